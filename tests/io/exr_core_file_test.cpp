// OpenEXRCore's header-only reading (io/exr_core_file, issue 16): a frame kao wrote opens with its
// windows and channels and decodes chunk by chunk, from a file or from memory; damaged data, a cut
// file and a header that lies about its size are reported, never thrown or printed.
#include "io/exr_core_file.h"
#include "io/exr_writer.h"
#include "render/integrator.h"
#include "support/exr_header_bytes.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace kao {
namespace {

namespace fs = std::filesystem;

std::string written_frame(const fs::path& folder, ExrCompression c) {
    Format format;
    format.width = 40;
    format.height = 30;
    AovSelection aovs;
    aovs.normal = true;
    Film film = make_film(format, 10, aovs);
    for (size_t i = 0; i < film.rgba.size(); ++i) film.rgba[i] = float((i * 7919) % 1000) / 1000.0f;
    const std::string path = (folder / "f.exr").string();
    write_exr(path, film, ExrMetadata{}, c);
    return path;
}

TEST(ExrCoreFile, AFrameOpensWithItsWindowsAndChannelsAndDecodes) {
    const std::string path = written_frame(test::fresh_folder("exr_core_whole"), ExrCompression::Zip);
    const ExrCoreFile exr = ExrCoreFile::open(path);
    ASSERT_TRUE(exr.opened()) << exr.error();
    ASSERT_EQ(exr.parts(), 1);
    EXPECT_EQ(exr.display_window(0).width(), 40);
    EXPECT_EQ(exr.display_window(0).height(), 30);
    EXPECT_GT(exr.data_window(0).width(), 40);  // the overscan
    std::vector<std::string> channels = exr.channels(0);
    for (const char* c : {"R", "G", "B", "A", "N.X"})
        EXPECT_NE(std::find(channels.begin(), channels.end(), c), channels.end()) << c;
    EXPECT_TRUE(exr.is_scanline(0));
    EXPECT_TRUE(exr.can_decode(0));  // ZIP
    EXPECT_EQ(exr.decode_every_chunk(0), "");
    EXPECT_TRUE(file_has_exr_magic(path));
}

TEST(ExrCoreFile, MemoryReadsAsTheFileDoesAndDwaIsLeftToTheCppReader) {
    const std::string path = written_frame(test::fresh_folder("exr_core_memory"), ExrCompression::Dwaa);
    std::ifstream in(path, std::ios::binary);
    const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_TRUE(has_exr_magic(bytes.data(), bytes.size()));
    const ExrCoreFile exr = ExrCoreFile::open_memory(bytes.data(), bytes.size());
    ASSERT_TRUE(exr.opened()) << exr.error();
    ASSERT_EQ(exr.parts(), 2);
    // The colour part is DWAA, which OpenEXRCore 3.1 does not decode (the resume check hands it to
    // the C++ reader); the data part is lossless and decodes.
    int decodable = 0;
    for (int p = 0; p < exr.parts(); ++p)
        if (exr.can_decode(p)) {
            EXPECT_EQ(exr.decode_every_chunk(p), "") << p;
            ++decodable;
        }
    EXPECT_EQ(decodable, 1);
}

TEST(ExrCoreFile, DamagedDataIsTheChunkThatFailsAndACutHeaderDoesNotOpen) {
    const std::string path = written_frame(test::fresh_folder("exr_core_damaged"), ExrCompression::Zip);
    std::string bytes = test::slurp(path);
    const size_t size = bytes.size();
    for (size_t i = size - 600; i < size - 500; ++i) bytes[i] = char(0x5a ^ bytes[i]);  // inside a chunk's zip data
    test::write_file(path, bytes);
    const ExrCoreFile damaged = ExrCoreFile::open(path);
    ASSERT_TRUE(damaged.opened()) << damaged.error();
    EXPECT_NE(damaged.decode_every_chunk(0).find("do not decode"), std::string::npos);

    test::write_file(path, bytes.substr(0, 40));
    const ExrCoreFile cut = ExrCoreFile::open(path);
    EXPECT_FALSE(cut.opened());
    EXPECT_FALSE(cut.error().empty());
    EXPECT_FALSE(ExrCoreFile::open(path + ".none").opened());
    EXPECT_FALSE(file_has_exr_magic(path + ".none"));
}

// The header's claim is read as it is: what the size checks above it compare to their limits.
TEST(ExrCoreFile, AHeaderThatLiesAboutItsSizeOpensAndSaysSo) {
    const std::string path = written_frame(test::fresh_folder("exr_core_lie"), ExrCompression::Zip);
    test::write_file(path, test::with_exr_data_window(test::slurp(path), 0, 0, 8716799, 255));
    const ExrCoreFile exr = ExrCoreFile::open(path);
    ASSERT_TRUE(exr.opened()) << exr.error();
    EXPECT_EQ(exr.data_window(0).width(), 8716800);
    EXPECT_EQ(exr.data_window(0).height(), 256);
}

}  // namespace
}  // namespace kao
