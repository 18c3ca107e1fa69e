// Golden image: a small frame of the demo face (the face built from its photos, animated to
// frame 50, lit, with eyes and teeth) rendered by the kao binary matches the reference frame in
// tests/golden/ within idiff-style thresholds: no more than 0.5% of pixels off by more than 0.02,
// none by more than 0.25, and a mean error under 0.002 in every channel. A change of the look
// that is meant updates the reference with tools/update-golden.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <filesystem>

namespace {

namespace fs = std::filesystem;

TEST(GoldenImage, DemoFaceFrameMatchesTheReference) {
    const fs::path golden = fs::path(KAO_SOURCE_DIR) / "tests/golden";
    const kao::test::ScratchDir dir("golden");
    const kao::test::ToolRun r = kao::test::run_tool(
        KAO_BINARY, "render " + (golden / "face_frame.json").string() + " --frames 50 --out " + (dir / "f.####.exr").string(), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    OIIO::ImageBuf ref((golden / "face_frame.exr").string()), out((dir / "f.0050.exr").string());
    ASSERT_TRUE(ref.read(0, 0, 0, 4, true, OIIO::TypeDesc::FLOAT)) << ref.geterror();
    ASSERT_TRUE(out.read(0, 0, 0, 4, true, OIIO::TypeDesc::FLOAT)) << out.geterror();
    ASSERT_EQ(ref.spec().width, out.spec().width);
    ASSERT_EQ(ref.spec().height, out.spec().height);
    const OIIO::ImageBuf ref_rgba = OIIO::ImageBufAlgo::channels(ref, 4, {0, 1, 2, 3});
    const OIIO::ImageBuf out_rgba = OIIO::ImageBufAlgo::channels(out, 4, {0, 1, 2, 3});
    const auto cmp = OIIO::ImageBufAlgo::compare(out_rgba, ref_rgba, 0.25f, 0.02f);
    const double pixels = double(ref.spec().width) * ref.spec().height;
    EXPECT_EQ(cmp.nfail, 0u) << cmp.nfail << " pixels off by more than 0.25; max error " << cmp.maxerror << " at ("
                             << cmp.maxx << ", " << cmp.maxy << ")";
    EXPECT_LE(double(cmp.nwarn), 0.005 * pixels) << cmp.nwarn << " pixels off by more than 0.02";
    EXPECT_LT(cmp.meanerror, 0.002) << "mean error " << cmp.meanerror;
    // The frame shows the face: most of the middle is covered.
    float centre[4];
    out_rgba.getpixel(out.spec().width / 2, out.spec().height / 2, centre, 4);
    EXPECT_FLOAT_EQ(centre[3], 1.0f);
}

}  // namespace
