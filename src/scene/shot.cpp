// Shot evaluation: surfaces into the world, the camera at a frame time.
#include "scene/shot.h"
#include "face/face_surface.h"
#include "face/neutral_input.h"

namespace kao {

uint32_t face_slot(const Shot& shot, size_t face, FacePart part) {
    return uint32_t(shot.surfaces.size()) + face_part_slot(face, part);
}

uint32_t eye_slot(const Shot& shot, size_t face, int eye) {
    return uint32_t(shot.surfaces.size()) + face_part_slot(shot.faces.size(), FacePart::Skin) + uint32_t(2 * face + size_t(eye));
}

uint32_t prop_slot(const Shot& shot, size_t prop, size_t material) {
    size_t slot = eye_slot(shot, shot.faces.size(), 0);  // after every face's parts and eyes
    for (size_t p = 0; p < prop; ++p) slot += shot.props[p].materials.size();
    return uint32_t(slot + material);
}

FramePart part_of_slot(const Shot& shot, uint32_t slot) {
    const size_t surfaces = shot.surfaces.size(), face_parts = face_part_slot(shot.faces.size(), FacePart::Skin);
    if (slot < surfaces) return FramePart::Prop;
    if (slot < surfaces + face_parts) {
        switch (face_part_at(uint32_t(slot - surfaces)).part) {
        case FacePart::Skin: return FramePart::Skin;
        case FacePart::Cavity: return FramePart::Cavity;
        case FacePart::Teeth: return FramePart::Teeth;
        }
    }
    if (slot < surfaces + face_parts + 2 * shot.faces.size()) return FramePart::Eye;
    if (slot < prop_slot(shot, shot.props.size(), 0)) return FramePart::Prop;
    return FramePart::None;
}

bool has_animation(const Shot& shot) {
    for (const FaceInstance& f : shot.faces)
        if (f.animation && !f.shown) return true;
    return false;
}

WorldSurfaces build_world_surfaces(const Shot& shot, double frame) {
    std::vector<BiquarticPatch> patches;
    auto reference = std::make_shared<std::vector<BiquarticPatch>>();
    std::vector<WorldSphere> spheres;
    auto owner = std::make_shared<std::vector<uint32_t>>();
    size_t count = 0;
    for (const Surface& s : shot.surfaces) count += s.patches.size();
    for (const FaceInstance& face : shot.faces) count += face.photographed()->patch_count();
    patches.reserve(count);
    reference->reserve(count);
    owner->reserve(count);
    for (size_t s = 0; s < shot.surfaces.size(); ++s) {
        for (const BiquarticPatch& p : shot.surfaces[s].patches) {
            patches.push_back(p.transformed(shot.surfaces[s].transform));
            reference->push_back(patches.back());
            owner->push_back(uint32_t(s));
        }
    }
    for (size_t f = 0; f < shot.faces.size(); ++f) {
        const FaceInstance& face = shot.faces[f];
        const std::shared_ptr<const FaceSurface> surface = face_at(face, shot.camera, frame);
        const FaceSurface& built = *surface;
        const bool animated = face.animation && !face.shown;
        FacePatches fp = built.patches(!animated);
        if (animated) fp.reference = face.face->reference;
        // The head turns; the texture reference (Pref) stays where the photos saw the face.
        const Mat4d place = face.shown ? face.transform : face_transform_at(face, frame);
        for (size_t k = 0; k < fp.patches.size(); ++k) {
            patches.push_back(fp.patches[k].transformed(place));
            reference->push_back(fp.reference[k].transformed(face.transform));
            owner->push_back(face_slot(shot, f, fp.part[k]));
        }
        for (int k = 0; k < 2; ++k) {
            const Eyeball& e = built.eyes[k];
            const double scale = transform_direction(place, Vec3d(1, 0, 0)).length();
            spheres.push_back({transform_point(place, e.center), e.radius * scale,
                               transform_direction(place, e.forward).normalized(), eye_slot(shot, f, k)});
        }
    }
    return {std::make_shared<PatchNetwork>(std::move(patches)), owner, reference, spheres};
}

std::optional<Timecode> timecode_of(const Shot& shot, int frame) {
    if (!shot.timecode) return std::nullopt;
    // Frames before the start count back through the previous day.
    const long per_day = long(nominal_fps(shot.rate)) * 86400;
    long offset = long(frame) - shot.frame_start;
    while (offset < 0) offset += per_day;
    return timecode_after(*shot.timecode, offset, shot.rate);
}

FrameState evaluate(const Shot& shot, const WorldSurfaces& world, double frame) {
    FrameState fs;
    fs.frame = frame;
    fs.network = world.network;
    fs.patch_surface = world.patch_surface;
    fs.reference = world.reference;
    fs.spheres = world.spheres;
    fs.camera = shot.camera.at(frame);
    return fs;
}

}  // namespace kao
