// RayScene: Embree quad geometry over the tessellation's shared vertex buffer (one per time step
// when the scene moves), the spheres, and the props' static triangles; the rays traced through
// them and the shading point of each geometry's hits.
#include "render/ray_scene.h"
#include "base/error.h"
#include "render/shadow_terminator.h"
#include "render/shutter.h"
#include <embree3/rtcore.h>
#include <cstring>
#include <string>

namespace kao {

RayDevice::RayDevice() : device_(rtcNewDevice("verbose=0")) {
    if (!device_) throw RenderError("Embree: cannot create a device");
}

RayDevice::~RayDevice() { rtcReleaseDevice(device_); }

namespace {
constexpr uint32_t kPairBit = 0x80000000u;

// Embree's form of a ray (every ray kao traces starts at distance 0 and sees every geometry).
RTCRayHit embree_ray(const Ray& r) {
    RTCRayHit rh;
    rh.ray.org_x = r.origin.x; rh.ray.org_y = r.origin.y; rh.ray.org_z = r.origin.z;
    rh.ray.dir_x = r.direction.x; rh.ray.dir_y = r.direction.y; rh.ray.dir_z = r.direction.z;
    rh.ray.tnear = 0.0f; rh.ray.tfar = r.tfar;
    rh.ray.mask = 0xffffffffu; rh.ray.flags = 0; rh.ray.time = r.time;
    rh.ray.id = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    return rh;
}

// Up to 8 rays as an Embree packet; the lanes past `n` are masked off (valid 0) and hold a
// harmless copy of the first ray.
void fill_packet(const Ray* rays, size_t n, RTCRay8& p, int* valid) {
    for (size_t k = 0; k < RayScene::kPacketSize; ++k) {
        const bool live = k < n;
        const Ray& r = rays[live ? k : 0];
        valid[k] = live ? -1 : 0;
        p.org_x[k] = r.origin.x; p.org_y[k] = r.origin.y; p.org_z[k] = r.origin.z;
        p.dir_x[k] = r.direction.x; p.dir_y[k] = r.direction.y; p.dir_z[k] = r.direction.z;
        p.tnear[k] = 0.0f; p.tfar[k] = r.tfar;
        p.mask[k] = 0xffffffffu; p.flags[k] = 0; p.time[k] = r.time;
        p.id[k] = unsigned(k);
    }
}

bool occluded_in(RTCScene scene, const Ray& r) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay ray = embree_ray(r).ray;
    rtcOccluded1(scene, &ctx, &ray);
    return ray.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

// A motion's time steps: none (still) or at least two, each with one entry per element.
template <class Step, class Size>
void check_steps(const std::vector<Step>& steps, size_t per_step, const char* what, Size size_of) {
    if (steps.size() == 1) throw RenderError(std::string("RayScene: one time step of ") + what + " (give none, or 2 or more)");
    for (const Step& s : steps)
        if (size_of(s) != per_step) throw RenderError(std::string("RayScene: a time step of ") + what + " of another size");
}

void copy_sphere_buffer(RTCGeometry g, unsigned slot, const std::vector<RaySphere>& spheres) {
    auto* sv = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, slot, RTC_FORMAT_FLOAT4,
                                                           4 * sizeof(float), spheres.size()));
    for (size_t k = 0; k < spheres.size(); ++k) {
        sv[4 * k] = spheres[k].center.x;
        sv[4 * k + 1] = spheres[k].center.y;
        sv[4 * k + 2] = spheres[k].center.z;
        sv[4 * k + 3] = spheres[k].radius;
    }
}

// The first n elements of `from` into an Embree buffer; nothing for none (memcpy's source must not
// be null, and an empty vector's data() is: UBSan's find, a scene of spheres alone).
template <class T>
void copy_elements(void* to, const std::vector<T>& from, size_t n) {
    if (n > 0) std::memcpy(to, from.data(), n * sizeof(T));
}

