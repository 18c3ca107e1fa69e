// AnimatedNode: a node's local transform at a time, and a chain's product.
#include "scene/animated_node.h"

namespace kao {

Mat4d AnimatedNode::local_at(double seconds) const {
    if (matrix) return *matrix;
    Vec3d t = translation, s = scale;
    Imath::Quatd r = rotation;
    if (translation_keys.animated()) {
        const auto v = translation_keys.at(seconds);
        t = Vec3d(v[0], v[1], v[2]);
    }
    if (scale_keys.animated()) {
        const auto v = scale_keys.at(seconds);
        s = Vec3d(v[0], v[1], v[2]);
    }
    if (rotation_keys.animated()) {
        const auto q = rotation_keys.at(seconds);  // glTF order (x, y, z, w)
        r = Imath::Quatd(q[3], q[0], q[1], q[2]);
    }
    Mat4d sm, tm;
    sm.setScale(s);
    tm.setTranslation(t);
    return sm * r.normalized().toMatrix44() * tm;
}

Mat4d world_at(const std::vector<AnimatedNode>& chain, double seconds) {
    Mat4d world;  // identity
    for (const AnimatedNode& node : chain) world = world * node.local_at(seconds);
    return world;
}

}  // namespace kao
