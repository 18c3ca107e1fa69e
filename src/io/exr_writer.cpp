// EXR writing with OpenEXR's C++ API: the header (OpenEXR's standard attributes where it has one),
// the data and display windows, half RGBA, and the AOVs as FLOAT slices read straight from the film.
//
// Z is the Film's depth as-is: camera-space distance along the view axis, FLOAT (half would lose
// depth precision), and +infinity where nothing was hit. OpenEXR calls Z the distance from the
// viewer and gives no sentinel for "no hit"; IEEE +inf is representable in FLOAT channels and kept
// by every compression (tests/io/exr_writer_test.cpp checks each). Nuke reads the channel unchanged
// as depth.Z; +inf means "no surface", where a finite stand-in (1e10) would pass for a far wall in
// a depth merge. Those pixels also have A = 0. Nuke's own ScanlineRender writes 1/z instead: a comp
// that wants that converts with an Expression node (1/Z), which maps +inf to exactly 0, the same
// value ScanlineRender gives empty pixels. Inverting in kao would lose the distance's units.
//
// DWAA/DWAB and the AOVs. OpenEXR 3.1's DwaCompressor (ImfDwaCompressor.cpp,
// initializeDefaultChannelRules, relevantChannelRules) chooses each channel's scheme from its
// pixel type and the part of its name after the last '.': R, G, B, Y, BY and RY are lossy DCT in
// HALF *and* FLOAT, A is RLE, everything else zlib. So in a single DWA part N.Y, P.Y, motion.Y and
// albedo.R/G/B would be quantised (measured with 3.1.5 at the default level 45: errors up to 0.017
// on values in [0, 1]) while N.X, Z or partId stayed exact. Under DWA kao therefore writes two
// parts with the same header: "beauty" (R, G, B, A; the chosen DWA) and "data" (every AOV; ZIP,
// lossless). OpenImageIO reads them as subimages 0 and 1; Nuke's Read node shows both parts'
// channels together.
#include "io/exr_writer.h"
#include "base/error.h"
#include "io/aov_channels.h"
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfMultiPartOutputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfOutputPart.h>
#include <OpenEXR/ImfPartType.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <Imath/half.h>
#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <system_error>
#include <vector>

