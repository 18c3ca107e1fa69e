// S4.3 reconstruction: synthetic 3D points projected into a front and a side photo (the side at
// another scale and offset) come back exactly; residuals name a mis-clicked point.
#include "base/error.h"
#include "face/landmarks.h"
#include "face/photo_reconstruction.h"
#include <gtest/gtest.h>
#include <random>

namespace kao {
namespace {

// Known 3D points for every landmark, mirror-symmetric, projected into two photos: the front at
// 40 px per unit, the side (showing `shows`) at 31 px per unit and shifted by (17, -23) px.
struct Synthetic {
    std::map<std::string, Vec3d> world;
    FacePhotos photos;
};

Synthetic make_synthetic(ShownSide shows) {
    Synthetic s;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    for (const Landmark& l : landmark_table()) {
        if (s.world.count(l.name)) continue;
        const Vec3d p(l.side == Side::Medial ? 0.0 : 0.3 + 0.5 * std::abs(d(rng)), 2 * d(rng), d(rng));
        s.world[l.name] = l.side == Side::Right ? Vec3d(-p.x, p.y, p.z) : p;
        if (l.side != Side::Medial) s.world[mirror_landmark(l.name)] = l.side == Side::Right ? p : Vec3d(-p.x, p.y, p.z);
    }
    s.photos.shows = shows;
    const double f = 40, sd = 31, sign = shows == ShownSide::Right ? 1 : -1;
    for (const Landmark& l : landmark_table()) {
        const Vec3d& p = s.world[l.name];
        if (l.on_front) s.photos.front.points[l.name] = Vec2d(300 + f * p.x, 400 - f * p.y);
        const bool shown = l.side == Side::Medial || (l.side == Side::Right) == (shows == ShownSide::Right);
        if (l.on_side && shown) s.photos.side.points[l.name] = Vec2d(250 + 17 + sign * sd * p.z, 400 * sd / f - 23 - sd * p.y);
    }
    return s;
}

TEST(PhotoReconstruction, RecoversKnownPointsUpToTheFrontPhotosScale) {
    for (ShownSide shows : {ShownSide::Right, ShownSide::Left}) {
        const Synthetic s = make_synthetic(shows);
        const PhotoReconstruction r = reconstruct_points(s.photos, "face.json");
        EXPECT_NEAR(r.a, 31.0 / 40.0, 1e-12);
        EXPECT_TRUE(r.warnings.empty());
        // Uncalibrated: front pixels, +Y up; X and Y up to the front's offset, Z up to its own.
        const FeaturePoint* ref = r.find("prn");
        ASSERT_TRUE(ref);
        const Vec3d pr = s.world.at("prn");
        for (const FeaturePoint& p : r.points) {
            const Vec3d w = s.world.at(p.name);
            if (p.known & kKnownX) {
                EXPECT_NEAR(p.position.x - ref->position.x, 40 * (w.x - pr.x), 1e-9) << p.name;
            }
            if (p.known & kKnownY) {
                EXPECT_NEAR(p.position.y - ref->position.y, 40 * (w.y - pr.y), 1e-9) << p.name;
            }
            if (p.known & kKnownZ) {
                EXPECT_NEAR(p.position.z - ref->position.z, 40 * (w.z - pr.z), 1e-9) << p.name;
            }
        }
        // Medial points seen on the side only sit on the mid-sagittal plane.
        EXPECT_EQ(r.find("se")->known, unsigned(kKnownAll));
        EXPECT_NEAR(r.find("se")->position.x, r.midline_x, 1e-12);
        // The hidden side's eye corner takes its depth from its partner.
        const FeaturePoint* hidden = r.find(shows == ShownSide::Right ? "ex_l" : "ex_r");
        EXPECT_TRUE(hidden->mirrored);
        EXPECT_EQ(hidden->known, unsigned(kKnownAll));
        // A front-only outline point leaves its depth to the surface.
        EXPECT_EQ(r.find("zy_l")->known, unsigned(kKnownX | kKnownY));
    }
}

TEST(PhotoReconstruction, CalibratedPhotosGiveWorldCoordinates) {
    Synthetic s = make_synthetic(ShownSide::Right);
    s.photos.front.calibration = PhotoCalibration{1.0 / 40, Vec2d(300, 400)};
    s.photos.side.calibration = PhotoCalibration{1.0 / 31, Vec2d(267, 400 * 31 / 40.0 - 23)};
    const PhotoReconstruction r = reconstruct_points(s.photos, "face.json");
    for (const FeaturePoint& p : r.points) {
        if (p.known != kKnownAll || p.mirrored) continue;
        EXPECT_LT((p.position - s.world.at(p.name)).length(), 1e-12) << p.name;
    }
}

TEST(PhotoReconstruction, TheMappingSendsPointsBackToTheirPixels) {
    for (bool calibrated : {false, true}) {
        Synthetic s = make_synthetic(ShownSide::Left);
        if (calibrated) {
            s.photos.front.calibration = PhotoCalibration{1.0 / 40, Vec2d(300, 400)};
            s.photos.side.calibration = PhotoCalibration{1.0 / 31, Vec2d(267, 400 * 31 / 40.0 - 23)};
        }
        const PhotoReconstruction r = reconstruct_points(s.photos, "face.json");
        for (const FeaturePoint& p : r.points) {
            if (p.known != kKnownAll) continue;
            const auto f = s.photos.front.points.find(p.name), sd = s.photos.side.points.find(p.name);
            if (f != s.photos.front.points.end()) {
                EXPECT_LT((r.mapping.front_pixel(p.position) - f->second).length(), 1e-9) << p.name;
            }
            if (sd != s.photos.side.points.end()) {
                EXPECT_LT((r.mapping.side_pixel(p.position) - sd->second).length(), 1e-9) << p.name;
            }
        }
    }
}

TEST(PhotoReconstruction, AMisclickedPointIsAWarningNamingIt) {
    Synthetic s = make_synthetic(ShownSide::Right);
    s.photos.side.points["ch_r"].y += 12;  // 12 side pixels off
    const PhotoReconstruction r = reconstruct_points(s.photos, "face.json");
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_EQ(r.warnings[0].rfind("ch_r:", 0), 0u) << r.warnings[0];
    EXPECT_GT(r.find("ch_r")->residual, 10.0);
    EXPECT_LT(r.find("prn")->residual, 3.0);
}

TEST(PhotoReconstruction, TooFewCommonPointsIsAnInputError) {
    FacePhotos photos;
    photos.front.points["prn"] = Vec2d(1, 2);
    photos.side.points["prn"] = Vec2d(1, 2);
    try {
        reconstruct_points(photos, "face.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("at least two feature points"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace kao
