// Tests for the EXR writer: a small film written and read back with OpenImageIO (channels, pixel
// values, header attributes, compression), plus compression names and write failures.
#include "io/exr_writer.h"
#include "base/error.h"
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>

namespace kao {
namespace {

namespace fs = std::filesystem;
constexpr float kInf = std::numeric_limits<float>::infinity();

fs::path temp_folder(const std::string& name) {
    const fs::path folder = fs::path(::testing::TempDir()) / ("kao_exr_writer_" + name);
    fs::remove_all(folder);
    fs::create_directories(folder);
    return folder;
}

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
    const fs::path path = temp_folder("channels") / "f.exr";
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

TEST(ExrWriter, PixelValuesRoundTripTopRowFirst) {
    const fs::path path = temp_folder("pixels") / "f.exr";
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
    const fs::path path = temp_folder("header") / "f.exr";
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
    const fs::path path = temp_folder("timecode") / "f.exr";
    ExrMetadata meta = test_metadata();
    meta.timecode = Timecode{0, 10, 0, 0, true};
    write_exr(path.string(), test_film(), meta, ExrCompression::Zip);
    Imf::InputFile file(path.string().c_str());
    ASSERT_TRUE(Imf::hasTimeCode(file.header()));
    const Imf::TimeCode tc = Imf::timeCode(file.header());
    EXPECT_EQ(tc.hours(), 0);
    EXPECT_EQ(tc.minutes(), 10);
    EXPECT_EQ(tc.seconds(), 0);
    EXPECT_EQ(tc.frame(), 0);
    EXPECT_TRUE(tc.dropFrame());
    write_exr(path.string(), test_film(), test_metadata(), ExrCompression::Zip);
    EXPECT_FALSE(Imf::hasTimeCode(Imf::InputFile(path.string().c_str()).header()));
}

// OpenEXR's own reader: the chromaticities are Rec.709's with a D65 white.
TEST(ExrWriter, ChromaticitiesAreRec709D65) {
    const fs::path path = temp_folder("chroma") / "f.exr";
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
    const fs::path path = temp_folder("line_order") / "f.exr";
    write_exr(path.string(), test_film(), test_metadata(), ExrCompression::Zip);
    Imf::InputFile file(path.string().c_str());
    EXPECT_EQ(file.header().lineOrder(), Imf::INCREASING_Y);
    EXPECT_FALSE(file.header().hasTileDescription());
}

TEST(ExrWriter, EveryCompressionIsRecordedAndKeepsInfiniteDepth) {
    const fs::path folder = temp_folder("compressions");
    for (const char* name : {"none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"}) {
        const fs::path path = folder / (std::string(name) + ".exr");
        const Film film = test_film();
        write_exr(path.string(), film, test_metadata(), parse_exr_compression(name, "test"));
        auto in = open_exr(path);
        ASSERT_TRUE(in) << name;
        const std::string recorded = in->spec().get_string_attribute("compression");  // dwaa may add ":45"
        EXPECT_TRUE(recorded == name || recorded.rfind(std::string(name) + ":", 0) == 0) << recorded;
        std::vector<float> pixels(size_t(film.width) * film.height * 5);
        ASSERT_TRUE(in->read_image(0, 0, 0, 5, OIIO::TypeFloat, pixels.data())) << name;
        const float empty_depth = pixels[5 * film.index(2, 1) + 4];
        EXPECT_TRUE(std::isinf(empty_depth) && empty_depth > 0) << name << ": " << empty_depth;
    }
}

TEST(ExrWriter, NoPartialFileIsLeftBehind) {
    const fs::path folder = temp_folder("partial");
    write_exr((folder / "f.exr").string(), test_film(), test_metadata(), ExrCompression::Zip);
    write_exr((folder / "f.exr").string(), test_film(), test_metadata(), ExrCompression::Zip);  // replaces
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(folder))
        files.push_back(entry.path().filename().string());
    EXPECT_EQ(files, std::vector<std::string>{"f.exr"});
}

TEST(ExrWriter, UnwritableFolderThrowsRenderErrorNamingThePath) {
    const std::string path = (temp_folder("unwritable") / "no_such_folder" / "f.exr").string();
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
    const fs::path path = temp_folder("bad_film") / "f.exr";
    EXPECT_THROW(write_exr(path.string(), film, test_metadata(), ExrCompression::Zip), RenderError);
    EXPECT_FALSE(fs::exists(path));
}

TEST(ExrWriter, StringMetadataMayNotReplaceKaosAttributes) {
    ExrMetadata meta = test_metadata();
    meta.strings["framesPerSecond"] = "25";
    const fs::path path = temp_folder("clash") / "f.exr";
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
