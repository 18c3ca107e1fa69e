// RayScene: the frame's Embree 3 scene of tessellated triangles, with what shading needs beside
// it (interpolated normals, patch coordinates, which surface a triangle belongs to).
#pragma once
#include "tessellate/triangle_mesh.h"
#include <embree3/rtcore.h>
#include <memory>
#include <vector>

namespace kao {

// One Embree device per process use; threads come from TBB (the caller's task arena).
class RayDevice {
public:
    RayDevice();
    ~RayDevice();
    RayDevice(const RayDevice&) = delete;
    RayDevice& operator=(const RayDevice&) = delete;
    RTCDevice get() const { return device_; }

private:
    RTCDevice device_;
};

class RayScene {
public:
    // Takes the mesh; `triangle_surface` maps patch index to surface index.
    RayScene(const RayDevice& device, TriangleMesh mesh, std::vector<uint32_t> patch_surface);
    ~RayScene();
    RayScene(const RayScene&) = delete;
    RayScene& operator=(const RayScene&) = delete;

    RTCScene get() const { return scene_; }
    const TriangleMesh& mesh() const { return mesh_; }
    uint32_t surface_of_patch(uint32_t patch) const { return patch_surface_[patch]; }

private:
    TriangleMesh mesh_;
    std::vector<uint32_t> patch_surface_;
    RTCScene scene_ = nullptr;
};

}  // namespace kao
