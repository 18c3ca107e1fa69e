// Photo projection [S4.8]: each skin patch reads the photo its choice gives (found by the world
// patch index less the face's first patch); the side photo, a parallel projection along X, gives
// a point on the far side its mirror image's colour; lookups are held inside the photo's
// silhouette, so the background never smears onto the skin.
#include "shaders/photo_projection.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

// A 16 x 8 image whose red channel is the pixel's x / 16 and green its y / 8.
std::shared_ptr<const Image> gradient() {
    auto img = std::make_shared<Image>();
    img->width = 16, img->height = 8;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) img->rgb.insert(img->rgb.end(), {x / 16.0f, y / 8.0f, 0.0f});
    return img;
}

std::shared_ptr<const Image> solid(const Vec3f& c) {
    auto img = std::make_shared<Image>();
    img->width = img->height = 1;
    img->rgb = {c.x, c.y, c.z};
    return img;
}

ShadingPoint at(const Vec3f& pref, uint32_t patch = 0, const Vec3f& nref = Vec3f(0, 0, 1)) {
    ShadingPoint sp;
    sp.p = sp.pref = pref;
    sp.n = sp.ng = sp.nref = nref;
    sp.uw = Vec2f(0.5f);
    sp.patch = patch;
    return sp;
}

// A flat square patch centred on `c` facing `n`, Pu x Pw = -n (the face grid's orientation).
BiquarticPatch facing_square(const Vec3d& c, const Vec3d& n) {
    const Vec3d along = n.cross(Vec3d(0, 1, 0)).normalized() * -1.0;
    BiquarticPatch p;
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 5; ++i) p.cp(i, j) = c + along * (0.1 * (i - 2)) + Vec3d(0, -0.1 * (j - 2), 0);
    return p;
}

TEST(PhotoProjection, TheFarSideReadsItsMirrorImageOnTheSidePhoto) {
    PhotoMapping m;
    m.front_scale = m.side_scale = 0.5;
    m.front_cx = m.side_cz = 8, m.front_cy = 4;
    auto side = std::make_shared<const PhotoChoice>(PhotoChoice::everywhere(PhotoSource::Side));
    for (double sign : {1.0, -1.0}) {  // the photo showing the subject's right, then left
        m.side_sign = sign;
        const PhotoProjection photo(ProjectedPhoto{gradient(), {}}, ProjectedPhoto{gradient(), {}}, m, Mat4d(), side);
        const Vec3f shown = photo.color(at(Vec3f(-1.5f, 0.7f, 1.2f), 0, Vec3f(-1, 0, 0)));
        const Vec3f far = photo.color(at(Vec3f(1.5f, 0.7f, 1.2f), 0, Vec3f(1, 0, 0)));
        EXPECT_EQ(shown, far);
        EXPECT_NE(shown, photo.color(at(Vec3f(-1.5f, 0.7f, -1.2f), 0, Vec3f(-1, 0, 0))));  // the projection does see Z
    }
}

TEST(PhotoProjection, EachPatchReadsThePhotoOfItsChoice) {
    // Round the head: two patches facing the front camera, then the subject's left, then right.
    SkinGrid grid;
    grid.patches = {facing_square(Vec3d(-0.3, 0, 1), Vec3d(0, 0, 1)), facing_square(Vec3d(0.3, 0, 1), Vec3d(0, 0, 1)),
                    facing_square(Vec3d(1, 0, 0), Vec3d(1, 0, 0)), facing_square(Vec3d(-1, 0, 0), Vec3d(-1, 0, 0))};
    grid.u_breaks = {0.0, 0.25, 0.5, 0.75, 1.0};
    grid.w_breaks = {0.0, 0.2};
    TextureParameters params;
    params.band_patches = 1;
    auto choice = std::make_shared<const PhotoChoice>(choose_photos(grid, params));
    const Vec3f red(1, 0, 0), green(0, 1, 0);
    const PhotoProjection photo(ProjectedPhoto{solid(red), {}}, ProjectedPhoto{solid(green), {}}, PhotoMapping{}, Mat4d(),
                                choice, 5);
    // The world's patch 5 is the face's patch 0: at its corner with patch 1 (both front) the
    // front photo alone; the side patches' shared corner the side photo alone; between the two
    // choices half each. Along the lower border (the upper one is the crown's pole, which every
    // patch of the row shares).
    auto at_uw = [](uint32_t patch, float u) {
        ShadingPoint sp = at(Vec3f(0.0f), patch);
        sp.uw = Vec2f(u, 1.0f);
        return sp;
    };
    EXPECT_EQ(photo.color(at_uw(5, 1.0f)), red);
    EXPECT_EQ(photo.color(at_uw(7, 1.0f)), green);
    EXPECT_DOUBLE_EQ(photo.front_weight(at_uw(5, 0.0f)), 0.5);
    EXPECT_DOUBLE_EQ(photo.front_weight(at_uw(6, 1.0f)), 0.5);
    EXPECT_DOUBLE_EQ(photo.front_weight(at_uw(5, 0.5f)), 0.75);
    EXPECT_GT(photo.front_weight(at_uw(4, 0.5f)), 0.999);  // not the face's patch: the outside weight
}

