// A face's fitted head [S4.5, S4.6]: fitted once, it gives the build its net and its insides, so
// the eyeballs and the upper teeth stay put in the skull when an expression moves the eye and mouth
// corners (without a head they are placed from the corners and move with them); the skin stays
// clear of both.
#include "face/face_head.h"
#include "face/face_surface.h"
#include "io/head_model_file.h"
#include "support/model_points.h"
#include <gtest/gtest.h>

namespace kao {
namespace {

// The corners moved as a smile and a squint move them (cm).
std::vector<FeaturePoint> expressed(std::vector<FeaturePoint> points) {
    for (FeaturePoint& p : points) {
        if (p.name == "ch_l") p.position += Vec3d(0.4, 0.3, -0.2);
        if (p.name == "ch_r") p.position += Vec3d(-0.4, 0.3, -0.2);
        if (p.name == "ex_l") p.position += Vec3d(-0.1, 0.1, 0);
        if (p.name == "en_l") p.position += Vec3d(0.05, 0.05, 0);
    }
    return points;
}

TEST(FaceHead, EyeballsAndUpperTeethStayInTheSkullWhenTheCornersMove) {
    FaceBuildInput in(test::model_neutral_points());
    in.head = fit_face_head(*shared_head_model(), in.points, in.params);
    ASSERT_TRUE(in.head->interior);
    const FaceSurface neutral = build_face_surface(in);
    in.points = expressed(in.points);
    const FaceSurface smile = build_face_surface(in);
    for (const FaceSurface* f : {&neutral, &smile}) {
        EXPECT_EQ(f->eye_interference_samples, 0);
        EXPECT_EQ(f->eyes[0].interference_samples + f->eyes[1].interference_samples, 0);
        EXPECT_EQ(f->mouth.interference_samples, 0);
        EXPECT_EQ(f->mouth.teeth_interference_samples, 0);
    }
    EXPECT_EQ(neutral.eyes[0].center, smile.eyes[0].center);
    EXPECT_EQ(neutral.eyes[0].radius, smile.eyes[0].radius);
    EXPECT_EQ(neutral.mouth.teeth[0]->controls(), smile.mouth.teeth[0]->controls());
    // The head's eyeball, settled: where the head put it, or stepped straight back from there.
    const Vec3d d = neutral.eyes[0].center - in.head->interior->eyes[0].center;
    EXPECT_LT(std::hypot(d.x, d.y), 1e-12);
    EXPECT_LE(d.z, 0.0);

    // Without the head's insides: placed from the corners, so they move with them.
    FaceHead net_only{in.head->net, std::nullopt};
    FaceBuildInput plain(test::model_neutral_points());
    plain.head = std::make_shared<const FaceHead>(net_only);
    const FaceSurface a = build_face_surface(plain);
    plain.points = expressed(plain.points);
    const FaceSurface b = build_face_surface(plain);
    EXPECT_GT((a.eyes[0].center - b.eyes[0].center).length(), 0.01);
    EXPECT_NE(a.mouth.teeth[0]->controls(), b.mouth.teeth[0]->controls());
}

// A row placed in front of the lips is stepped back until the skin hides it.
TEST(FaceHead, TeethInFrontOfTheLipsAreSteppedBack) {
    FaceBuildInput in(test::model_neutral_points());
    auto head = std::make_shared<FaceHead>(*fit_face_head(*shared_head_model(), in.points, in.params));
    const double forward = 0.3;  // cm: the incisors out through the lips
    head->interior->dental_arch.upper.front.z += forward;
    head->interior->dental_arch.lower.front.z += forward;
    in.head = head;
    const FaceSurface f = build_face_surface(in);
    EXPECT_EQ(f.mouth.teeth_interference_samples, 0);
    double front = -1e9;
    for (const Vec3d& c : f.mouth.teeth[0]->controls()) front = std::max(front, c.z);
    EXPECT_LT(front, f.fit("sto")->on_surface.z);
}

}  // namespace
}  // namespace kao
