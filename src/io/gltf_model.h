// glTF 2.0 files (.gltf JSON or .glb binary) parsed with tinygltf for kao's readers (the mesh and
// prop loader io/gltf_mesh, the camera reader io/gltf_camera): read and parse with messages that
// name the file, images' encoded bytes kept on request, and numeric accessors read with every
// index and byte range checked.
#pragma once
#include <tiny_gltf.h>
#include <memory>
#include <string>
#include <vector>

namespace kao {

// The JSON pointer of an element of a top-level array: "/nodes/3".
std::string gltf_pointer(const std::string& array, size_t index);

// Each image's encoded bytes as tinygltf found them (an external file's contents, a data URI's,
// a buffer view's), still encoded: decoding them is the reader's business.
struct GltfImageBytes {
    std::vector<std::shared_ptr<const std::vector<unsigned char>>> bytes;  // per image, null if none
    // Per image, "" if none: what is wrong with where its bytes are (a buffer view past the end of
    // its buffer, which tinygltf does not check), for the reader to report at the image.
    std::vector<std::string> problems;
};

// Reads and parses the file. Images are never decoded; with `images`, their encoded bytes are
// kept there, without it they are not even loaded. Throws InputError(path, "", what) for an
// unreadable, empty or truncated file, or one tinygltf cannot parse (its message on one line).
tinygltf::Model load_gltf_model(const std::string& path, GltfImageBytes* images = nullptr);

// A parsed file and its path, for the messages of what is read from it.
struct GltfFile {
    const std::string& path;
    const tinygltf::Model& model;
    [[noreturn]] void fail(const std::string& where, const std::string& what) const;

    // Accessor `index`, used at `used_at` (a pointer, for the message if it does not exist).
    const tinygltf::Accessor& accessor(int index, const std::string& used_at) const;
    // Its elements, `components` numbers each, as doubles (normalized integers mapped to [0, 1]
    // or [-1, 1]; an accessor without a buffer view is all zeros); a missing buffer or buffer
    // view, a byte range past its end, a type other than `components` numbers and sparse
    // storage are InputErrors at the accessor's pointer.
    std::vector<double> read(int index, const std::string& used_at, int components) const;
};

}  // namespace kao
