// RayScene: the frame's Embree 3 scene of the tessellated mesh, with what shading needs beside it
// (interpolated normals, patch coordinates, which surface a triangle belongs to). Inner-grid
// triangle pairs go to Embree as quads, the stitching triangles as quads with a repeated corner.
// For motion blur the mesh's vertices and the spheres may come at several time steps over the
// shutter (SceneMotion): Embree moves them by each ray's time, and the shading normals and
// sphere axes here follow the same interpolation. Props (glTF meshes) are a third geometry of
// plain triangles with no time steps: they stand still at every ray time.
#pragma once
#include "scene/prop_mesh.h"
#include "tessellate/mesh_vertices.h"
#include "tessellate/triangle_mesh.h"
#include <embree3/rtcore.h>
#include "surface/biquartic_patch.h"
#include <algorithm>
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

// The scene's motion over the shutter: the mesh's vertices and the spheres at time steps evenly
// spaced from shutter open (ray time 0) to close (ray time 1), at least two of each when given.
// Between steps everything moves linearly (Embree's motion blur).
struct SceneMotion {
    std::vector<MeshVertices> vertices;           // per step; empty: the mesh stands still
    std::vector<std::vector<RaySphere>> spheres;  // per step, as many as the scene's; empty: still
};

class RayScene {
public:
    static constexpr unsigned kMeshGeometry = 0, kSphereGeometry = 1, kPropGeometry = 2;
    // Takes the mesh; `patch_surface` maps patch index to shading slot. With `motion`, the
    // mesh's own positions and normals are not traced: its steps' are. `props`: the shot's
    // props (combined_prop_mesh: triangle_material is the shading slot); null or empty: none,
    // and no prop geometry is attached.
    RayScene(const RayDevice& device, TriangleMesh mesh, std::vector<uint32_t> patch_surface,
             std::vector<RaySphere> spheres = {}, SceneMotion motion = {},
             std::shared_ptr<const PropMesh> props = nullptr);
    ~RayScene();
    RayScene(const RayScene&) = delete;
    RayScene& operator=(const RayScene&) = delete;

    RTCScene get() const { return scene_; }
    const TriangleMesh& mesh() const { return mesh_; }
    // The mesh triangle and its barycentrics (b1, b2) of an Embree hit (primitive, u, v).
    uint32_t triangle_of_hit(uint32_t prim, float u, float v, float& b1, float& b2) const;
    size_t primitive_count() const { return prim_triangle_.size(); }
    const std::vector<RaySphere>& spheres() const { return spheres_; }

    // Time steps of the mesh and of the spheres (1: still).
    size_t mesh_steps() const { return std::max<size_t>(1, motion_.vertices.size()); }
    size_t sphere_steps() const { return std::max<size_t>(1, motion_.spheres.size()); }
    // Mesh vertex `v` at ray time `time` (as Embree moves it), and its shading normal (not
    // renormalised between steps).
    Vec3f vertex_position(uint32_t v, float time) const;
    Vec3f vertex_normal(uint32_t v, float time) const;
    // The mesh's vertex positions at a time step (0: shutter open; mesh_steps() - 1: close).
    const std::vector<Vec3f>& positions_at_step(size_t step) const {
        return motion_.vertices.empty() ? mesh_.positions : motion_.vertices[step].positions;
    }
    // Sphere `k` at ray time `time`, and all spheres at a time step.
    RaySphere sphere_at(uint32_t k, float time) const;
    const std::vector<RaySphere>& spheres_at_step(size_t step) const {
        return motion_.spheres.empty() ? spheres_ : motion_.spheres[step];
    }
    uint32_t surface_of_patch(uint32_t patch) const { return patch_surface_[patch]; }
    // The props traced as kPropGeometry (an Embree hit's primID is the triangle); null if none.
    const PropMesh* props() const { return props_.get(); }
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
    SceneMotion motion_;
    std::shared_ptr<const PropMesh> props_;
    RTCScene scene_ = nullptr;
};

}  // namespace kao
