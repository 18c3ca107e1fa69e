// The landmark table [S2]: every feature point of the face model, by its anthropometric (Farkas)
// name, with its attributes S2.1-S2.5 and the photograph(s) that show it [S4.2]. This is the one
// place in the code that lists them; file readers, the surface build and the tools all ask it.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace kao {

// S2.1-S2.5 as bit flags.
enum LandmarkAttribute : unsigned {
    kBasicShape = 1u << 0,  // S2.1: coordinates entered for the neutral face
    kEyeForming = 1u << 1,  // S2.2: around the eye openings
    kMouthForming = 1u << 2,  // S2.3: around the mouth opening
    kMoving = 1u << 3,      // S2.4: moved by expressions
    kFixing = 1u << 4,      // S2.5: its neighbourhood depends on it alone (e.g. the nose tip)
    kOutline = 1u << 5,     // a point of the photo outline that closes the head (not Farkas)
};

enum class Side { Medial, Left, Right };  // the subject's own left and right

struct Landmark {
    std::string name;        // e.g. "prn", "ex_l"
    std::string description; // what to click on a photo
    Side side;
    unsigned attributes;     // LandmarkAttribute flags
    bool on_front;           // entered on the front photo
    bool on_side;            // entered on the side photo (when that side is shown, for bilateral)
    bool has(LandmarkAttribute a) const { return (attributes & a) != 0; }
};

// Every landmark, medial first, then bilateral pairs (left, right).
const std::vector<Landmark>& landmark_table();
std::optional<Landmark> find_landmark(const std::string& name);
// The mirror partner of a bilateral landmark ("ex_l" <-> "ex_r"); the name itself if medial.
std::string mirror_landmark(const std::string& name);

}  // namespace kao
