// The photo choice as a render shows it [S4.8], on the demo face: with a red front photo and a
// green side photo (unlit, photo mode), the neck (its sides and the throat that faces the front
// camera) reads the side photo, the forehead the
// front photo, the back of the head and neck the side photo on both sides; and with the real
// photos, no skin pixel of the side view shows the photos' grey background smeared onto the back
// of the neck.
#include "face/photo_reconstruction.h"
#include "io/face_file.h"
#include "io/face_from_file.h"
#include "io/image_input.h"
#include "io/png_output.h"
#include "batch/shot_binding.h"
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <optional>

namespace kao {
namespace {

const std::string kLee = std::string(KAO_SOURCE_DIR) + "/scenes/faces/lee/";

// The demo face, its photos replaced by `front` and `side` when given (solid images of the real
// photos' sizes, so every point stays inside).
FaceInstance demo_face(const std::string& front = "", const std::string& side = "") {
    FaceDescription d = load_face_file(kLee + "face.json");
    if (!front.empty()) d.photos.front.image = front;
    if (!side.empty()) d.photos.side.image = side;
    DecodedPhotos photos;
    FaceFileChoices analytic;  // S3.1's profiles: the photo choice alone is under test
    analytic.head_model = false;
    FaceInstance f("lee", face_from_description(std::move(d), photos, analytic));
    f.skin = SkinShading::Photo;  // the photos as they are: the beauty is the projected colour
    return f;
}

void write_solid(const std::string& path, int width, int height, const Vec3f& colour) {
    Image img;
    img.width = width, img.height = height;
    for (int k = 0; k < width * height; ++k) img.rgb.insert(img.rgb.end(), {colour.x, colour.y, colour.z});
    write_png(path, img);
}

// One `px` x `px` frame of `face` from direction `dir` toward `target`, the frame `size` world
// units wide, with world positions and parts per pixel.
Film render_face(const FaceInstance& face, const Vec3d& target, const Vec3d& dir, double size, int px = 160) {
    Shot shot;
    shot.path = face.description().path;
    shot.format = Format{px, px, 1.0};
    shot.settings.samples = 1;
    shot.settings.aovs.position = shot.settings.aovs.part = true;
    CameraKey key;
    key.position = target + dir.normalized() * (size * 4.0);
    key.look_at = target;
    key.focal_mm = 36.0 * 4.0;
    shot.camera = CameraPath({key}, CameraPath::Aim::LookAt, 36, 36);
    shot.faces = {face};
    DecodedPhotos photos;
    return bind_shot(shot, photos).renderer()->render(1).film;
}

// The mean colour of the skin pixels (fully covered) whose world position passes `where`, and
// how many there were.
template <class Where>
Vec3f skin_mean(const Film& film, const Where& where, int& count) {
    Vec3f sum(0.0f);
    count = 0;
    for (size_t i = 0; i < film.pixels(); ++i) {
        const Vec3d p(film.position[3 * i], film.position[3 * i + 1], film.position[3 * i + 2]);
        if (film.part[i] != float(uint8_t(FramePart::Skin)) || film.rgba[4 * i + 3] < 0.999f || !where(p)) continue;
        sum += Vec3f(film.rgba[4 * i], film.rgba[4 * i + 1], film.rgba[4 * i + 2]);
        ++count;
    }
    return count ? sum / float(count) : sum;
}

struct ColouredPhotos : ::testing::Test {
    test::ScratchDir dir{"photo_choice_render"};
    std::optional<FaceInstance> face;
    void SetUp() override {
        const FaceDescription real = load_face_file(kLee + "face.json");
        write_solid((dir / "red.png").string(), real.photos.front.width, real.photos.front.height, Vec3f(1, 0, 0));
        write_solid((dir / "green.png").string(), real.photos.side.width, real.photos.side.height, Vec3f(0, 1, 0));
        face = demo_face((dir / "red.png").string(), (dir / "green.png").string());
    }
    Vec3d point(const char* landmark) const { return face->face->neutral->fit(landmark)->on_surface; }
};

// The share of green (the side photo) in a mean colour.
float side_share(const Vec3f& c) { return c.y / std::max(1e-6f, c.x + c.y); }

TEST_F(ColouredPhotos, TheNeckReadsTheSidePhotoTheForeheadTheFront) {
    const double width = face->face->neutral->face_width;
    const Vec3d me = point("me"), nk = point("nk_f"), g = point("g"), tr = point("tr");
    const Film film = render_face(*face, 0.5 * (me + g), Vec3d(0.7, -0.2, 0.7), 2.0 * width);
    // The neck's left side (toward the camera): below the chin, left of it by a third of the
    // face's width.
    int neck_pixels = 0, forehead_pixels = 0;
    const Vec3f neck = skin_mean(film, [&](const Vec3d& p) {
        return p.y < me.y - 0.15 * width && p.y > nk.y && p.x > me.x + 0.3 * width;
    }, neck_pixels);
    const Vec3f forehead = skin_mean(film, [&](const Vec3d& p) {
        return p.y > g.y + 0.05 * width && p.y < tr.y && std::abs(p.x - g.x) < 0.2 * width;
    }, forehead_pixels);
    // The throat, though it faces the front camera: the middle of the neck's front.
    int throat_pixels = 0;
    const Vec3f throat = skin_mean(film, [&](const Vec3d& p) {
        return p.y < me.y - 0.35 * width && p.y > nk.y && std::abs(p.x - me.x) < 0.15 * width && p.z > nk.z - 0.1 * width;
    }, throat_pixels);
    ASSERT_GT(neck_pixels, 300);
    ASSERT_GT(throat_pixels, 100);
    ASSERT_GT(forehead_pixels, 300);
    EXPECT_GT(side_share(neck), 0.9f) << neck.x << " " << neck.y;
    EXPECT_GT(side_share(throat), 0.9f) << throat.x << " " << throat.y;
    EXPECT_LT(side_share(forehead), 0.05f) << forehead.x << " " << forehead.y;
}

TEST_F(ColouredPhotos, TheBackOfTheHeadAndNeckReadTheSidePhotoOnBothSides) {
    const double width = face->face->neutral->face_width;
    const Vec3d op = point("op"), nk = point("nk_b");
    const Film film = render_face(*face, 0.5 * (op + nk), Vec3d(0, 0.1, -1), 2.0 * width);
    for (const double side : {-1.0, 1.0}) {  // the subject's right (shown) and left (mirrored) halves
        int n = 0;
        const Vec3f back = skin_mean(film, [&](const Vec3d& p) { return (p.x - op.x) * side > 0.05 * width && p.z < op.z + 0.5 * width; }, n);
        ASSERT_GT(n, 200) << side;
        EXPECT_GT(side_share(back), 0.97f) << side << ": " << back.x << " " << back.y;
    }
}

// The real photos: their background (the side photo's corner grey) must not show on the skin of
// the side view, where the surface's neck reaches past the photographed neck's outline.
TEST(PhotoChoiceRender, NoBackgroundSmearedOntoTheSideView) {
    const FaceInstance face = demo_face();
    const double width = face.face->neutral->face_width;
    const Vec3d t = face.face->neutral->fit("t_r")->on_surface;
    const Film film = render_face(face, t + Vec3d(0, -0.3 * width, -0.1 * width), Vec3d(-1, 0, 0.0001), 2.2 * width, 400);
    const FacePhoto& side = face.description().photos.side;
    const Vec3f bg = load_image(side.image, side.color_space).texel(0, 0);
    int skin = 0, grey = 0;
    skin_mean(film, [](const Vec3d&) { return true; }, skin);
    for (size_t i = 0; i < film.pixels(); ++i) {
        if (film.part[i] != float(uint8_t(FramePart::Skin)) || film.rgba[4 * i + 3] < 0.999f) continue;
        const Vec3f d = Vec3f(film.rgba[4 * i], film.rgba[4 * i + 1], film.rgba[4 * i + 2]) - bg;
        grey += std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}) < 0.01f;
    }
    ASSERT_GT(skin, 30000);
    EXPECT_LT(grey, skin / 1000) << grey << " of " << skin << " skin pixels show the background";
}

}  // namespace
}  // namespace kao
