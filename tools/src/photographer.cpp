// The photographer of tools/photograph and tools/bench --expression-truth (photographer.h): views,
// Embree tracing through kao's RayScene, the jittered pixel samples, the landmarks' placement.
#include "photographer.h"
#include "base/error.h"
#include "io/json_document.h"
#include "render/ray_scene.h"
#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

namespace photographer {

namespace {

namespace fs = std::filesystem;
using kao::InputError;
using kao::Vec2d;
using kao::Vec2f;
using kao::Vec3d;
using kao::Vec3f;
using ordered_json = nlohmann::ordered_json;

constexpr float kBackground = 0.5f;  // flat neutral grey (sRGB-encoded), so the silhouette shows
constexpr int kStrata = 4;           // 4 x 4 jittered samples per pixel
constexpr double kMargin = 0.05;     // of the mesh's extent, on each side of the picture


// ---------------------------------------------------------------------------------------------
// Views: parallel projection onto the plane spanned by `right` and +Y; rays go along `forward`.

struct View {
    std::string name;
    Vec3d right, forward;
    int width = 0, height = 0;
    double s = 0;          // units per pixel
    double c = 0, cy = 0;  // origin_px: where the world origin projects
    double start = 0;      // depth along `forward` where the rays start, in front of the whole mesh

    Vec2d pixel_of(const Vec3d& p) const { return Vec2d(c + p.dot(right) / s, cy - p.y / s); }
    Vec3d ray_origin(double px, double py) const {
        return right * ((px - c) * s) + Vec3d(0, (cy - py) * s, 0) + forward * start;
    }
};

std::vector<Vec3d> corners(const Imath::Box3f& b) {
    std::vector<Vec3d> out;
    for (int i = 0; i < 8; ++i)
        out.emplace_back(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z);
    return out;
}

// The scale that fits the mesh's height (with the margin) into `height` pixels.
double units_per_pixel(const Imath::Box3f& b, int height, const std::string& head) {
    const double extent = double(b.max.y) - double(b.min.y);
    if (!(extent > 0)) throw InputError(head, "", "the mesh has no height (its Y extent is 0)");
    return extent * (1 + 2 * kMargin) / height;
}

View make_view(const std::string& name, const Vec3d& right, const Vec3d& forward, const Imath::Box3f& b,
               int height, double s) {
    View v{name, right, forward, 0, height, s, 0, 0, 0};
    double lo = INFINITY, hi = -INFINITY, near = INFINITY;
    for (const Vec3d& p : corners(b)) {
        lo = std::min(lo, p.dot(right));
        hi = std::max(hi, p.dot(right));
        near = std::min(near, p.dot(forward));
    }
    constexpr int kMaxWidth = 32768;
    const double width = std::ceil((hi - lo) * (1 + 2 * kMargin) / s);
    if (width > kMaxWidth)
        throw InputError("", "", "the " + name + " photo would be " + std::to_string((long long)width) +
                                     " pixels wide: the mesh is too flat for its height");
    v.width = std::max(1, int(width));
    v.c = v.width / 2.0 - (lo + hi) / (2 * s);
    v.cy = height / 2.0 + (double(b.min.y) + double(b.max.y)) / (2 * s);
    v.start = near - 0.01 * double((b.max - b.min).length()) - 1.0;
    return v;
}

// ---------------------------------------------------------------------------------------------
// Ray tracing the mesh with kao's Embree scene

kao::TriangleMesh to_triangle_mesh(const kao::TexturedMesh& m) {
    kao::TriangleMesh t;
    t.positions = m.positions;
    t.normals = m.normals;
    t.indices = m.indices;
    t.vertex_patch.assign(m.vertex_count(), 0);
    t.vertex_uw = m.texcoords;
    t.triangle_patch.assign(m.triangle_count(), 0);
    t.quad_start.assign(m.triangle_count(), 0);
    t.corner_uw.reserve(m.indices.size());
    for (uint32_t i : m.indices) t.corner_uw.push_back(m.texcoords[i]);  // texcoords per corner
    return t;
}

struct Hit {
    bool hit = false;
    float t = 0;
    Vec2f uv;  // the interpolated texture coordinate
};

Hit trace(const kao::RayScene& scene, const Vec3d& origin, const Vec3d& dir) {
    const kao::RayHit rh = scene.intersect(kao::Ray{Vec3f(origin), Vec3f(dir)});
    Hit h;
    if (!rh.found()) return h;
    h.hit = true;
    h.t = rh.t;
    h.uv = scene.shading_point(rh).uw;  // the mesh's texcoords, kept per corner as the patch (u, w)
    return h;
}

// A deterministic jitter in [0, 1) per pixel, stratum and axis (a counter hash).
float jitter(uint32_t x, uint32_t y, uint32_t k) {
    uint64_t h = (uint64_t(x) << 40) ^ (uint64_t(y) << 16) ^ k;
    h ^= h >> 33; h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33; h *= 0xc4ceb9fe1a85ec53ull;
    h ^= h >> 33;
    return float(h >> 40) * (1.0f / 16777216.0f);
}

// The texture's colour where the ray through image point (px, py) meets the mesh; unlit.
Vec3f sample(const kao::RayScene& scene, const Texture& tex, const View& v, double px, double py) {
    const Hit h = trace(scene, v.ray_origin(px, py), v.forward);
    return h.hit ? tex.lookup(h.uv) : Vec3f(kBackground);
}

Vec3f pixel_colour(const kao::RayScene& scene, const Texture& tex, const View& v, int x, int y) {
    Vec3f sum(0.0f);
    for (int j = 0; j < kStrata; ++j)
        for (int i = 0; i < kStrata; ++i) {
            const uint32_t k = uint32_t(2 * (j * kStrata + i));
            const double px = x + (i + jitter(uint32_t(x), uint32_t(y), k)) / kStrata;
            const double py = y + (j + jitter(uint32_t(x), uint32_t(y), k + 1)) / kStrata;
            sum += sample(scene, tex, v, px, py);
        }
    return sum / float(kStrata * kStrata);
}

std::vector<float> render(const kao::RayScene& scene, const Texture& tex, const View& v) {
    std::vector<float> rgb(size_t(v.width) * size_t(v.height) * 3);
    tbb::parallel_for(tbb::blocked_range<int>(0, v.height), [&](const tbb::blocked_range<int>& rows) {
        for (int y = rows.begin(); y != rows.end(); ++y)
            for (int x = 0; x < v.width; ++x) {
                const Vec3f c = pixel_colour(scene, tex, v, x, y);
                float* p = &rgb[3 * (size_t(y) * size_t(v.width) + size_t(x))];
                p[0] = c.x; p[1] = c.y; p[2] = c.z;
            }
    });
    return rgb;
}

// 8-bit PNG, the values as they are (already sRGB-encoded, see Texture).
void write_png(const std::string& path, const View& v, const std::vector<float>& rgb) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) throw kao::RenderError(path + ": cannot write a PNG: " + OIIO::geterror());
    OIIO::ImageSpec spec(v.width, v.height, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, rgb.data()) || !out->close())
        throw kao::RenderError(path + ": cannot write: " + out->geterror());
}

