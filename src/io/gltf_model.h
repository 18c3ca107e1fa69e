// glTF 2.0 files (.gltf JSON or .glb binary) parsed with tinygltf for kao's readers (the camera
// reader; io/gltf_mesh has its own copy of these steps): read and parse with messages that name
// the file, and numeric accessors read with every index and byte range checked.
#pragma once
#include <tiny_gltf.h>
#include <string>
#include <vector>

namespace kao {

// The JSON pointer of an element of a top-level array: "/nodes/3".
std::string gltf_pointer(const std::string& array, size_t index);

// Reads and parses the file (images are not decoded). Throws InputError(path, "", what) for an
// unreadable, empty or truncated file, or one tinygltf cannot parse (its message on one line).
tinygltf::Model load_gltf_model(const std::string& path);

// A parsed file and its path, for the messages of what is read from it.
struct GltfFile {
    const std::string& path;
    const tinygltf::Model& model;
    [[noreturn]] void fail(const std::string& where, const std::string& what) const;

    // Accessor `index`, used at `used_at` (a pointer, for the message if it does not exist).
    const tinygltf::Accessor& accessor(int index, const std::string& used_at) const;
    // Its elements, `components` numbers each, as doubles (normalized integers mapped to [0, 1]
    // or [-1, 1]); a missing buffer or buffer view, a byte range past its end, a type other
    // than `components` numbers and sparse storage are InputErrors at the accessor's pointer.
    std::vector<double> read(int index, const std::string& used_at, int components) const;
};

}  // namespace kao
