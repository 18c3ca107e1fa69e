// tools/bench --expression-truth (expression_truth.h): the identities, their photographs, kao's
// builds and posed builds, the comparison per expression, the report.
#include "expression_truth.h"
#include "arkit_shapes.h"
#include "base/error.h"
#include "base/stopwatch.h"
#include "expression/expression.h"
#include "face/face_surface.h"
#include "io/face_from_file.h"
#include "face/openings.h"
#include "io/expression_file.h"
#include "io/face_file.h"
#include "io/head_model_file.h"
#include "motion_truth.h"
#include "photographer.h"
#include <nlohmann/json.hpp>
#include <stdlib.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>

namespace kao {

namespace {

namespace fs = std::filesystem;

constexpr double kTarget = 0.10;  // issue 13: the mean error within 10% of the largest displacement

// ---------------------------------------------------------------------------------------------
// The identities

// Head `h`'s coefficients, one per identity mode, ~N(0, 1): head h takes the draws after heads
// 0..h-1's, so --heads 1 is the first head of --heads 5. Box-Muller on std::mt19937_64's 53-bit
// uniforms (the engine is specified bit for bit; std::normal_distribution is not, and would make
// a seed name other heads under another standard library).
std::vector<Eigen::VectorXd> identity_coefficients(uint64_t seed, int heads, int modes) {
    std::mt19937_64 engine(seed);
    auto uniform = [&] { return double(engine() >> 11) * (1.0 / 9007199254740992.0); };  // [0, 1)
    std::vector<double> draws;
    while (draws.size() < size_t(heads) * size_t(modes)) {
        const double r = std::sqrt(-2.0 * std::log(1.0 - uniform())), a = 2.0 * kPi * uniform();
        draws.push_back(r * std::cos(a));
        draws.push_back(r * std::sin(a));
    }
    std::vector<Eigen::VectorXd> out;
    for (int h = 0; h < heads; ++h)
        out.push_back(Eigen::Map<const Eigen::VectorXd>(draws.data() + size_t(h) * size_t(modes), modes));
    return out;
}

// The model's mesh of a shape, as the photographer takes a head: its triangles, area-weighted
// normals and a texture coordinate per vertex (all (0, 0): the model has no colour map, the head
// is photographed in one skin colour).
TexturedMesh model_mesh(const HeadModel& m, const Eigen::VectorXd& shape) {
    TexturedMesh mesh;
    for (int v = 0; v < m.vertex_count; ++v) mesh.positions.push_back(Vec3f(m.vertex(shape, v)));
    for (const std::array<int, 3>& t : m.triangles)
        for (int v : t) mesh.indices.push_back(uint32_t(v));
    mesh.normals.resize(mesh.positions.size());
    compute_normals(mesh);
    mesh.texcoords.assign(mesh.positions.size(), Vec2f(0.0f));
    return mesh;
}

// Every landmark of kao's table where the model's correspondence puts it on the shape.
std::vector<photographer::Placed> model_landmarks(const HeadModel& m, const Eigen::VectorXd& shape) {
    std::vector<photographer::Placed> out;
    for (const Landmark& l : landmark_table())
        if (m.landmarks.count(l.name)) out.push_back({l, m.landmark(shape, l.name)});
    return out;
}

// The identity photographed as the test heads are (scenes/faces/test-heads: hidden points kept
// at their projection), into DIR: DIR/face.json, with no build choices (the defaults, as the
// library's authoring face has them).
std::string photograph_identity(const HeadModel& m, const Eigen::VectorXd& c, const std::string& name,
                                const fs::path& dir, int size) {
    const Eigen::VectorXd shape = m.shape(c, {});
    photographer::Settings settings;
    settings.size = size;
    settings.keep_hidden = true;
    photographer::photograph(model_mesh(m, shape), "the head model's " + name, name,
                             photographer::plain_texture(Vec3f(0.80f, 0.62f, 0.52f)), model_landmarks(m, shape),
                             dir.string(), settings);
    return (dir / "face.json").string();
}

// ---------------------------------------------------------------------------------------------
// The library, by the model's shapes

struct LibraryExpression {
    Expression expression;
    ArkitShape shape;  // the model's shapes it was made from
};

std::vector<LibraryExpression> load_library(const HeadModel& m, const ExpressionTruthOptions& o) {
    std::map<std::string, ArkitShape> by_name;
    for (const ArkitShape& s : arkit_shapes(m)) by_name[s.name] = s;
    std::vector<LibraryExpression> out;
    for (auto& [name, e] : load_expression_folder(o.library)) {  // by name
        if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), name) == o.only.end()) continue;
        const auto it = by_name.find(name);
        if (it == by_name.end())
            throw InputError((fs::path(o.library) / (name + ".json")).string(), "",
                             "no expression shape of the head model has this ARKit name");
        out.push_back({std::move(e), it->second});
    }
    for (const std::string& name : o.only)
        if (std::none_of(out.begin(), out.end(), [&](const LibraryExpression& e) { return e.shape.name == name; }))
            throw InputError(o.library, "", "--expressions: no " + name + ".json in the library");
    if (out.empty()) throw InputError(o.library, "", "no expression files (NAME.json) in the library folder");
    return out;
}

