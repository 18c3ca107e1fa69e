// File hash: a short, stable fingerprint of a file's bytes (64-bit FNV-1a, hex), written into
// every frame's header so a frame can be traced to the exact shot file that made it.
#pragma once
#include <string>

namespace kao {

// 16 hex digits; throws InputError naming the file if it cannot be read.
std::string file_hash(const std::string& path);

}  // namespace kao
