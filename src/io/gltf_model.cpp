// glTF 2.0 parsing, image bytes and accessor reading for every glTF reader in kao (Debian ships
// tinygltf as a shared library, so there is no TINYGLTF_IMPLEMENTATION here).
#include "io/gltf_model.h"
#include "base/error.h"
#include "base/file_read.h"
#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <limits>

namespace kao {

namespace tg = tinygltf;

namespace {

// ---------------------------------------------------------------------------------------------
// The file

std::vector<unsigned char> file_bytes(const std::string& path) {
    std::vector<unsigned char> bytes = read_file_bytes(path, "glTF file");
    if (bytes.empty()) throw InputError(path, "", "empty file: expected glTF 2.0 (.gltf JSON or .glb binary)");
    if (bytes.size() > std::numeric_limits<uint32_t>::max())
        throw InputError(path, "", "larger than 4 GB, which glTF does not allow");
    return bytes;
}

uint32_t little_endian_u32(const unsigned char* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

// A GLB cut short (an interrupted copy) is said so plainly, before tinygltf reads past its end.
void check_glb_length(const std::string& path, const std::vector<unsigned char>& bytes) {
    constexpr size_t kHeaders = 20;  // the 12-byte file header and the JSON chunk's 8-byte header
    if (bytes.size() < kHeaders)
        throw InputError(path, "", "truncated GLB: " + std::to_string(bytes.size()) +
                                       " bytes, less than the 20-byte header");
    const uint32_t declared = little_endian_u32(&bytes[8]);
    if (declared > bytes.size())
        throw InputError(path, "", "truncated GLB: the header declares " + std::to_string(declared) +
                                       " bytes, the file has " + std::to_string(bytes.size()));
}

// Without GltfImageBytes, images are not needed: skip loading them.
bool skip_image(tg::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;
}

// With GltfImageBytes, each image's bytes are kept as tinygltf hands them over. It hands a buffer
// view's bytes over without checking the view against its buffer, so that is checked here first.
struct ImageKeeper {
    const tg::Model* model;  // being loaded: its buffers and views come before its images
    GltfImageBytes* kept;
};

bool keep_image(tg::Image* image, const int index, std::string*, std::string*, int, int, const unsigned char* data,
                int size, void* user) {
    const ImageKeeper& keeper = *static_cast<const ImageKeeper*>(user);
    GltfImageBytes& kept = *keeper.kept;
    const size_t i = size_t(index);
    if (kept.bytes.size() <= i) {
        kept.bytes.resize(i + 1);
        kept.problems.resize(i + 1);
    }
    if (image->bufferView >= 0) {
        const tg::BufferView& view = keeper.model->bufferViews[size_t(image->bufferView)];  // tinygltf checked the index
        const size_t have = keeper.model->buffers[size_t(view.buffer)].data.size();
        if (view.byteOffset > have || view.byteLength > have - view.byteOffset) {
            kept.problems[i] = "its buffer view " + std::to_string(image->bufferView) + " reaches past the end of buffer " +
                               std::to_string(view.buffer) + " (" + std::to_string(have) + " bytes)";
            return true;
        }
    }
    if (size > 0) kept.bytes[i] = std::make_shared<const std::vector<unsigned char>>(data, data + size);
    return true;
}

// tinygltf's errors are lines: one line, "; " between them.
std::string on_one_line(std::string s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    for (size_t i = 0; (i = s.find('\n', i)) != std::string::npos;) s.replace(i, 1, "; ");
    return s.empty() ? "unknown error" : s;
}

// ---------------------------------------------------------------------------------------------
// Accessor components

size_t component_bytes(int type) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
    }
}

template <class T>
double stored(const unsigned char* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return double(v);
}

// One component; normalized integers as glTF 2.0 section 3.11 maps them.
double component(const unsigned char* p, int type, bool normalized) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return normalized ? std::max(stored<int8_t>(p) / 127.0, -1.0) : stored<int8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? stored<uint8_t>(p) / 255.0 : stored<uint8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_SHORT: return normalized ? std::max(stored<int16_t>(p) / 32767.0, -1.0) : stored<int16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return normalized ? stored<uint16_t>(p) / 65535.0 : stored<uint16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return normalized ? stored<uint32_t>(p) / 4294967295.0 : stored<uint32_t>(p);
    default: return stored<float>(p);
    }
}