// ---------------------------------------------------------------------------------------------
// One head: kao's build, each expression's posed build, the comparison

// Where each face vertex is sampled on kao's skin: its chart (u, w), except that a vertex the
// chart put on the wrong side of an opening's seam (by the model's topology: margin_sides) is
// taken at the seam on its own margin, the nearest skin of its own lip or lid.
struct SkinSample {
    double u = 0, w = 0;
    bool lower = false;  // on a seam: the lower margin
};

std::vector<SkinSample> skin_samples(const HeadModel& m, const std::vector<int>& vertices, const FaceSurface& s,
                                     size_t& corrected) {
    std::vector<std::pair<const OpeningRegion*, std::vector<int>>> openings;
    for (const OpeningSides& o : s.openings) {
        const OpeningRegion& r = *o.region;
        const std::vector<int>& loop = r.kind == OpeningKind::Mouth ? m.openings.mouth
                                       : r.name == "eye_l"         ? m.openings.eye[0]
                                                                   : m.openings.eye[1];
        openings.push_back({&r, margin_sides(m, loop)});
    }
    std::vector<SkinSample> out;
    corrected = 0;
    for (int v : vertices) {
        const Vec2d uw = m.chart[size_t(v)];
        SkinSample sample{uw.x, uw.y, false};
        for (const auto& [r, sides] : openings) {
            const int side = sides[size_t(v)];
            if (side < 0 || uw.x < r->seam_u0 || uw.x > r->seam_u1 || uw.y < r->top_w || uw.y > r->bottom_w) continue;
            if ((side == 1) != (uw.y > r->seam_w)) sample = {uw.x, r->seam_w, side == 1}, ++corrected;
        }
        out.push_back(sample);
    }
    return out;
}

// The skin at each sample, angles included (FaceSurface::evaluate is the posed spline with the
// openings' sides, which carry the jaw's and the lids' turns: what landmark_point reads).
std::vector<Vec3d> skin_at(const FaceSurface& s, const std::vector<SkinSample>& samples) {
    std::vector<Vec3d> out;
    out.reserve(samples.size());
    for (const SkinSample& p : samples) out.push_back(s.evaluate(p.u, p.w, p.lower));
    return out;
}

struct HeadResult {
    double face_width = 0, build_seconds = 0, posed_seconds = 0;
    // Mean |S_neutral(u, w) - X(c, 0)| over the face's vertices: how near kao's neutral skin at a
    // vertex's chart coordinates is to the vertex itself (the correspondence's quality).
    double neutral_distance = 0;
    size_t seam_side_corrections = 0;  // vertices taken on their own margin (skin_samples)
    std::vector<MotionFigures> figures;  // per library expression
};

HeadResult measure_head(const HeadModel& m, const Eigen::VectorXd& c, const std::string& face_path,
                        const std::vector<LibraryExpression>& library, const std::vector<int>& vertices) {
    HeadResult r;
    // As every command makes a face (io/face_from_file): the build reads the photos alone.
    const Stopwatch build_clock;
    DecodedPhotos photos;
    const std::shared_ptr<const MadeFace> made = face_from_file(face_path, photos);
    const FaceBuildInput& neutral_in = made->input;
    const FaceSurface& neutral = *made->neutral;
    r.build_seconds = build_clock.seconds();
    r.face_width = neutral.face_width;
    const std::vector<SkinSample> samples = skin_samples(m, vertices, neutral, r.seam_side_corrections);
    const std::vector<Vec3d> neutral_skin = skin_at(neutral, samples);
    const Eigen::VectorXd model_neutral = m.shape(c, Eigen::VectorXd::Zero(Eigen::Index(m.expression_names.size())));
    for (size_t k = 0; k < vertices.size(); ++k)
        r.neutral_distance += (neutral_skin[k] - m.vertex(model_neutral, vertices[k])).length() / double(vertices.size());
    for (const LibraryExpression& e : library) {
        // As kao expression apply does, at weight 1.
        const Stopwatch posed_clock;
        const FaceSurface posed = build_face_surface(posed_input(neutral_in, neutral, {{&e.expression, 1.0}}));
        r.posed_seconds += posed_clock.seconds();
        const std::vector<Vec3d> posed_skin = skin_at(posed, samples);
        const Eigen::VectorXd model_posed = m.shape(c, arkit_weights(m, e.shape));
        std::vector<Vec3d> kao_motion, model_motion;
        for (size_t k = 0; k < vertices.size(); ++k) {
            kao_motion.push_back(posed_skin[k] - neutral_skin[k]);
            model_motion.push_back(m.vertex(model_posed, vertices[k]) - m.vertex(model_neutral, vertices[k]));
        }
        r.figures.push_back(compare_motion(kao_motion, model_motion));
    }
    return r;
}

