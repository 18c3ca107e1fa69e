// A blink on every head: the demo face and each test head posed by the library's blink
// (`kao expression apply ... --report`). The upper lid's margin point ps goes down over the
// eyeball, not back into the head, and ends on the lower lid's pi (or past it, covering it); the
// eyeballs stay clear of the skin. Each head's own lids are as its face file sets them, so a head
// photographed with open eyes is not opened further before it blinks.
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using kao::test::run_tool;
using kao::test::ScratchDir;

const std::string kSource = KAO_SOURCE_DIR;

std::vector<fs::path> faces() {
    std::vector<fs::path> out = {kSource + "/scenes/faces/lee/face.json"};
    for (const auto& e : fs::directory_iterator(kSource + "/scenes/faces/test-heads"))
        if (fs::exists(e.path() / "face.json")) out.push_back(e.path() / "face.json");
    std::sort(out.begin() + 1, out.end());
    return out;
}

TEST(Blink, EveryHeadsUpperLidComesDownOverTheEyeballOntoTheLowerLid) {
    ScratchDir dir("blink");
    const std::vector<fs::path> all = faces();
    ASSERT_GE(all.size(), 6u);
    for (const fs::path& face : all) {
        const std::string name = face.parent_path().filename().string();
        const fs::path report = dir / (name + ".json");
        const auto run = run_tool(KAO_BINARY, "expression apply " + face.string() + " " + kSource +
                                                  "/scenes/expressions/blink.json --report " + report.string(), dir);
        ASSERT_EQ(run.code, 0) << name << "\n" << run.err;
        nlohmann::json r;
        std::ifstream(report) >> r;
        const double width = r["face_width"].get<double>();
        EXPECT_EQ(r["eye_interference_samples"].get<int>(), 0) << name;
        for (const char* side : {"l", "r"}) {
            const nlohmann::json& ps = r["points"][std::string("ps_") + side];
            const nlohmann::json& pi = r["points"][std::string("pi_") + side];
            const double down = (ps["neutral"][1].get<double>() - ps["posed"][1].get<double>()) / width;
            const double back = (ps["neutral"][2].get<double>() - ps["posed"][2].get<double>()) / width;
            const double above_pi = (ps["posed"][1].get<double>() - pi["posed"][1].get<double>()) / width;
            // Down by a lid's height (the demo face's lids travel 8% of its width), back by at
            // most the eyeball's curve under it; the margins meet within 1% of the face width.
            EXPECT_GT(down, 0.03) << name << " ps_" << side;
            EXPECT_LT(back, 0.02) << name << " ps_" << side;
            EXPECT_LT(above_pi, 0.01) << name << " ps_" << side << ": the closed lids do not meet";
        }
    }
}

}  // namespace
