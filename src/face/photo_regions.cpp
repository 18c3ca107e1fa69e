// Named photo regions: boxes placed by the face layout's landmark nodes.
#include "face/photo_regions.h"
#include "face/face_layout.h"

namespace kao {

namespace {

Vec2d node(const char* landmark) { return face_layout().node.at(landmark); }

PhotoRegion box(double u0, double u1, double w0, double w1) {
    PhotoRegion r;
    r.u0 = u0, r.u1 = u1, r.w0 = w0, r.w1 = w1;
    return r;
}

}  // namespace

const PhotoRegion& neck_region() {
    static const PhotoRegion neck = box(0, 1, node("me").y, 1);
    return neck;
}

std::optional<PhotoRegion> named_photo_region(const std::string& name) {
    if (name == "neck") return neck_region();
    if (name == "back_of_head") return box(node("t_l").x, node("t_r").x, 0, node("me").y);
    if (name == "face") return box(node("t_r").x, node("t_l").x, node("tr").y, node("me").y);
    return std::nullopt;
}

std::vector<std::string> photo_region_names() { return {"neck", "back_of_head", "face"}; }

}  // namespace kao
