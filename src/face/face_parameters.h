// FaceParameters: the face file's choices beyond the feature points: the S3.1 global-shape
// offsets, the S3.3 local corrections, the eyes [S4.5] and their lids, the mouth and teeth
// [S4.6], and how the photos are projected [S4.8]. Every field has a default that suits a face
// photographed as the paper asks (neutral, eyes open, lips closed).
#pragma once
#include "base/math.h"
#include "face/eyes.h"
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace kao {

// The lids' pose in the built face, beyond the photos: degrees about the eyeball's centre
// (positive opens: the upper lid up, the lower lid down). A face photographed with its eyes
// closed is opened here.
struct LidParameters {
    double upper_deg = 0, lower_deg = 0;
    double tuck = 0.12;  // how far each lid margin draws toward the eyeball's centre (fraction),
                         // in full once the lids are 15 degrees open; closed lids meet
};

struct MouthParameters {
    double lips_part_deg = 0;  // the lower lip rotated about the jaw axis [S5.1], degrees
    double tuck = 0.04;        // the lip margins drawn toward the jaw axis (fraction), as the lids'
};

// The teeth rows [S4.6], as fractions of the mouth's width (ch_r - ch_l).
struct TeethParameters {
    double depth = 0.16;      // the incisors' front behind the stomion (no fitted head)
    double lip_gap = 0.02;    // the incisors' front behind the fitted head's inner lips
    double arch_width = 0.9;  // across the molars
    double arch_depth = 0.75; // from the incisors back to the molars
    double height = 0.2;      // each row's visible crown
    double thickness = 0.12;  // front to back
    bool enabled = true;
};

// A pose of the face's moving parts [S5.1], on top of the face file's own lids and lips: the jaw
// about its axis, each eye's lids about its eyeball's centre, each eyeball's gaze. Degrees;
// index 0 is the subject's left eye, 1 the right.
struct FacePose {
    double jaw_deg = 0;                        // positive opens the mouth
    double upper_lid_deg[2] = {0, 0};          // positive opens (lifts the upper lid)
    double lower_lid_deg[2] = {0, 0};          // positive opens (lowers the lower lid)
    double eye_yaw_deg[2] = {0, 0};            // positive toward the subject's left
    double eye_pitch_deg[2] = {0, 0};          // positive up
};

// S4.8: which photo colours the skin. `Normal` chooses per patch from its mean normal
// (face/photo_choice.h), `Front` and `Side` put one photo everywhere; regions override either.
enum class PhotoBlend { Normal, Front, Side };

// One patch's photo [S4.8]: the front photo, the side photo, or a mix of both.
enum class PhotoSource { Front, Side, Blend };

// A box of the face layout's parameters (face_layout.h: u around the head, 0.5 the front
// midline, 0.75 the subject's left; w from the crown, 0, to the neck, 1) whose skin patches take
// `photo`; none: the patches' own choice by normal. A patch belongs when its centre is inside;
// u0 > u1 is a box that wraps through the back of the head (u = 0 = 1).
struct PhotoRegion {
    double u0 = 0, u1 = 1, w0 = 0, w1 = 1;
    std::optional<PhotoSource> photo;
    bool contains(double u, double w) const {
        const bool in_u = u0 <= u1 ? (u >= u0 && u <= u1) : (u >= u0 || u <= u1);
        return in_u && w >= w0 && w <= w1;
    }
};

// How the photos are projected back [S4.8].
struct TextureParameters {
    PhotoBlend blend = PhotoBlend::Normal;
    std::vector<PhotoRegion> regions;  // in the face file's order: a later region wins
    int band_patches = 3;              // the blend between choices spans about this many patches
                                       // on each side of their seam
};

struct FaceParameters {
    // S3.1: X-Z offsets of coarse control points (i around the head, j down from the crown).
    std::map<std::pair<int, int>, Vec2d> global_offsets;
    // S3.3: displacements of fine control points from their S3.2 positions, re-applied on
    // every rebuild.
    std::map<std::pair<int, int>, Vec3d> local_corrections;
    EyeParameters eyes;
    LidParameters lids;
    MouthParameters mouth;
    TeethParameters teeth;
    TextureParameters texture;
    // The head model's fit also follows the photos' silhouettes (plain backgrounds; rows that
    // reach the image border are left out). Off for photos whose background is not plain.
    bool head_outline = true;
};

}  // namespace kao
