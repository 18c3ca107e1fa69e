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

RayScene::RayScene(const RayDevice& device, TriangleMesh mesh, std::vector<uint32_t> patch_surface)
    : mesh_(std::move(mesh)), patch_surface_(std::move(patch_surface)) {
    scene_ = rtcNewScene(device.get());
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_MEDIUM);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry g = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
    // Embree reads vertices as 16-byte loads: its own buffers carry the padding it needs.
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), mesh_.positions.size()));
    std::memcpy(v, mesh_.positions.data(), mesh_.positions.size() * sizeof(Vec3f));
    auto* idx = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(uint32_t), mesh_.triangle_count()));
    std::memcpy(idx, mesh_.indices.data(), mesh_.indices.size() * sizeof(uint32_t));
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene_);
    const RTCError err = rtcGetDeviceError(device.get());
    if (err != RTC_ERROR_NONE)
        throw RenderError("Embree could not build the scene (error " + std::to_string(int(err)) + ")");
}

RayScene::~RayScene() {
    if (scene_) rtcReleaseScene(scene_);
}

}  // namespace kao
