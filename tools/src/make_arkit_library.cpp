// kao_make_arkit_library (run as tools/make-arkit-library): encodes the head model's 53 measured
// expression shapes as kao expressions named with ARKit's 52 blendshape names
// (scenes/expressions/arkit/NAME.json) [S2.4, S5.1, S5.2]. Made from the model's generic neutral
// head alone (the chosen identity: every coefficient 0), never from a face kao builds or the demo
// scan:
//   1. the authoring face: kao's build of the neutral head, its feature points every landmark on
//      the model, known on all axes, its head fitted to them (eyeballs and teeth included);
//   2. each shape: the model posed by it (weight 1; browInnerUp and cheekPuff are the sum of the
//      model's _L and _R shapes) and unposed, each turned into a control net by the same procedure
//      (face/head_net: model_shape_net); the nets' difference is the skin's dense motion, stored
//      at every fine-grid control point it moves by more than --min-motion face widths, against
//      the authoring face's frame there. No feature point is listed: each rides on the dense
//      motion at its node (expression/expression.h), so the S3 solve's corrections stay the
//      neutral face's (listing the model's own landmark motion, sharper than the net's, made the
//      solve pull spikes at the mouth corners);
//   3. the angles: jawOpen turns the jaw by the angle its chin turns about kao's jaw axis (the
//      dense motion is what the jaw's turn leaves; the lips, which kao turns with the jaw as the
//      lids with their angles, are left to the turn, the motion fading out toward the seam); the
//      blinks turn the lids by the angle their lid margin points turn about the eyeball's centre,
//      their lids' dense motion fading out the same way (the lid angles close the lids
//      along the eyeball; the model's straight-line lid motion would cut into it); the eye-look
//      shapes turn their eye by the gaze angles below (the model has no eyeballs to measure).
// ARKit's tongueOut has no shape in the model and no file: kao's faces have no tongue.
#include "arkit_shapes.h"
#include "base/error.h"
#include "base/exit_codes.h"
#include "expression/expression.h"
#include "face/face_head.h"
#include "face/face_layout.h"
#include "face/grid_openings.h"
#include "face/head_model.h"
#include "face/head_net.h"
#include "face/landmarks.h"
#include "io/expression_file.h"
#include "io/head_model_file.h"
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

