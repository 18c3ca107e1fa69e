// Live Link Face CSV text and an arkit/ expression folder for the take tests.
#include "support/live_link_csv.h"
#include <nlohmann/json.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace kao::test {

std::vector<std::string> live_link_columns() {
    return {"Timecode", "BlendShapeCount", "EyeBlinkLeft", "EyeLookDownLeft", "EyeLookInLeft", "EyeLookOutLeft",
            "EyeLookUpLeft", "EyeSquintLeft", "EyeWideLeft", "EyeBlinkRight", "EyeLookDownRight", "EyeLookInRight",
            "EyeLookOutRight", "EyeLookUpRight", "EyeSquintRight", "EyeWideRight", "JawForward", "JawRight", "JawLeft",
            "JawOpen", "MouthClose", "MouthFunnel", "MouthPucker", "MouthRight", "MouthLeft", "MouthSmileLeft",
            "MouthSmileRight", "MouthFrownLeft", "MouthFrownRight", "MouthDimpleLeft", "MouthDimpleRight",
            "MouthStretchLeft", "MouthStretchRight", "MouthRollLower", "MouthRollUpper", "MouthShrugLower",
            "MouthShrugUpper", "MouthPressLeft", "MouthPressRight", "MouthLowerDownLeft", "MouthLowerDownRight",
            "MouthUpperUpLeft", "MouthUpperUpRight", "BrowDownLeft", "BrowDownRight", "BrowInnerUp", "BrowOuterUpLeft",
            "BrowOuterUpRight", "CheekPuff", "CheekSquintLeft", "CheekSquintRight", "NoseSneerLeft", "NoseSneerRight",
            "TongueOut", "HeadYaw", "HeadPitch", "HeadRoll", "LeftEyeYaw", "LeftEyePitch", "LeftEyeRoll", "RightEyeYaw",
            "RightEyePitch", "RightEyeRoll"};
}

std::string live_link_header() {
    std::string s;
    for (const std::string& c : live_link_columns()) s += (s.empty() ? "" : ",") + c;
    return s;
}

std::string live_link_row(const std::string& timecode, const std::map<std::string, double>& values) {
    std::ostringstream s;
    s.precision(10);
    s << timecode << ",61";
    const std::vector<std::string> columns = live_link_columns();
    for (size_t c = 2; c < columns.size(); ++c) {
        const auto v = values.find(columns[c]);
        s << ',' << std::fixed << (v == values.end() ? 0.0 : v->second);
    }
    return s.str();
}

std::filesystem::path write_arkit_expressions(const std::filesystem::path& folder) {
    const std::filesystem::path library = std::filesystem::path(KAO_SOURCE_DIR) / "scenes/expressions";
    const std::map<std::string, std::string> shaped = {
        {"jawOpen", "arkit/jawOpen"}, {"mouthSmileLeft", "arkit/mouthSmileLeft"}, {"eyeBlinkLeft", "arkit/eyeBlinkLeft"}};
    std::filesystem::create_directories(folder / "arkit");
    const std::vector<std::string> columns = live_link_columns();
    for (size_t c = 2; c + 9 < columns.size(); ++c) {
        std::string name = columns[c];
        name[0] = char(std::tolower(static_cast<unsigned char>(name[0])));
        if (name == "tongueOut") continue;
        const auto s = shaped.find(name);
        nlohmann::json e;
        std::ifstream(library / ((s == shaped.end() ? std::string("neutral") : s->second) + ".json")) >> e;
        e["name"] = "arkit/" + name;
        std::ofstream(folder / "arkit" / (name + ".json")) << e.dump();
    }
    return folder;
}

}  // namespace kao::test
