// glTF take reading: the animation chosen, its weights channel, the mesh's ARKit target names
// and the sampler's times and weights, every index checked (io/gltf_model).
#include "io/gltf_take.h"
#include "io/gltf_model.h"
#include "io/json_document.h"
#include <cmath>
#include <vector>

namespace kao {

namespace tg = tinygltf;

namespace {

size_t chosen_animation(const GltfFile& file, const GltfTakeChoice& choice) {
    const auto& animations = file.model.animations;
    if (animations.empty()) file.fail("/animations", "no animations: expected one of ARKit-named morph weights");
    if (!choice.given) {
        if (animations.size() == 1) return 0;
        file.fail("/animations", std::to_string(animations.size()) +
                                     " animations: name one with the take's \"animation\" (an index or a name)");
    }
    if (choice.by_name) {
        for (size_t i = 0; i < animations.size(); ++i)
            if (animations[i].name == choice.name) return i;
        file.fail("/animations", "no animation named \"" + choice.name + "\"");
    }
    if (choice.index < 0 || size_t(choice.index) >= animations.size())
        file.fail("/animations", "no animation " + std::to_string(choice.index) + " (the file has " +
                                     std::to_string(animations.size()) + ")");
    return size_t(choice.index);
}

// The mesh's target names as ARKit indices, in target order.
std::vector<size_t> target_curves(const GltfFile& file, int node) {
    const std::string node_where = gltf_pointer("nodes", size_t(node));
    if (node < 0 || size_t(node) >= file.model.nodes.size()) file.fail(node_where, "no such node");
    const int mesh = file.model.nodes[size_t(node)].mesh;
    if (mesh < 0 || size_t(mesh) >= file.model.meshes.size())
        file.fail(node_where + "/mesh", "the weights channel's node has no mesh");
    const std::string where = gltf_pointer("meshes", size_t(mesh)) + "/extras/targetNames";
    const tg::Value& extras = file.model.meshes[size_t(mesh)].extras;
    if (!extras.IsObject() || !extras.Has("targetNames") || !extras.Get("targetNames").IsArray())
        file.fail(where, "missing: expected the morph targets' ARKit names (extras.targetNames)");
    const tg::Value& names = extras.Get("targetNames");
    const std::vector<std::string> known(arkit_shape_names().begin(), arkit_shape_names().end());
    std::vector<size_t> curves;
    for (size_t k = 0; k < names.ArrayLen(); ++k) {
        const tg::Value& n = names.Get(int(k));
        const std::string name = without_arkit_folder(n.IsString() ? n.Get<std::string>() : std::string());
        const int index = arkit_shape_index(name);
        if (index < 0) {
            const std::string near = closest_name(name, known);
            file.fail(where + "/" + std::to_string(k), "\"" + name + "\" is not an ARKit blendshape name" +
                                                           (near.empty() ? "" : " (did you mean \"" + near + "\"?)"));
        }
        curves.push_back(size_t(index));
    }
    return curves;
}

}  // namespace

CaptureTake load_gltf_take(const std::string& path, const GltfTakeChoice& choice) {
    const tg::Model model = load_gltf_model(path);
    const GltfFile file{path, model};
    const size_t a = chosen_animation(file, choice);
    const tg::Animation& animation = model.animations[a];
    const std::string where = gltf_pointer("animations", a);
    size_t c = 0;
    while (c < animation.channels.size() && animation.channels[c].target_path != "weights") ++c;
    if (c == animation.channels.size()) file.fail(where + "/channels", "no channel animates a mesh's \"weights\"");
    const tg::AnimationChannel& channel = animation.channels[c];
    const std::vector<size_t> curves = target_curves(file, channel.target_node);
    if (channel.sampler < 0 || size_t(channel.sampler) >= animation.samplers.size())
        file.fail(where + "/channels/" + std::to_string(c) + "/sampler", "no such sampler");
    const std::string sampler_where = where + "/samplers/" + std::to_string(channel.sampler);
    const tg::AnimationSampler& sampler = animation.samplers[size_t(channel.sampler)];
    if (sampler.interpolation != "LINEAR")
        file.fail(sampler_where + "/interpolation", "\"" + sampler.interpolation +
                                                        "\": kao reads a take's weights with LINEAR interpolation only");
    const std::vector<double> times = file.read(sampler.input, sampler_where + "/input", 1);
    const std::vector<double> values = file.read(sampler.output, sampler_where + "/output", 1);
    if (times.empty() || values.size() != times.size() * curves.size())
        file.fail(sampler_where + "/output", std::to_string(values.size()) + " weights: expected " +
                                                 std::to_string(times.size()) + " times x " +
                                                 std::to_string(curves.size()) + " targets");
    CaptureTake take;
    take.file = path;
    take.clock = CaptureTake::Clock::ShotStart;
    for (size_t k : curves) take.has_curve[k] = true;
    for (size_t i = 0; i < times.size(); ++i) {
        if (!std::isfinite(times[i]) || (i > 0 && !(times[i] > times[i - 1])))
            file.fail(sampler_where + "/input", "times that do not increase (key " + std::to_string(i) + ")");
        CaptureSample s;
        s.seconds = times[i];
        for (size_t k = 0; k < curves.size(); ++k) s.weights[curves[k]] = values[i * curves.size() + k];
        take.samples.push_back(s);
    }
    return take;
}

}  // namespace kao
