// Test support: a small glTF scene built with GltfBuilder, as an exporter writes one: a textured
// unit quad under a two-node hierarchy, its base-colour image a PNG embedded in the buffer or an
// external file; and PNGs encoded by OpenImageIO.
#pragma once
#include "support/gltf_builder.h"
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace kao::test {

// The quad: corners (-0.5, -0.5, 0) .. (0.5, 0.5, 0) facing +Z, TEXCOORD_0 with the image's
// top-left (0, 0) at the corner (-0.5, 0.5), so the image appears upright seen from +Z; vertex
// order bottom-left, bottom-right, top-right, top-left; normals +Z. Node 0 (the scene's root)
// holds `parent_*` and node 1, its child, which holds the mesh and `child_scale`.
struct QuadScene {
    std::array<double, 3> parent_translation{0, 0, 0};
    std::array<double, 4> parent_rotation{0, 0, 0, 1};  // quaternion (x, y, z, w)
    double child_scale = 1.0;
    std::vector<unsigned char> png;  // the base-colour image embedded in the buffer; empty: none
    std::string mime_type = "image/png";  // the embedded image's
    std::string image_uri;           // or an external base-colour image; "": none
    std::array<double, 4> base_color_factor{1, 1, 1, 1};
    double metallic = 0.0, roughness = 1.0;
    int mag_filter = -1;  // the sampler's (-1: unset)
};
// The quad's glTF (write it with write_glb or write_gltf; an external image is the caller's file).
GltfBuilder quad_gltf(const QuadScene& scene);

// An 8-bit RGB image file's bytes (`extension` "png" or "jpg") of `width` x `height` texels
// (rows top to bottom).
std::vector<unsigned char> image_bytes(const std::string& extension, int width, int height, const std::vector<uint8_t>& rgb);

// 2x2 texels: the left column `left`, the right column `right`.
std::vector<unsigned char> two_column_png(const std::array<uint8_t, 3>& left, const std::array<uint8_t, 3>& right);

}  // namespace kao::test