void copy_vertex_buffer(RTCGeometry g, unsigned slot, const std::vector<Vec3f>& positions) {
    // Embree reads vertices as 16-byte loads: its own buffers carry the padding it needs.
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, slot, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), positions.size()));
    copy_elements(v, positions, positions.size());
}

// The props as one triangle geometry with a single time step: Embree traces it the same at
// every ray time, beside the moving face.
void check_props(const PropMesh& props) {
    if (props.normals.size() != props.positions.size() || props.triangle_material.size() != props.triangle_count() ||
        (!props.texcoords.empty() && props.texcoords.size() != props.positions.size()))
        throw RenderError("RayScene: a prop mesh whose normals, texture coordinates or materials do not match it");
}

void attach_props(RTCDevice device, RTCScene scene, const PropMesh& props) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    copy_vertex_buffer(g, 0, props.positions);
    auto* t = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                             3 * sizeof(uint32_t), props.triangle_count()));
    copy_elements(t, props.indices, props.indices.size());
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(scene, g, RayScene::kPropGeometry);
    rtcReleaseGeometry(g);
}

}  // namespace

RayScene::RayScene(const RayDevice& device, TriangleMesh mesh, std::vector<uint32_t> patch_surface,
                   std::vector<RaySphere> spheres, SceneMotion motion, std::shared_ptr<const PropMesh> props)
    : mesh_(std::move(mesh)), patch_surface_(std::move(patch_surface)), spheres_(std::move(spheres)),
      motion_(std::move(motion)), props_(props && props->triangle_count() > 0 ? std::move(props) : nullptr) {
    check_steps(motion_.vertices, mesh_.positions.size(), "mesh vertices", [](const MeshVertices& v) {
        return v.positions.size() == v.normals.size() ? v.positions.size() : ~size_t(0);
    });
    check_steps(motion_.spheres, spheres_.size(), "spheres", [](const std::vector<RaySphere>& s) { return s.size(); });
    if (props_) check_props(*props_);
    const size_t n_tri = mesh_.triangle_count();
    prim_triangle_.reserve(n_tri);
    for (size_t t = 0; t < n_tri; ++t) {
        const bool pair = mesh_.quad_start[t] && t + 1 < n_tri;
        prim_triangle_.push_back(uint32_t(t) | (pair ? kPairBit : 0u));
        if (pair) ++t;
    }
    scene_ = rtcNewScene(device.get());
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_MEDIUM);
    // Robust mode: shared edges watertight (near-exact vertex hits aside: tests/tessellate).
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry g = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_QUAD);
    if (motion_.vertices.empty()) {
        copy_vertex_buffer(g, 0, mesh_.positions);
    } else {
        rtcSetGeometryTimeStepCount(g, unsigned(motion_.vertices.size()));
        for (size_t k = 0; k < motion_.vertices.size(); ++k) copy_vertex_buffer(g, unsigned(k), motion_.vertices[k].positions);
    }
    auto* q = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4,
                                                             4 * sizeof(uint32_t), prim_triangle_.size()));
    const uint32_t* idx = mesh_.indices.data();
    for (size_t k = 0; k < prim_triangle_.size(); ++k, q += 4) {
        const uint32_t t = prim_triangle_[k] & ~kPairBit;
        const uint32_t* a = idx + 3 * size_t(t);
        if (prim_triangle_[k] & kPairBit) {
            // Cell (a0, a1, a2) + (a0, a2, d): Embree splits a quad (v0..v3) along v1-v3 into
            // (v0, v1, v3) and (v2, v3, v1); v = (a1, a2, d, a0) puts that split on a0-a2.
            q[0] = a[1]; q[1] = a[2]; q[2] = idx[3 * size_t(t) + 5]; q[3] = a[0];
        } else {
            q[0] = a[0]; q[1] = a[1]; q[2] = a[2]; q[3] = a[2];  // a triangle as a quad
        }
    }
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(scene_, g, kMeshGeometry);
    rtcReleaseGeometry(g);
    // The spheres always get their geometry (possibly empty) so the IDs stay fixed.
    RTCGeometry sg = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_SPHERE_POINT);
    if (motion_.spheres.empty()) {
        copy_sphere_buffer(sg, 0, spheres_);
    } else {
        rtcSetGeometryTimeStepCount(sg, unsigned(motion_.spheres.size()));
        for (size_t k = 0; k < motion_.spheres.size(); ++k) copy_sphere_buffer(sg, unsigned(k), motion_.spheres[k]);
    }
    rtcCommitGeometry(sg);
    rtcAttachGeometryByID(scene_, sg, kSphereGeometry);
    rtcReleaseGeometry(sg);
    if (props_) attach_props(device.get(), scene_, *props_);
    rtcCommitScene(scene_);
    const RTCError err = rtcGetDeviceError(device.get());
    if (err != RTC_ERROR_NONE)
        throw RenderError("Embree could not build the scene (error " + std::to_string(int(err)) + ")");
}

