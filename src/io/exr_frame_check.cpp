// The completeness check of an EXR frame: its headers through OpenEXRCore (io/exr_core_file), then
// every chunk decoded, by OpenEXRCore or, for the DWA part it cannot decode, by OpenEXR's C++ reader
// (the writer makes one part, or two under DWA compression).
#include "io/exr_frame_check.h"
#include "io/aov_channels.h"
#include "io/exr_core_file.h"
#include "io/shot_limits.h"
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

// Decodes every scanline of a part that OpenEXRCore cannot (DWA, io/exr_core_file) with OpenEXR's
// C++ reader, kBlock lines at a time into one reused float buffer; "" or the failure. Its header has
// passed the strict parse by then.
std::string read_every_scanline(const std::string& path, int part) {
    constexpr int kBlock = 32;
    try {
        Imf::MultiPartInputFile file(path.c_str());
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
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

std::string size_text(const ExrWindow& w) { return std::to_string(w.width()) + "x" + std::to_string(w.height()); }

}  // namespace

FrameCheck check_exr_frame(const std::string& path, const ExpectedFrame& expected) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return {false, "missing"};
    const ExrCoreFile file = ExrCoreFile::open(path);
    if (!file.opened()) return {false, "truncated or corrupt: " + file.error()};
    const ExrWindow display = file.display_window(0);
    if (display.width() != expected.display_width || display.height() != expected.display_height)
        return {false, "is " + size_text(display) + ", the shot renders " + std::to_string(expected.display_width) + "x" +
                           std::to_string(expected.display_height)};
    std::vector<std::string> channels;
    for (int p = 0; p < file.parts(); ++p) {
        if (!file.is_scanline(p)) return {false, "part " + std::to_string(p) + " is not scanline storage, as kao writes"};
        // A damaged header may claim any size; kao's frames, overscan included, are within the limit.
        const ExrWindow data = file.data_window(p);
        if (data.width() <= 0 || data.height() <= 0 || data.width() * data.height() > kMaxFramePixels)
            return {false, "truncated or corrupt: part " + std::to_string(p) + "'s data window claims " + size_text(data) +
                               " pixels"};
        for (std::string& c : file.channels(p)) channels.push_back(std::move(c));
    }
    std::sort(channels.begin(), channels.end());
    if (channels != expected.channels)
        return {false, "has channels " + joined(channels) + ", the shot writes " + joined(expected.channels)};
    for (int p = 0; p < file.parts(); ++p) {
        const std::string why = file.can_decode(p) ? file.decode_every_chunk(p) : read_every_scanline(path, p);
        if (!why.empty()) return {false, "truncated or corrupt: " + why};
    }
    return {true, ""};
}

}  // namespace kao
