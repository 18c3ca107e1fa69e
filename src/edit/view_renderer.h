// ViewRenderer: kao edit's textured views of one build of the face after another, each the image
// the fast preview renders of it from scratch (FacePreview::render without it), to the bit, with
// the dicing plan of the view's camera kept from build to build. A dragged point moves the patches
// around it and leaves the others' control points as they were to the bit, and the camera stays
// while the head is kept (FacePreview's framing), so a move's plan works out only the moved
// patches' counts (tessellate/dicing_plan's DicingMemo: a third of the patches, a fifth of the
// time). The mesh is diced again and the BVH built again for every build: the moved patches' counts
// change with nearly every move, and with them the mesh's vertices and triangles.
#pragma once
#include "io/decoded_photos.h"
#include "image/image.h"
#include "render/ray_scene.h"
#include "scene/shot.h"
#include "tessellate/dicing_plan.h"
#include <mutex>
#include <optional>
#include <vector>

namespace kao {

class ViewRenderer {
public:
    // `shot`: a fast-preview view of a still face (inspection's face_view_shot), rendered as
    // render_face_view renders it. Views may render on several threads at once.
    Image render(const Shot& shot, DecodedPhotos& photos);
    // How many patches the last view's plan worked out again (all of them for a new camera).
    size_t patches_planned();

private:
    // The plan of `network` for this camera and rate, from the memo of the last one asked for
    // (a memo for another camera or rate is replaced).
    std::vector<PatchDicing> plan(const PatchNetwork& network, const DicingCamera& camera, const DicingRate& rate);

    RayDevice device_;  // before the scenes it makes: they are released first
    std::mutex mutex_;  // over the memo
    std::optional<DicingMemo> memo_;
};

}  // namespace kao