Vec3f RayScene::vertex_position(uint32_t v, float time) const {
    if (motion_.vertices.empty()) return mesh_.positions[v];
    const TimeSegment s = time_segment(time, motion_.vertices.size());
    return motion_.vertices[s.step].positions[v] * (1.0f - s.t) + motion_.vertices[s.step + 1].positions[v] * s.t;
}

Vec3f RayScene::vertex_normal(uint32_t v, float time) const {
    if (motion_.vertices.empty()) return mesh_.normals[v];
    const TimeSegment s = time_segment(time, motion_.vertices.size());
    return motion_.vertices[s.step].normals[v] * (1.0f - s.t) + motion_.vertices[s.step + 1].normals[v] * s.t;
}

RaySphere RayScene::sphere_at(uint32_t k, float time) const {
    if (motion_.spheres.empty()) return spheres_[k];
    const TimeSegment s = time_segment(time, motion_.spheres.size());
    const RaySphere &a = motion_.spheres[s.step][k], &b = motion_.spheres[s.step + 1][k];
    RaySphere r = a;
    r.center = a.center * (1.0f - s.t) + b.center * s.t;
    r.radius = a.radius * (1.0f - s.t) + b.radius * s.t;
    const Vec3f forward = a.forward * (1.0f - s.t) + b.forward * s.t;
    if (forward.length() > 0) r.forward = forward.normalized();
    return r;
}

uint32_t RayScene::triangle_of_hit(uint32_t prim, float u, float v, float& b1, float& b2) const {
    const uint32_t entry = prim_triangle_[prim], t = entry & ~kPairBit;
    if (!(entry & kPairBit)) {  // (v0, v1, v3) = (a0, a1, a2): Embree's u, v are the barycentrics
        b1 = u;
        b2 = v;
        return t;
    }
    if (u + v <= 1.0f) {
        // Triangle (v0, v1, v3) = (a1, a2, a0) of mesh triangle t = (a0, a1, a2):
        // P = (1-u-v) a1 + u a2 + v a0.
        b1 = 1.0f - u - v;
        b2 = u;
        return t;
    }
    // Triangle (v2, v3, v1) = (d, a0, a2): P = (u+v-1) d + (1-u) a0 + (1-v) a2; mesh triangle
    // t + 1 = (a0, a2, d) has barycentrics b1 on a2 and b2 on d.
    b1 = 1.0f - v;
    b2 = u + v - 1.0f;
    return t + 1;
}

RayScene::~RayScene() {
    if (scene_) rtcReleaseScene(scene_);
}

