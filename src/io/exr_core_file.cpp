// ExrCoreFile: OpenEXRCore contexts over kao's own read callbacks (pread on a file descriptor, or
// a copy out of memory), so every message the library reports lands in the Stream that the
// context's user data points at, and nothing is printed.
#include "io/exr_core_file.h"
#include <OpenEXR/openexr.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cstring>

namespace kao {

struct ExrCoreFile::Stream {
    int fd = -1;
    const unsigned char* bytes = nullptr;
    size_t size = 0;
    exr_context_t context = nullptr;
    std::string error;

    ~Stream() {
        if (context) exr_finish(&context);
        if (fd >= 0) ::close(fd);
    }
};

namespace {

using Stream = ExrCoreFile::Stream;

Stream& stream_of(exr_const_context_t ctxt) {
    void* data = nullptr;
    exr_get_user_data(ctxt, &data);
    return *static_cast<Stream*>(data);
}

void keep_error(exr_const_context_t ctxt, exr_result_t code, const char* message) {
    Stream& s = stream_of(ctxt);
    if (!s.error.empty()) s.error += "; ";
    s.error += message && *message ? message : exr_get_default_error_message(code);
}

int64_t read_bytes(exr_const_context_t, void* data, void* buffer, uint64_t size, uint64_t offset,
                   exr_stream_error_func_ptr_t) {
    const Stream& s = *static_cast<const Stream*>(data);
    if (s.fd >= 0) {
        uint64_t done = 0;
        while (done < size) {
            const ssize_t n = ::pread(s.fd, static_cast<char*>(buffer) + done, size - done, off_t(offset + done));
            if (n < 0) return -1;
            if (n == 0) break;
            done += uint64_t(n);
        }
        return int64_t(done);
    }
    if (offset >= s.size) return 0;
    const uint64_t n = std::min<uint64_t>(size, s.size - offset);
    std::memcpy(buffer, s.bytes + offset, n);
    return int64_t(n);
}

int64_t stream_size(exr_const_context_t, void* data) {
    const Stream& s = *static_cast<const Stream*>(data);
    if (s.fd < 0) return int64_t(s.size);
    struct stat st {};
    return ::fstat(s.fd, &st) == 0 ? int64_t(st.st_size) : -1;
}

// Starts reading the headers of the stream, keeping any failure in s.error.
void start(Stream& s, const char* name) {
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.user_data = &s;
    init.error_handler_fn = keep_error;
    init.read_fn = read_bytes;
    init.size_fn = stream_size;
    // A chunk table that does not hold together is an error, not something to rebuild by
    // scanning the file; a header is taken as the format defines it, without fix-ups.
    init.flags = EXR_CONTEXT_FLAG_DISABLE_CHUNK_RECONSTRUCTION | EXR_CONTEXT_FLAG_STRICT_HEADER;
    const exr_result_t rv = exr_start_read(&s.context, name, &init);
    if (rv != EXR_ERR_SUCCESS) {
        if (s.context) exr_finish(&s.context);
        s.context = nullptr;
        if (s.error.empty()) s.error = exr_get_default_error_message(rv);
    }
}

ExrWindow window_of(const exr_attr_box2i_t& b) { return {b.min.x, b.min.y, b.max.x, b.max.y}; }

}  // namespace

ExrCoreFile::ExrCoreFile() : stream_(std::make_unique<Stream>()) {}
ExrCoreFile::ExrCoreFile(ExrCoreFile&&) noexcept = default;
ExrCoreFile& ExrCoreFile::operator=(ExrCoreFile&&) noexcept = default;
ExrCoreFile::~ExrCoreFile() = default;

ExrCoreFile ExrCoreFile::open(const std::string& path) {
    ExrCoreFile f;
    f.stream_->fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (f.stream_->fd < 0) {
        f.stream_->error = std::string("cannot open the file: ") + std::strerror(errno);
        return f;
    }
    start(*f.stream_, path.c_str());
    return f;
}

ExrCoreFile ExrCoreFile::open_memory(const unsigned char* bytes, size_t size) {
    ExrCoreFile f;
    f.stream_->bytes = bytes;
    f.stream_->size = size;
    start(*f.stream_, "memory.exr");
    return f;
}

bool ExrCoreFile::opened() const { return stream_->context != nullptr; }
const std::string& ExrCoreFile::error() const { return stream_->error; }

int ExrCoreFile::parts() const {
    int n = 0;
    if (opened()) exr_get_count(stream_->context, &n);
    return n;
}

ExrWindow ExrCoreFile::data_window(int part) const {
    exr_attr_box2i_t b{};
    if (exr_get_data_window(stream_->context, part, &b) != EXR_ERR_SUCCESS) return {};
    return window_of(b);
}

ExrWindow ExrCoreFile::display_window(int part) const {
    exr_attr_box2i_t b{};
    if (exr_get_display_window(stream_->context, part, &b) != EXR_ERR_SUCCESS) return {};
    return window_of(b);
}

std::vector<std::string> ExrCoreFile::channels(int part) const {
    const exr_attr_chlist_t* list = nullptr;
    std::vector<std::string> names;
    if (exr_get_channels(stream_->context, part, &list) != EXR_ERR_SUCCESS || !list) return names;
    for (int c = 0; c < list->num_channels; ++c) names.emplace_back(list->entries[c].name.str);
    return names;
}

bool ExrCoreFile::is_scanline(int part) const {
    exr_storage_t storage = EXR_STORAGE_LAST_TYPE;
    return exr_get_storage(stream_->context, part, &storage) == EXR_ERR_SUCCESS && storage == EXR_STORAGE_SCANLINE;
}

bool ExrCoreFile::can_decode(int part) const {
    exr_compression_t c = EXR_COMPRESSION_LAST_TYPE;
    if (exr_get_compression(stream_->context, part, &c) != EXR_ERR_SUCCESS) return false;
    return c != EXR_COMPRESSION_DWAA && c != EXR_COMPRESSION_DWAB && c != EXR_COMPRESSION_LAST_TYPE;
}

std::string ExrCoreFile::decode_every_chunk(int part) const {
    const exr_context_t ctxt = stream_->context;
    const ExrWindow dw = data_window(part);
    int32_t lines = 0;
    if (exr_get_scanlines_per_chunk(ctxt, part, &lines) != EXR_ERR_SUCCESS || lines <= 0)
        return "the part's scanlines per chunk cannot be read";
    std::vector<float> buffer;
    for (long long y = dw.min_y; y <= dw.max_y; y += lines) {
        exr_chunk_info_t chunk{};
        exr_decode_pipeline_t decoder = EXR_DECODE_PIPELINE_INITIALIZER;
        stream_->error.clear();
        exr_result_t rv = exr_read_scanline_chunk_info(ctxt, part, int(y), &chunk);
        if (rv == EXR_ERR_SUCCESS) rv = exr_decoding_initialize(ctxt, part, &chunk, &decoder);
        if (rv == EXR_ERR_SUCCESS) {
            // Each channel decodes as float into its own plane of the one buffer.
            size_t plane = 0;
            for (int c = 0; c < decoder.channel_count; ++c)
                plane = std::max(plane, size_t(std::max(0, decoder.channels[c].width)) * size_t(std::max(0, decoder.channels[c].height)));
            buffer.assign(plane * size_t(std::max<int16_t>(decoder.channel_count, 1)), 0.0f);
            for (int c = 0; c < decoder.channel_count; ++c) {
                exr_coding_channel_info_t& ch = decoder.channels[c];
                ch.decode_to_ptr = reinterpret_cast<uint8_t*>(buffer.data() + plane * size_t(c));
                ch.user_bytes_per_element = 4;
                ch.user_data_type = EXR_PIXEL_FLOAT;
                ch.user_pixel_stride = 4;
                ch.user_line_stride = 4 * ch.width;
            }
            rv = exr_decoding_choose_default_routines(ctxt, part, &decoder);
            if (rv == EXR_ERR_SUCCESS) rv = exr_decoding_run(ctxt, part, &decoder);
        }
        exr_decoding_destroy(ctxt, &decoder);
        if (rv != EXR_ERR_SUCCESS)
            return "the scanlines from " + std::to_string(y) + " do not decode (" +
                   (stream_->error.empty() ? std::string(exr_get_default_error_message(rv)) : stream_->error) + ")";
    }
    return "";
}

bool has_exr_magic(const unsigned char* bytes, size_t size) {
    return size >= 4 && bytes[0] == 0x76 && bytes[1] == 0x2f && bytes[2] == 0x31 && bytes[3] == 0x01;
}

bool file_has_exr_magic(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return false;
    unsigned char magic[4] = {};
    const ssize_t n = ::read(fd, magic, sizeof magic);
    ::close(fd);
    return n == 4 && has_exr_magic(magic, 4);
}

}  // namespace kao
