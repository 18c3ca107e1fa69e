// Live Link Face CSV takes: a small take written here reads back by name whatever the column
// order, with timecodes (sub-frame fractions too) as seconds since midnight and the normalised
// angles in kao's degrees and signs; every bad input names the file, the line and the column.
#include "base/error.h"
#include "io/capture_take_file.h"
#include "support/live_link_csv.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <fstream>

namespace kao {
namespace {

const FrameRate k60{60, 1};

std::string write_take(const test::ScratchDir& dir, const std::string& text) {
    const std::string path = (dir / "take.csv").string();
    std::ofstream(path) << text;
    return path;
}

// With a UTF-8 byte order mark and CRLF at the end, as some editors save it.
std::string two_rows() {
    return "\xEF\xBB\xBF" + test::live_link_header() + "\n" +
           test::live_link_row("01:00:00:00", {{"JawOpen", 0.2}, {"JawLeft", 0.7}, {"HeadYaw", 0.1}, {"LeftEyePitch", -0.05}}) +
           "\n" + test::live_link_row("01:00:00:30.500", {{"JawOpen", 0.6}, {"MouthSmileLeft", 1.0}}) + "\r\n\n";
}

TEST(TakeCsv, ReadsEveryCurveByNameWithTimesAndAngles) {
    const test::ScratchDir dir("kao_take_csv");
    const CaptureTake take = load_capture_take_csv(write_take(dir, two_rows()), k60);
    ASSERT_EQ(take.samples.size(), 2u);
    EXPECT_EQ(take.clock, CaptureTake::Clock::TimeOfDay);
    EXPECT_NEAR(take.samples[0].seconds, 3600.0, 1e-9);
    EXPECT_NEAR(take.samples[1].seconds, 3600.0 + 30.5 / 60.0, 1e-9);
    const CaptureSample& a = take.samples[0];
    EXPECT_DOUBLE_EQ(a.weights[size_t(arkit_shape_index("jawOpen"))], 0.2);
    EXPECT_DOUBLE_EQ(a.weights[size_t(arkit_shape_index("jawLeft"))], 0.7);  // not JawRight, its neighbour
    EXPECT_DOUBLE_EQ(a.weights[size_t(arkit_shape_index("jawRight"))], 0.0);
    EXPECT_DOUBLE_EQ(take.samples[1].weights[size_t(arkit_shape_index("mouthSmileLeft"))], 1.0);
    // -1..1 is -180..180 degrees; Live Link Face's negative yaw is toward the subject's left, its
    // positive pitch down: kao's are the other way.
    EXPECT_NEAR(a.angles.head_yaw_deg, -18.0, 1e-9);
    EXPECT_NEAR(a.angles.eye_pitch_deg[0], 9.0, 1e-9);
    EXPECT_NEAR(a.angles.eye_pitch_deg[1], 0.0, 1e-12);
    for (bool has : take.has_curve) EXPECT_TRUE(has);
}

TEST(TakeCsv, DropFrameTimecodesCountOutTheSkippedNumbers) {
    const test::ScratchDir dir("kao_take_csv_df");
    const std::string text = test::live_link_header() + "\n" + test::live_link_row("00:10:00;00") + "\n";
    const CaptureTake take = load_capture_take_csv(write_take(dir, text), FrameRate{30000, 1001});
    EXPECT_NEAR(take.samples[0].seconds, 17982 * 1001.0 / 30000.0, 1e-9);
}

// The message of loading `text`, checked to name the file and `where` ("line L, column C").
std::string error_of(const std::string& text, const std::string& where) {
    const test::ScratchDir dir("kao_take_csv_bad");
    const std::string path = write_take(dir, text);
    try {
        load_capture_take_csv(path, k60);
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_EQ(e.file(), path);
        EXPECT_NE(m.find(path + ": " + where), std::string::npos) << m;
        return m;
    }
    ADD_FAILURE() << "loaded";
    return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    return s.replace(s.find(from), from.size(), to);
}

TEST(TakeCsv, BadInputNamesTheLineAndTheColumn) {
    const std::string header = test::live_link_header(), row = test::live_link_row("01:00:00:00");
    const std::string next = test::live_link_row("01:00:00:01");
    std::string m = error_of(replaced(header, "EyeLookInLeft", "EyeLookInLft") + "\n" + row + "\n", "line 1, column 5");
    EXPECT_NE(m.find("did you mean \"EyeLookInLeft\""), std::string::npos) << m;
    m = error_of(replaced(header, ",TongueOut", "") + "\n" + row + "\n", "line 1");
    EXPECT_NE(m.find("missing column \"TongueOut\""), std::string::npos) << m;
    m = error_of(header + "\n" + row + "\n" + replaced(next, ",61,0.0000000000,0.0000000000", ",61,0.0000000000,zero") + "\n",
                 "line 3, column 4 (EyeLookDownLeft)");
    EXPECT_NE(m.find("\"zero\""), std::string::npos) << m;
    m = error_of(header + "\n" + test::live_link_row("01:00:00:60") + "\n", "line 2, column 1 (Timecode)");
    EXPECT_NE(m.find("60 fps"), std::string::npos) << m;
    error_of(header + "\n" + test::live_link_row("01:00:00:12.5x") + "\n", "line 2, column 1 (Timecode)");
    m = error_of(header + "\n" + row + "\n" + next.substr(0, next.rfind(',')) + "\n", "line 3, column 63 (RightEyeRoll)");
    EXPECT_NE(m.find("62 cells, expected 63"), std::string::npos) << m;
    m = error_of(header + "\n" + row + ",0\n", "line 2, column 64");
    m = error_of(header + "\n" + next + "\n" + row + "\n", "line 3, column 1 (Timecode)");
    EXPECT_NE(m.find("not after 01:00:00:01 on line 2"), std::string::npos) << m;
}

}  // namespace
}  // namespace kao
