// PropTexture: a prop's base-colour texture, decoded into the working space, with the glTF
// sampler's wrap modes and filter. Texture coordinates are glTF's: (0, 0) the image's top-left
// corner, u to the right, v down.
#pragma once
#include <vector>

namespace kao {

enum class TextureWrap { Repeat, ClampToEdge, MirroredRepeat };

struct PropTexture {
    int width = 0, height = 0;
    std::vector<float> rgb;  // scene-linear working space, 3 per texel, rows top to bottom
    TextureWrap wrap_u = TextureWrap::Repeat, wrap_v = TextureWrap::Repeat;
    bool nearest = false;  // else bilinear
};

}  // namespace kao
