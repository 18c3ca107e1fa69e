// Tests for the EXR writer: films written and read back with OpenImageIO, as compositors' tools
// read them (channels and their types for every AOV, data and display windows with overscan, pixel
// values, header attributes, every compression, DWA keeping the AOVs exact in a ZIP part), plus
// compression names and write failures.
#include "io/exr_writer.h"
#include "base/error.h"
#include "io/aov_channels.h"
#include "render/integrator.h"
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenImageIO/imageio.h>
#include "support/exr_expectations.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>

namespace kao {
namespace {

namespace fs = std::filesystem;
constexpr float kInf = std::numeric_limits<float>::infinity();

// A 3x2 film; values are exact in half. Pixel (x, y): R = x, G = y, B = 0.25, A = 0.5 except the
// last pixel, which is empty (A = 0, depth +inf).
Film test_film() {
    Film film(3, 2);
    for (int y = 0; y < film.height; ++y) {
        for (int x = 0; x < film.width; ++x) {
            const size_t i = film.index(x, y);
            const bool empty = x == 2 && y == 1;
            film.rgba[4 * i + 0] = float(x);
            film.rgba[4 * i + 1] = float(y);
            film.rgba[4 * i + 2] = 0.25f;
            film.rgba[4 * i + 3] = empty ? 0.0f : 0.5f;
            film.depth[i] = empty ? kInf : 1.5f + float(i) * 1000.123f;
        }
    }
    return film;
}

Mat4d test_world_to_camera() {
    Mat4d m;
    m.rotate(Vec3d(0.1, 0.2, 0.3));
    m[3][0] = 1.5;
    m[3][1] = -2;
    m[3][2] = 7.25;
    return m;
}

Mat4d test_world_to_ndc() {
    return Mat4d(1, 0, 0, 0, 0, -1.5, 0, 0, 0.5, 0.5, 0, 1, 0, 0, 1, 0) * test_world_to_camera();
}

ExrMetadata test_metadata() {
    ExrMetadata meta;
    meta.rate = FrameRate{30000, 1001};
    meta.world_to_camera = test_world_to_camera();
    meta.world_to_ndc = test_world_to_ndc();
    meta.pixel_aspect = 1.5;
    meta.software = "kao test";
    meta.strings["kao/shot"] = "shots/demo.json";
    return meta;
}

AovSelection every_aov() {
    AovSelection all;
    for (const AovChannels& aov : aov_channels()) all.*aov.selected = true;
    return all;
}

// A film from make_film (the renderer's own geometry) with every buffer filled with values that
// differ per pixel, channel and buffer and are not exact in half: noise-like, so DWA has work.
Film filled_film(int width, int height, double overscan_percent, const AovSelection& aovs) {
    Film film = make_film(Format{width, height, 1.0}, overscan_percent, aovs);
    uint32_t state = 12345;
    auto next = [&state] {
        state = state * 1664525u + 1013904223u;
        return float(state >> 8) / float(1u << 24);
    };
    for (float& v : film.rgba) v = next();
    for (const AovChannels& aov : aov_channels())
        for (float& v : film.*aov.buffer) v = 100.0f * next() - 50.0f;
    for (float& v : film.part) v = float(int(next() * 6));
    return film;
}

// The channel names of one subimage and their formats, as OpenImageIO reports them.
std::map<std::string, OIIO::TypeDesc> channel_types(const OIIO::ImageSpec& spec) {
    std::map<std::string, OIIO::TypeDesc> types;
    for (int c = 0; c < spec.nchannels; ++c) types[spec.channelnames[size_t(c)]] = spec.channelformat(c);
    return types;
}

// Every pixel of a subimage's channels as float, in the file's data window, channel-interleaved.
std::vector<float> read_all(OIIO::ImageInput& in, int subimage) {
    EXPECT_TRUE(in.seek_subimage(subimage, 0));
    const OIIO::ImageSpec& spec = in.spec();
    std::vector<float> px(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
    EXPECT_TRUE(in.read_image(subimage, 0, 0, spec.nchannels, OIIO::TypeFloat, px.data())) << in.geterror();
    return px;
}

// The film's value of `channel` (an EXR channel name) at film pixel i.
float film_value(const Film& film, const std::string& channel, size_t i) {
    const char* rgba[4] = {"R", "G", "B", "A"};
    for (size_t c = 0; c < 4; ++c)
        if (channel == rgba[c]) return film.rgba[4 * i + c];
    for (const AovChannels& aov : aov_channels())
        for (size_t c = 0; c < aov.per_pixel(); ++c)
            if (channel == aov.channels[c]) return (film.*aov.buffer)[aov.per_pixel() * i + c];
    ADD_FAILURE() << "no channel " << channel;
    return 0;
}

uint32_t bits(float v) {
    uint32_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

std::unique_ptr<OIIO::ImageInput> open_exr(const fs::path& path) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) ADD_FAILURE() << "cannot open " << path << ": " << OIIO::geterror();
    return in;
}

void expect_matrix_attribute(const OIIO::ImageSpec& spec, const char* name, const Mat4d& expected) {
    const OIIO::ParamValue* p = spec.find_attribute(name, OIIO::TypeMatrix44);
    ASSERT_NE(p, nullptr) << name;
    const float* m = static_cast<const float*>(p->data());
    for (int i = 0; i < 16; ++i)
        EXPECT_FLOAT_EQ(m[i], float(expected[i / 4][i % 4])) << name << " [" << i << "]";
}

TEST(ExrWriter, ChannelsAreHalfRgbaAndFloatZ) {
    const fs::path path = kao::test::fresh_folder("exr_writer_channels") / "f.exr";
    write_exr(path.string(), test_film(), test_metadata(), ExrCompression::Zip);
    auto in = open_exr(path);
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();
    EXPECT_EQ(spec.width, 3);
    EXPECT_EQ(spec.height, 2);
    ASSERT_EQ(spec.nchannels, 5);
    const std::vector<std::string> names{"R", "G", "B", "A", "Z"};
    for (int c = 0; c < 5; ++c) {
        EXPECT_EQ(spec.channelnames[size_t(c)], names[size_t(c)]);
        EXPECT_EQ(spec.channelformat(c), c < 4 ? OIIO::TypeHalf : OIIO::TypeFloat) << names[size_t(c)];
    }
    EXPECT_EQ(spec.alpha_channel, 3);
    EXPECT_EQ(spec.z_channel, 4);
}

// Every AOV with OpenEXR's layer.channel names: R, G, B, A half, every data channel FLOAT; one part.
TEST(ExrWriter, EveryAovIsAFloatChannelNamedAsOpenExrLayers) {
    const fs::path path = kao::test::fresh_folder("exr_writer_all_aovs") / "f.exr";
    write_exr(path.string(), filled_film(8, 6, 0, every_aov()), test_metadata(), ExrCompression::Zip);
    auto in = open_exr(path);
    ASSERT_TRUE(in);
    const std::map<std::string, OIIO::TypeDesc> expected{
        {"R", OIIO::TypeHalf},         {"G", OIIO::TypeHalf},         {"B", OIIO::TypeHalf},
        {"A", OIIO::TypeHalf},         {"Z", OIIO::TypeFloat},        {"N.X", OIIO::TypeFloat},
        {"N.Y", OIIO::TypeFloat},      {"N.Z", OIIO::TypeFloat},      {"P.X", OIIO::TypeFloat},
        {"P.Y", OIIO::TypeFloat},      {"P.Z", OIIO::TypeFloat},      {"motion.X", OIIO::TypeFloat},
        {"motion.Y", OIIO::TypeFloat}, {"albedo.R", OIIO::TypeFloat}, {"albedo.G", OIIO::TypeFloat},
        {"albedo.B", OIIO::TypeFloat}, {"partId", OIIO::TypeFloat},   {"shadow", OIIO::TypeFloat},
    };
    EXPECT_EQ(channel_types(in->spec()), expected);
    EXPECT_FALSE(in->seek_subimage(1, 0));  // ZIP: a single part
}

// Without depth (the shot left Z out) there is no Z channel: the beauty alone.
TEST(ExrWriter, FilmWithoutDepthWritesRgbaOnly) {
    Film film = test_film();
    film.depth.clear();
    const fs::path path = kao::test::fresh_folder("exr_writer_no_depth") / "f.exr";
    write_exr(path.string(), film, test_metadata(), ExrCompression::Zip);
    auto in = open_exr(path);
    ASSERT_TRUE(in);
    EXPECT_EQ(std::vector<std::string>(in->spec().channelnames.begin(), in->spec().channelnames.end()),
              (std::vector<std::string>{"R", "G", "B", "A"}));
}

// 10% overscan on 64x36: the data window is 6 px wider on each side and 4 px taller (rounded), the
// display window the format's; display pixel (0, 0) is the film's pixel (-x0, -y0).
TEST(ExrWriter, DataWindowHasTheOverscanAndDisplayWindowTheFormat) {
    const Film film = filled_film(64, 36, 10, AovSelection{});
    ASSERT_EQ(film.x0, -6);
    ASSERT_EQ(film.y0, -4);
    const fs::path path = kao::test::fresh_folder("exr_writer_overscan") / "f.exr";
    write_exr(path.string(), film, test_metadata(), ExrCompression::Zip);
    auto in = open_exr(path);
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();
    kao::test::expect_windows(spec, {-6, -4, 76, 44}, {0, 0, 64, 36});
    // The file's pixels run over the data window; display pixel (dx, dy) is its pixel
    // (dx - spec.x, dy - spec.y), and must be the film's pixel (dx - x0, dy - y0).
    const std::vector<float> px = read_all(*in, 0);
    for (const auto& [dx, dy] : {std::pair{0, 0}, std::pair{63, 35}, std::pair{-6, -4}}) {
        const size_t file = (size_t(dy - spec.y) * size_t(spec.width) + size_t(dx - spec.x)) * 5;
        const size_t i = film.index(dx - film.x0, dy - film.y0);
        EXPECT_EQ(px[file + 4], film.depth[i]) << dx << "," << dy;  // float: exact
        for (size_t c = 0; c < 4; ++c) EXPECT_EQ(px[file + c], float(half(film.rgba[4 * i + c]))) << dx << "," << dy;
    }
}

TEST(ExrWriter, PixelValuesRoundTripTopRowFirst) {
    const fs::path path = kao::test::fresh_folder("exr_writer_pixels") / "f.exr";
    const Film film = test_film();
    write_exr(path.string(), film, test_metadata(), ExrCompression::Piz);
    auto in = open_exr(path);
    ASSERT_TRUE(in);
    std::vector<float> pixels(size_t(film.width) * film.height * 5);
    ASSERT_TRUE(in->read_image(0, 0, 0, 5, OIIO::TypeFloat, pixels.data()));
    for (int y = 0; y < film.height; ++y) {
        for (int x = 0; x < film.width; ++x) {
            const size_t i = film.index(x, y);
            for (int c = 0; c < 4; ++c) EXPECT_EQ(pixels[5 * i + size_t(c)], film.rgba[4 * i + size_t(c)]);
            EXPECT_EQ(pixels[5 * i + 4], film.depth[i]) << x << "," << y;  // float: exact
        }
    }
    EXPECT_TRUE(std::isinf(pixels[5 * film.index(2, 1) + 4]));
}

TEST(ExrWriter, HeaderAttributes) {
    const fs::path path = kao::test::fresh_folder("exr_writer_header") / "f.exr";
    write_exr(path.string(), test_film(), test_metadata(), ExrCompression::Zip);
    auto in = open_exr(path);
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();

    const OIIO::ParamValue* fps = spec.find_attribute("FramesPerSecond", OIIO::TypeRational);
    ASSERT_NE(fps, nullptr);
    const int* rational = static_cast<const int*>(fps->data());
    EXPECT_EQ(rational[0], 30000);
    EXPECT_EQ(rational[1], 1001);

    expect_matrix_attribute(spec, "worldtocamera", test_world_to_camera());
    expect_matrix_attribute(spec, "worldtoNDC", test_world_to_ndc());
    EXPECT_FLOAT_EQ(spec.get_float_attribute("PixelAspectRatio"), 1.5f);
    EXPECT_EQ(spec.get_string_attribute("Software"), "kao test");
    EXPECT_EQ(spec.get_string_attribute("kao/shot"), "shots/demo.json");
    EXPECT_EQ(spec.get_string_attribute("compression"), "zip");
    EXPECT_EQ(spec.tile_width, 0);  // scanlines
}

// The SMPTE timeCode, drop-frame flag included, as OpenEXR reads it back.
TEST(ExrWriter, TimeCodeWhenTheShotGivesOne) {
    const fs::path path = kao::test::fresh_folder("exr_writer_timecode") / "f.exr";
    ExrMetadata meta = test_metadata();
    meta.timecode = Timecode{0, 10, 0, 0, true};
    write_exr(path.string(), test_film(), meta, ExrCompression::Zip);
    Imf::InputFile file(path.string().c_str());
    kao::test::expect_timecode(file.header(), 0, 10, 0, 0, true);
    write_exr(path.string(), test_film(), test_metadata(), ExrCompression::Zip);
    EXPECT_FALSE(Imf::hasTimeCode(Imf::InputFile(path.string().c_str()).header()));
}

// What a compositor's tool sees of the header through OpenImageIO: timeCode, chromaticities and
// kao's own attributes beside the ones HeaderAttributes checks.
TEST(ExrWriter, HeaderAttributesThroughOpenImageIo) {
    const fs::path path = kao::test::fresh_folder("exr_writer_header_oiio") / "f.exr";
    ExrMetadata meta = test_metadata();
    meta.timecode = Timecode{1, 2, 3, 4, false};
    meta.overscan_percent = 12.5;
    meta.strings["kao/shotHash"] = "0123456789abcdef";
    write_exr(path.string(), filled_film(8, 6, 12.5, every_aov()), meta, ExrCompression::Zip);
    auto in = open_exr(path);
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();
    const OIIO::ParamValue* fps = spec.find_attribute("FramesPerSecond", OIIO::TypeRational);
    ASSERT_NE(fps, nullptr);
    EXPECT_EQ(static_cast<const int*>(fps->data())[0], 30000);
    EXPECT_EQ(static_cast<const int*>(fps->data())[1], 1001);
    expect_matrix_attribute(spec, "worldtocamera", test_world_to_camera());
    expect_matrix_attribute(spec, "worldtoNDC", test_world_to_ndc());
    EXPECT_FLOAT_EQ(spec.get_float_attribute("PixelAspectRatio"), 1.5f);
    EXPECT_EQ(spec.get_string_attribute("Software"), "kao test");
    const OIIO::ParamValue* tc = spec.find_attribute("smpte:TimeCode", OIIO::TypeTimeCode);
    ASSERT_NE(tc, nullptr);
    const Imf::TimeCode code(static_cast<const unsigned*>(tc->data())[0], static_cast<const unsigned*>(tc->data())[1]);
    EXPECT_EQ(code.hours(), 1);
    EXPECT_EQ(code.minutes(), 2);
    EXPECT_EQ(code.seconds(), 3);
    EXPECT_EQ(code.frame(), 4);
    EXPECT_FALSE(code.dropFrame());
    const OIIO::ParamValue* chroma = spec.find_attribute("chromaticities", OIIO::TypeDesc(OIIO::TypeDesc::FLOAT, 8));
    ASSERT_NE(chroma, nullptr);
    const float* xy = static_cast<const float*>(chroma->data());  // red, green, blue, white (x, y)
    const float rec709[8] = {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
    for (int i = 0; i < 8; ++i) EXPECT_NEAR(xy[i], rec709[i], 1e-6) << i;
    EXPECT_FLOAT_EQ(spec.get_float_attribute("kao/overscanPercent", -1), 12.5f);
    EXPECT_EQ(spec.get_string_attribute("kao/partIds"), "0=none,1=skin,2=eye,3=teeth,4=cavity,5=prop");
    EXPECT_EQ(spec.get_string_attribute("kao/shot"), "shots/demo.json");
    EXPECT_EQ(spec.get_string_attribute("kao/shotHash"), "0123456789abcdef");
}

// partId's values named in kao/partIds, following FramePart's numbers; only with a partId channel.
TEST(ExrWriter, PartIdsAreNamedInTheHeader) {
    EXPECT_EQ(part_id_legend(), "0=none,1=skin,2=eye,3=teeth,4=cavity,5=prop");
    EXPECT_EQ(part_ids().at(size_t(FramePart::Cavity)).second, "cavity");
    EXPECT_EQ(part_ids().at(size_t(FramePart::Prop)).first, 5);
    const fs::path folder = kao::test::fresh_folder("exr_writer_part_ids");
    AovSelection parts;
    parts.part = true;
    write_exr((folder / "ids.exr").string(), filled_film(4, 4, 0, parts), test_metadata(), ExrCompression::Zip);
    Imf::InputFile file((folder / "ids.exr").string().c_str());
    const auto* legend = file.header().findTypedAttribute<Imf::StringAttribute>("kao/partIds");
    ASSERT_NE(legend, nullptr);
    EXPECT_EQ(legend->value(), part_id_legend());

    write_exr((folder / "none.exr").string(), test_film(), test_metadata(), ExrCompression::Zip);
    Imf::InputFile plain((folder / "none.exr").string().c_str());
    EXPECT_EQ(plain.header().findTypedAttribute<Imf::StringAttribute>("kao/partIds"), nullptr);
}

// DWA is lossy by channel name, for FLOAT as well as HALF (N.Y, albedo.R, ... would be quantised),
// so under DWAA and DWAB the AOVs go into a second part, "data", compressed with ZIP: every data
// value comes back bit for bit; the beauty part keeps DWA (lossy RGB, alpha exact).
TEST(ExrWriter, DwaKeepsEveryAovExactInAZipPart) {
    const Film film = filled_film(48, 40, 10, every_aov());
    const fs::path folder = kao::test::fresh_folder("exr_writer_dwa");
    ExrMetadata meta = test_metadata();
    meta.overscan_percent = 10;
    for (const ExrCompression dwa : {ExrCompression::Dwaa, ExrCompression::Dwab}) {
        const std::string name = exr_compression_name(dwa);
        const fs::path path = folder / (name + ".exr");
        write_exr(path.string(), film, meta, dwa);
        auto in = open_exr(path);
        ASSERT_TRUE(in) << name;

        // Every channel of every part, as a compositor's reader gathers them.
        std::map<std::string, std::vector<float>> channels;
        for (int sub = 0; in->seek_subimage(sub, 0); ++sub) {
            const OIIO::ImageSpec spec = in->spec();
            EXPECT_EQ(spec.x, film.x0) << name << " part " << sub;  // every part: the same windows
            EXPECT_EQ(spec.full_width, film.display_width) << name << " part " << sub;
            const std::vector<float> px = read_all(*in, sub);
            for (int c = 0; c < spec.nchannels; ++c) {
                std::vector<float>& values = channels[spec.channelnames[size_t(c)]];
                for (size_t i = 0; i < film.pixels(); ++i) values.push_back(px[i * size_t(spec.nchannels) + size_t(c)]);
            }
        }
        ASSERT_EQ(channels.size(), 18u) << name;
        size_t data_values = 0;
        double worst_rgb = 0;
        for (const auto& [channel, values] : channels) {
            for (size_t i = 0; i < film.pixels(); ++i) {
                const float written = film_value(film, channel, i);
                if (channel == "R" || channel == "G" || channel == "B") {
                    worst_rgb = std::max(worst_rgb, double(std::abs(values[i] - written)));
                } else if (channel == "A") {
                    ASSERT_EQ(values[i], float(half(written))) << name << " A at " << i;  // RLE: exact
                } else {
                    ASSERT_EQ(bits(values[i]), bits(written)) << name << " " << channel << " at pixel " << i;
                    ++data_values;
                }
            }
        }
        EXPECT_EQ(data_values, 14 * film.pixels()) << name;
        EXPECT_LT(worst_rgb, 0.25) << name;  // lossy, within DWA's quantisation of noise in [0, 1)

        // How: the beauty keeps DWA in part 0, the AOVs are part 1 with ZIP and the same header.
        ASSERT_TRUE(in->seek_subimage(0, 0));
        EXPECT_EQ(in->spec().get_string_attribute("oiio:subimagename"), "beauty");
        EXPECT_EQ(in->spec().get_string_attribute("compression").substr(0, 4), name);
        EXPECT_EQ(in->spec().channelnames, (std::vector<std::string>{"R", "G", "B", "A"}));
        ASSERT_TRUE(in->seek_subimage(1, 0)) << name;
        EXPECT_EQ(in->spec().get_string_attribute("oiio:subimagename"), "data");
        EXPECT_EQ(in->spec().get_string_attribute("compression"), "zip");
        EXPECT_FLOAT_EQ(in->spec().get_float_attribute("kao/overscanPercent", -1), 10.0f);
        EXPECT_FALSE(in->seek_subimage(2, 0));
    }
    // The beauty alone stays a single DWA part.
    Film beauty = test_film();
    beauty.depth.clear();
    write_exr((folder / "beauty.exr").string(), beauty, meta, ExrCompression::Dwaa);
    auto in = open_exr(folder / "beauty.exr");
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().nchannels, 4);
    EXPECT_FALSE(in->seek_subimage(1, 0));
}

// OpenEXR's own reader: the chromaticities are Rec.709's with a D65 white.
TEST(ExrWriter, ChromaticitiesAreRec709D65) {
    const fs::path path = kao::test::fresh_folder("exr_writer_chroma") / "f.exr";
    write_exr(path.string(), test_film(), test_metadata(), ExrCompression::Zip);
    Imf::InputFile file(path.string().c_str());
    ASSERT_TRUE(Imf::hasChromaticities(file.header()));
    const Imf::Chromaticities c = Imf::chromaticities(file.header());
    EXPECT_NEAR(c.red.x, 0.64, 1e-6);
    EXPECT_NEAR(c.red.y, 0.33, 1e-6);
    EXPECT_NEAR(c.green.x, 0.30, 1e-6);
    EXPECT_NEAR(c.blue.y, 0.06, 1e-6);
    EXPECT_NEAR(c.white.x, 0.3127, 1e-6);
    EXPECT_NEAR(c.white.y, 0.3290, 1e-6);
    // An ACES working space writes AP0's; an unknown one writes none.
    ExrMetadata aces = test_metadata();
    aces.working_space = "ACES2065-1";
    write_exr(path.string(), test_film(), aces, ExrCompression::Zip);
    EXPECT_NEAR(Imf::chromaticities(Imf::InputFile(path.string().c_str()).header()).red.x, 0.7347, 1e-6);
    ExrMetadata other = test_metadata();
    other.working_space = "Some Log";
    write_exr(path.string(), test_film(), other, ExrCompression::Zip);
    EXPECT_FALSE(Imf::hasChromaticities(Imf::InputFile(path.string().c_str()).header()));
}

// OpenImageIO does not report the line order; OpenEXR's own reader does.
TEST(ExrWriter, ScanlineFileWithIncreasingY) {
    const fs::path path = kao::test::fresh_folder("exr_writer_line_order") / "f.exr";
    write_exr(path.string(), test_film(), test_metadata(), ExrCompression::Zip);
    Imf::InputFile file(path.string().c_str());
    EXPECT_EQ(file.header().lineOrder(), Imf::INCREASING_Y);
    EXPECT_FALSE(file.header().hasTileDescription());
}

TEST(ExrWriter, EveryCompressionIsRecordedAndKeepsInfiniteDepth) {
    const fs::path folder = kao::test::fresh_folder("exr_writer_compressions");
    for (const char* name : {"none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"}) {
        const fs::path path = folder / (std::string(name) + ".exr");
        const Film film = test_film();
        write_exr(path.string(), film, test_metadata(), parse_exr_compression(name, "test"));
        auto in = open_exr(path);
        ASSERT_TRUE(in) << name;
        const std::string recorded = in->spec().get_string_attribute("compression");  // dwaa may add ":45"
        EXPECT_TRUE(recorded == name || recorded.rfind(std::string(name) + ":", 0) == 0) << recorded;
        // Under DWA, Z is in the second part (DwaKeepsEveryAovExactInAZipPart).
        const bool dwa = exr_compression_is_dwa(parse_exr_compression(name, "test"));
        const std::vector<float> pixels = read_all(*in, dwa ? 1 : 0);
        const int z = dwa ? 0 : 4, channels = dwa ? 1 : 5;
        ASSERT_EQ(in->spec().channelnames.at(size_t(z)), "Z") << name;
        const float empty_depth = pixels[size_t(channels) * film.index(2, 1) + size_t(z)];
        EXPECT_TRUE(std::isinf(empty_depth) && empty_depth > 0) << name << ": " << empty_depth;
    }
}

TEST(ExrWriter, NoPartialFileIsLeftBehind) {
    const fs::path folder = kao::test::fresh_folder("exr_writer_partial");
    write_exr((folder / "f.exr").string(), test_film(), test_metadata(), ExrCompression::Zip);
    write_exr((folder / "f.exr").string(), test_film(), test_metadata(), ExrCompression::Zip);  // replaces
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(folder))
        files.push_back(entry.path().filename().string());
    EXPECT_EQ(files, std::vector<std::string>{"f.exr"});
}

TEST(ExrWriter, UnwritableFolderThrowsRenderErrorNamingThePath) {
    const std::string path = (kao::test::fresh_folder("exr_writer_unwritable") / "no_such_folder" / "f.exr").string();
    try {
        write_exr(path, test_film(), test_metadata(), ExrCompression::Zip);
        FAIL() << "no error";
    } catch (const RenderError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
}

TEST(ExrWriter, FilmWithWrongBufferSizesThrowsRenderError) {
    Film film = test_film();
    film.depth.pop_back();
    const fs::path path = kao::test::fresh_folder("exr_writer_bad_film") / "f.exr";
    EXPECT_THROW(write_exr(path.string(), film, test_metadata(), ExrCompression::Zip), RenderError);
    EXPECT_FALSE(fs::exists(path));
}

TEST(ExrWriter, AovBufferOfTheWrongSizeThrowsRenderError) {
    Film film = test_film();
    film.normal.assign(film.pixels() * 2, 0.0f);  // N needs 3 per pixel
    const fs::path path = kao::test::fresh_folder("exr_writer_bad_aov") / "f.exr";
    try {
        write_exr(path.string(), film, test_metadata(), ExrCompression::Zip);
        FAIL() << "no error";
    } catch (const RenderError& e) {
        EXPECT_NE(std::string(e.what()).find("12 N values"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(path));
}

TEST(ExrWriter, StringMetadataMayNotReplaceKaosAttributes) {
    ExrMetadata meta = test_metadata();
    meta.strings["framesPerSecond"] = "25";
    const fs::path path = kao::test::fresh_folder("exr_writer_clash") / "f.exr";
    EXPECT_THROW(write_exr(path.string(), test_film(), meta, ExrCompression::Zip), RenderError);
}

TEST(ExrCompressionNames, ParseEveryNameAnyCase) {
    EXPECT_EQ(parse_exr_compression("zip", "x"), ExrCompression::Zip);
    EXPECT_EQ(parse_exr_compression("ZIPS", "x"), ExrCompression::Zips);
    EXPECT_EQ(parse_exr_compression("Dwab", "x"), ExrCompression::Dwab);
    for (const char* name : {"none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"})
        EXPECT_EQ(exr_compression_name(parse_exr_compression(name, "x")), name);
}

TEST(ExrCompressionNames, UnknownNameListsTheChoices) {
    try {
        parse_exr_compression("zip2", "--compression");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "--compression: expected an EXR compression (none, rle, zips, zip, piz, pxr24, "
                     "b44, b44a, dwaa, dwab), got \"zip2\"");
    }
    EXPECT_THROW(parse_exr_compression("", "--compression"), InputError);
}

}  // namespace
}  // namespace kao
