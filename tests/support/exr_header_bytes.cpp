// The EXR header's attributes are walked as the file format lays them out: after the magic number
// and version (8 bytes), each attribute is its name and type name (zero-terminated), a 32-bit
// little-endian size and that many bytes of value; an empty name ends the header.
#include "support/exr_header_bytes.h"
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace kao::test {

namespace {

void put_int32(std::string& bytes, size_t at, int32_t v) {
    for (int i = 0; i < 4; ++i) bytes[at + size_t(i)] = char((uint32_t(v) >> (8 * i)) & 0xff);
}

int32_t int32_at(const std::string& bytes, size_t at) {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= uint32_t(uint8_t(bytes[at + size_t(i)])) << (8 * i);
    return int32_t(v);
}

}  // namespace

std::string with_exr_data_window(std::string exr, int min_x, int min_y, int max_x, int max_y) {
    size_t at = 8;
    while (at < exr.size() && exr[at] != '\0') {
        const std::string name = exr.c_str() + at;
        at += name.size() + 1;
        const std::string type = exr.c_str() + at;
        at += type.size() + 1;
        const int32_t size = int32_at(exr, at);
        at += 4;
        if (name == "dataWindow" && type == "box2i" && size == 16) {
            put_int32(exr, at, min_x);
            put_int32(exr, at + 4, min_y);
            put_int32(exr, at + 8, max_x);
            put_int32(exr, at + 12, max_y);
            return exr;
        }
        at += size_t(size);
    }
    throw std::runtime_error("with_exr_data_window: the bytes hold no dataWindow attribute");
}

}  // namespace kao::test
