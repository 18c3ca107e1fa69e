// GltfBuilder: buffers, views and accessors of a glTF model, and the .glb file.
#include "export/gltf_builder.h"
#include "base/error.h"
#include <algorithm>
#include <cstring>
#include <limits>

namespace kao {

namespace tg = tinygltf;

GltfBuilder::GltfBuilder() {
    model_.asset.version = "2.0";
    model_.asset.generator = std::string("kao ") + KAO_VERSION_STRING;
    model_.buffers.emplace_back();
}

int GltfBuilder::add_view(const void* data, size_t bytes, int target) {
    std::vector<unsigned char>& buf = model_.buffers[0].data;
    buf.resize((buf.size() + 3) & ~size_t(3), 0);  // every view 4-byte aligned
    tg::BufferView view;
    view.buffer = 0;
    view.byteOffset = buf.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), p, p + bytes);
    model_.bufferViews.push_back(view);
    return int(model_.bufferViews.size() - 1);
}

int GltfBuilder::add_accessor(int view, int component, int type, size_t count, std::vector<double> min,
                              std::vector<double> max) {
    tg::Accessor a;
    a.bufferView = view;
    a.componentType = component;
    a.type = type;
    a.count = count;
    a.minValues = std::move(min);
    a.maxValues = std::move(max);
    model_.accessors.push_back(a);
    return int(model_.accessors.size() - 1);
}

namespace {

// Per-component bounds of `n` elements of `k` floats.
void bounds(const float* v, size_t n, int k, std::vector<double>& lo, std::vector<double>& hi) {
    lo.assign(size_t(k), std::numeric_limits<double>::infinity());
    hi.assign(size_t(k), -std::numeric_limits<double>::infinity());
    for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < k; ++c) {
            lo[size_t(c)] = std::min(lo[size_t(c)], double(v[i * size_t(k) + size_t(c)]));
            hi[size_t(c)] = std::max(hi[size_t(c)], double(v[i * size_t(k) + size_t(c)]));
        }
}

}  // namespace

int GltfBuilder::add_vec3(const std::vector<Vec3f>& v, bool with_bounds, int target) {
    std::vector<double> lo, hi;
    if (with_bounds) bounds(&v[0].x, v.size(), 3, lo, hi);
    const int view = add_view(v.data(), v.size() * sizeof(Vec3f), target);
    return add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, v.size(), lo, hi);
}

int GltfBuilder::add_vec2(const std::vector<Vec2f>& v, int target) {
    const int view = add_view(v.data(), v.size() * sizeof(Vec2f), target);
    return add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, v.size());
}

int GltfBuilder::add_vec4(const std::vector<float>& xyzw, int target) {
    const int view = add_view(xyzw.data(), xyzw.size() * sizeof(float), target);
    return add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, xyzw.size() / 4);
}

int GltfBuilder::add_scalars(const std::vector<float>& s, bool with_bounds, int target) {
    std::vector<double> lo, hi;
    if (with_bounds) bounds(s.data(), s.size(), 1, lo, hi);
    const int view = add_view(s.data(), s.size() * sizeof(float), target);
    return add_accessor(view, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, s.size(), lo, hi);
}

int GltfBuilder::add_indices(const std::vector<uint32_t>& i) {
    const int view = add_view(i.data(), i.size() * sizeof(uint32_t), 34963);
    return add_accessor(view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, i.size());
}

int GltfBuilder::add_png(const std::vector<unsigned char>& png, const std::string& name) {
    tg::Image image;
    image.name = name;
    image.mimeType = "image/png";
    image.bufferView = add_view(png.data(), png.size(), 0);
    model_.images.push_back(image);
    return int(model_.images.size() - 1);
}

void GltfBuilder::use_extension(const std::string& name) {
    if (std::find(model_.extensionsUsed.begin(), model_.extensionsUsed.end(), name) == model_.extensionsUsed.end())
        model_.extensionsUsed.push_back(name);
}

void GltfBuilder::write_glb(const std::string& path) {
    model_.buffers[0].data.resize((model_.buffers[0].data.size() + 3) & ~size_t(3), 0);
    tg::TinyGLTF writer;
    // Images are already PNG bytes in bufferViews: nothing for tinygltf to encode or embed.
    if (!writer.WriteGltfSceneToFile(&model_, path, /*embedImages=*/false, /*embedBuffers=*/true,
                                     /*prettyPrint=*/false, /*writeBinary=*/true))
        throw RenderError(path + ": cannot write the glTF file");
}

}  // namespace kao