RayHit RayScene::hit_of(const Ray& ray, unsigned geom, uint32_t prim, float u, float v, float tfar,
                        const Vec3f& ng) const {
    RayHit hit;
    hit.ray = ray;
    hit.t = tfar;
    if (geom == RTC_INVALID_GEOMETRY_ID) return hit;
    hit.geometry = geom;
    hit.ng = ng;
    if (hit.geometry == kMeshGeometry) {
        hit.element = triangle_of_hit(prim, u, v, hit.b1, hit.b2);
    } else {  // a sphere (no u, v) or a prop triangle (u, v its barycentrics)
        hit.element = prim;
        hit.b1 = u;
        hit.b2 = v;
    }
    return hit;
}

RayHit RayScene::intersect(const Ray& ray) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh = embree_ray(ray);
    rtcIntersect1(scene_, &ctx, &rh);
    return hit_of(ray, rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v, rh.ray.tfar,
                  Vec3f(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
}

namespace {

// Up to kPacketSize rays (the rest of the packet masked off) intersected as one 8-wide packet.
void intersect_packet(RTCScene scene, RTCIntersectContext& ctx, const Ray* rays, size_t n, RTCRayHit8& rh) {
    alignas(32) int valid[RayScene::kPacketSize];
    fill_packet(rays, n, rh.ray, valid);
    for (size_t k = 0; k < RayScene::kPacketSize; ++k) {
        rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.primID[k] = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect8(valid, scene, &ctx, &rh);
}

}  // namespace

void RayScene::intersect_run(const Ray* rays, size_t count, RayHit* hits) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (size_t first = 0; first < count; first += kPacketSize) {
        const size_t n = std::min(kPacketSize, count - first);
        alignas(32) RTCRayHit8 rh;
        intersect_packet(scene_, ctx, rays + first, n, rh);
        for (size_t k = 0; k < n; ++k)
            hits[first + k] = hit_of(rays[first + k], rh.hit.geomID[k], rh.hit.primID[k], rh.hit.u[k], rh.hit.v[k],
                                     rh.ray.tfar[k], Vec3f(rh.hit.Ng_x[k], rh.hit.Ng_y[k], rh.hit.Ng_z[k]));
    }
}

size_t RayScene::count_hits(const Ray* rays, size_t count, RayPacking packing) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    size_t found = 0;
    if (packing == RayPacking::Single) {
        for (size_t k = 0; k < count; ++k) {
            RTCRayHit rh = embree_ray(rays[k]);
            rtcIntersect1(scene_, &ctx, &rh);
            found += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        }
        return found;
    }
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (size_t first = 0; first < count; first += kPacketSize) {
        const size_t n = std::min(kPacketSize, count - first);
        alignas(32) RTCRayHit8 rh;
        intersect_packet(scene_, ctx, rays + first, n, rh);
        for (size_t k = 0; k < n; ++k) found += rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
    }
    return found;
}

void RayScene::occluded_run(const Ray* rays, size_t count, uint8_t* blocked) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (size_t first = 0; first < count; first += kPacketSize) {
        const size_t n = std::min(kPacketSize, count - first);
        alignas(32) RTCRay8 ray;
        alignas(32) int valid[kPacketSize];
        fill_packet(rays + first, n, ray, valid);
        rtcOccluded8(valid, scene_, &ctx, &ray);
        for (size_t k = 0; k < n; ++k) blocked[first + k] = ray.tfar[k] < 0.0f;
    }
}

size_t RayScene::count_occluded(const Ray* rays, size_t count, RayPacking packing) const {
    size_t found = 0;
    if (packing == RayPacking::Single) {
        for (size_t k = 0; k < count; ++k) found += occluded_in(scene_, rays[k]);
        return found;
    }
    std::vector<uint8_t> blocked(count);
    occluded_run(rays, count, blocked.data());
    for (uint8_t b : blocked) found += b;
    return found;
}

bool RayScene::occluded(const Ray& ray) const { return occluded_in(scene_, ray); }

