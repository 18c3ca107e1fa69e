// The data folder: $KAO_DATA when set, else found beside the executable; the build tree's
// (build/share/kao) is the source tree's scenes/, so the tests read the same data as kao.
#include "base/data_paths.h"
#include "io/color_config.h"
#include "io/head_model_file.h"
#include <gtest/gtest.h>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace kao {
namespace {

namespace fs = std::filesystem;

// Sets (or with nullptr unsets) an environment variable for the scope, then puts it back.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        if (value) ::setenv(name, value, 1);
        else ::unsetenv(name);
    }
    ~ScopedEnv() {
        if (old_) ::setenv(name_, old_->c_str(), 1);
        else ::unsetenv(name_);
    }

private:
    const char* name_;
    std::optional<std::string> old_;
};

TEST(DataPaths, TheBuildTreesDataIsTheSourceTreesScenes) {
    const ScopedEnv none("KAO_DATA", nullptr);
    const fs::path exe_dir = fs::read_symlink("/proc/self/exe").parent_path();
    EXPECT_EQ(fs::path(data_dir()), exe_dir / "share/kao");
    EXPECT_TRUE(fs::equivalent(data_path("ocio/config.ocio"), fs::path(KAO_SOURCE_DIR) / "scenes/ocio/config.ocio"));
    EXPECT_TRUE(fs::equivalent(data_path("head-model"), fs::path(KAO_SOURCE_DIR) / "scenes/head-model"));
}

TEST(DataPaths, KaoDataAndTheSpecificVariablesOverrideInThatOrder) {
    const ScopedEnv ocio_kao("KAO_OCIO", nullptr), ocio("OCIO", nullptr), head("KAO_HEAD_MODEL", nullptr);
    {
        const ScopedEnv data("KAO_DATA", "/opt/kao-data");
        EXPECT_EQ(data_dir(), "/opt/kao-data");
        EXPECT_EQ(ColorConfig::default_path(), "/opt/kao-data/ocio/config.ocio");
        EXPECT_EQ(default_head_model_dir(), "/opt/kao-data/head-model");
        const ScopedEnv model("KAO_HEAD_MODEL", "/m");
        EXPECT_EQ(default_head_model_dir(), "/m");
        const ScopedEnv general("OCIO", "/o.ocio");
        EXPECT_EQ(ColorConfig::default_path(), "/o.ocio");
        const ScopedEnv own("KAO_OCIO", "/k.ocio");
        EXPECT_EQ(ColorConfig::default_path(), "/k.ocio");
    }
    const ScopedEnv empty("KAO_DATA", "");  // empty is unset
    EXPECT_TRUE(fs::equivalent(ColorConfig::default_path(), fs::path(KAO_SOURCE_DIR) / "scenes/ocio/config.ocio"));
}

}  // namespace
}  // namespace kao