namespace kao {

namespace {

struct CompressionName {
    ExrCompression value;
    const char* name;
    Imf::Compression imf;
};

constexpr std::array<CompressionName, 10> kCompressions{{
    {ExrCompression::None, "none", Imf::NO_COMPRESSION},
    {ExrCompression::Rle, "rle", Imf::RLE_COMPRESSION},
    {ExrCompression::Zips, "zips", Imf::ZIPS_COMPRESSION},
    {ExrCompression::Zip, "zip", Imf::ZIP_COMPRESSION},
    {ExrCompression::Piz, "piz", Imf::PIZ_COMPRESSION},
    {ExrCompression::Pxr24, "pxr24", Imf::PXR24_COMPRESSION},
    {ExrCompression::B44, "b44", Imf::B44_COMPRESSION},
    {ExrCompression::B44a, "b44a", Imf::B44A_COMPRESSION},
    {ExrCompression::Dwaa, "dwaa", Imf::DWAA_COMPRESSION},
    {ExrCompression::Dwab, "dwab", Imf::DWAB_COMPRESSION},
}};

const CompressionName& compression_entry(ExrCompression c) {
    return *std::find_if(kCompressions.begin(), kCompressions.end(),
                         [c](const CompressionName& e) { return e.value == c; });
}

std::string lower_case(std::string s) {
    for (char& ch : s) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    return s;
}

Imath::M44f to_m44f(const Mat4d& m) {
    Imath::M44f f;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) f[r][c] = float(m[r][c]);
    return f;
}

Imath::Box2i display_window(const Film& film) {
    return Imath::Box2i(Imath::V2i(0, 0), Imath::V2i(film.display_width - 1, film.display_height - 1));
}

Imath::Box2i data_window(const Film& film) {
    return Imath::Box2i(Imath::V2i(film.x0, film.y0), Imath::V2i(film.x0 + film.width - 1, film.y0 + film.height - 1));
}

// The film's size, windows and buffers agree: RGBA 4 values per pixel, each AOV none or its
// channel count per pixel.
void check_film(const std::string& path, const Film& film) {
    const std::string where = "cannot write EXR " + path + ": the film is " + std::to_string(film.width) + "x" +
                              std::to_string(film.height);
    if (film.width <= 0 || film.height <= 0 || film.display_width <= 0 || film.display_height <= 0)
        throw RenderError(where + " with a display window of " + std::to_string(film.display_width) + "x" +
                          std::to_string(film.display_height));
    const size_t pixels = film.pixels();
    if (film.rgba.size() != pixels * 4)
        throw RenderError(where + " but holds " + std::to_string(film.rgba.size()) + " colour values");
    for (const AovChannels& aov : aov_channels()) {
        const size_t n = (film.*aov.buffer).size();
        if (n != 0 && n != pixels * aov.per_pixel())
            throw RenderError(where + " but holds " + std::to_string(n) + " " + aov.name + " values");
    }
}

bool has_aovs(const Film& film) {
    for (const AovChannels& aov : aov_channels())
        if (!(film.*aov.buffer).empty()) return true;
    return false;
}

void add_chromaticities(Imf::Header& header, const std::string& working_space) {
    // The working space's primaries and white, so a compositor need not assume them.
    if (working_space == "Linear Rec.709") Imf::addChromaticities(header, Imf::Chromaticities());  // Rec.709, D65
    if (working_space == "ACES2065-1")
        Imf::addChromaticities(header, Imf::Chromaticities(Imath::V2f(0.7347f, 0.2653f), Imath::V2f(0.0f, 1.0f),
                                                            Imath::V2f(0.0001f, -0.077f), Imath::V2f(0.32168f, 0.33767f)));
    if (working_space == "CIE-XYZ-D65")
        Imf::addChromaticities(header, Imf::Chromaticities(Imath::V2f(1, 0), Imath::V2f(0, 1), Imath::V2f(0, 0),
                                                            Imath::V2f(0.3127f, 0.3290f)));
}

// Every part's header: the windows and all attributes, no channels yet.
Imf::Header base_header(const std::string& path, const Film& film, const ExrMetadata& meta) {
    Imf::Header header(display_window(film), data_window(film), float(meta.pixel_aspect), Imath::V2f(0, 0), 1,
                       Imf::INCREASING_Y, Imf::ZIP_COMPRESSION);
    Imf::addFramesPerSecond(header, Imf::Rational(meta.rate.numerator, unsigned(meta.rate.denominator)));
    Imf::addWorldToCamera(header, to_m44f(meta.world_to_camera));
    Imf::addWorldToNDC(header, to_m44f(meta.world_to_ndc));
    if (meta.timecode) {
        const Timecode& t = *meta.timecode;
        Imf::addTimeCode(header, Imf::TimeCode(t.hours, t.minutes, t.seconds, t.frames, t.drop_frame));
    }
    add_chromaticities(header, meta.working_space);
    if (!meta.software.empty()) header.insert("software", Imf::StringAttribute(meta.software));
    header.insert("kao/overscanPercent", Imf::FloatAttribute(float(meta.overscan_percent)));
    // partId's names as text. OpenEXR's idManifest attribute would be the standard place, but
    // Debian's OpenEXR 3.1.5 reads back the attribute after an idManifest with its name's first
    // four bytes lost (a kao/x after it comes back as "x"), so kao does not write one.
    if (!film.part.empty()) header.insert("kao/partIds", Imf::StringAttribute(part_id_legend()));
    auto add = [&](const std::string& name, const Imf::Attribute& value) {
        if (header.find(name) != header.end())
            throw RenderError("cannot write EXR " + path + ": metadata \"" + name +
                              "\" would replace a header attribute kao writes itself");
        header.insert(name, value);
    };
    for (const auto& [name, value] : meta.strings) add(name, Imf::StringAttribute(value));
    for (const auto& [name, value] : meta.numbers) add(name, Imf::FloatAttribute(float(value)));
    return header;
}

// One part of the file: its header (with its channels) and the slices its pixels come from.
struct ExrPart {
    Imf::Header header;
    Imf::FrameBuffer pixels;
};

// A channel of `values` (interleaved, `per_pixel` per pixel, rows of the film) starting at `first`.
template <class T>
void add_channel(ExrPart& part, const Film& film, const char* name, Imf::PixelType type, const T* first,
                 size_t per_pixel) {
    part.header.channels().insert(name, Imf::Channel(type));
    const size_t x_stride = per_pixel * sizeof(T);
    part.pixels.insert(name, Imf::Slice::Make(type, first, data_window(film), x_stride, x_stride * size_t(film.width)));
}

void add_beauty(ExrPart& part, const Film& film, const std::vector<half>& rgba) {
    const char* names[4] = {"R", "G", "B", "A"};
    for (size_t c = 0; c < 4; ++c) add_channel(part, film, names[c], Imf::HALF, rgba.data() + c, 4);
}

void add_aovs(ExrPart& part, const Film& film) {
    for (const AovChannels& aov : aov_channels()) {
        const std::vector<float>& values = film.*aov.buffer;
        if (values.empty()) continue;
        for (size_t c = 0; c < aov.per_pixel(); ++c)
            add_channel(part, film, aov.channels[c], Imf::FLOAT, values.data() + c, aov.per_pixel());
    }
}

ExrPart named_part(const Imf::Header& base, const char* name, Imf::Compression compression) {
    ExrPart part{base, {}};
    part.header.compression() = compression;
    part.header.setName(name);
    part.header.setType(Imf::SCANLINEIMAGE);
    return part;
}

// One part with everything, or under DWA the beauty and the AOVs apart (see the top of the file).
std::vector<ExrPart> plan_parts(const Imf::Header& base, const Film& film, const std::vector<half>& rgba,
                                ExrCompression c) {
    const Imf::Compression chosen = compression_entry(c).imf;
    if (!exr_compression_is_dwa(c) || !has_aovs(film)) {
        ExrPart part{base, {}};
        part.header.compression() = chosen;
        add_beauty(part, film, rgba);
        add_aovs(part, film);
        return {part};
    }
    std::vector<ExrPart> parts{named_part(base, "beauty", chosen), named_part(base, "data", Imf::ZIP_COMPRESSION)};
    add_beauty(parts[0], film, rgba);
    add_aovs(parts[1], film);
    return parts;
}

}  // namespace