Box3d RayScene::bounds() const {
    RTCLinearBounds b;
    rtcGetSceneLinearBounds(scene_, &b);
    Box3d box;
    for (const RTCBounds& e : {b.bounds0, b.bounds1}) {
        if (!(e.lower_x <= e.upper_x && e.lower_y <= e.upper_y && e.lower_z <= e.upper_z)) continue;
        box.extendBy(Vec3d(e.lower_x, e.lower_y, e.lower_z));
        box.extendBy(Vec3d(e.upper_x, e.upper_y, e.upper_z));
    }
    return box;
}

ShadingPoint RayScene::shading_point(const RayHit& hit) const {
    switch (hit.geometry) {
    case kSphereGeometry: return sphere_point(hit);
    case kPropGeometry: return prop_point(hit);
    default: return mesh_point(hit);  // kMeshGeometry: the diced surfaces
    }
}

namespace {

// A triangle hit's finish: the geometric normal turned toward the viewer (against the ray's `d`),
// the shading normal to its side, and the shadow rays' origin lifted onto the smooth surface the
// corners' normals imply; Pref is the point itself. Whether the shading normal was turned.
bool orient_triangle_point(ShadingPoint& sp, const Vec3f& d, const Vec3f (&corner_p)[3], const Vec3f (&corner_n)[3],
                           const float (&bary)[3]) {
    if (sp.ng.dot(d) > 0) sp.ng = -sp.ng;
    const bool flipped = sp.n.dot(sp.ng) < 0;
    if (flipped) sp.n = -sp.n;
    const Vec3f* corner[3] = {&corner_p[0], &corner_p[1], &corner_p[2]};
    const float sign = flipped ? -1.0f : 1.0f;
    const Vec3f vn[3] = {corner_n[0] * sign, corner_n[1] * sign, corner_n[2] * sign};
    sp.shadow_origin = terminator_lift(sp.p, corner, vn, bary);
    sp.pref = sp.p;
    sp.nref = sp.n;
    return flipped;
}

}  // namespace

// A mesh hit: the patch's (u, w) and the normal interpolated over the triangle's corners at the
// ray's time (the mesh's own when it stands still), Pref on the reference patch when there is one.
ShadingPoint RayScene::mesh_point(const RayHit& hit) const {
    const uint32_t t = hit.element;
    const float b1 = hit.b1, b2 = hit.b2, b0 = 1.0f - b1 - b2;
    const uint32_t* idx = &mesh_.indices[3 * size_t(t)];
    ShadingPoint sp;
    sp.p = hit.point();
    sp.ng = hit.ng.normalized();
    const float time = hit.ray.time;
    const Vec3f corner_p[3] = {vertex_position(idx[0], time), vertex_position(idx[1], time),
                               vertex_position(idx[2], time)};
    const Vec3f corner_n[3] = {vertex_normal(idx[0], time), vertex_normal(idx[1], time), vertex_normal(idx[2], time)};
    sp.n = (corner_n[0] * b0 + corner_n[1] * b1 + corner_n[2] * b2).normalized();
    const Vec2f* uw = &mesh_.corner_uw[3 * size_t(t)];
    sp.uw = uw[0] * b0 + uw[1] * b1 + uw[2] * b2;
    sp.patch = mesh_.triangle_patch[t];
    sp.surface = surface_of_patch(sp.patch);
    sp.time = time;
    const float bary[3] = {b0, b1, b2};
    const bool flipped = orient_triangle_point(sp, hit.ray.direction, corner_p, corner_n, bary);
    if (reference_vertices_) {
        const std::vector<Vec3f>& rp = reference_vertices_->positions;
        const std::vector<Vec3f>& rn = reference_vertices_->normals;
        sp.pref = rp[idx[0]] * b0 + rp[idx[1]] * b1 + rp[idx[2]] * b2;
        const Vec3f nr = (rn[idx[0]] * b0 + rn[idx[1]] * b1 + rn[idx[2]] * b2).normalized();
        sp.nref = flipped ? -nr : nr;
    } else if (const BiquarticPatch* ref = reference_patch(sp.patch)) {
        sp.pref = to_float(ref->evaluate(sp.uw.x, sp.uw.y));
        const Vec3f nr = to_float(ref->normal(sp.uw.x, sp.uw.y));
        sp.nref = flipped ? -nr : nr;
    }
    return sp;
}