// ---------------------------------------------------------------------------------------------
// The report

nlohmann::ordered_json figures_json(const std::string& name, const MotionFigures& f, const HeadModel& m,
                                    const std::vector<int>& vertices) {
    const int v = vertices[f.largest_error_at];
    return {{"name", name},
            {"largest_cm", f.largest},
            {"mean_error_cm", f.mean_error},
            {"mean_error_over_largest", f.mean_error_over_largest},
            {"moving_mean_error_over_largest", f.moving_mean_error_over_largest},
            {"moving_vertices", f.moving},
            {"still_mean_over_largest", f.still_mean_over_largest},
            {"still_moving_mean_over_largest", f.still_moving_mean_over_largest},
            {"largest_error_cm", f.largest_error},
            {"largest_error_vertex", v},
            {"largest_error_uw", {m.chart[size_t(v)].x, m.chart[size_t(v)].y}}};
}

// Each figure's largest over the heads. (The model's expression shapes add to any identity
// alike, so largest_cm and the moving vertices are the same on every head.)
MotionFigures worst_over(const std::vector<HeadResult>& heads, size_t k) {
    MotionFigures w = heads[0].figures[k];
    for (const HeadResult& h : heads) {
        const MotionFigures& f = h.figures[k];
        w.largest = std::max(w.largest, f.largest);
        w.mean_error = std::max(w.mean_error, f.mean_error);
        w.mean_error_over_largest = std::max(w.mean_error_over_largest, f.mean_error_over_largest);
        w.moving_mean_error_over_largest = std::max(w.moving_mean_error_over_largest, f.moving_mean_error_over_largest);
        w.moving = std::max(w.moving, f.moving);
        w.still_mean_over_largest = std::max(w.still_mean_over_largest, f.still_mean_over_largest);
        w.still_moving_mean_over_largest = std::max(w.still_moving_mean_over_largest, f.still_moving_mean_over_largest);
        if (f.largest_error > w.largest_error) w.largest_error = f.largest_error, w.largest_error_at = f.largest_error_at;
    }
    return w;
}

void print_table(const std::vector<LibraryExpression>& library, const std::vector<HeadResult>& heads) {
    std::fprintf(stderr, "%-22s %9s %9s %7s %7s %7s %7s  mean error / largest per head\n", "expression", "largest",
                 "error", "ratio", "still", "moving", "still");
    std::fprintf(stderr, "%-22s %9s %9s %7s %7s %7s %7s\n", "", "cm", "cm", "worst", "", "worst", "moving");
    for (size_t k = 0; k < library.size(); ++k) {
        const MotionFigures w = worst_over(heads, k);
        std::fprintf(stderr, "%-22s %9.4f %9.4f %7.3f %7.3f %7.3f %7.3f %s", library[k].shape.name.c_str(), w.largest,
                     w.mean_error, w.mean_error_over_largest, w.still_mean_over_largest, w.moving_mean_error_over_largest,
                     w.still_moving_mean_over_largest,
                     w.mean_error_over_largest <= kTarget ? " " : "*");
        for (const HeadResult& h : heads) std::fprintf(stderr, " %6.3f", h.figures[k].mean_error_over_largest);
        std::fprintf(stderr, "\n");
    }
    std::fprintf(stderr, "(* over the target %.2f; error: mean |d_kao - d_model| over the face; moving: over the "
                         "vertices moving more than %.0f%% of the largest; still: the figure of a face that does not "
                         "move, mean |d_model|)\n", kTarget, 100 * kMovingShare);
}

