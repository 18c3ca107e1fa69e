// A match-move's camera from a glTF 2.0 file (.gltf or .glb): a perspective camera node, the chain
// of nodes from it up to its root, and the channels of one animation that move them (TRS,
// STEP/LINEAR/CUBICSPLINE), kept as the file's own keys so the camera can be evaluated at any
// (sub-frame) time. glTF's axes are kao's: +Y up, metres as world units, a camera looking down -Z.
#pragma once
#include "scene/animated_node.h"
#include <string>
#include <vector>

namespace kao {

struct GltfCameraRequest {
    std::string path;       // the glTF file
    std::string node;       // the camera node's name; "" for the file's only camera node
    std::string animation;  // the animation's name; "" for the only one that moves the camera
};

struct GltfCamera {
    std::vector<AnimatedNode> chain;  // the camera's node first, then its parents up to the root
    double yfov_deg = 0;              // vertical field of view
    double aspect_ratio = 0;          // width / height the camera was made for; 0 if the file has none
    std::string node_name;
    std::string lens_pointer;         // the camera's JSON pointer, "/cameras/0", for messages
};

// Reads the camera the request names. Throws InputError(file, JSON pointer in the glTF, what) for
// a file that cannot be read or parsed (truncated GLB included), an extension it requires that
// changes nodes or animation data, no such camera node (or several to choose from without a
// name), an orthographic camera, a node hierarchy with a cycle or a node with two parents, an
// animated node given by a matrix, a channel whose sampler or accessors are missing or wrong
// (type, count, times not increasing, numbers not finite) or a target used twice.
GltfCamera load_gltf_camera(const GltfCameraRequest& request);

}  // namespace kao
