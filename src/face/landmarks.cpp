// The landmark table's contents: 18 medial and 16 bilateral landmarks (50 points); 43 are entered on
// the front photo and 27 on the side photo, as in the paper's 41 and 27 [S4.2], plus outline points
// for closing the head.
#include "face/landmarks.h"

namespace kao {

namespace {

struct Row {
    const char* name;
    const char* description;
    bool bilateral;
    unsigned attributes;
    bool on_front, on_side;
};

constexpr unsigned B = kBasicShape, E = kEyeForming, M = kMouthForming, V = kMoving, F = kFixing,
                   O = kOutline;

// clang-format off
const Row kRows[] = {
    // medial (on the mid-sagittal line)
    {"v",    "vertex: the highest point of the head",                       false, B | O,     true,  true},
    {"tr",   "trichion: the hairline on the midline",                       false, B,         true,  true},
    {"g",    "glabella: the most prominent point between the brows",        false, B | V,     true,  true},
    {"n",    "nasion: the root of the nose, at the frontonasal suture",     false, B,         true,  true},
    {"se",   "sellion: the deepest point of the nasal bridge",              false, B,         false, true},
    {"prn",  "pronasale: the tip of the nose",                              false, B | F,     true,  true},
    {"c",    "columella: the lowest point of the columella, before sn",     false, B,         false, true},
    {"sn",   "subnasale: where the columella meets the upper lip",          false, B | F,     true,  true},
    {"ls",   "labiale superius: the upper lip's vermilion border, midline", false, B | M | V, true,  true},
    {"sto",  "stomion: where the lips meet, midline",                       false, B | M | V, true,  true},
    {"li",   "labiale inferius: the lower lip's vermilion border, midline", false, B | M | V, true,  true},
    {"sl",   "sublabiale: the deepest point below the lower lip",           false, B | V,     true,  true},
    {"pg",   "pogonion: the most anterior point of the chin",               false, B | V,     false, true},
    {"gn",   "gnathion: the lowest point of the chin's front curve",        false, B | V,     true,  true},
    {"me",   "menton: the lowest point of the chin",                        false, B | V,     false, true},
    {"op",   "opisthocranion: the back of the head, farthest from g",       false, B | O,     false, true},
    {"nk_f", "neck front: the front of the neck at its base",               false, B | O,     false, true},
    {"nk_b", "neck back: the back of the neck at its base",                 false, B | O,     false, true},
    // bilateral (listed once; _l and _r are made from each row)
    {"eu",   "eurion: the widest point of the head, above the ear",         true,  B | O,     true,  false},
    {"ft",   "frontotemporale: the temple, where the forehead turns",       true,  B,         true,  false},
    {"zy",   "zygion: the widest point of the cheekbones",                  true,  B,         true,  false},
    {"go",   "gonion: the angle of the jaw",                                true,  B | V,     true,  true},
    {"t",    "tragion: the notch above the tragus of the ear",              true,  B,         true,  true},
    {"ex",   "exocanthion: the outer corner of the eye",                    true,  B | E,     true,  true},
    {"en",   "endocanthion: the inner corner of the eye",                   true,  B | E,     true,  false},
    {"ps",   "palpebrale superius: the highest point of the upper lid margin", true, B | E | V, true, true},
    {"pi",   "palpebrale inferius: the lowest point of the lower lid margin",  true, B | E | V, true, true},
    {"or",   "orbitale: the lowest point of the orbit's rim",               true,  B,         true,  true},
    {"sci",  "superciliare: the highest point of the brow",                 true,  B | V,     true,  true},
    {"al",   "alare: the most lateral point of the nose wing",              true,  B,         true,  false},
    {"sbal", "subalare: where the nose wing meets the face, lowest",        true,  B,         true,  true},
    {"cph",  "crista philtri: the top of the philtrum ridge on the lip",    true,  B | M | V, true,  false},
    {"ch",   "cheilion: the corner of the mouth",                           true,  B | M | V, true,  true},
    {"nk",   "neck side: the side of the neck at its base",                 true,  B | O,     true,  false},
};
// clang-format on

std::vector<Landmark> build_table() {
    std::vector<Landmark> table;
    for (const Row& r : kRows) {
        if (!r.bilateral) {
            table.push_back({r.name, r.description, Side::Medial, r.attributes, r.on_front, r.on_side});
            continue;
        }
        for (Side s : {Side::Left, Side::Right})
            table.push_back({std::string(r.name) + (s == Side::Left ? "_l" : "_r"), r.description, s,
                             r.attributes, r.on_front, r.on_side});
    }
    return table;
}

}  // namespace

const std::vector<Landmark>& landmark_table() {
    static const std::vector<Landmark> table = build_table();
    return table;
}

std::optional<Landmark> find_landmark(const std::string& name) {
    for (const Landmark& l : landmark_table())
        if (l.name == name) return l;
    return std::nullopt;
}

std::string mirror_landmark(const std::string& name) {
    const size_t n = name.size();
    if (n > 2 && name.compare(n - 2, 2, "_l") == 0) return name.substr(0, n - 2) + "_r";
    if (n > 2 && name.compare(n - 2, 2, "_r") == 0) return name.substr(0, n - 2) + "_l";
    return name;
}

}  // namespace kao
