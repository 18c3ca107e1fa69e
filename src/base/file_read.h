// Whole-file reads with one error for a file that cannot be read, naming the file and its kind.
#pragma once
#include <string>
#include <vector>

namespace kao {

// The file's bytes. InputError(path, "", "cannot read the <kind>: <reason>") when it cannot be
// opened or read, e.g. kind "shot file": "cannot read the shot file: No such file or directory".
std::string read_text_file(const std::string& path, const std::string& kind);
// The same as bytes, for binary formats.
std::vector<unsigned char> read_file_bytes(const std::string& path, const std::string& kind);

}  // namespace kao