// A sphere hit: its normal, and in uw its own coordinates: the angle from its gaze axis (radians)
// and the azimuth around it.
ShadingPoint RayScene::sphere_point(const RayHit& hit) const {
    const RaySphere s = sphere_at(hit.element, hit.ray.time);
    const Vec3f& d = hit.ray.direction;
    ShadingPoint sp;
    sp.p = hit.point();
    sp.n = sp.ng = (sp.p - s.center).normalized();
    const float c = std::clamp(sp.n.dot(s.forward), -1.0f, 1.0f);
    const Vec3f side = (s.forward.cross(Vec3f(0, 1, 0))).normalized();
    sp.uw = Vec2f(std::acos(c), std::atan2(sp.n.dot(s.forward.cross(side)), sp.n.dot(side)));
    sp.patch = UINT32_MAX;
    sp.surface = s.slot;
    sp.time = hit.ray.time;
    sp.pref = sp.shadow_origin = sp.p;
    sp.nref = sp.n;
    if (sp.ng.dot(d) > 0) sp.ng = -sp.ng;
    return sp;
}

// A prop hit: the interpolated normal and TEXCOORD_0 in uw; props never move, so the ray's time
// changes nothing.
ShadingPoint RayScene::prop_point(const RayHit& hit) const {
    const PropMesh& m = *props_;
    const size_t t = hit.element;
    const float b1 = hit.b1, b2 = hit.b2, b0 = 1.0f - b1 - b2;
    const uint32_t* idx = &m.indices[3 * t];
    ShadingPoint sp;
    sp.p = hit.point();
    sp.ng = hit.ng.normalized();
    const Vec3f corner_p[3] = {m.positions[idx[0]], m.positions[idx[1]], m.positions[idx[2]]};
    const Vec3f corner_n[3] = {m.normals[idx[0]], m.normals[idx[1]], m.normals[idx[2]]};
    const Vec3f n = corner_n[0] * b0 + corner_n[1] * b1 + corner_n[2] * b2;
    sp.n = n.length() > 0.0f ? n.normalized() : sp.ng;
    sp.uw = m.texcoords.empty() ? Vec2f(0.0f)
                                : m.texcoords[idx[0]] * b0 + m.texcoords[idx[1]] * b1 + m.texcoords[idx[2]] * b2;
    sp.patch = UINT32_MAX;
    sp.surface = m.triangle_material[t];
    sp.time = hit.ray.time;
    const float bary[3] = {b0, b1, b2};
    orient_triangle_point(sp, hit.ray.direction, corner_p, corner_n, bary);
    return sp;
}

OcclusionMesh::OcclusionMesh(const RayDevice& device, const std::vector<Vec3f>& positions,
                             const std::vector<uint32_t>& indices) {
    scene_ = rtcNewScene(device.get());
    RTCGeometry g = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
    copy_vertex_buffer(g, 0, positions);
    auto* t = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                             3 * sizeof(uint32_t), indices.size() / 3));
    copy_elements(t, indices, (indices.size() / 3) * 3);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene_);
    const RTCError err = rtcGetDeviceError(device.get());
    if (err != RTC_ERROR_NONE)
        throw RenderError("Embree could not build an occlusion mesh (error " + std::to_string(int(err)) + ")");
}

OcclusionMesh::~OcclusionMesh() {
    if (scene_) rtcReleaseScene(scene_);
}

bool OcclusionMesh::occluded(const Ray& ray) const { return occluded_in(scene_, ray); }

}  // namespace kao
