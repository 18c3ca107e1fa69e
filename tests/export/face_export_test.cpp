// The face export [issue 7]: the .glb read back with tinygltf holds the neutral tessellation's
// vertices exactly, each morph target's deltas are the rebuilt face's displacement for that
// expression alone at weight 1 (and the rebuilt vertices lie on the rebuilt surface), the weights
// animation follows the shot's keys, and the camera node and its yfov are the shot camera's.
#include "export/face_export.h"
#include "io/image_input.h"
#include "io/shot_file.h"
#include "support/run_tool.h"
#include <Imath/ImathQuat.h>
#include <tiny_gltf.h>
#include <gtest/gtest.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <tuple>

namespace kao {
namespace {

namespace tg = tinygltf;

// The demo face shot (9 expressions), exported coarse and small for speed; shared by the tests.
struct Exported {
    Shot shot;
    FaceExportOptions options;
    FaceExportGeometry geometry;
    tg::Model model;
    size_t images_decoded = 0;  // by the shot's load and the export together
};

const Exported& exported() {
    static const Exported e = [] {
        Exported x;
        const size_t decoded_before = images_decoded();
        DecodedPhotos photos;
        x.shot = load_shot(std::string(KAO_SOURCE_DIR) + "/scenes/demo/face.json", photos);
        x.options.frames = {1, 2, 3, 13, 14, 40, 60, 75, 90, 100};
        x.options.dicing_rate_px = 12;
        x.options.texture_px = 1024;
        x.options.eye_rings = 8;
        const std::string path = (kao::test::fresh_folder("face_export") / "face.glb").string();
        write_face_gltf(x.shot, x.options, path, photos);
        x.images_decoded = images_decoded() - decoded_before;
        x.geometry = face_export_geometry(x.shot, x.options);
        tg::TinyGLTF loader;
        std::string err, warn;
        EXPECT_TRUE(loader.LoadBinaryFromFile(&x.model, &err, &warn, path)) << err;
        return x;
    }();
    return e;
}

template <class T>
std::vector<T> read_accessor(const tg::Model& m, int index) {
    const tg::Accessor& a = m.accessors[size_t(index)];
    const tg::BufferView& v = m.bufferViews[size_t(a.bufferView)];
    const unsigned char* p = m.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset;
    std::vector<T> out(a.count);
    std::memcpy(out.data(), p, a.count * sizeof(T));
    return out;
}

const tg::Mesh& mesh_named(const tg::Model& m, const std::string& name) {
    for (const tg::Mesh& mesh : m.meshes)
        if (mesh.name == name) return mesh;
    ADD_FAILURE() << "no mesh " << name;
    return m.meshes.front();
}

using Key = std::tuple<uint32_t, uint32_t, uint32_t>;
Key bits(const Vec3f& p) {
    Key k;
    std::memcpy(&std::get<0>(k), &p.x, 4);
    std::memcpy(&std::get<1>(k), &p.y, 4);
    std::memcpy(&std::get<2>(k), &p.z, 4);
    return k;
}

// One start-up path: the head fit's silhouettes and the bake's photo projection read the same two
// decoded photos (before DecodedPhotos each photo was decoded twice: 4).
TEST(FaceExport, TheShotsLoadAndTheExportDecodeEachPhotoOnce) {
    EXPECT_EQ(exported().images_decoded, 2u);
}

TEST(FaceExport, VerticesAreTheTessellationsAndMorphDeltasTheRebuiltDisplacement) {
    const Exported& e = exported();
    const FaceExportGeometry& g = e.geometry;
    ASSERT_EQ(g.targets.size(), 9u);
    std::map<Key, uint32_t> vertex_at;
    for (uint32_t v = 0; v < g.mesh.positions.size(); ++v) vertex_at.emplace(bits(g.mesh.positions[v]), v);
    size_t checked = 0;
    double largest_smile = 0;
    for (const char* part : {"lee skin", "lee cavity", "lee teeth"}) {
        const tg::Primitive& prim = mesh_named(e.model, part).primitives.at(0);
        const std::vector<Vec3f> pos = read_accessor<Vec3f>(e.model, prim.attributes.at("POSITION"));
        ASSERT_EQ(prim.targets.size(), g.targets.size());
        std::vector<std::vector<Vec3f>> deltas;
        for (const auto& t : prim.targets) deltas.push_back(read_accessor<Vec3f>(e.model, t.at("POSITION")));
        for (size_t i = 0; i < pos.size(); ++i) {
            const auto it = vertex_at.find(bits(pos[i]));
            ASSERT_NE(it, vertex_at.end()) << part << " vertex " << i << " is not a vertex of the tessellation";
            for (size_t k = 0; k < g.targets.size(); ++k) {
                const Vec3f want = g.on_target[k].positions[it->second] - g.mesh.positions[it->second];
                ASSERT_LE((deltas[k][i] - want).length(), 1e-6f) << part << " " << g.targets[k];
                if (g.targets[k] == "smile") largest_smile = std::max(largest_smile, double(deltas[k][i].length()));
            }
            ++checked;
        }
    }
    EXPECT_GE(checked, g.mesh.positions.size());  // every vertex, some on shared borders twice
    EXPECT_GT(largest_smile, 0.05);                // a smile moves the mouth corners visibly
}

TEST(FaceExport, EachTargetsVerticesLieOnTheFaceRebuiltWithThatExpression) {
    const FaceExportGeometry& g = exported().geometry;
    for (size_t k = 0; k < g.targets.size(); k += 4) {
        const WorldSurfaces rebuilt = build_world_surfaces(posed_faces(exported().shot, {{g.targets[k], 1.0}}));
        for (uint32_t v = 0; v < g.mesh.positions.size(); v += 97) {
            const Vec2f uw = g.mesh.vertex_uw[v];
            const Vec3d on = rebuilt.network->patch(g.mesh.vertex_patch[v]).evaluate(uw.x, uw.y);
            EXPECT_LE((Vec3d(g.on_target[k].positions[v]) - on).length(), 1e-5) << g.targets[k] << " vertex " << v;
        }
    }
}

TEST(FaceExport, WeightsAnimationFollowsTheShotsKeys) {
    const Exported& e = exported();
    ASSERT_EQ(e.model.animations.size(), 1u);
    const tg::Animation& a = e.model.animations[0];
    int skin_node = -1;
    for (size_t n = 0; n < e.model.nodes.size(); ++n)
        if (e.model.nodes[n].name == "lee skin") skin_node = int(n);
    const tg::AnimationChannel* weights = nullptr;
    for (const auto& c : a.channels)
        if (c.target_node == skin_node && c.target_path == "weights") weights = &c;
    ASSERT_NE(weights, nullptr);
    const tg::AnimationSampler& s = a.samplers[size_t(weights->sampler)];
    const std::vector<float> t = read_accessor<float>(e.model, s.input), w = read_accessor<float>(e.model, s.output);
    const std::vector<int>& frames = e.options.frames;
    const size_t n = e.geometry.targets.size();
    ASSERT_EQ(t.size(), frames.size());
    ASSERT_EQ(w.size(), frames.size() * n);
    const FaceAnimation& anim = *e.shot.faces[0].animation;
    const std::vector<double>& defaults = mesh_named(e.model, "lee skin").weights;
    ASSERT_EQ(defaults.size(), n);
    for (size_t k = 0; k < n; ++k) EXPECT_NEAR(defaults[k], w[k], 1e-6);  // the first frame's pose
    for (size_t f = 0; f < frames.size(); ++f) {
        EXPECT_NEAR(t[f], (frames[f] - frames[0]) / e.shot.rate.fps(), 1e-6);
        const std::map<std::string, double> want = anim.weights_at(frames[f]);
        for (size_t k = 0; k < n; ++k) {
            const auto it = want.find(e.geometry.targets[k]);
            EXPECT_NEAR(w[f * n + k], it == want.end() ? 0.0 : it->second, 1e-6) << e.geometry.targets[k] << " frame " << frames[f];
        }
    }
}

// The eyes follow the shot's gaze: each eye node's rotation at a frame turns its neutral gaze onto
// the gaze of the face rebuilt at that frame (the demo face looks at the moving camera).
TEST(FaceExport, EyeNodesTurnAsTheShotsGazeTurnsThem) {
    const Exported& e = exported();
    const tg::Animation& a = e.model.animations.at(0);
    Shot animated = e.shot;
    animated.surfaces.clear();
    double largest_turn = 0;
    for (size_t k = 0; k < 2; ++k) {
        int node = -1;
        for (size_t n = 0; n < e.model.nodes.size(); ++n)
            if (e.model.nodes[n].name == "eye " + std::to_string(k)) node = int(n);
        ASSERT_GE(node, 0);
        const tg::AnimationChannel* turn = nullptr;
        for (const auto& c : a.channels)
            if (c.target_node == node && c.target_path == "rotation") turn = &c;
        ASSERT_NE(turn, nullptr) << "eye " << k;
        const std::vector<std::array<float, 4>> xyzw =
            read_accessor<std::array<float, 4>>(e.model, a.samplers[size_t(turn->sampler)].output);
        ASSERT_EQ(xyzw.size(), e.options.frames.size());
        const Vec3d neutral = e.geometry.neutral.spheres[k].forward.normalized();
        for (size_t f = 0; f < e.options.frames.size(); f += 5) {
            const std::array<float, 4>& q = xyzw[f];
            const Imath::Quatd r(q[3], q[0], q[1], q[2]);
            const Vec3d want = build_world_surfaces(animated, e.options.frames[f]).spheres[k].forward.normalized();
            const Vec3d got = neutral * r.toMatrix44();
            EXPECT_LE((got - want).length(), 1e-6) << "eye " << k << " frame " << e.options.frames[f];
            largest_turn = std::max(largest_turn, std::acos(std::clamp(neutral.dot(want), -1.0, 1.0)));
        }
    }
    EXPECT_GT(largest_turn, 0.05);  // the gaze does turn: the test can see it
}

TEST(FaceExport, TheCameraNodeAndItsFieldOfViewAreTheShotCameras) {
    const Exported& e = exported();
    ASSERT_EQ(e.model.cameras.size(), 1u);
    const CameraState c = e.shot.camera.at(e.options.frames.front());
    const tg::PerspectiveCamera& p = e.model.cameras[0].perspective;
    const double aspect = double(e.shot.format.width) / e.shot.format.height;
    EXPECT_NEAR(p.aspectRatio, aspect, 1e-9);
    // Horizontal fit: the horizontal half-width over the focal length is tan(yfov / 2) * aspect.
    EXPECT_NEAR(std::tan(p.yfov / 2) * aspect * c.focal_mm, c.filmback_w_mm / 2, 1e-9);
    const tg::Node* node = nullptr;
    for (const tg::Node& n : e.model.nodes)
        if (n.camera == 0) node = &n;
    ASSERT_NE(node, nullptr);
    const Imath::Quatd q(node->rotation[3], node->rotation[0], node->rotation[1], node->rotation[2]);
    for (const Vec3d& local : {Vec3d(0, 0, -1), Vec3d(1, 0, 0), Vec3d(0.3, -2, 5)}) {
        const Vec3d want = transform_point(c.camera_to_world, local);
        const Vec3d got = local * q.toMatrix44() + Vec3d(node->translation[0], node->translation[1], node->translation[2]);
        EXPECT_LE((got - want).length(), 1e-9);
    }
}

}  // namespace
}  // namespace kao