// ---------------------------------------------------------------------------------------------
// Landmarks: LANDMARKS.json's 3D points, placed on the photos that show them

// Whether the mesh is met clearly before the landmark on the ray from the camera toward it.
bool hidden(const kao::RayScene& scene, const View& v, const Vec3d& p, double tolerance) {
    const double depth = p.dot(v.forward) - v.start;
    const Hit h = trace(scene, p - v.forward * depth, v.forward);
    return h.hit && h.t < depth - tolerance;
}

void warn(const std::string& text) { std::cerr << "photograph: warning: " << text << std::endl; }

// The photo's points: every wanted landmark that is given, visible and inside the picture.
ordered_json photo_points(const kao::RayScene& scene, const View& v, const std::vector<Placed>& given,
                          const std::vector<std::string>& wanted, double tolerance, bool keep_hidden) {
    ordered_json points = ordered_json::object();
    std::string missing;
    for (const std::string& name : wanted) {
        const auto it = std::find_if(given.begin(), given.end(), [&](const Placed& p) { return p.landmark.name == name; });
        if (it == given.end()) {
            missing += " " + name;
            continue;
        }
        const Vec2d px = v.pixel_of(it->position);
        if (px.x < 0 || px.y < 0 || px.x >= v.width || px.y >= v.height)
            warn(v.name + " photo: " + name + " is outside the picture: skipped");
        else if (!hidden(scene, v, it->position, tolerance))
            points[name] = {px.x, px.y};
        else if (!keep_hidden)
            warn(v.name + " photo: " + name + " is hidden from the camera by the mesh: skipped");
        else {
            warn(v.name + " photo: " + name + " is hidden from the camera by the mesh: written at its projection");
            points[name] = {px.x, px.y};
        }
    }
    if (!missing.empty()) warn(v.name + " photo: not in the landmark file, skipped:" + missing);
    return points;
}