namespace {

using namespace kao;

// The eye-look shapes' gaze at full weight (degrees): ARKit's eyeLook curves at 1 are the eye's
// extreme; these are a comfortable extreme (the angles kao's hand-made look_* expressions had,
// which are now mixes of these shapes).
constexpr double kLookYawDeg = 25, kLookUpDeg = 20, kLookDownDeg = 20;

// The signed angle that turns `a` into `b` about `axis` through `centre` (right-handed).
double turn_angle(const Vec3d& a, const Vec3d& b, const Vec3d& centre, const Vec3d& axis) {
    const Vec3d n = axis.normalized();
    Vec3d pa = a - centre, pb = b - centre;
    pa -= n * pa.dot(n);
    pb -= n * pb.dot(n);
    return std::atan2(n.dot(pa.cross(pb)), pa.dot(pb));
}

struct Authoring {
    const HeadModel* model;
    Eigen::VectorXd neutral_shape;
    SplineSurface neutral_net;
    FaceSurface face;  // kao's neutral build of the neutral head
};

Authoring authoring_face(const HeadModel& m) {
    Authoring a{&m, m.neutral, model_shape_net(m, m.neutral), {}};
    std::vector<FeaturePoint> points;
    for (const Landmark& l : landmark_table()) points.push_back({l.name, m.landmark(m.neutral, l.name), kKnownAll, 0, false});
    FaceBuildInput in(points);
    in.head = fit_face_head(m, points, in.params);
    a.face = build_face_surface(in);
    return a;
}

// The pose, and the eye whose lids it turns (their dense motion then fades out).
struct ShapePose {
    FacePose pose;
    int blink_eye = -1;  // 0 the subject's left, 1 right: its lids go by angle
};

ShapePose shape_pose(const Authoring& a, const ArkitShape& s, const Eigen::VectorXd& posed) {
    const HeadModel& m = *a.model;
    ShapePose p;
    const FaceSurface& f = a.face;
    if (s.name == "jawOpen") {
        const Vec3d from = m.landmark(a.neutral_shape, "pg"), to = m.landmark(posed, "pg");
        const double t = turn_angle(from, to, f.jaw.point, f.jaw.direction);
        // JawAxis::turn's positive angle carries the chin down; take whichever sign lands on `to`.
        const double jaw = (f.jaw.turn(from, t) - to).length() <= (f.jaw.turn(from, -t) - to).length() ? t : -t;
        p.pose.jaw_deg = degrees(jaw);
    }
    for (int k = 0; k < 2; ++k) {
        const std::string side = k == 0 ? "Left" : "Right", l = k == 0 ? "_l" : "_r";
        if (s.name == "eyeBlink" + side) {
            p.blink_eye = k;
            // Lids turn about the eyeball's centre on the x axis; a positive turn carries a point
            // in front downward. Closing is negative for both lids (kao's lid angles).
            const Vec3d c = f.eyes[k].center, x(1, 0, 0);
            const double up = turn_angle(m.landmark(a.neutral_shape, "ps" + l), m.landmark(posed, "ps" + l), c, x);
            const double down = turn_angle(m.landmark(a.neutral_shape, "pi" + l), m.landmark(posed, "pi" + l), c, x);
            p.pose.upper_lid_deg[k] = -degrees(std::abs(up));
            p.pose.lower_lid_deg[k] = -degrees(std::abs(down));
        }
        // Yaw toward +X (the subject's left) is positive: the left eye looks in toward -X.
        const double in = k == 0 ? -kLookYawDeg : kLookYawDeg;
        if (s.name == "eyeLookIn" + side) p.pose.eye_yaw_deg[k] = in;
        if (s.name == "eyeLookOut" + side) p.pose.eye_yaw_deg[k] = -in;
        if (s.name == "eyeLookUp" + side) p.pose.eye_pitch_deg[k] = kLookUpDeg;
        if (s.name == "eyeLookDown" + side) p.pose.eye_pitch_deg[k] = -kLookDownDeg;
    }
    return p;
}

Expression encode_shape(const Authoring& a, const ArkitShape& s, double min_motion) {
    const HeadModel& m = *a.model;
    const Eigen::VectorXd posed = m.shape(Eigen::VectorXd(), arkit_weights(m, s));
    const ShapePose sp = shape_pose(a, s, posed);
    const FaceSurface& f = a.face;
    // The posed net with the jaw's turn taken back out (the rebuild turns it in again).
    SplineSurface net = model_shape_net(m, posed);
    turn_jaw(net, f.jaw, -radians(sp.pose.jaw_deg));
    // The share of the dense motion the angles leave: a blinking eye's lids, and for the jaw the
    // lips (the lower lip follows the jaw in full, past the band's share that turn_jaw gives the
    // rest), go by their angles, so the motion fades out toward their seam the way the openings'
    // own turns fade in (a sine across the seam's u, linear in w from the region's edge).
    std::map<std::pair<int, int>, double> kept;
    const std::vector<OpeningRegion>& regions = grid_opening_regions(f.fine_photographed);
    for (const OpeningRegion& r : regions) {
        const bool lids = sp.blink_eye >= 0 && &r == &regions[size_t(sp.blink_eye)];
        const bool lips = r.kind == OpeningKind::Mouth && sp.pose.jaw_deg != 0;
        if (!lids && !lips) continue;
        for (int j : r.j) {
            const double g = f.fine_photographed.w().greville(j);
            const double fade = g < r.seam_w ? r.upper_share(g) : r.lower_share(g);
            for (int i : r.i) kept[{i, j}] = 1 - fade * r.seam_taper(f.fine_photographed.u().greville(i));
        }
    }
    const SplineSurface& s0 = f.fine_photographed;
    std::map<std::pair<int, int>, Vec3d> controls;
    for (int j = 1; j < s0.nw(); ++j)
        for (int i = 0; i < s0.nu(); ++i) {
            const auto share = kept.find({i, j});
            const Vec3d d = (net.control(i, j) - a.neutral_net.control(i, j)) * (share == kept.end() ? 1.0 : share->second);
            if (d.length() <= min_motion * f.face_width) continue;
            controls[{i, j}] = s0.control(i, j) + d;
        }
    return encode_expression(s.name, f, {}, sp.pose, controls);
}

// The expression's JSON with its numbers rounded to `digits` significant digits (the files are
// data in the repository; 1e-7 of a face width is far below anything a render shows).
nlohmann::json rounded(nlohmann::json j, int digits) {
    if (j.is_number_float()) {
        const double v = j.get<double>();
        if (v == 0) return 0.0;
        const double scale = std::pow(10.0, digits - 1 - int(std::floor(std::log10(std::abs(v)))));
        return std::round(v * scale) / scale;
    }
    if (j.is_array() || j.is_object())
        for (auto& item : j) item = rounded(item, digits);
    return j;
}

// The file with its control rows one to a line (thousands of them: diffable, and a fifth of the
// size an indented dump takes).
void write_library_file(const std::string& path, nlohmann::json j) {
    const nlohmann::json controls = j.contains("controls") ? j["controls"] : nlohmann::json::array();
    j.erase("controls");
    std::string text = j.dump(1);
    text.erase(text.find_last_of('}'));
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    std::ofstream out(path);
    out << text;
    if (!controls.empty()) {
        out << ",\n \"controls\": [";
        for (size_t k = 0; k < controls.size(); ++k) out << (k ? ",\n  " : "\n  ") << controls[k].dump();
        out << "\n ]";
    }
    out << "\n}\n";
}

int run(const std::string& model_dir, const std::string& out_dir, double min_motion) {
    const HeadModel m = load_head_model(model_dir, true);
    const Authoring a = authoring_face(m);
    std::filesystem::create_directories(out_dir);
    for (const ArkitShape& s : arkit_shapes(m)) {
        const Expression e = encode_shape(a, s, min_motion);
        const std::string path = out_dir + "/" + s.name + ".json";
        write_library_file(path, rounded(expression_json(e), 6));
        std::cout << s.name << ": " << e.points.size() << " points, " << e.controls.size() << " control points";
        if (e.pose.jaw_deg != 0) std::cout << ", jaw " << e.pose.jaw_deg << " deg";
        for (int k = 0; k < 2; ++k)
            if (e.pose.upper_lid_deg[k] != 0)
                std::cout << ", lids " << e.pose.upper_lid_deg[k] << " / " << e.pose.lower_lid_deg[k] << " deg";
        std::cout << "\n";
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"make-arkit-library: the head model's expression shapes as kao expressions with ARKit's names"};
    std::string model_dir = kao::default_head_model_dir(), out_dir = "scenes/expressions/arkit";
    double min_motion = 1e-3;
    app.add_option("--model", model_dir, "The head model's folder (default: scenes/head-model)");
    app.add_option("--out", out_dir, "The library folder to write (default: scenes/expressions/arkit)");
    app.add_option("--min-motion", min_motion, "Control points moved less than this (face widths) are left out")
        ->check(CLI::NonNegativeNumber);
    CLI11_PARSE(app, argc, argv);
    return kao::run_with_exit_codes("make-arkit-library", [&] { return run(model_dir, out_dir, min_motion); });
}
