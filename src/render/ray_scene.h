// RayScene: the frame's Embree 3 scene of the tessellated mesh, with what shading needs beside it
// (interpolated normals, patch coordinates, which surface a triangle belongs to). Inner-grid
// triangle pairs go to Embree as quads, the stitching triangles as quads with a repeated corner.
#pragma once
#include "tessellate/triangle_mesh.h"
#include <embree3/rtcore.h>
#include "surface/biquartic_patch.h"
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

// A sphere primitive (an eyeball): Embree's RTC_GEOMETRY_TYPE_SPHERE_POINT returns no u, v, so the
// sphere's own coordinates come from the hit point and its gaze axis.
struct RaySphere {
    Vec3f center;
    float radius = 0;
    Vec3f forward{0, 0, 1};
    uint32_t slot = 0;
};

class RayScene {
public:
    static constexpr unsigned kMeshGeometry = 0, kSphereGeometry = 1;
    // Takes the mesh; `patch_surface` maps patch index to shading slot.
    RayScene(const RayDevice& device, TriangleMesh mesh, std::vector<uint32_t> patch_surface,
             std::vector<RaySphere> spheres = {});
    ~RayScene();
    RayScene(const RayScene&) = delete;
    RayScene& operator=(const RayScene&) = delete;

    RTCScene get() const { return scene_; }
    const TriangleMesh& mesh() const { return mesh_; }
    // The mesh triangle and its barycentrics (b1, b2) of an Embree hit (primitive, u, v).
    uint32_t triangle_of_hit(uint32_t prim, float u, float v, float& b1, float& b2) const;
    size_t primitive_count() const { return prim_triangle_.size(); }
    const std::vector<RaySphere>& spheres() const { return spheres_; }
    uint32_t surface_of_patch(uint32_t patch) const { return patch_surface_[patch]; }
    // Reference patches (Pref: each patch as its texture sees it), indexed like the mesh's
    // patches; null when the scene has none.
    void set_reference(std::shared_ptr<const std::vector<BiquarticPatch>> r) { reference_ = std::move(r); }
    const BiquarticPatch* reference_patch(uint32_t patch) const {
        return reference_ && patch < reference_->size() ? &(*reference_)[patch] : nullptr;
    }

private:
    std::shared_ptr<const std::vector<BiquarticPatch>> reference_;
    TriangleMesh mesh_;
    std::vector<uint32_t> patch_surface_;
    std::vector<uint32_t> prim_triangle_;  // first triangle of each Embree quad; high bit: a pair
    std::vector<RaySphere> spheres_;
    RTCScene scene_ = nullptr;
};

}  // namespace kao
