// Shot file test support: see shot_json.h.
#include "support/shot_json.h"
#include "base/error.h"
#include "io/shot_file.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <fstream>
#include <unistd.h>

namespace kao::test {

namespace fs = std::filesystem;
using nlohmann::json;

// One folder per test process: CTest runs the cases in parallel processes, and a shared folder
// removed by one process's first case lost another's files.
fs::path shot_test_folder() {
    static const fs::path folder = [] {
        const fs::path f = fs::path(::testing::TempDir()) / ("kao_shot_file_test_" + std::to_string(::getpid()));
        fs::remove_all(f);
        fs::create_directories(f);
        return f;
    }();
    return folder;
}

json flat_patch(int degree) {
    const int n = degree + 1;
    json points = json::array();
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) points.push_back({i, j, 0});
    return points;
}

json minimal_shot() {
    return json{
        {"kao_shot", 1},
        {"format", {{"width", 320}, {"height", 180}}},
        {"fps", 25},
        {"frames", {1, 10}},
        {"surfaces", {{{"degree", 4}, {"patches", {flat_patch(4)}}}}},
        {"camera", {{"keys", {{{"frame", 1}, {"position", {0, 0, 5}}, {"look_at", {0, 0, 0}}}}}}},
    };
}

std::string write_shot_text(const std::string& name, const std::string& text) {
    const fs::path path = shot_test_folder() / (name + ".json");
    std::ofstream(path) << text;
    return path.string();
}

std::string write_shot(const std::string& name, const json& shot) { return write_shot_text(name, shot.dump(2)); }

std::string load_error(const std::string& path, const std::string& pointer) { return load_error_in(path, path, pointer); }

std::string load_error_in(const std::string& path, const std::string& file, const std::string& where) {
    try {
        load_shot(path);
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), file);
        EXPECT_EQ(e.where(), where);
        const std::string prefix = file + ": " + (where.empty() ? "" : where + ": ");
        const std::string what = e.what();
        EXPECT_EQ(what.substr(0, prefix.size()), prefix);
        return what.substr(std::min(prefix.size(), what.size()));
    }
    ADD_FAILURE() << path << " loaded without an error";
    return "";
}

std::string load_error(const std::string& name, const json& shot, const std::string& pointer) {
    return load_error(write_shot(name, shot), pointer);
}

}  // namespace kao::test
