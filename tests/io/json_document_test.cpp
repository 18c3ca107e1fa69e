// Tests for the validated-JSON layer on a tiny made-up "pet" format: each mistake is an InputError
// naming the file, the exact JSON pointer and the same messages every kao file format gives.
#include "io/json_document.h"
#include "base/error.h"
#include <gtest/gtest.h>
#include <filesystem>
#include <string>

namespace kao {
namespace {

const std::string kFile = "pet.json";

struct Pet {
    std::string name;
    int legs = 0;
    Vec3d colour;
};

// The pet format: {"name": string, "legs": 0..8, "colour"?: [r, g, b] from 0 to 1}.
Pet read_pet(const JsonField& f) {
    f.expect_object({"name", "legs", "colour"}, "a pet object {name, legs, colour}");
    Pet pet;
    pet.name = f.required("name", "a name string").string("a name string");
    pet.legs = f.required("legs", "an integer from 0 to 8").integer_in(0, 8, "an integer from 0 to 8");
    if (f.has("colour")) pet.colour = f.at("colour").unit_color();
    return pet;
}

Pet read_pet_text(const std::string& text) {
    const JsonDocument document(text, kFile);
    return read_pet(document.root());
}

// The error from reading `text`: checks it names the file and `pointer`, and returns the rest.
std::string pet_error(const std::string& text, const std::string& pointer) {
    try {
        read_pet_text(text);
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), kFile);
        EXPECT_EQ(e.where(), pointer);
        const std::string prefix = kFile + ": " + (pointer.empty() ? "" : pointer + ": ");
        const std::string what = e.what();
        EXPECT_EQ(what.substr(0, prefix.size()), prefix);
        return what.substr(std::min(prefix.size(), what.size()));
    }
    ADD_FAILURE() << text << " read without an error";
    return "";
}

TEST(JsonDocument, ValidDocumentReads) {
    const Pet pet = read_pet_text(R"({"name": "Tama", "legs": 4, "colour": [1, 0.5, 0]})");
    EXPECT_EQ(pet.name, "Tama");
    EXPECT_EQ(pet.legs, 4);
    EXPECT_EQ(pet.colour, Vec3d(1, 0.5, 0));
}

TEST(JsonDocument, UnknownKeyWithDidYouMean) {
    EXPECT_EQ(pet_error(R"({"name": "Tama", "legs": 4, "color": [1, 1, 1]})", "/color"),
              "unknown key \"color\" (did you mean \"colour\"?)");
}

TEST(JsonDocument, UnknownKeyWithoutCloseMatchListsTheKeys) {
    EXPECT_EQ(pet_error(R"({"name": "Tama", "legs": 4, "a/b~c": 1})", "/a~1b~0c"),
              "unknown key \"a/b~c\" (expected one of name, legs, colour)");
}

TEST(JsonDocument, MissingRequiredKey) {
    EXPECT_EQ(pet_error(R"({"name": "Tama"})", ""),
              "missing required key \"legs\" (expected an integer from 0 to 8)");
}

TEST(JsonDocument, TypeErrorAtTheElementsPointer) {
    EXPECT_EQ(pet_error(R"({"name": "Tama", "legs": 4, "colour": [1, "red", 0]})", "/colour/1"),
              "expected a number from 0 to 1, got \"red\"");
    EXPECT_EQ(pet_error(R"({"name": "Tama", "legs": 4.5})", "/legs"),
              "expected an integer from 0 to 8, got 4.5");
}

TEST(JsonDocument, SyntaxErrorGivesLineAndColumn) {
    EXPECT_EQ(pet_error("{\n  \"name\": \"Tama\",\n  \"legs\": 4,\n}\n", ""),
              "parse error at line 4, column 1: syntax error while parsing object key - unexpected '}'; "
              "expected string literal");
}

TEST(JsonDocument, DuplicateKey) {
    EXPECT_EQ(pet_error(R"({"name": "Tama", "legs": 4, "legs": 3})", "/legs"), "duplicate key \"legs\"");
}

TEST(JsonDocument, NumberTooLargeGivesLineAndColumn) {
    EXPECT_EQ(pet_error("{\"name\": \"Tama\",\n \"legs\": 1e999}", "/legs"),
              "expected a finite number, got 1e999 (line 2, column 10)");
}

TEST(JsonDocument, MissingFileNamesItsKind) {
    const std::string path =
        (std::filesystem::path(::testing::TempDir()) / "kao_no_such_pet.json").string();
    try {
        load_json_file(path, "pet file");
        ADD_FAILURE() << path << " loaded without an error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.where(), "");
        EXPECT_EQ(std::string(e.what()), path + ": cannot read the pet file: No such file or directory");
    }
}

}  // namespace
}  // namespace kao
