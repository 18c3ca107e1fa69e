// `kao export` end to end [issue 7]: the demo shot's export passes the Khronos glTF-Validator with
// zero errors (tools/validate-gltf.js, the validator tools/setup installs) and, when Blender is
// installed, imports into Blender 3.4 with its morph targets as shape keys and their animation;
// bad input is exit code 2 with one message and no file.
#include "support/run_tool.h"
#include <nlohmann/json.hpp>
#include <gtest/gtest.h>
#include <cstdlib>
#include <filesystem>

namespace {

namespace fs = std::filesystem;
using kao::test::ToolRun;

ToolRun run_kao(const std::string& args, const fs::path& dir) { return kao::test::run_tool(KAO_BINARY, args, dir); }

const std::string kDemo = std::string(KAO_SOURCE_DIR) + "/scenes/demo/face.json";

TEST(ExportCli, TheDemoShotsExportPassesTheKhronosValidatorWithoutErrors) {
    const kao::test::ScratchDir dir("export_validator");
    const fs::path glb = dir / "face.glb";
    const ToolRun r = run_kao("export " + kDemo + " -o " + glb.string() + " --frames 1-25 --dicing-rate 8 --texture-size 1024", dir);
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("9 morph targets, 25 frames"), std::string::npos) << r.out;
    const fs::path report = dir / "report.json";
    const ToolRun v = kao::test::run_tool("node", std::string(KAO_SOURCE_DIR) + "/tools/validate-gltf.js " + glb.string() +
                                                      " --report " + report.string(), dir);
    ASSERT_EQ(v.code, 0) << v.out << v.err;
    const nlohmann::json j = nlohmann::json::parse(kao::test::slurp(report));
    EXPECT_EQ(j["issues"]["numErrors"].get<int>(), 0) << v.out;
    EXPECT_EQ(j["info"]["animationCount"].get<int>(), 1);
    EXPECT_TRUE(j["info"]["hasMorphTargets"].get<bool>());
    EXPECT_TRUE(j["info"]["hasTextures"].get<bool>());
    EXPECT_EQ(j["info"]["drawCallCount"].get<int>(), 5);  // skin, cavity, teeth, two eyes
}

TEST(ExportCli, BlenderImportsTheExportWithItsShapeKeysWhenInstalled) {
    if (std::system("command -v blender >/dev/null 2>&1") != 0) GTEST_SKIP() << "Blender is not installed";
    const kao::test::ScratchDir dir("export_blender");
    const fs::path glb = dir / "face.glb";
    ASSERT_EQ(run_kao("export " + kDemo + " -o " + glb.string() + " --frames 1-10 --dicing-rate 12 --texture-size 1024", dir).code, 0);
    const ToolRun b = kao::test::run_tool("blender", "-b --factory-startup -P " + std::string(KAO_SOURCE_DIR) +
                                                         "/tools/blender_gltf_check.py -- " + glb.string(), dir);
    ASSERT_EQ(b.code, 0) << b.err;
    const size_t at = b.out.find("KAO_BLENDER ");
    ASSERT_NE(at, std::string::npos) << b.out << b.err;
    const nlohmann::json j = nlohmann::json::parse(b.out.substr(at + 12, b.out.find('\n', at) - at - 12));
    const nlohmann::json& skin = j["meshes"]["lee skin"];
    EXPECT_EQ(skin["shape_keys"].size(), 9u) << j.dump();
    EXPECT_NE(std::find(skin["shape_keys"].begin(), skin["shape_keys"].end(), "smile"), skin["shape_keys"].end());
    EXPECT_TRUE(skin["shape_key_animated"].get<bool>());
    EXPECT_EQ(j["cameras"].size(), 1u);
    EXPECT_TRUE(j["meshes"].contains("eye 0"));
}

// A face file is exported from a one-face shot made in memory (the shot file once written beside
// the output lacked "fps" and failed to load), its expression library's every expression a
// morph target.
TEST(ExportCli, AFaceFileExportsWithItsLibraryAsMorphTargets) {
    const kao::test::ScratchDir dir("export_face_file");
    const fs::path glb = dir / "lee.glb";
    const ToolRun r = run_kao("export " + std::string(KAO_SOURCE_DIR) + "/scenes/faces/lee/face.json -o " + glb.string() +
                                  " --expressions " + std::string(KAO_SOURCE_DIR) + "/scenes/expressions --dicing-rate 16 --texture-size 512",
                              dir);
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("23 morph targets, 1 frames"), std::string::npos) << r.out;
    EXPECT_GT(fs::file_size(glb), 0u);
}

TEST(ExportCli, BadInputIsExitTwoWithOneMessageAndNoFile) {
    const kao::test::ScratchDir dir("export_bad");
    const ToolRun missing = run_kao("export " + (dir / "none.json").string() + " -o " + (dir / "x.glb").string(), dir);
    EXPECT_EQ(missing.code, 2);
    EXPECT_NE(missing.err.find("none.json"), std::string::npos) << missing.err;
    kao::test::run_tool("touch", (dir / "file").string(), dir);
    const ToolRun blocked = run_kao("export " + kDemo + " -o " + (dir / "file/x.glb").string(), dir);
    EXPECT_EQ(blocked.code, 2);
    EXPECT_NE(blocked.err.find("output folder"), std::string::npos) << blocked.err;
    EXPECT_FALSE(fs::exists(dir / "x.glb"));
}

}  // namespace
