// File hash: FNV-1a over the bytes.
#include "io/file_hash.h"
#include <cstdint>
#include <cstdio>

namespace kao {

std::string bytes_hash(const std::string& bytes) {
    uint64_t h = 0xcbf29ce484222325ull;
    for (const char c : bytes) {
        h ^= uint8_t(c);
        h *= 0x100000001b3ull;
    }
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return hex;
}

}  // namespace kao
