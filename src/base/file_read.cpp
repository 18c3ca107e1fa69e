// Whole-file reads: the bytes of a file, or an InputError naming it.
#include "base/file_read.h"
#include "base/error.h"
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

namespace kao {

namespace {

template <class Bytes>
Bytes read_whole(const std::string& path, const std::string& kind) {
    std::ifstream in(path, std::ios::binary);
    const int error = errno;  // before the message's strings are built
    if (!in) throw InputError(path, "", "cannot read the " + kind + ": " + std::strerror(error));
    Bytes bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(path, "", "cannot read the " + kind + ": read error");
    return bytes;
}

}  // namespace

std::string read_text_file(const std::string& path, const std::string& kind) {
    return read_whole<std::string>(path, kind);
}

std::vector<unsigned char> read_file_bytes(const std::string& path, const std::string& kind) {
    return read_whole<std::vector<unsigned char>>(path, kind);
}

}  // namespace kao
