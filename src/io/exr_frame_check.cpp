// The completeness check of an EXR frame through OpenEXR's multi-part reader (the writer makes one
// part, or two under DWA compression).
#include "io/exr_frame_check.h"
#include "io/aov_channels.h"
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputPart.h>
#include <OpenEXR/ImfMultiPartInputFile.h>
#include <algorithm>
#include <filesystem>

namespace kao {

ExpectedFrame expected_frame(const Format& format, const AovSelection& aovs) {
    ExpectedFrame e;
    e.display_width = format.width;
    e.display_height = format.height;
    e.channels = {"R", "G", "B", "A"};
    for (const AovChannels& a : aov_channels())
        if (aovs.*a.selected) e.channels.insert(e.channels.end(), a.channels.begin(), a.channels.end());
    std::sort(e.channels.begin(), e.channels.end());
    return e;
}

namespace {

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : " ") + n;
    return s;
}

// Decodes every scanline of one part, kBlock lines at a time into one reused float buffer.
void read_every_scanline(Imf::MultiPartInputFile& file, int part) {
    constexpr int kBlock = 32;
    Imf::InputPart in(file, part);
    const Imath::Box2i dw = in.header().dataWindow();
    const long width = long(dw.max.x) - dw.min.x + 1;
    std::vector<std::string> names;
    for (auto c = in.header().channels().begin(); c != in.header().channels().end(); ++c) names.emplace_back(c.name());
    std::vector<float> buffer(size_t(width) * kBlock * names.size());
    const size_t xs = sizeof(float) * names.size(), ys = xs * size_t(width);
    for (int y0 = dw.min.y; y0 <= dw.max.y; y0 += kBlock) {
        const int y1 = std::min(dw.max.y, y0 + kBlock - 1);
        Imf::FrameBuffer fb;
        // The slice's origin is pixel (0, 0); the buffer holds (dw.min.x, y0) onwards.
        char* base = reinterpret_cast<char*>(buffer.data()) - long(dw.min.x) * long(xs) - long(y0) * long(ys);
        for (size_t c = 0; c < names.size(); ++c)
            fb.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xs, ys));
        in.setFrameBuffer(fb);
        in.readPixels(y0, y1);
    }
}

}  // namespace

FrameCheck check_exr_frame(const std::string& path, const ExpectedFrame& expected) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return {false, "missing"};
    try {
        Imf::MultiPartInputFile file(path.c_str());
        const Imath::Box2i display = file.header(0).displayWindow();
        const int w = display.max.x - display.min.x + 1, h = display.max.y - display.min.y + 1;
        if (w != expected.display_width || h != expected.display_height)
            return {false, "is " + std::to_string(w) + "x" + std::to_string(h) + ", the shot renders " +
                               std::to_string(expected.display_width) + "x" + std::to_string(expected.display_height)};
        std::vector<std::string> channels;
        for (int p = 0; p < file.parts(); ++p)
            for (auto c = file.header(p).channels().begin(); c != file.header(p).channels().end(); ++c)
                channels.emplace_back(c.name());
        std::sort(channels.begin(), channels.end());
        if (channels != expected.channels)
            return {false, "has channels " + joined(channels) + ", the shot writes " + joined(expected.channels)};
        for (int p = 0; p < file.parts(); ++p) read_every_scanline(file, p);
    } catch (const std::exception& e) {
        return {false, std::string("truncated or corrupt: ") + e.what()};
    }
    return {true, ""};
}

}  // namespace kao
