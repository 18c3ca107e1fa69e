// An EXR file read through OpenEXRCore, OpenEXR's C library. Opening it parses the headers and
// nothing else (a chunk's offset is looked up when that chunk is asked for), so a damaged or
// hostile header is measured here, in microseconds, before OpenImageIO or OpenEXR's C++ reader
// allocate or scan anything for it. The fuzzer found both: a 607-byte file whose data window
// claims 8716800 x 256 pixels cost the C++ reader 36 s to refuse, and damaged frame headers cost it
// 10 s each. Used by the image input's size check and by the resume check.
#pragma once
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace kao {

struct ExrWindow {
    int min_x = 0, min_y = 0, max_x = -1, max_y = -1;
    long long width() const { return (long long)max_x - min_x + 1; }
    long long height() const { return (long long)max_y - min_y + 1; }
};

class ExrCoreFile {
public:
    // The file at `path`, or an encoded EXR held in memory (the bytes must outlive the object).
    // Neither throws: opened() says whether the headers parsed, error() why not. The parse is
    // strict: a required attribute missing, or one whose size does not fit its type, fails it (the
    // damaged frame headers that cost the C++ reader 10 s each fail here).
    static ExrCoreFile open(const std::string& path);
    static ExrCoreFile open_memory(const unsigned char* bytes, size_t size);
    ExrCoreFile(ExrCoreFile&&) noexcept;
    ExrCoreFile& operator=(ExrCoreFile&&) noexcept;
    ~ExrCoreFile();

    bool opened() const;
    // What OpenEXRCore reported, its messages joined by "; ".
    const std::string& error() const;

    int parts() const;
    ExrWindow data_window(int part) const;
    ExrWindow display_window(int part) const;
    std::vector<std::string> channels(int part) const;
    bool is_scanline(int part) const;
    // Whether this OpenEXRCore decodes the part's compression: Debian 12's 3.1 has no DWAA/DWAB
    // decoder in C (OpenEXR's C++ reader has).
    bool can_decode(int part) const;
    // Reads and decompresses every chunk of a scanline part into a small reused buffer (one chunk
    // at a time): "" when each one decoded, else the first failure.
    std::string decode_every_chunk(int part) const;

    struct Stream;  // the file or bytes and what the library said (exr_core_file.cpp)

private:
    ExrCoreFile();
    std::unique_ptr<Stream> stream_;
};

// Whether the bytes begin with the EXR magic number (0x76, 0x2f, 0x31, 0x01).
bool has_exr_magic(const unsigned char* bytes, size_t size);
bool file_has_exr_magic(const std::string& path);

}  // namespace kao
