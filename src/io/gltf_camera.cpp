// glTF camera reading: find the camera node, walk up to its root, and turn the channels of one
// animation that target that chain into KeyframeTracks, checking every index on the way.
#include "io/gltf_camera.h"
#include "base/error.h"
#include "io/gltf_model.h"
#include "io/json_document.h"
#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace kao {

namespace {

namespace tg = tinygltf;

// ---------------------------------------------------------------------------------------------
// The file as a whole

// Extensions that do not touch nodes, cameras or animation data, so the camera reads the same
// without them (a file that compresses or redirects animation, like EXT_meshopt_compression or
// KHR_animation_pointer, does not).
bool harmless_extension(const std::string& e) {
    for (const char* prefix : {"KHR_materials_", "KHR_texture_", "EXT_texture_"})
        if (e.rfind(prefix, 0) == 0) return true;
    return e == "KHR_mesh_quantization" || e == "KHR_draco_mesh_compression";
}

void check_required_extensions(const GltfFile& file) {
    const std::vector<std::string>& required = file.model.extensionsRequired;
    for (size_t i = 0; i < required.size(); ++i)
        if (!harmless_extension(required[i]))
            file.fail(gltf_pointer("extensionsRequired", i),
                      "the file requires the extension \"" + required[i] + "\", which kao's camera reader does not support");
}

std::string node_label(const tg::Model& m, size_t i) {
    const std::string& name = m.nodes[i].name;
    return (name.empty() ? "node " + std::to_string(i) : "node \"" + name + "\"") + " (" + gltf_pointer("nodes", i) + ")";
}

std::vector<std::string> camera_node_names(const tg::Model& m) {
    std::vector<std::string> names;
    for (size_t i = 0; i < m.nodes.size(); ++i)
        if (m.nodes[i].camera >= 0) names.push_back(m.nodes[i].name.empty() ? gltf_pointer("nodes", i) : m.nodes[i].name);
    return names;
}

std::string camera_nodes_hint(const tg::Model& m) {
    const std::vector<std::string> names = camera_node_names(m);
    return names.empty() ? "the file has no camera node" : "its camera nodes: " + quoted_list(names);
}

// ---------------------------------------------------------------------------------------------
// The camera node and its lens

size_t find_camera_node(const GltfFile& file, const std::string& name) {
    const tg::Model& m = file.model;
    std::vector<size_t> found;
    for (size_t i = 0; i < m.nodes.size(); ++i)
        if (name.empty() ? m.nodes[i].camera >= 0 : m.nodes[i].name == name) found.push_back(i);
    if (name.empty()) {
        if (found.empty()) file.fail("/nodes", "no camera node: expected a node with a \"camera\"");
        if (found.size() > 1)
            file.fail("/nodes", std::to_string(found.size()) + " camera nodes (" + quoted_list(camera_node_names(m)) +
                                    "): name one with the shot's camera \"node\"");
        return found.front();
    }
    if (found.empty()) {
        const std::string near = closest_name(name, camera_node_names(m));
        file.fail("/nodes", "no node named \"" + name + "\" (" + camera_nodes_hint(m) + ")" +
                                (near.empty() ? "" : "; did you mean \"" + near + "\"?"));
    }
    if (found.size() > 1)
        file.fail("/nodes", std::to_string(found.size()) + " nodes are named \"" + name + "\" (" +
                                gltf_pointer("nodes", found[0]) + ", " + gltf_pointer("nodes", found[1]) +
                                "): expected one");
    if (m.nodes[found[0]].camera < 0)
        file.fail(gltf_pointer("nodes", found[0]), node_label(m, found[0]) + " has no camera (" + camera_nodes_hint(m) + ")");
    return found[0];
}

void read_lens(const GltfFile& file, size_t node, GltfCamera& out) {
    const tg::Model& m = file.model;
    const int index = m.nodes[node].camera;
    if (size_t(index) >= m.cameras.size())
        file.fail(gltf_pointer("nodes", node) + "/camera", "camera " + std::to_string(index) +
                                                               " does not exist (the file has " +
                                                               std::to_string(m.cameras.size()) + ")");
    const tg::Camera& camera = m.cameras[size_t(index)];
    out.lens_pointer = gltf_pointer("cameras", size_t(index));
    if (camera.type != "perspective")
        file.fail(out.lens_pointer + "/type", "expected \"perspective\" for the camera of " + node_label(m, node) +
                                                  ", got \"" + camera.type + "\": kao renders perspective film cameras");
    const double yfov = camera.perspective.yfov;
    if (!(yfov > 0 && yfov < kPi))
        file.fail(out.lens_pointer + "/perspective/yfov", "expected a vertical field of view between 0 and pi radians");
    out.yfov_deg = degrees(yfov);
    out.aspect_ratio = camera.perspective.aspectRatio;
}

// ---------------------------------------------------------------------------------------------
// The chain up to the root

std::vector<int> parents_of(const GltfFile& file) {
    const auto& nodes = file.model.nodes;
    std::vector<int> parent(nodes.size(), -1);
    for (size_t n = 0; n < nodes.size(); ++n)
        for (size_t k = 0; k < nodes[n].children.size(); ++k) {
            const int c = nodes[n].children[k];
            const std::string where = gltf_pointer("nodes", n) + "/children/" + std::to_string(k);
            if (c < 0 || size_t(c) >= nodes.size())
                file.fail(where, "node " + std::to_string(c) + " does not exist (the file has " +
                                     std::to_string(nodes.size()) + ")");
            if (parent[size_t(c)] >= 0)
                file.fail(where, node_label(file.model, size_t(c)) + " is already a child of " +
                                     node_label(file.model, size_t(parent[size_t(c)])) + ": a node has one parent");
            parent[size_t(c)] = int(n);
        }
    return parent;
}

AnimatedNode rest_pose(const tg::Node& n) {
    AnimatedNode a;
    if (n.matrix.size() == 16) {
        Mat4d m;  // glTF's column-major matrix for column vectors, read row by row, is Imath's p * M
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) m[i][j] = n.matrix[size_t(4 * i + j)];
        a.matrix = m;
        return a;
    }
    if (n.translation.size() == 3) a.translation = Vec3d(n.translation[0], n.translation[1], n.translation[2]);
    if (n.rotation.size() == 4) a.rotation = Imath::Quatd(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    if (n.scale.size() == 3) a.scale = Vec3d(n.scale[0], n.scale[1], n.scale[2]);
    return a;
}

// The node indices from the camera's node up to its root.
std::vector<size_t> chain_to_root(const GltfFile& file, size_t node) {
    const std::vector<int> parent = parents_of(file);
    std::vector<size_t> chain{node};
    while (parent[chain.back()] >= 0) {
        if (chain.size() > file.model.nodes.size())
            file.fail(gltf_pointer("nodes", node), "the node hierarchy above " + node_label(file.model, node) + " has a cycle");
        chain.push_back(size_t(parent[chain.back()]));
    }
    return chain;
}

// ---------------------------------------------------------------------------------------------
// The animation

bool moves_any(const tg::Animation& a, const std::vector<size_t>& chain) {
    return std::any_of(a.channels.begin(), a.channels.end(), [&](const tg::AnimationChannel& c) {
        return c.target_path != "weights" &&
               std::find(chain.begin(), chain.end(), size_t(c.target_node)) != chain.end();
    });
}

std::vector<std::string> animation_names(const tg::Model& m, const std::vector<size_t>& indices) {
    std::vector<std::string> names;
    for (size_t i : indices)
        names.push_back(m.animations[i].name.empty() ? gltf_pointer("animations", i) : m.animations[i].name);
    return names;
}

// The animation that moves the camera: the one named, or the only one with a channel on the
// chain; -1 when none does (a still camera).
int choose_animation(const GltfFile& file, const std::string& name, const std::vector<size_t>& chain) {
    const auto& animations = file.model.animations;
    std::vector<size_t> all(animations.size()), moving;
    for (size_t i = 0; i < animations.size(); ++i) {
        all[i] = i;
        if (moves_any(animations[i], chain)) moving.push_back(i);
    }
    if (!name.empty()) {
        for (size_t i = 0; i < animations.size(); ++i)
            if (animations[i].name == name) return int(i);
        const std::vector<std::string> names = animation_names(file.model, all);
        const std::string near = closest_name(name, names);
        file.fail("/animations", "no animation named \"" + name + "\" (" +
                                     (names.empty() ? std::string("the file has none") : "its animations: " + quoted_list(names)) +
                                     ")" + (near.empty() ? "" : "; did you mean \"" + near + "\"?"));
    }
    if (moving.size() > 1)
        file.fail("/animations", std::to_string(moving.size()) + " animations move the camera (" +
                                     quoted_list(animation_names(file.model, moving)) +
                                     "): name one with the shot's camera \"animation\"");
    return moving.empty() ? -1 : int(moving.front());
}

TrackInterpolation interpolation_of(const GltfFile& file, const tg::AnimationSampler& s, const std::string& where) {
    if (s.interpolation == "LINEAR") return TrackInterpolation::Linear;
    if (s.interpolation == "STEP") return TrackInterpolation::Step;
    if (s.interpolation == "CUBICSPLINE") return TrackInterpolation::CubicSpline;
    file.fail(where + "/interpolation", "expected \"LINEAR\", \"STEP\" or \"CUBICSPLINE\", got \"" + s.interpolation + "\"");
}

// A sampler's keys: its input times (strictly increasing, finite) and as many output values.
KeyframeTrack read_track(const GltfFile& file, const tg::Animation& animation, const std::string& animation_where,
                         const tg::AnimationChannel& channel, const std::string& channel_where, bool rotation) {
    if (channel.sampler < 0 || size_t(channel.sampler) >= animation.samplers.size())
        file.fail(channel_where + "/sampler", "missing sampler: sampler " + std::to_string(channel.sampler) +
                                                  " does not exist (the animation has " +
                                                  std::to_string(animation.samplers.size()) + ")");
    const tg::AnimationSampler& sampler = animation.samplers[size_t(channel.sampler)];
    const std::string where = animation_where + "/samplers/" + std::to_string(channel.sampler);
    KeyframeTrack track;
    track.rotation = rotation;
    track.interpolation = interpolation_of(file, sampler, where);
    track.times = file.read(sampler.input, where + "/input", 1);
    const std::string times_where = gltf_pointer("accessors", size_t(sampler.input));
    if (track.times.empty()) file.fail(times_where, "no key times: expected at least one");
    for (size_t i = 0; i < track.times.size(); ++i)
        if (!std::isfinite(track.times[i]) || (i > 0 && !(track.times[i] > track.times[i - 1])))
            file.fail(times_where, "key time " + std::to_string(i) + " is " + std::to_string(track.times[i]) +
                                       ": expected finite times that strictly increase");
    track.values = file.read(sampler.output, where + "/output", track.width());
    const std::string values_where = gltf_pointer("accessors", size_t(sampler.output));
    const bool cubic = track.interpolation == TrackInterpolation::CubicSpline;
    const size_t expected = track.times.size() * (cubic ? 3 : 1);
    const size_t got = track.values.size() / size_t(track.width());
    if (got != expected)
        file.fail(values_where, std::to_string(got) + (got == 1 ? " value" : " values") + " for " +
                                    std::to_string(track.times.size()) +
                                    " key times: expected " + std::to_string(expected) +
                                    (cubic ? " (CUBICSPLINE: in-tangent, value and out-tangent per key)" : ""));
    for (double v : track.values)
        if (!std::isfinite(v)) file.fail(values_where, "a value is not a finite number");
    return track;
}

void apply_animation(const GltfFile& file, size_t index, const std::vector<size_t>& chain,
                     std::vector<AnimatedNode>& nodes) {
    const tg::Animation& animation = file.model.animations[index];
    const std::string animation_where = gltf_pointer("animations", index);
    std::set<std::pair<int, std::string>> targets;
    for (size_t c = 0; c < animation.channels.size(); ++c) {
        const tg::AnimationChannel& channel = animation.channels[c];
        const std::string where = animation_where + "/channels/" + std::to_string(c);
        const auto link = std::find(chain.begin(), chain.end(), size_t(channel.target_node));
        if (channel.target_path == "weights" || link == chain.end()) continue;
        const std::string& path = channel.target_path;
        if (path != "translation" && path != "rotation" && path != "scale")
            file.fail(where + "/target/path", "expected \"translation\", \"rotation\", \"scale\" or \"weights\", got \"" + path + "\"");
        if (!targets.insert({channel.target_node, path}).second)
            file.fail(where + "/target", "a second channel for the " + path + " of " +
                                             node_label(file.model, size_t(channel.target_node)) + " in this animation");
        AnimatedNode& node = nodes[size_t(link - chain.begin())];
        if (node.matrix)
            file.fail(gltf_pointer("nodes", size_t(channel.target_node)) + "/matrix",
                      node_label(file.model, size_t(channel.target_node)) + " is given by a \"matrix\", but " + where +
                          " animates its " + path + ": an animated node needs translation, rotation and scale instead");
        KeyframeTrack track = read_track(file, animation, animation_where, channel, where, path == "rotation");
        (path == "translation" ? node.translation_keys : path == "rotation" ? node.rotation_keys : node.scale_keys) =
            std::move(track);
    }
}

}  // namespace

GltfCamera load_gltf_camera(const GltfCameraRequest& request) {
    const tg::Model model = load_gltf_model(request.path);
    const GltfFile file{request.path, model};
    check_required_extensions(file);
    GltfCamera camera;
    const size_t node = find_camera_node(file, request.node);
    camera.node_name = model.nodes[node].name;
    read_lens(file, node, camera);
    const std::vector<size_t> chain = chain_to_root(file, node);
    for (size_t n : chain) camera.chain.push_back(rest_pose(model.nodes[n]));
    const int animation = choose_animation(file, request.animation, chain);
    if (animation >= 0) apply_animation(file, size_t(animation), chain, camera.chain);
    return camera;
}

}  // namespace kao
