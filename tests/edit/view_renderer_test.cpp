// ViewRenderer: kao edit's textured view of a build after a move is the very image the fast
// preview renders of that build from scratch, with the move's plan worked out for the moved
// patches alone; the views' camera stays while the head is kept and follows a refit.
#include "edit/face_preview.h"
#include "edit/view_renderer.h"
#include "io/face_file.h"
#include "io/json_document.h"
#include "io/expression_file.h"
#include <gtest/gtest.h>
#include <filesystem>

namespace kao {
namespace {

namespace fs = std::filesystem;

const fs::path kLee = fs::path(KAO_SOURCE_DIR) / "scenes/faces/lee";
constexpr int kSize = 160;

FaceDescription demo_face() {
    const std::string path = (kLee / "face.json").string();
    return read_face_file(read_text_file(path, "face file"), path, FacePoints::AsPlaced);
}

FaceDescription moved(FaceDescription face, const char* name, const Vec2d& by) {
    face.photos.front.points.at(name) += by;
    return face;
}

TEST(ViewRenderer, AViewAfterAMoveIsTheFreshRenderOfThatBuild) {
    DecodedPhotos photos;
    const std::map<std::string, Expression> library = load_expression_folder((fs::path(KAO_SOURCE_DIR) / "scenes/expressions").string());
    const FaceDescription face = demo_face();
    const FacePreview first(face, photos);
    ASSERT_TRUE(first.built());
    ViewRenderer kept;
    const ViewRequest front{}, turned{35, 10, ViewKind::Textured, "", 0},
        smiling{0, 0, ViewKind::Textured, library.begin()->first, 0.7};
    const Image before = first.render(front, kSize, library, photos, &kept);
    EXPECT_EQ(before.rgb, first.render(front, kSize, library, photos).rgb);
    const size_t all = kept.patches_planned();
    ASSERT_GT(all, 1000u) << "a first view plans every patch";

    // A drag: one point after another, the head kept, each build's view from the one before's plan.
    const FacePreview* last = &first;
    std::vector<std::unique_ptr<FacePreview>> builds;
    FaceDescription now = face;
    for (const char* name : {"prn", "ch_l", "gn"}) {
        SCOPED_TRACE(name);
        now = moved(now, name, Vec2d(3, -2));
        builds.push_back(std::make_unique<FacePreview>(now, photos, true, last));
        const FacePreview& p = *builds.back();
        ASSERT_TRUE(p.built());
        EXPECT_EQ(p.framing().centre, first.framing().centre) << "the views' camera stays with the head";
        const Image view = p.render(front, kSize, library, photos, &kept);
        EXPECT_LT(kept.patches_planned(), all) << "the patches the move left as they were keep their counts";
        EXPECT_GT(kept.patches_planned(), 0u);
        EXPECT_EQ(view.rgb, p.render(front, kSize, library, photos).rgb) << "the fresh render of this build";
        EXPECT_NE(view.rgb, before.rgb) << "the move shows";
        last = &p;
    }
    // Another direction and a posed face: a camera of their own, the same images as from scratch.
    for (const ViewRequest& v : {turned, smiling, front})
        EXPECT_EQ(last->render(v, kSize, library, photos, &kept).rgb, last->render(v, kSize, library, photos).rgb);
    // A refit frames the views again.
    const FacePreview refitted(now, photos);
    EXPECT_NE(refitted.framing().centre, first.framing().centre);
}

}  // namespace
}  // namespace kao
