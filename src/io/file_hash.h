// File hash: a short, stable fingerprint of a file's bytes (64-bit FNV-1a, hex), written into
// every frame's header so a frame can be traced to the exact shot file that made it. load_shot
// takes it from the bytes it parsed, so the file is read once.
#pragma once
#include <string>

namespace kao {

// 16 hex digits.
std::string bytes_hash(const std::string& bytes);

}  // namespace kao