nlohmann::ordered_json report(const ExpressionTruthOptions& o, const HeadModel& m, const std::vector<int>& vertices,
                              const std::vector<LibraryExpression>& library, const std::vector<HeadResult>& heads,
                              double seconds) {
    nlohmann::ordered_json per_expression = nlohmann::ordered_json::array(), per_head = nlohmann::ordered_json::array();
    double worst = 0;
    std::string worst_name;
    int within = 0;
    for (size_t k = 0; k < library.size(); ++k) {
        const MotionFigures w = worst_over(heads, k);
        per_expression.push_back(figures_json(library[k].shape.name, w, m, vertices));
        if (w.mean_error_over_largest <= kTarget) ++within;
        if (w.mean_error_over_largest >= worst) worst = w.mean_error_over_largest, worst_name = library[k].shape.name;
    }
    for (size_t h = 0; h < heads.size(); ++h) {
        nlohmann::ordered_json list = nlohmann::ordered_json::array();
        double head_worst = 0;
        for (size_t k = 0; k < library.size(); ++k) {
            list.push_back(figures_json(library[k].shape.name, heads[h].figures[k], m, vertices));
            head_worst = std::max(head_worst, heads[h].figures[k].mean_error_over_largest);
        }
        per_head.push_back({{"head", h}, {"face_width_cm", heads[h].face_width},
                            {"neutral_mean_distance_cm", heads[h].neutral_distance},
                            {"seam_side_corrections", heads[h].seam_side_corrections},
                            {"build_seconds", heads[h].build_seconds}, {"posed_builds_seconds", heads[h].posed_seconds},
                            {"worst_mean_error_over_largest", head_worst}, {"per_expression", list}});
    }
    nlohmann::ordered_json j;
    j["seed"] = o.seed;
    j["heads"] = o.heads;
    j["library"] = o.library;
    j["expressions"] = library.size();
    j["units"] = "cm (the head model's)";
    j["face_region"] = "charted model vertices from the hairline (tr) to the chin (me), within 70 degrees of the midline";
    j["face_vertices"] = vertices.size();
    j["target_mean_error_over_largest"] = kTarget;
    j["per_expression"] = per_expression;
    j["per_head"] = per_head;
    j["worst_mean_error_over_largest"] = worst;
    j["worst_expression"] = worst_name;
    j["expressions_within_target"] = within;
    j["seconds"] = seconds;
    return {{"expression_truth", j}};
}

// The photographs' folder: --keep's, or a temporary one removed when the run ends.
struct WorkFolder {
    fs::path path;
    bool remove = false;
    explicit WorkFolder(const std::string& keep) {
        if (!keep.empty()) {
            path = keep;
            return;
        }
        std::string pattern = (fs::temp_directory_path() / "kao-truth-XXXXXX").string();
        if (!mkdtemp(pattern.data())) throw RenderError("kao_bench: cannot make a temporary folder in " + pattern);
        path = pattern;
        remove = true;
    }
    ~WorkFolder() {
        std::error_code ec;
        if (remove) fs::remove_all(path, ec);
    }
};

}  // namespace

int run_expression_truth(const ExpressionTruthOptions& o) {
    if (o.heads < 1) throw InputError("", "--heads", "at least one head");
    const Stopwatch run_clock;
    const std::shared_ptr<const HeadModel> model = shared_head_model();
    const HeadModel& m = *model;
    const std::vector<LibraryExpression> library = load_library(m, o);
    const std::vector<int> vertices = truth_face_vertices(m);
    const WorkFolder work(o.keep);
    const std::vector<Eigen::VectorXd> identities = identity_coefficients(o.seed, o.heads, int(m.identity.cols()));
    std::vector<HeadResult> heads;
    for (int h = 0; h < o.heads; ++h) {
        const std::string name = "identity-" + std::to_string(h);
        const std::string face = photograph_identity(m, identities[size_t(h)], name, work.path / name, o.photo_size);
        heads.push_back(measure_head(m, identities[size_t(h)], face, library, vertices));
        const HeadResult& r = heads.back();
        std::cerr << "kao_bench: " << name << ": face width " << r.face_width << " cm, neutral skin "
                  << r.neutral_distance << " cm from the model's vertices (mean); built in " << r.build_seconds
                  << " s, " << library.size() << " posed builds in " << r.posed_seconds << " s" << std::endl;
    }
    print_table(library, heads);
    std::cout << report(o, m, vertices, library, heads, run_clock.seconds()).dump(1) << std::endl;
    return 0;
}

}  // namespace kao
