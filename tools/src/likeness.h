// tools/bench --likeness FACE.json HEAD.glb [--out DIR]: the built face against its true head as
// light sees them. The face is built as `kao build` builds it (neutral, its lids and
// lips as its photos show them) and the reference head is traced as a prop; kao renders both
// through the same ten cameras framing the head (eight around it at eye height, one from 35
// degrees below, one from 45 degrees above) and compares their pixel-centre normals (the N AOV)
// where both show the head above the plane through the face's neck points (nk_f, nk_b, nk_l,
// nk_r). Where kao shows an eyeball, a tooth or the mouth's inside there is no skin to compare;
// such pixels count for the coverage only.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace kao {

struct LikenessOptions {
    std::string face;       // the face file
    std::string reference;  // the true head (glTF/GLB) in the face's frame
    std::string out;        // each view's normals side by side (and the angle between them) as PNGs; "" none
    int size = 480;         // each view's width and height in pixels
    // What stands for the face (to see where a difference comes from): the build (kao's skin,
    // "build"), the fitted head's net before the feature points are imposed ("net"), or the
    // fitted head model's own mesh ("fitted-head").
    std::string surface = "build";
};

// One view's figures (or all views' pixels pooled).
struct LikenessView {
    std::string name;
    double normal_angle_p50_deg = 0, normal_angle_p95_deg = 0, normal_over_30_deg_fraction = 0;
    double mask_iou = 0;
    size_t compared = 0;  // pixels whose normals were compared
};

// The head's regions, from the built face's landmarks (in the face's frame: +Y up, facing +Z):
// the ears (within 0.3 face widths of a tragion), the neck (below the menton), the face (between
// the hairline's and the menton's heights, in front of the tragions) and the rest of the skull.
enum class LikenessRegion { Face, Ears, Skull, Neck };
constexpr int kLikenessRegions = 4;
const char* likeness_region_name(LikenessRegion r);

struct LikenessFigures {
    LikenessView overall;
    std::vector<LikenessView> per_view;
    LikenessView per_region[kLikenessRegions];  // mask_iou is not measured per region (0)
    double region_share[kLikenessRegions] = {};  // of the compared pixels
};

// The ten views' directions from the head's centre toward the camera, and their names.
struct LikenessCamera {
    std::string name;
    double azimuth_deg;    // around the head from the front toward the subject's left
    double elevation_deg;  // up from eye height
};
const std::vector<LikenessCamera>& likeness_cameras();

// The figures of `options` (InputError for a face or reference that cannot be used).
LikenessFigures measure_likeness(const LikenessOptions& options);

// tools/bench --likeness: measure_likeness's figures as one JSON line on stdout (the names are a
// contract: docs/DEVELOPING.md, tools/bench). Returns the exit code.
int run_likeness(const LikenessOptions& options);

}  // namespace kao
