// PNG output: the bytes made in memory decode to the file's pixels, the image's in sRGB,
// and every 8-bit code is the sRGB curve's own (the writer finds it by table).
#include "io/png_output.h"
#include "base/file_read.h"
#include "support/run_tool.h"
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>

namespace kao {
namespace {

Image gradient(int w, int h) {
    Image img{w, h, std::vector<float>(size_t(w) * size_t(h) * 3)};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) img.rgb[3 * (size_t(y) * size_t(w) + size_t(x)) + size_t(c)] = float(x + y * c) / float(w + h * 2);
    return img;
}

std::vector<unsigned char> decoded(const std::filesystem::path& file, int w, int h) {
    auto in = OIIO::ImageInput::open(file.string());
    std::vector<unsigned char> px(size_t(w) * size_t(h) * 3);
    if (!in || in->spec().width != w || in->spec().height != h || !in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()))
        px.clear();
    return px;
}

std::vector<unsigned char> decoded(const std::vector<unsigned char>& png, int w, int h) {
    const test::ScratchDir dir("png_output_bytes");
    test::write_file(dir / "p.png", std::string(png.begin(), png.end()));
    return decoded(dir / "p.png", w, h);
}

TEST(PngOutput, BytesInMemoryAreTheFilesPixels) {
    const test::ScratchDir dir("png_output");
    const Image img = gradient(37, 21);
    write_png((dir / "a.png").string(), img);
    const std::vector<unsigned char> file = decoded(dir / "a.png", 37, 21);
    ASSERT_EQ(file.size(), 37u * 21u * 3u);
    EXPECT_EQ(decoded(png_bytes(img), 37, 21), file);
    // 8-bit sRGB of the linear values.
    EXPECT_EQ(file[0], 0);
    EXPECT_EQ(file[3 * 36], 180);  // x = 36: linear 36 / 79 = 0.456, sRGB 0.705
}

// encode_png's Small packing is the file writer's: the same pixels give the file's very bytes
// (the glTF export's textures are made so); Fast gives other bytes of the same pixels.
TEST(PngOutput, SmallPackingInMemoryIsTheFileToTheByte) {
    const test::ScratchDir dir("png_output_small");
    write_png((dir / "a.png").string(), gradient(37, 21));
    const std::vector<unsigned char> px = decoded(dir / "a.png", 37, 21);
    ASSERT_EQ(px.size(), 37u * 21u * 3u);
    const std::vector<unsigned char> small = encode_png(px, 37, 21, PngPacking::Small, "a test image");
    EXPECT_EQ(std::string(small.begin(), small.end()), read_text_file((dir / "a.png").string(), "PNG file"));
    EXPECT_EQ(decoded(encode_png(px, 37, 21, PngPacking::Fast, "a test image"), 37, 21), px);
}

// The sRGB curve's 8-bit code as the curve defines it (IEC 61966-2-1), to compare with.
unsigned char srgb_code(float linear) {
    const float v = std::clamp(linear, 0.0f, 1.0f);
    const float s = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
    return static_cast<unsigned char>(std::lround(s * 255.0f));
}

TEST(PngOutput, EveryCodeIsTheCurvesOwnAtItsSteps) {
    // Each code's first linear value and the float just below it, found on the curve, then a
    // sweep of [-0.1, 1.1] and values past either end.
    std::vector<float> values;
    for (int b = 1; b < 256; ++b) {
        float lo = 0.0f, hi = 1.0f;
        while (std::nextafter(lo, 2.0f) < hi) {
            const float mid = lo + (hi - lo) / 2;
            if (mid <= lo || mid >= hi) break;
            (srgb_code(mid) >= b ? hi : lo) = mid;
        }
        for (float v : {std::nextafter(hi, -1.0f), hi, std::nextafter(hi, 2.0f)}) values.push_back(v);
    }
    for (int k = 0; k <= 120000; ++k) values.push_back(-0.1f + 1.2f * float(k) / 120000);
    for (float v : {-5.0f, -0.0f, 0.0f, 1.0f, 7.5f, INFINITY, -INFINITY}) values.push_back(v);
    while (values.size() % 3) values.push_back(0.5f);
    const int w = int(values.size() / 3);
    Image img{w, 1, values};
    const std::vector<unsigned char> px = decoded(png_bytes(img), w, 1);
    ASSERT_EQ(px.size(), values.size());
    size_t wrong = 0;
    for (size_t i = 0; i < values.size(); ++i) wrong += px[i] != srgb_code(values[i]);
    EXPECT_EQ(wrong, 0u);
}

}  // namespace
}  // namespace kao