const char* type_name(int components) {
    static const char* const names[] = {"?", "SCALAR", "VEC2", "VEC3", "VEC4"};
    return names[components >= 1 && components <= 4 ? components : 0];
}

}  // namespace

std::string gltf_pointer(const std::string& array, size_t index) { return "/" + array + "/" + std::to_string(index); }

tg::Model load_gltf_model(const std::string& path, GltfImageBytes* images) {
    const std::vector<unsigned char> bytes = file_bytes(path);
    tg::Model model;
    ImageKeeper keeper{&model, images};
    tg::TinyGLTF loader;
    if (images)
        loader.SetImageLoader(keep_image, &keeper);
    else
        loader.SetImageLoader(skip_image, nullptr);
    const std::string folder = std::filesystem::path(path).parent_path().string();
    std::string err, warn;
    const bool glb = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    if (glb) check_glb_length(path, bytes);
    const bool ok = glb ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), folder)
                        : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                                     unsigned(bytes.size()), folder);
    if (!ok) throw InputError(path, "", "cannot load the glTF: " + on_one_line(err));
    return model;
}

void GltfFile::fail(const std::string& where, const std::string& what) const { throw InputError(path, where, what); }

const tg::Accessor& GltfFile::accessor(int index, const std::string& used_at) const {
    if (index < 0 || size_t(index) >= model.accessors.size())
        fail(used_at, "missing accessor: accessor " + std::to_string(index) + " does not exist (the file has " +
                          std::to_string(model.accessors.size()) + ")");
    return model.accessors[size_t(index)];
}

std::vector<double> GltfFile::read(int index, const std::string& used_at, int components) const {
    const tg::Accessor& a = accessor(index, used_at);
    const std::string where = gltf_pointer("accessors", size_t(index));
    if (tg::GetNumComponentsInType(uint32_t(a.type)) != components)
        fail(where + "/type", std::string("expected ") + type_name(components) + " for " + used_at);
    const size_t size = component_bytes(a.componentType);
    if (size == 0) fail(where + "/componentType", "unsupported component type " + std::to_string(a.componentType));
    if (a.sparse.isSparse) fail(where + "/sparse", "sparse accessors are not supported");
    constexpr size_t kMaxCount = size_t(1) << 28;
    if (a.count > kMaxCount) fail(where + "/count", std::to_string(a.count) + " elements: too many");
    std::vector<double> out(a.count * size_t(components), 0.0);
    if (a.bufferView < 0) return out;  // glTF: an accessor without a buffer view is all zeros
    if (size_t(a.bufferView) >= model.bufferViews.size())
        fail(where + "/bufferView", "missing buffer view: buffer view " + std::to_string(a.bufferView) +
                                        " does not exist (the file has " + std::to_string(model.bufferViews.size()) + ")");
    const tg::BufferView& view = model.bufferViews[size_t(a.bufferView)];
    const std::string view_where = gltf_pointer("bufferViews", size_t(a.bufferView));
    if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
        fail(view_where + "/buffer", "missing buffer: buffer " + std::to_string(view.buffer) +
                                         " does not exist (the file has " + std::to_string(model.buffers.size()) + ")");
    const std::vector<unsigned char>& data = model.buffers[size_t(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
        fail(view_where, "buffer " + std::to_string(view.buffer) + " has " + std::to_string(data.size()) +
                             " bytes, the buffer view needs " + std::to_string(view.byteOffset + view.byteLength));
    const size_t element = size * size_t(components);
    const size_t stride = view.byteStride ? view.byteStride : element;
    // Each bound is checked before it goes into a product, so a huge count cannot wrap around.
    if (a.count > 0 && (a.byteOffset > view.byteLength || a.count > view.byteLength ||
                        (a.count > 1 && stride > view.byteLength) ||
                        a.byteOffset + stride * (a.count - 1) + element > view.byteLength))
        fail(where, "its " + std::to_string(a.count) + " elements reach past the end of buffer view " +
                        std::to_string(a.bufferView));
    const unsigned char* p = data.data() + view.byteOffset + a.byteOffset;
    for (size_t e = 0; e < a.count; ++e)
        for (int c = 0; c < components; ++c)
            out[e * size_t(components) + size_t(c)] = component(p + e * stride + size_t(c) * size, a.componentType, a.normalized);
    return out;
}

}  // namespace kao
