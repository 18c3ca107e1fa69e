// The completeness check behind `kao render --resume` [issue 6]: a whole frame passes; a frame cut
// anywhere (header, offset table, pixel data), of another size, or with other channels does not.
#include "io/exr_frame_check.h"
#include "io/exr_writer.h"
#include "render/integrator.h"
#include "support/exr_header_bytes.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>

namespace kao {
namespace {

namespace fs = std::filesystem;

Format small_format() {
    Format f;
    f.width = 40;
    f.height = 30;
    return f;
}

// A frame of the format with the AOVs, its pixels varied so compression cannot make it tiny.
std::string written_frame(const fs::path& folder, const AovSelection& aovs, ExrCompression c, double overscan = 0) {
    Film film = make_film(small_format(), overscan, aovs);
    for (size_t i = 0; i < film.rgba.size(); ++i) film.rgba[i] = float((i * 7919) % 1000) / 1000.0f;
    for (size_t i = 0; i < film.depth.size(); ++i) film.depth[i] = 1.0f + float(i % 97);
    for (size_t i = 0; i < film.normal.size(); ++i) film.normal[i] = float((i * 31) % 17) / 17.0f;
    const std::string path = (folder / "f.exr").string();
    write_exr(path, film, ExrMetadata{}, c);
    return path;
}

void truncate_to(const std::string& path, uintmax_t size) { fs::resize_file(path, size); }

TEST(ExrFrameCheck, AWholeFrameIsCompleteWhateverItsCompressionOverscanOrParts) {
    AovSelection aovs;
    aovs.normal = true;
    for (ExrCompression c : {ExrCompression::Zip, ExrCompression::Piz, ExrCompression::Dwaa}) {
        const std::string path = written_frame(kao::test::fresh_folder("exr_frame_check_whole"), aovs, c, 10);
        const FrameCheck check = check_exr_frame(path, expected_frame(small_format(), aovs));
        EXPECT_TRUE(check.complete) << exr_compression_name(c) << ": " << check.problem;
    }
}

TEST(ExrFrameCheck, AMissingFrameIsNotComplete) {
    const FrameCheck check = check_exr_frame((kao::test::fresh_folder("exr_frame_check_missing") / "none.exr").string(),
                                             expected_frame(small_format(), AovSelection{}));
    EXPECT_FALSE(check.complete);
    EXPECT_EQ(check.problem, "missing");
}

// A writer killed at any byte leaves a frame the check refuses.
TEST(ExrFrameCheck, AFrameCutAtAnyPointIsNotComplete) {
    const AovSelection aovs;
    const fs::path folder = kao::test::fresh_folder("exr_frame_check_cut");
    const std::string path = written_frame(folder, aovs, ExrCompression::Zip);
    const uintmax_t size = fs::file_size(path);
    ASSERT_GT(size, 2000u);
    const ExpectedFrame expected = expected_frame(small_format(), aovs);
    for (uintmax_t cut : {uintmax_t(0), uintmax_t(10), uintmax_t(300), size / 3, size / 2, size - 100, size - 1}) {
        written_frame(folder, aovs, ExrCompression::Zip);
        truncate_to(path, cut);
        const FrameCheck check = check_exr_frame(path, expected);
        EXPECT_FALSE(check.complete) << "cut at " << cut << " of " << size;
        EXPECT_NE(check.problem.find("truncated or corrupt"), std::string::npos) << check.problem;
    }
}

TEST(ExrFrameCheck, AFrameOfAnotherSizeOrWithOtherChannelsIsNotComplete) {
    AovSelection with_normals;
    with_normals.normal = true;
    const std::string path = written_frame(kao::test::fresh_folder("exr_frame_check_other"), AovSelection{}, ExrCompression::Zip);
    const FrameCheck channels = check_exr_frame(path, expected_frame(small_format(), with_normals));
    EXPECT_FALSE(channels.complete);
    EXPECT_NE(channels.problem.find("N.X"), std::string::npos) << channels.problem;
    Format bigger = small_format();
    bigger.width = 80;
    const FrameCheck size = check_exr_frame(path, expected_frame(bigger, AovSelection{}));
    EXPECT_FALSE(size.complete);
    EXPECT_NE(size.problem.find("40x30"), std::string::npos) << size.problem;
}

// A damaged header's data window is refused from the header (OpenEXRCore), before any chunk is
// read: OpenEXR's C++ reader spent seconds on such frames (issue 16's fuzzing).
TEST(ExrFrameCheck, AHeaderClaimingAHugeDataWindowIsNotComplete) {
    const std::string path = written_frame(kao::test::fresh_folder("exr_frame_check_claim"), AovSelection{}, ExrCompression::Zip);
    test::write_file(path, test::with_exr_data_window(test::slurp(path), 0, 0, 8716799, 255));
    const FrameCheck check = check_exr_frame(path, expected_frame(small_format(), AovSelection{}));
    EXPECT_FALSE(check.complete);
    EXPECT_NE(check.problem.find("data window claims 8716800x256 pixels"), std::string::npos) << check.problem;
}

TEST(ExrFrameCheck, AFileThatIsNotAnExrIsNotComplete) {
    const fs::path path = kao::test::fresh_folder("exr_frame_check_text") / "f.exr";
    std::ofstream(path) << "not an image";
    EXPECT_FALSE(check_exr_frame(path.string(), expected_frame(small_format(), AovSelection{})).complete);
}

}  // namespace
}  // namespace kao
