// Image input's checks before and after decoding (issue 16): a header claiming more pixels than
// the limit is refused before anything is allocated; a JPEG whose entropy-coded data is damaged
// (it decodes without failing, to garbage) is refused naming what the decoder reported, or read
// with a warning when KAO_ACCEPT_DAMAGED_IMAGES=1; the limit is settable.
#include "base/error.h"
#include "io/image_input.h"
#include "support/exr_header_bytes.h"
#include "support/run_tool.h"
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <zlib.h>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

namespace kao {
namespace {

// Sets an environment variable for one scope.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : name_(name) { ::setenv(name, value, 1); }
    ~ScopedEnv() { ::unsetenv(name_); }

private:
    const char* name_;
};

// A noisy RGB picture written by OpenImageIO (so its entropy-coded data is long).
void write_picture(const std::string& path, int w, int h) {
    std::vector<unsigned char> px(size_t(w) * size_t(h) * 3);
    unsigned state = 12345;
    for (unsigned char& v : px) v = (unsigned char)((state = state * 1103515245u + 12345u) >> 24);
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out && out->open(path, OIIO::ImageSpec(w, h, 3, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
    out->close();
}

std::string error_of(const std::string& path) {
    try {
        load_image(path, "sRGB");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// PNG chunk: length, type, data, CRC of type and data (zlib's crc32, as the format defines it).
void put_chunk(std::string& png, const std::string& type, const std::string& data) {
    auto be32 = [&](uint32_t v) { for (int s = 24; s >= 0; s -= 8) png += char((v >> s) & 0xff); };
    be32(uint32_t(data.size()));
    const std::string td = type + data;
    png += td;
    be32(uint32_t(crc32(0, reinterpret_cast<const Bytef*>(td.data()), uInt(td.size()))));
}

TEST(ImageInput, AHeaderClaimingTooManyPixelsIsRefusedBeforeDecoding) {
    const test::ScratchDir dir("kao_image_bomb");
    const std::string path = (dir / "bomb.png").string();
    std::string png = "\x89PNG\r\n\x1a\n", ihdr;
    for (uint32_t v : {60000u, 60000u})
        for (int s = 24; s >= 0; s -= 8) ihdr += char((v >> s) & 0xff);
    ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit RGB
    put_chunk(png, "IHDR", ihdr);
    const std::string row(1001, '\0');  // a scrap of the claimed pixels: the header is what counts
    std::vector<Bytef> packed(compressBound(uLong(row.size())));
    uLongf packed_size = uLongf(packed.size());
    ASSERT_EQ(compress(packed.data(), &packed_size, reinterpret_cast<const Bytef*>(row.data()), uLong(row.size())), Z_OK);
    put_chunk(png, "IDAT", std::string(reinterpret_cast<const char*>(packed.data()), packed_size));
    put_chunk(png, "IEND", "");
    std::ofstream(path, std::ios::binary) << png;
    const size_t before = images_decoded();
    const std::string m = error_of(path);
    EXPECT_NE(m.find(path + ": the image is 60000 x 60000 pixels, more than kao's limit of 67108864 pixels"), std::string::npos) << m;
    EXPECT_EQ(images_decoded(), before);  // refused before its pixels were read
}

// The fuzzer's find: OpenEXR's C++ reader, under OpenImageIO, spent 36 s opening such a header
// before refusing it. OpenEXRCore reads the claim first, from the file and from memory (a glTF's
// embedded image), and the shot check's header-only look says the same.
TEST(ImageInput, AnExrHeaderClaimingTooManyPixelsIsRefusedBeforeItIsOpened) {
    const test::ScratchDir dir("kao_image_exr_claim");
    const std::string path = (dir / "claim.exr").string();
    write_picture(path, 16, 9);
    EXPECT_EQ(error_of(path), "");
    const std::string lying = test::with_exr_data_window(test::slurp(path), 0, 0, 8716799, 255);
    test::write_file(path, lying);
    const std::string claim = "the image is 8716800 x 256 pixels, more than kao's limit of 67108864 pixels";
    EXPECT_NE(error_of(path).find(path + ": " + claim), std::string::npos) << error_of(path);
    EXPECT_EQ(image_header_size(path).error.find(claim), 0u) << image_header_size(path).error;
    EXPECT_EQ(image_open_error(path), image_header_size(path).error);
    const std::vector<unsigned char> bytes(lying.begin(), lying.end());
    try {
        load_image_from_memory(bytes, "image/x-exr", "linear", ColorConfig::default_config(), "prop.glb", "/images/0");
        ADD_FAILURE() << "the lying EXR in memory was read";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("prop.glb: /images/0: " + claim), std::string::npos) << e.what();
    }
}

TEST(ImageInput, AHeaderOnlyLookGivesTheSizeOrWhyNot) {
    const test::ScratchDir dir("kao_image_header_size");
    const std::string path = (dir / "p.png").string();
    write_picture(path, 64, 32);
    const ImageHeaderSize size = image_header_size(path);
    EXPECT_EQ(size.width, 64);
    EXPECT_EQ(size.height, 32);
    EXPECT_EQ(size.error, "");
    test::write_file(path, "not an image");
    EXPECT_NE(image_header_size(path).error, "");
    EXPECT_NE(image_header_size((dir / "none.png").string()).error, "");
}

TEST(ImageInput, TheLimitIsSettable) {
    const test::ScratchDir dir("kao_image_limit");
    const std::string path = (dir / "small.png").string();
    write_picture(path, 64, 32);
    EXPECT_EQ(error_of(path), "");
    {
        const ScopedEnv limit("KAO_MAX_IMAGE_PIXELS", "2000");
        EXPECT_NE(error_of(path).find("64 x 32 pixels, more than kao's limit of 2000 pixels"), std::string::npos);
    }
    const ScopedEnv bad("KAO_MAX_IMAGE_PIXELS", "lots");
    EXPECT_NE(error_of(path).find("KAO_MAX_IMAGE_PIXELS: \"lots\": expected a positive whole number"), std::string::npos);
}

TEST(ImageInput, ADamagedJpegIsRefusedUnlessAccepted) {
    const test::ScratchDir dir("kao_image_jpeg");
    const std::string good = (dir / "good.jpg").string(), bad = (dir / "bad.jpg").string();
    write_picture(good, 256, 256);
    EXPECT_EQ(error_of(good), "");
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (size_t k = bytes.size() / 2; k < bytes.size() / 2 + 300; ++k) bytes[k] = char(bytes[k] ^ 0x5a);
    std::ofstream(bad, std::ios::binary) << bytes;
    const std::string m = error_of(bad);
    EXPECT_NE(m.find(bad + ": the image's data is damaged (the decoder reported: "), std::string::npos) << m;
    EXPECT_NE(m.find("KAO_ACCEPT_DAMAGED_IMAGES=1"), std::string::npos) << m;
    const ScopedEnv accept("KAO_ACCEPT_DAMAGED_IMAGES", "1");
    EXPECT_EQ(load_image(bad, "sRGB").width, 256);
}

}  // namespace
}  // namespace kao
