// kao_make_environment OUT.exr: writes the studio environment of scenes/environments/ (run by
// tools/make-environment). A lat-long image in kao's mapping (render/latlong.h: row 0 up, the
// image centre facing +X, s = 3/4 facing +Z), 512 x 256 half RGB, scene-linear Rec.709:
//  - a dim grey-blue studio, a little lighter toward the ceiling, darker at the floor;
//  - a warm, bright soft box up and to the front-left (camera-left for a camera at +Z looking at
//    a face that looks along +Z): a flat rectangle about 28° x 20° seen from the centre;
//  - a dimmer, cool, larger fill low on the camera's right.
// Every pixel is the mean of 4 x 4 stratified directions, so edges are anti-aliased; nothing is
// random, so the file is the same on every run.
#include "render/latlong.h"
#include <OpenEXR/ImfChromaticities.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

using kao::Vec2f;
using kao::Vec3f;

float smoothstep(float e0, float e1, float x) {
    const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
    return t * t * (3 - 2 * t);
}

// A flat rectangular source around direction `axis`, `half_w_deg` x `half_h_deg` across (as seen
// from the centre), upright, with edges softened over `soft_deg`.
struct SoftBox {
    Vec3f axis, right, up;
    float tan_w, tan_h, soft;
    Vec3f radiance;

    SoftBox(Vec3f toward, float half_w_deg, float half_h_deg, float soft_deg, Vec3f rgb) : radiance(rgb) {
        axis = toward.normalized();
        right = axis.cross(Vec3f(0, 1, 0)).normalized();
        up = right.cross(axis);
        const float k = float(kao::kPi / 180);
        tan_w = std::tan(half_w_deg * k);
        tan_h = std::tan(half_h_deg * k);
        soft = std::tan(soft_deg * k);
    }
    // Its radiance along d (gnomonic coordinates on the box's plane).
    Vec3f at(const Vec3f& d) const {
        const float c = d.dot(axis);
        if (c <= 0) return Vec3f(0.0f);
        const float x = std::abs(d.dot(right) / c), y = std::abs(d.dot(up) / c);
        return radiance * ((1 - smoothstep(tan_w - soft, tan_w + soft, x)) * (1 - smoothstep(tan_h - soft, tan_h + soft, y)));
    }
};

Vec3f studio(const Vec3f& d, const SoftBox& key, const SoftBox& fill) {
    const float up = d.y;  // -1 floor .. 1 ceiling
    const Vec3f walls(0.045f, 0.052f, 0.068f);
    const Vec3f ceiling(0.075f, 0.082f, 0.100f);
    const Vec3f floor(0.028f, 0.029f, 0.033f);
    const Vec3f base = up >= 0 ? walls + (ceiling - walls) * up : walls + (floor - walls) * smoothstep(0.0f, 0.3f, -up);
    return base + key.at(d) + fill.at(d);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: kao_make_environment OUT.exr\n");
        return 2;
    }
    const int w = 512, h = 256, ss = 4;
    const SoftBox key(Vec3f(-0.6f, 0.6f, 0.55f), 14, 10, 1.5f, Vec3f(20.0f, 16.4f, 12.4f));
    const SoftBox fill(Vec3f(0.75f, 0.12f, 0.65f), 18, 14, 4.0f, Vec3f(2.3f, 2.7f, 3.4f));
    std::vector<Imf::Rgba> pixels(size_t(w) * size_t(h));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            Vec3f sum(0.0f);
            for (int j = 0; j < ss; ++j)
                for (int i = 0; i < ss; ++i) {
                    const Vec2f st((x + (i + 0.5f) / ss) / w, (y + (j + 0.5f) / ss) / h);
                    sum += studio(kao::latlong_direction(st), key, fill);
                }
            sum /= float(ss * ss);
            pixels[size_t(y) * size_t(w) + size_t(x)] = Imf::Rgba(sum.x, sum.y, sum.z, 1.0f);
        }
    try {
        Imf::Header header(w, h);
        header.compression() = Imf::ZIP_COMPRESSION;
        Imf::addChromaticities(header, Imf::Chromaticities());  // Rec.709 primaries, D65: the working space
        Imf::RgbaOutputFile out(argv[1], header, Imf::WRITE_RGB);
        out.setFrameBuffer(pixels.data(), 1, size_t(w));
        out.writePixels(h);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "kao_make_environment: %s: %s\n", argv[1], e.what());
        return 1;
    }
    std::printf("%s\n", argv[1]);
    return 0;
}
