// Tests for the whole-file readers: every byte back, and a missing file's error naming it.
#include "base/file_read.h"
#include "base/error.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace kao {
namespace {

namespace fs = std::filesystem;

fs::path temp_file(const std::string& name) {
    return fs::path(::testing::TempDir()) / ("kao_file_read_" + std::to_string(::getpid()) + "_" + name);
}

TEST(FileRead, EveryByteBack) {
    const fs::path path = temp_file("bytes.bin");
    std::string written;
    for (int k = 0; k < 70000; ++k) written.push_back(char(k * 37 % 256));  // NULs, CRs, LFs, 0xff included
    {
        std::ofstream out(path, std::ios::binary);
        out << written;
    }
    EXPECT_EQ(read_text_file(path.string(), "test file"), written);
    const std::vector<unsigned char> bytes = read_file_bytes(path.string(), "test file");
    EXPECT_EQ(std::string(bytes.begin(), bytes.end()), written);
    fs::remove(path);
}

TEST(FileRead, EmptyFileIsNoBytes) {
    const fs::path path = temp_file("empty");
    std::ofstream(path).close();
    EXPECT_EQ(read_text_file(path.string(), "test file"), "");
    EXPECT_TRUE(read_file_bytes(path.string(), "test file").empty());
    fs::remove(path);
}

TEST(FileRead, MissingFileNamesTheFileAndItsKind) {
    const std::string path = temp_file("missing.json").string();
    for (int binary = 0; binary < 2; ++binary) {
        try {
            if (binary)
                read_file_bytes(path, "glTF file");
            else
                read_text_file(path, "glTF file");
            ADD_FAILURE() << path << " read without an error";
        } catch (const InputError& e) {
            EXPECT_EQ(e.file(), path);
            EXPECT_EQ(e.where(), "");
            EXPECT_EQ(std::string(e.what()), path + ": cannot read the glTF file: No such file or directory");
        }
    }
}

}  // namespace
}  // namespace kao
