// Reading the head model's GLB, landmark table and chart.
#include "io/head_model_file.h"
#include "base/data_paths.h"
#include "base/error.h"
#include "face/head_net.h"
#include "face/head_openings.h"
#include "face/made_face.h"
#include "io/gltf_model.h"
#include "io/json_document.h"
#include "io/photo_silhouette.h"
#include <cstdlib>
#include <fstream>
#include <mutex>

namespace kao {

namespace {

const char* kGlbName = "ict-face-light.glb";

// The GLB: neutral positions, triangles, and the morph targets split into identity modes and
// expression shapes by their names.
void read_mesh(const std::string& path, HeadModel& h) {
    const tinygltf::Model model = load_gltf_model(path);
    const GltfFile file{path, model};
    if (model.meshes.empty() || model.meshes[0].primitives.empty()) file.fail("/meshes/0", "expected one mesh with one primitive");
    const tinygltf::Mesh& mesh = model.meshes[0];
    const tinygltf::Primitive& prim = mesh.primitives[0];
    const auto pos = prim.attributes.find("POSITION");
    if (pos == prim.attributes.end()) file.fail("/meshes/0/primitives/0/attributes", "expected POSITION");
    const std::vector<double> p = file.read(pos->second, "/meshes/0/primitives/0/attributes/POSITION", 3);
    h.vertex_count = int(p.size() / 3);
    h.neutral = Eigen::Map<const Eigen::VectorXd>(p.data(), long(p.size()));
    const std::vector<double> idx = file.read(prim.indices, "/meshes/0/primitives/0/indices", 1);
    for (size_t k = 0; k + 2 < idx.size(); k += 3) {
        const std::array<int, 3> t{int(idx[k]), int(idx[k + 1]), int(idx[k + 2])};
        for (int v : t)
            if (v < 0 || v >= h.vertex_count) file.fail("/meshes/0/primitives/0/indices", "an index past the vertices");
        h.triangles.push_back(t);
    }
    const tinygltf::Value& names = mesh.extras.Get("targetNames");
    if (!names.IsArray() || names.ArrayLen() != prim.targets.size())
        file.fail("/meshes/0/extras/targetNames", "expected one name per morph target");
    std::vector<int> identity, expression;
    for (size_t t = 0; t < prim.targets.size(); ++t) {
        const std::string name = names.Get(int(t)).IsString() ? names.Get(int(t)).Get<std::string>() : "";
        (name.rfind("identity", 0) == 0 ? identity : expression).push_back(int(t));
        if (name.rfind("identity", 0) != 0) h.expression_names.push_back(name);
    }
    h.identity.resize(3 * h.vertex_count, long(identity.size()));
    h.expression.resize(3 * h.vertex_count, long(expression.size()));
    auto fill = [&](const std::vector<int>& targets, Eigen::MatrixXf& m) {
        for (size_t c = 0; c < targets.size(); ++c) {
            const std::string at = "/meshes/0/primitives/0/targets/" + std::to_string(targets[c]);
            const auto it = prim.targets[size_t(targets[c])].find("POSITION");
            if (it == prim.targets[size_t(targets[c])].end()) file.fail(at, "expected POSITION");
            const std::vector<double> d = file.read(it->second, at + "/POSITION", 3);
            if (d.size() != p.size()) file.fail(at + "/POSITION", "expected one delta per vertex");
            for (size_t k = 0; k < d.size(); ++k) m(long(k), long(c)) = float(d[k]);
        }
    };
    fill(identity, h.identity);
    fill(expression, h.expression);
    if (identity.empty()) file.fail("/meshes/0/extras/targetNames", "expected identity modes (identity000, ...)");
}

void read_landmarks(const std::string& path, HeadModel& h) {
    const JsonDocument doc = load_json_file(path, "head model's landmark table");
    const JsonField root = doc.root();
    if (!root.value().is_object()) root.expected("an object of landmarks");
    for (const auto& [name, value] : root.value().items()) {
        const JsonField f = root.at(name);
        f.expect_object({"vertices", "weights"}, "{\"vertices\": [...], \"weights\": [...]}");
        const JsonField vs = f.required("vertices", "an array of vertex indices");
        const JsonField ws = f.required("weights", "an array of weights");
        const size_t n = vs.expect_array("an array of vertex indices");
        ws.expect_array("one weight per vertex", n);
        ModelPoint p;
        for (size_t k = 0; k < n; ++k) {
            p.vertices.push_back(vs.at(k).integer_in(0, h.vertex_count - 1, "a vertex index of the model"));
            p.weights.push_back(ws.at(k).number("a weight"));
        }
        h.landmarks[name] = p;
    }
}

void read_chart(const std::string& path, HeadModel& h) {
    const JsonDocument doc = load_json_file(path, "head model's chart");
    const JsonField root = doc.root();
    root.expect_object({"kao_head_chart", "uw"}, "a head chart");
    const JsonField uw = root.required("uw", "an array of [u, w] or null per vertex");
    uw.expect_array("one [u, w] or null per model vertex", size_t(h.vertex_count));
    h.chart.assign(size_t(h.vertex_count), Vec2d(0.0));
    h.charted.assign(size_t(h.vertex_count), 0);
    for (size_t v = 0; v < size_t(h.vertex_count); ++v) {
        const JsonField e = uw.at(v);
        if (e.value().is_null()) continue;
        e.expect_array("[u, w] or null", 2);
        h.chart[v] = Vec2d(e.at(size_t(0)).number_in(0, 1, "u in [0, 1]"), e.at(size_t(1)).number_in(0, 1, "w in [0, 1]"));
        h.charted[v] = 1;
    }
}

}  // namespace

std::string default_head_model_dir() {
    const char* env = std::getenv("KAO_HEAD_MODEL");
    return env && *env ? env : data_path("head-model");
}

HeadModel load_head_model(const std::string& dir, bool with_chart) {
    HeadModel h;
    read_mesh(dir + "/" + kGlbName, h);
    read_landmarks(dir + "/kao-landmarks.json", h);
    try {
        h.openings = find_head_openings(h);
    } catch (const RenderError& e) {
        throw InputError(dir + "/" + kGlbName, "/meshes/0", e.what());
    }
    if (with_chart) {
        read_chart(dir + "/kao-chart.json", h);
        h.net_fitter = std::make_shared<const HeadNetFitter>(h.chart, h.charted);
    }
    return h;
}

std::shared_ptr<const HeadModel> shared_head_model() {
    static std::mutex mutex;
    static std::shared_ptr<const HeadModel> model;
    std::lock_guard<std::mutex> lock(mutex);
    if (!model) model = std::make_shared<const HeadModel>(load_head_model(default_head_model_dir()));
    return model;
}

std::shared_ptr<const FaceHead> face_head(const FaceDescription& face, const PhotoReconstruction& rec,
                                          FittedHead* fit, const PhotoSilhouette* front,
                                          const PhotoSilhouette* side) {
    const std::shared_ptr<const HeadModel> model = shared_head_model();
    PhotoSilhouette decoded[2];
    if (face.params.head_outline) {  // the silhouettes not given are made from the photos
        if (!front) front = &(decoded[0] = photo_silhouette(face.photos.front));
        if (!side) side = &(decoded[1] = photo_silhouette(face.photos.side));
    }
    return fit_face_head(*model, face, rec, front, side, fit);
}

void write_head_chart(const std::string& path, const std::vector<Vec2d>& uw, const std::vector<char>& charted) {
    std::ofstream out(path);
    out << "{\"kao_head_chart\": 1, \"uw\": [\n";
    char buf[64];
    for (size_t v = 0; v < uw.size(); ++v) {
        if (charted[v]) std::snprintf(buf, sizeof buf, "[%.6f, %.6f]", uw[v].x, uw[v].y);
        else std::snprintf(buf, sizeof buf, "null");
        out << buf << (v + 1 < uw.size() ? ",\n" : "\n");
    }
    out << "]}\n";
    if (!out) throw InputError(path, "", "cannot write the head chart");
}

}  // namespace kao
