// Determinism [DESIGN: Determinism]: the same shot gives bit-identical pixels whatever the thread
// count and whether a frame is rendered alone or inside a range.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::vector<float> pixels(const fs::path& file) {
    auto in = OIIO::ImageInput::open(file.string());
    EXPECT_TRUE(in) << file;
    if (!in) return {};
    const OIIO::ImageSpec& spec = in->spec();
    std::vector<float> px(size_t(spec.width) * spec.height * spec.nchannels);
    EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
    return px;
}

int render(const std::string& args) {
    const std::string demo = std::string(KAO_SOURCE_DIR) + "/scenes/demo/shot.json";
    const std::string cmd = std::string(KAO_BINARY) + " render " + demo +
                            " --resolution 192x108 --samples 4 " + args + " >/dev/null";
    return std::system(cmd.c_str());
}

TEST(Determinism, ThreadCountAndChunkingNeverChangeAFrame) {
    const fs::path dir = fs::temp_directory_path() / ("kao_det_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    ASSERT_EQ(render("--frames 20 --threads 1 --out " + (dir / "one.####.exr").string()), 0);
    ASSERT_EQ(render("--frames 19-21 --threads 2 --out " + (dir / "two.####.exr").string()), 0);
    const std::vector<float> a = pixels(dir / "one.0020.exr"), b = pixels(dir / "two.0020.exr");
    ASSERT_FALSE(a.empty());
    ASSERT_EQ(a.size(), b.size());
    size_t differ = 0;
    for (size_t i = 0; i < a.size(); ++i)
        differ += std::memcmp(&a[i], &b[i], sizeof(float)) != 0;
    EXPECT_EQ(differ, 0u);
    // And the frames of the range are not copies of each other: the camera moves.
    const std::vector<float> c = pixels(dir / "two.0021.exr");
    EXPECT_NE(a, c);
    fs::remove_all(dir);
}

}  // namespace
