// EXR writing with OpenEXR's C++ API: header attributes, a half RGBA buffer, the float Z slice.
//
// Z is the Film's depth as-is: camera-space distance along the view axis, FLOAT (half would lose
// depth precision), and +infinity where nothing was hit. OpenEXR calls Z the distance from the
// viewer and gives no sentinel for "no hit"; IEEE +inf is representable in FLOAT channels and kept
// by every compression (tests/io/exr_writer_test.cpp checks each). Nuke reads the channel unchanged
// as depth.Z; +inf means "no surface", where a finite stand-in (1e10) would pass for a far wall in
// a depth merge. Those pixels also have A = 0. Nuke's own ScanlineRender writes 1/z instead: a comp
// that wants that converts with an Expression node (1/Z), which maps +inf to exactly 0, the same
// value ScanlineRender gives empty pixels. Inverting in kao would lose the distance's units.
#include "io/exr_writer.h"
#include "base/error.h"
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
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

void check_film(const std::string& path, const Film& film) {
    const size_t pixels = size_t(std::max(film.width, 0)) * size_t(std::max(film.height, 0));
    if (film.width <= 0 || film.height <= 0 || film.rgba.size() != pixels * 4 || film.depth.size() != pixels)
        throw RenderError("cannot write EXR " + path + ": the film is " + std::to_string(film.width) + "x" +
                          std::to_string(film.height) + " but holds " + std::to_string(film.rgba.size()) +
                          " colour and " + std::to_string(film.depth.size()) + " depth values");
}

Imf::Header make_header(const std::string& path, const Film& film, const ExrMetadata& meta,
                        ExrCompression c) {
    Imf::Header header(film.width, film.height, float(meta.pixel_aspect), Imath::V2f(0, 0), 1,
                       Imf::INCREASING_Y, compression_entry(c).imf);
    for (const char* name : {"R", "G", "B", "A"}) header.channels().insert(name, Imf::Channel(Imf::HALF));
    header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    Imf::addFramesPerSecond(header, Imf::Rational(meta.rate.numerator, unsigned(meta.rate.denominator)));
    Imf::addWorldToCamera(header, to_m44f(meta.world_to_camera));
    Imf::addWorldToNDC(header, to_m44f(meta.world_to_ndc));
    if (meta.timecode) {
        const Timecode& t = *meta.timecode;
        Imf::addTimeCode(header, Imf::TimeCode(t.hours, t.minutes, t.seconds, t.frames, t.drop_frame));
    }
    // The working space's primaries and white, so a compositor need not assume them.
    if (meta.working_space == "Linear Rec.709") Imf::addChromaticities(header, Imf::Chromaticities());  // Rec.709, D65
    if (meta.working_space == "ACES2065-1")
        Imf::addChromaticities(header, Imf::Chromaticities(Imath::V2f(0.7347f, 0.2653f), Imath::V2f(0.0f, 1.0f),
                                                            Imath::V2f(0.0001f, -0.077f), Imath::V2f(0.32168f, 0.33767f)));
    if (meta.working_space == "CIE-XYZ-D65")
        Imf::addChromaticities(header, Imf::Chromaticities(Imath::V2f(1, 0), Imath::V2f(0, 1), Imath::V2f(0, 0),
                                                            Imath::V2f(0.3127f, 0.3290f)));
    if (!meta.software.empty()) header.insert("software", Imf::StringAttribute(meta.software));
    for (const auto& [name, value] : meta.strings) {
        if (header.find(name) != header.end())
            throw RenderError("cannot write EXR " + path + ": metadata \"" + name +
                              "\" would replace a header attribute kao writes itself");
        header.insert(name, Imf::StringAttribute(value));
    }
    return header;
}

// The colour as interleaved half RGBA, the layout of the film's float buffer.
std::vector<half> half_rgba(const Film& film) {
    return std::vector<half>(film.rgba.begin(), film.rgba.end());
}

Imf::FrameBuffer frame_buffer(const Film& film, std::vector<half>& rgba) {
    Imf::FrameBuffer fb;
    const size_t pixel_stride = 4 * sizeof(half), row_stride = pixel_stride * size_t(film.width);
    const char* channel_names[4] = {"R", "G", "B", "A"};
    for (int ch = 0; ch < 4; ++ch)
        fb.insert(channel_names[ch],
                  Imf::Slice(Imf::HALF, reinterpret_cast<char*>(rgba.data() + ch), pixel_stride, row_stride));
    // OutputFile only reads from its slices; the film stays unchanged.
    char* depth = reinterpret_cast<char*>(const_cast<float*>(film.depth.data()));
    fb.insert("Z", Imf::Slice(Imf::FLOAT, depth, sizeof(float), sizeof(float) * size_t(film.width)));
    return fb;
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

void write_exr(const std::string& path, const Film& film, const ExrMetadata& meta, ExrCompression c) {
    check_film(path, film);
    try {
        Imf::Header header = make_header(path, film, meta, c);
        std::vector<half> rgba = half_rgba(film);
        Imf::OutputFile file(path.c_str(), header);
        file.setFrameBuffer(frame_buffer(film, rgba));
        file.writePixels(film.height);
    } catch (const RenderError&) {
        throw;
    } catch (const std::exception& e) {
        std::error_code ignored;
        std::filesystem::remove(path, ignored);  // never leave a truncated file behind
        throw RenderError("cannot write EXR " + path + ": " + e.what());
    }
}

}  // namespace kao
