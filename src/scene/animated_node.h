// AnimatedNode: one node of a transform hierarchy as glTF 2.0 gives it: translation, rotation and
// scale at rest, each of which a KeyframeTrack may animate, or a fixed matrix (never animated);
// and the world transform of a node as the product of its chain up to the root.
#pragma once
#include "base/math.h"
#include "scene/keyframe_track.h"
#include <Imath/ImathQuat.h>
#include <optional>
#include <vector>

namespace kao {

struct AnimatedNode {
    Vec3d translation{0, 0, 0};
    Imath::Quatd rotation;  // identity
    Vec3d scale{1, 1, 1};
    std::optional<Mat4d> matrix;  // a node given by a matrix instead of TRS (Imath row vectors)
    KeyframeTrack translation_keys, rotation_keys, scale_keys;  // not animated when empty

    // Node to parent at `seconds`: scale, then rotate, then translate (row vectors: S * R * T).
    Mat4d local_at(double seconds) const;
};

// Node to world at `seconds` of chain[0], whose parent is chain[1], and so on up to the root.
Mat4d world_at(const std::vector<AnimatedNode>& chain, double seconds);

}  // namespace kao