TEST(PhotoProjection, LookupsStayInsideTheSilhouette) {
    ProjectedPhoto photo{gradient(), {}};
    EXPECT_EQ(photo.inside(Vec2d(0.2, 3.5)), Vec2d(0.2, 3.5));  // no silhouette: as it is
    photo.silhouette.first.assign(8, 2.0);
    photo.silhouette.last.assign(8, 12.0);
    photo.silhouette.first[5] = photo.silhouette.last[5] = -1;  // an empty row
    const double lo = 2.5 + ProjectedPhoto::kInsideMarginPx, hi = 12.5 - ProjectedPhoto::kInsideMarginPx;
    EXPECT_EQ(photo.inside(Vec2d(0.2, 3.5)), Vec2d(lo, 3.5));
    EXPECT_EQ(photo.inside(Vec2d(15.0, 3.5)), Vec2d(hi, 3.5));
    EXPECT_EQ(photo.inside(Vec2d(7.0, 3.5)), Vec2d(7.0, 3.5));
    EXPECT_EQ(photo.inside(Vec2d(0.2, 5.5)), Vec2d(0.2, 5.5));
    EXPECT_EQ(photo.inside(Vec2d(0.2, -3.0)), Vec2d(lo, -3.0));  // above the photo: its top row's extent
    EXPECT_EQ(photo.color(Vec2d(0.2, 3.5)), photo.image->bilinear(lo, 3.5));
}

// Where the side photo sees the skin edge-on (the back of the head), one of its pixel rows would
// streak across the skin; there the lookup is the mean along the outline's direction (up the
// photo for the back), so rows of alternating colour read as their mix. Facing the photo, as is.
TEST(PhotoProjection, EdgeOnSkinReadsTheMeanAlongTheOutline) {
    auto stripes = std::make_shared<Image>();
    stripes->width = 16, stripes->height = 32;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 16; ++x) stripes->rgb.insert(stripes->rgb.end(), {float(y % 2), 0.0f, 0.0f});
    PhotoMapping m;
    m.side_cz = 8, m.front_cy = 16;
    auto side = std::make_shared<const PhotoChoice>(PhotoChoice::everywhere(PhotoSource::Side));
    const PhotoProjection photo(ProjectedPhoto{stripes, {}}, ProjectedPhoto{stripes, {}}, m, Mat4d(), side);
    const Vec3f p(0.0f, 0.5f, 0.0f);  // the middle of row 15
    EXPECT_EQ(photo.color(at(p, 0, Vec3f(-1, 0, 0))).x, 1.0f);  // facing the side camera: row 15 alone
    const float back = photo.color(at(p, 0, Vec3f(0, 0, -1))).x;
    EXPECT_GT(back, 0.2f);
    EXPECT_LT(back, 0.8f);
    const float crown = photo.color(at(p, 0, Vec3f(0, 1, 0))).x;  // edge-on too, but along the rows
    EXPECT_EQ(crown, 1.0f);
}

}  // namespace
}  // namespace kao
