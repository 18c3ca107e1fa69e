// Test support for shot files: a minimal valid shot as JSON, written to a scratch folder, and the
// error a broken one gives (checked to name the file and the JSON pointer). Shared by the shot
// file tests and those of what shots read (lights, props, cameras).
#pragma once
#include <nlohmann/json.hpp>
#include <filesystem>
#include <string>

namespace kao::test {

// The folder the shot tests write into (emptied once per test run).
std::filesystem::path shot_test_folder();

// A flat patch over [0, degree]^2 in z = 0: point (i, j) at (i, j, 0).
nlohmann::json flat_patch(int degree);
// One flat surface, one camera key: the smallest shot that loads.
nlohmann::json minimal_shot();

// `name`.json in shot_test_folder(); its path.
std::string write_shot_text(const std::string& name, const std::string& text);
std::string write_shot(const std::string& name, const nlohmann::json& shot);

// The message of the InputError loading `path` gives, after "<path>: <pointer>: "; checks (with
// EXPECTs) that it names the file and exactly `pointer`, and fails the test if it loads.
std::string load_error(const std::string& path, const std::string& pointer);
std::string load_error(const std::string& name, const nlohmann::json& shot, const std::string& pointer);
// The same for a mistake in a file the shot at `path` reads (a glTF, a .chan): the message after
// "<file>: <where>: ", checked to name `file` and exactly `where` (a pointer, a line).
std::string load_error_in(const std::string& path, const std::string& file, const std::string& where);

}  // namespace kao::test