ExrCompression parse_exr_compression(const std::string& name, const std::string& source) {
    const std::string wanted = lower_case(name);
    for (const CompressionName& e : kCompressions)
        if (wanted == e.name) return e.value;
    std::string choices;
    for (const CompressionName& e : kCompressions)
        choices += std::string(choices.empty() ? "" : ", ") + e.name;
    throw InputError(source, "", "expected an EXR compression (" + choices + "), got \"" + name + "\"");
}

std::string exr_compression_name(ExrCompression c) { return compression_entry(c).name; }

bool exr_compression_is_dwa(ExrCompression c) { return c == ExrCompression::Dwaa || c == ExrCompression::Dwab; }

void write_exr(const std::string& path, const Film& film, const ExrMetadata& meta, ExrCompression c) {
    check_film(path, film);
    try {
        const std::vector<half> rgba(film.rgba.begin(), film.rgba.end());
        const std::vector<ExrPart> parts = plan_parts(base_header(path, film, meta), film, rgba, c);
        if (parts.size() == 1) {  // a plain single-part file, as every reader expects
            Imf::OutputFile file(path.c_str(), parts[0].header);
            file.setFrameBuffer(parts[0].pixels);
            file.writePixels(film.height);
            return;
        }
        std::vector<Imf::Header> headers;
        for (const ExrPart& p : parts) headers.push_back(p.header);
        Imf::MultiPartOutputFile file(path.c_str(), headers.data(), int(headers.size()));
        for (size_t i = 0; i < parts.size(); ++i) {
            Imf::OutputPart part(file, int(i));
            part.setFrameBuffer(parts[i].pixels);
            part.writePixels(film.height);
        }
    } catch (const RenderError&) {
        throw;
    } catch (const std::exception& e) {
        std::error_code ignored;
        std::filesystem::remove(path, ignored);  // never leave a truncated file behind
        throw RenderError("cannot write EXR " + path + ": " + e.what());
    }
}

void set_exr_threads(int threads) { Imf::setGlobalThreadCount(std::max(0, threads)); }

}  // namespace kao
