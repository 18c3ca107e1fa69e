// RayScene: the frame's Embree 3 scene of the tessellated mesh, with what shading needs beside it
// (interpolated normals, patch coordinates, which surface a triangle belongs to). Inner-grid
// triangle pairs go to Embree as quads, the stitching triangles as quads with a repeated corner.
// For motion blur the mesh's vertices and the spheres may come at several time steps over the
// shutter (SceneMotion): Embree moves them by each ray's time, and the shading normals and
// sphere axes here follow the same interpolation. Props (glTF meshes) are a third geometry of
// plain triangles with no time steps: they stand still at every ray time.
// RayScene owns every Embree call of the renderer: a ray's first hit (intersect, or a run of
// coherent rays in packets of 8: intersect_run) or whether anything blocks it (occluded), each at
// the ray's shutter time, and the shading point of a hit on each of the three geometries. Nothing
// outside this file fills an Embree ray. For measuring, the same scene traces rays with nothing
// made of the hits (count_hits, count_occluded): Embree alone, the ceiling of what kao can trace.
#pragma once
#include "render/shader.h"
#include "scene/prop_mesh.h"
#include "tessellate/mesh_vertices.h"
#include "tessellate/triangle_mesh.h"
#include "surface/biquartic_patch.h"
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

// Embree's handles, opaque here: only render/ray_scene.cpp includes Embree.
struct RTCDeviceTy;
struct RTCSceneTy;

namespace kao {

// One Embree device per process use; threads come from TBB (the caller's task arena). Only the
// scenes below reach the device itself.
class RayDevice {
public:
    RayDevice();
    ~RayDevice();
    RayDevice(const RayDevice&) = delete;
    RayDevice& operator=(const RayDevice&) = delete;

private:
    friend class RayScene;
    friend class OcclusionMesh;
    RTCDeviceTy* get() const { return device_; }
    RTCDeviceTy* device_;
};

// A ray from `origin` along `direction` (not necessarily unit) up to distance `tfar`, at ray
// time `time` over the shutter (0 open, 1 close).
struct Ray {
    Vec3f origin{0, 0, 0}, direction{0, 0, 1};
    float tfar = INFINITY;
    float time = 0;
};

// What a ray met first. On the mesh, `element` is the mesh triangle (Embree's quads mapped back)
// and (b1, b2) its barycentrics on corners 1 and 2; on a prop, the prop mesh's triangle and its
// barycentrics; on a sphere, the sphere's index (no barycentrics).
struct RayHit {
    static constexpr unsigned kNothing = ~0u;
    unsigned geometry = kNothing;  // RayScene::kMeshGeometry, kSphereGeometry, kPropGeometry
    uint32_t element = 0;
    float b1 = 0, b2 = 0;
    float t = INFINITY;  // the distance along the ray (its tfar when nothing was met)
    Vec3f ng{0, 0, 0};   // the geometric normal as Embree gives it (not unit)
    Ray ray;

    bool found() const { return geometry != kNothing; }
    Vec3f point() const { return ray.origin + ray.direction * t; }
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

// How a run of rays goes to Embree: one ray per call (rtcIntersect1, rtcOccluded1) or in packets
// of 8 in the order given (rtcIntersect8, rtcOccluded8; a short last packet masks the rest).
enum class RayPacking { Single, Packets8 };

class RayScene {
public:
    static constexpr unsigned kMeshGeometry = 0, kSphereGeometry = 1, kPropGeometry = 2;
    static constexpr size_t kPacketSize = 8;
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

    // The ray's first hit at its time; found() false when it meets nothing before tfar.
    RayHit intersect(const Ray& ray) const;
    // The first hits of `count` rays, traced in packets of 8 in the order given: for rays that
    // start close together and point alike (camera rays), which Embree then traverses together.
    // Each hit is the one intersect() gives for its ray, to the bit (tests/render/ray_scene_test).
    void intersect_run(const Ray* rays, size_t count, RayHit* hits) const;
    // Whether anything lies on the ray before tfar, at its time (a shadow ray).
    bool occluded(const Ray& ray) const;
    // The same for `count` rays in packets of 8 in the order given (shadow rays toward one light
    // from neighbouring hits, which Embree then traverses together): blocked[k] for rays[k].
    void occluded_run(const Ray* rays, size_t count, uint8_t* blocked) const;
    // A box around everything the scene holds at every ray time (Embree's bounds at shutter
    // open and close, joined: the scene at any time lies between them); empty for an empty scene.
    Box3d bounds() const;
    // The shading context of a hit, normals turned toward the viewer: on the mesh its patch
    // (u, w), the interpolated normal at the ray's time, the shadow origin lifted onto the smooth
    // surface and Pref from the reference patch; on a sphere the angle from its gaze axis and the
    // azimuth around it; on a prop its TEXCOORD_0 and material slot.
    ShadingPoint shading_point(const RayHit& hit) const;

    // Embree alone, for measuring the ceiling (tools/bench): how many of `count` rays meet
    // anything (first hits), or are blocked (occlusion), with nothing made of the hits.
    size_t count_hits(const Ray* rays, size_t count, RayPacking packing) const;
    size_t count_occluded(const Ray* rays, size_t count, RayPacking packing) const;

    const TriangleMesh& mesh() const { return mesh_; }
    // Embree primitives of the mesh (a quad per triangle pair, one per lone triangle).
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
    // Or Pref per mesh vertex (vertices_on the reference patches), interpolated over each
    // triangle as RenderMan interpolates a vertex primvar: the fast preview's, made once for its
    // shot-wide meshes; null (the full render): each hit evaluates its reference patch exactly.
    void set_reference_vertices(std::shared_ptr<const MeshVertices> v) { reference_vertices_ = std::move(v); }

private:
    // The mesh triangle and its barycentrics (b1, b2) of an Embree hit (primitive, u, v).
    uint32_t triangle_of_hit(uint32_t prim, float u, float v, float& b1, float& b2) const;
    // A RayHit from what Embree returned for `ray` (geometry, primitive, u, v, tfar, Ng).
    RayHit hit_of(const Ray& ray, unsigned geom, uint32_t prim, float u, float v, float tfar, const Vec3f& ng) const;
    ShadingPoint mesh_point(const RayHit& hit) const;
    ShadingPoint sphere_point(const RayHit& hit) const;
    ShadingPoint prop_point(const RayHit& hit) const;

    std::shared_ptr<const std::vector<BiquarticPatch>> reference_;
    std::shared_ptr<const MeshVertices> reference_vertices_;
    TriangleMesh mesh_;
    std::vector<uint32_t> patch_surface_;
    std::vector<uint32_t> prim_triangle_;  // first triangle of each Embree quad; high bit: a pair
    std::vector<RaySphere> spheres_;
    SceneMotion motion_;
    std::shared_ptr<const PropMesh> props_;
    RTCSceneTy* scene_ = nullptr;
};

// A plain triangle mesh traced for occlusion alone, as given (Embree's default build, no robust
// mode): whether a reference scan's vertices see out of it (render/surface_distance).
class OcclusionMesh {
public:
    OcclusionMesh(const RayDevice& device, const std::vector<Vec3f>& positions, const std::vector<uint32_t>& indices);
    ~OcclusionMesh();
    OcclusionMesh(const OcclusionMesh&) = delete;
    OcclusionMesh& operator=(const OcclusionMesh&) = delete;

    bool occluded(const Ray& ray) const;

private:
    RTCSceneTy* scene_ = nullptr;
};

}  // namespace kao
