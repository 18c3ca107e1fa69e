// The photographer that tools/photograph is, as a piece the tools share (tools/photograph on a
// mesh file, tools/bench --expression-truth on the head model's identities) [S4.1-S4.3]: a front
// and a side picture of a textured head by parallel projection, unlit, and face.json with the
// landmarks' pixel positions on the pictures that show them, as a user would click them.
// Conventions: tools/photograph --help (the mesh's frame: +Y up, facing +Z, the subject's left +X).
#pragma once
#include "base/math.h"
#include "face/landmarks.h"
#include "io/gltf_mesh.h"
#include <cmath>
#include <string>
#include <vector>

namespace photographer {

// The texture: the scan's colour map. Its values are kept as stored (sRGB-encoded): the photos
// only copy texture colours, so they are written back unchanged, with no colour conversion.

struct Texture {
    int width = 0, height = 0;
    std::vector<float> rgb;

    kao::Vec3f texel(int x, int y) const {  // wraps around (glTF's default sampler, REPEAT)
        x = ((x % width) + width) % width;
        y = ((y % height) + height) % height;
        const float* p = &rgb[3 * (size_t(y) * size_t(width) + size_t(x))];
        return kao::Vec3f(p[0], p[1], p[2]);
    }
    // Bilinear, with v bottom-up: image row = (1 - v) * height (how the scan's map is meant).
    kao::Vec3f lookup(const kao::Vec2f& uv) const {
        const float fx = uv.x * float(width) - 0.5f, fy = (1.0f - uv.y) * float(height) - 0.5f;
        const float x0 = std::floor(fx), y0 = std::floor(fy), ax = fx - x0, ay = fy - y0;
        const int x = int(x0), y = int(y0);
        const kao::Vec3f top = texel(x, y) * (1 - ax) + texel(x + 1, y) * ax;
        const kao::Vec3f bottom = texel(x, y + 1) * (1 - ax) + texel(x + 1, y + 1) * ax;
        return top * (1 - ay) + bottom * ay;
    }
};

// The texture as an image file holds it (any image OpenImageIO reads).
Texture load_texture(const std::string& path);
// One colour everywhere (sRGB-encoded): a head without a colour map.
Texture plain_texture(const kao::Vec3f& srgb);

// A landmark's point in the mesh's frame.
struct Placed {
    kao::Landmark landmark;
    kao::Vec3d position;
};

// A landmark file's points {"prn": [x, y, z], ...}, in the landmark table's order; an unknown name
// is an InputError at its pointer.
std::vector<Placed> load_landmarks(const std::string& path);

struct Settings {
    int size = 1024;            // photo height in pixels
    std::string side = "right"; // which side of the subject the side photo shows
    bool keep_hidden = false;   // write hidden points at their projection, as a user would estimate them
};

// Writes OUT/front.png, OUT/side.png and OUT/face.json (named `name`) of `mesh` (TEXCOORD_0
// needed); `head` names the mesh in messages.
void photograph(const kao::TexturedMesh& mesh, const std::string& head, const std::string& name, const Texture& texture,
                const std::vector<Placed>& landmarks, const std::string& out, const Settings& settings);

}  // namespace photographer
