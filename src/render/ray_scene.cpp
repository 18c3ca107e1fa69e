// RayScene: Embree triangle geometry over the tessellation's shared vertex buffer.
#include "render/ray_scene.h"
#include "base/error.h"
#include <cstring>
#include <string>

namespace kao {

RayDevice::RayDevice() : device_(rtcNewDevice("verbose=0")) {
    if (!device_) throw RenderError("Embree: cannot create a device");
}

RayDevice::~RayDevice() { rtcReleaseDevice(device_); }

namespace {
constexpr uint32_t kPairBit = 0x80000000u;
}  // namespace

RayScene::RayScene(const RayDevice& device, TriangleMesh mesh, std::vector<uint32_t> patch_surface,
                   std::vector<RaySphere> spheres)
    : mesh_(std::move(mesh)), patch_surface_(std::move(patch_surface)), spheres_(std::move(spheres)) {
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
    // Embree reads vertices as 16-byte loads: its own buffers carry the padding it needs.
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), mesh_.positions.size()));
    std::memcpy(v, mesh_.positions.data(), mesh_.positions.size() * sizeof(Vec3f));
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
    auto* sv = static_cast<float*>(rtcSetNewGeometryBuffer(sg, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                           4 * sizeof(float), spheres_.size()));
    for (size_t k = 0; k < spheres_.size(); ++k) {
        sv[4 * k] = spheres_[k].center.x;
        sv[4 * k + 1] = spheres_[k].center.y;
        sv[4 * k + 2] = spheres_[k].center.z;
        sv[4 * k + 3] = spheres_[k].radius;
    }
    rtcCommitGeometry(sg);
    rtcAttachGeometryByID(scene_, sg, kSphereGeometry);
    rtcReleaseGeometry(sg);
    rtcCommitScene(scene_);
    const RTCError err = rtcGetDeviceError(device.get());
    if (err != RTC_ERROR_NONE)
        throw RenderError("Embree could not build the scene (error " + std::to_string(int(err)) + ")");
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

}  // namespace kao