std::vector<std::string> wanted_on(bool front, kao::Side shown) {
    std::vector<std::string> out;
    for (const kao::Landmark& lm : kao::landmark_table()) {
        const bool on_side = lm.on_side && (lm.side == kao::Side::Medial || lm.side == shown);
        if (front ? lm.on_front : on_side) out.push_back(lm.name);
    }
    return out;
}

ordered_json photo_json(const std::string& image, const View& v, const ordered_json& points,
                        const std::string& shows) {
    ordered_json j;
    j["image"] = image;
    j["color_space"] = "sRGB";
    if (!shows.empty()) j["shows"] = shows;
    j["calibration"] = {{"units_per_pixel", v.s}, {"origin_px", {v.c, v.cy}}};
    j["points"] = points;
    return j;
}

void write_text(const fs::path& path, const std::string& text) {
    std::ofstream f(path);
    f << text;
    f.close();
    if (!f) throw kao::RenderError(path.string() + ": cannot write");
}

// ---------------------------------------------------------------------------------------------

}  // namespace

Texture load_texture(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw InputError(path, "", "cannot read the texture: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    const int channels = spec.nchannels;
    std::vector<float> pixels(size_t(spec.width) * size_t(spec.height) * size_t(channels));
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels.data()))
        throw InputError(path, "", "cannot read the texture: " + in->geterror());
    Texture t{spec.width, spec.height, {}};
    t.rgb.reserve(size_t(t.width) * size_t(t.height) * 3);
    for (size_t i = 0; i < pixels.size(); i += size_t(channels))
        for (int c = 0; c < 3; ++c) t.rgb.push_back(pixels[i + size_t(channels >= 3 ? c : 0)]);
    return t;
}

Texture plain_texture(const Vec3f& srgb) { return Texture{1, 1, {srgb.x, srgb.y, srgb.z}}; }

// In the landmark table's order; an unknown name is an InputError at its pointer.
std::vector<Placed> load_landmarks(const std::string& path) {
    const kao::JsonDocument doc = kao::load_json_file(path, "landmark file");
    const kao::JsonField root = doc.root();
    if (!root.value().is_object()) root.expected("an object of landmarks {\"prn\": [x, y, z], ...}");
    std::map<std::string, Vec3d> given;
    for (const auto& item : root.value().items()) {
        const kao::JsonField f = root.at(item.key());
        if (!kao::find_landmark(item.key()))
            f.fail("unknown landmark \"" + item.key() + "\": expected a name of the landmark table "
                   "(src/face/landmarks.cpp), e.g. prn, sn, ex_l, ex_r");
        given[item.key()] = f.vec3("[x, y, z]: a point in the mesh's frame");
    }
    std::vector<Placed> out;
    for (const kao::Landmark& lm : kao::landmark_table())
        if (given.count(lm.name)) out.push_back({lm, given[lm.name]});
    return out;
}

void photograph(const kao::TexturedMesh& mesh, const std::string& head, const std::string& name, const Texture& texture,
                const std::vector<Placed>& given, const std::string& out, const Settings& o) {
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw InputError("--out", "", "cannot create the folder \"" + out + "\": " + ec.message());

    const Imath::Box3f bounds = mesh.bounds();
    const double s = units_per_pixel(bounds, o.size, head);
    const bool right = o.side == "right";
    const View front = make_view("front", Vec3d(1, 0, 0), Vec3d(0, 0, -1), bounds, o.size, s);
    const View side = right ? make_view("side", Vec3d(0, 0, 1), Vec3d(1, 0, 0), bounds, o.size, s)
                            : make_view("side", Vec3d(0, 0, -1), Vec3d(-1, 0, 0), bounds, o.size, s);

    const kao::RayDevice device;
    const kao::RayScene scene(device, to_triangle_mesh(mesh), {0});
    const double tolerance = 0.005 * double((bounds.max - bounds.min).length());
    const kao::Side shown = right ? kao::Side::Right : kao::Side::Left;
    ordered_json photos;
    photos["front"] = photo_json("front.png", front, photo_points(scene, front, given, wanted_on(true, shown), tolerance, o.keep_hidden), "");
    photos["side"] = photo_json("side.png", side, photo_points(scene, side, given, wanted_on(false, shown), tolerance, o.keep_hidden), o.side);

    write_png((fs::path(out) / "front.png").string(), front, render(scene, texture, front));
    write_png((fs::path(out) / "side.png").string(), side, render(scene, texture, side));
    ordered_json face;
    face["kao_face"] = 1;
    face["name"] = name;
    face["photos"] = photos;
    write_text(fs::path(out) / "face.json", face.dump(2) + "\n");
}

}  // namespace photographer
