// Test support for capture takes: Live Link Face CSV text in the app's own column order (as
// recorded takes have it: JawRight before JawLeft, MouthRight before MouthLeft), rows of chosen
// values, and a folder of small kao expressions named arkit/<name> for a take to drive.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace kao::test {

// The header's columns, Timecode first.
std::vector<std::string> live_link_columns();
std::string live_link_header();
// One row: `timecode`, BlendShapeCount 61, then each column's value from `values` (by Live Link
// Face's name: "JawOpen", "HeadYaw"), 0 where none is given.
std::string live_link_row(const std::string& timecode, const std::map<std::string, double>& values = {});

// `folder`/arkit/<name>.json for every ARKit curve but tongueOut: the library's neutral
// expression, except jawOpen, mouthSmileLeft, eyeBlinkLeft and eyeLookOutLeft (copies of the
// ARKit library's own files); the folder.
std::filesystem::path write_arkit_expressions(const std::filesystem::path& folder);

}  // namespace kao::test
