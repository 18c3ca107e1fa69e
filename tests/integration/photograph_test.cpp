// End to end through kao_photograph: a textured cube (turned 45 degrees about Y, so the front and
// the side camera both see its front-right face) photographed; the PNGs' sizes, face.json's points,
// their reprojection through the calibration, the photo's colour at each landmark, hidden and
// unknown landmarks.
#include <OpenImageIO/imageio.h>
#include "support/run_tool.h"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Vec3 = std::array<double, 3>;

kao::test::ToolRun run_photograph(const std::string& args, const fs::path& dir) {
    return kao::test::run_tool(KAO_PHOTOGRAPH_BINARY, args, dir);
}


// ---------------------------------------------------------------------------------------------
// The scene: a cube [-1, 1]^3, rotated 45 degrees about Y, then moved by kShift. Its six faces map
// to six regions (2 x 2 cells each) of a texture of 8 x 4 cells, each cell its own colour.

constexpr int kTexW = 128, kTexH = 64, kCell = 16;
const double kTurn = M_PI / 4;
const Vec3 kShift = {0.3, 0.2, -0.1};

struct Face {
    Vec3 n, a, b;  // normal and the face's axes, a x b = n
};
const Face kFaces[6] = {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
                        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
enum { kPlusZ, kMinusZ, kPlusX, kMinusX };

std::array<uint8_t, 3> cell_colour(int cx, int cy) {
    return {uint8_t(cx * 32 + 16), uint8_t(cy * 64 + 32), uint8_t((cx + cy) % 2 ? 220 : 20)};
}

// Face f's point at (a, b) in [-1, 1]^2, before the node transform; its texture coordinate.
Vec3 face_point(int f, double a, double b) {
    const Face& k = kFaces[f];
    return {k.n[0] + a * k.a[0] + b * k.b[0], k.n[1] + a * k.a[1] + b * k.b[1], k.n[2] + a * k.a[2] + b * k.b[2]};
}
std::array<float, 2> face_uv(int f, double a, double b) {
    const double u0 = (f % 4) * 0.25, v0 = 1.0 - (f / 4 + 1) * 0.5;  // region f's lower-left corner
    return {float(u0 + (a + 1) / 2 * 0.25), float(v0 + (b + 1) / 2 * 0.5)};
}

// What the node transform does: rotate about Y, then translate.
Vec3 to_world(const Vec3& p) {
    const double c = std::cos(kTurn), s = std::sin(kTurn);
    return {c * p[0] + s * p[2] + kShift[0], p[1] + kShift[1], -s * p[0] + c * p[2] + kShift[2]};
}

// The texture's colour at a face point, read with v bottom-up: row = (1 - v) * height.
std::array<uint8_t, 3> expected_colour(int f, double a, double b) {
    const std::array<float, 2> uv = face_uv(f, a, b);
    return cell_colour(int(uv[0] * kTexW) / kCell, int((1 - uv[1]) * kTexH) / kCell);
}

void write_texture(const fs::path& path) {
    std::vector<uint8_t> px;
    for (int y = 0; y < kTexH; ++y)
        for (int x = 0; x < kTexW; ++x)
            for (uint8_t c : cell_colour(x / kCell, y / kCell)) px.push_back(c);
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(path.string(), OIIO::ImageSpec(kTexW, kTexH, 3, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, px.data()));
    out->close();
}

void append_bytes(std::vector<unsigned char>& bin, const void* p, size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    bin.insert(bin.end(), b, b + n);
}

// The cube as a GLB: float positions and texcoords, uint16 indices, one node with the transform.
void write_cube_glb(const fs::path& path) {
    std::vector<float> pos, uv;
    std::vector<uint16_t> idx;
    for (int f = 0; f < 6; ++f) {
        const uint16_t base = uint16_t(pos.size() / 3);
        const int corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const auto& ab : corners) {
            for (double c : face_point(f, ab[0], ab[1])) pos.push_back(float(c));
            for (float c : face_uv(f, ab[0], ab[1])) uv.push_back(c);
        }
        for (int k : {0, 1, 2, 0, 2, 3}) idx.push_back(uint16_t(base + k));
    }
    std::vector<unsigned char> bin;
    append_bytes(bin, pos.data(), pos.size() * 4);
    append_bytes(bin, uv.data(), uv.size() * 4);
    append_bytes(bin, idx.data(), idx.size() * 2);
    while (bin.size() % 4) bin.push_back(0);
    const size_t n = pos.size() / 3, uv_at = pos.size() * 4, idx_at = uv_at + uv.size() * 4;
    const double h = std::sin(kTurn / 2), w = std::cos(kTurn / 2);
    const json doc = {
        {"asset", {{"version", "2.0"}}},
        {"buffers", json::array({{{"byteLength", bin.size()}}})},
        {"bufferViews", json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", uv_at}},
                                     {{"buffer", 0}, {"byteOffset", uv_at}, {"byteLength", idx_at - uv_at}},
                                     {{"buffer", 0}, {"byteOffset", idx_at}, {"byteLength", idx.size() * 2}}})},
        {"accessors", json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", n}, {"type", "VEC3"}},
                                   {{"bufferView", 1}, {"componentType", 5126}, {"count", n}, {"type", "VEC2"}},
                                   {{"bufferView", 2}, {"componentType", 5123}, {"count", idx.size()}, {"type", "SCALAR"}}})},
        {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}},
                                                              {"indices", 2}}})}}})},
        {"nodes", json::array({{{"mesh", 0}, {"rotation", {0, h, 0, w}}, {"translation", {kShift[0], kShift[1], kShift[2]}}}})},
        {"scenes", json::array({{{"nodes", {0}}}})},
        {"scene", 0}};
    std::string text = doc.dump();
    while (text.size() % 4) text += ' ';
    std::vector<unsigned char> glb;
    auto u32 = [&glb](uint32_t v) { append_bytes(glb, &v, 4); };  // little-endian hosts
    u32(0x46546C67u);  // "glTF"
    u32(2);
    u32(uint32_t(28 + text.size() + bin.size()));
    u32(uint32_t(text.size()));
    u32(0x4E4F534Au);
    append_bytes(glb, text.data(), text.size());
    u32(uint32_t(bin.size()));
    u32(0x004E4942u);
    append_bytes(glb, bin.data(), bin.size());
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(glb.data()), std::streamsize(glb.size()));
}

// The landmarks: where on which face each one is.
struct Mark {
    int face;
    double a, b;
};
const std::map<std::string, Mark> kMarks = {
    {"ex_r", {kMinusX, 0.5, 0.5}},    // front-right face: both cameras see it
    {"sn", {kMinusX, -0.5, -0.5}},    // front-right face
    {"ex_l", {kPlusZ, -0.5, 0.5}},    // front-left face: the front camera only (and the left side)
    {"se", {kMinusZ, 0.5, -0.5}},     // back-right face: the right side only (se is not on the front)
    {"n", {kPlusX, 0.5, 0.5}},        // back-left face: hidden from the front and the right side
};

Vec3 mark_position(const Mark& m) { return to_world(face_point(m.face, m.a, m.b)); }

void write_landmarks(const fs::path& path, const std::map<std::string, Mark>& marks) {
    json j = json::object();
    for (const auto& [name, m] : marks) {
        const Vec3 p = mark_position(m);
        j[name] = {p[0], p[1], p[2]};
    }
    std::ofstream(path) << j.dump();
}

struct Photo {
    int width = 0, height = 0;
    std::vector<uint8_t> rgb;
    std::array<int, 3> at(int x, int y) const {
        const uint8_t* p = &rgb[3 * (size_t(y) * size_t(width) + size_t(x))];
        return {p[0], p[1], p[2]};
    }
};

Photo read_photo(const fs::path& path) {
    Photo p;
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) return p;
    p.width = in->spec().width;
    p.height = in->spec().height;
    p.rgb.resize(size_t(p.width) * size_t(p.height) * 3);
    in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, p.rgb.data());
    return p;
}

// A point of face.json against its landmark: within half a pixel through the calibration, and
// the photo's colour at its pixel is the texture's there. `axis` 0 (front: X) or 2 (side: Z);
// `sign` -1 for a side photo showing the left.
void check_point(const json& photo, const Photo& img, const std::string& name, int axis, double sign) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(photo["points"].contains(name));
    const double s = photo["calibration"]["units_per_pixel"], c = photo["calibration"]["origin_px"][0],
                 cy = photo["calibration"]["origin_px"][1];
    const double x = photo["points"][name][0], y = photo["points"][name][1];
    const Mark& m = kMarks.at(name);
    const Vec3 p = mark_position(m);
    EXPECT_NEAR(sign * (x - c) * s, p[size_t(axis)], 0.5 * s);
    EXPECT_NEAR((cy - y) * s, p[1], 0.5 * s);
    const std::array<uint8_t, 3> want = expected_colour(m.face, m.a, m.b);
    const std::array<int, 3> got = img.at(int(x), int(y));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[size_t(k)], want[size_t(k)], 1) << "channel " << k;
}

std::string common_args(const kao::test::ScratchDir& dir) {
    return (dir / "cube.glb").string() + " --texture " + (dir / "tex.png").string() + " --landmarks " +
           (dir / "lm.json").string() + " --out " + (dir / "photos").string() + " --size 96";
}

void make_inputs(const kao::test::ScratchDir& dir) {
    write_cube_glb(dir / "cube.glb");
    write_texture(dir / "tex.png");
    write_landmarks(dir / "lm.json", kMarks);
}

TEST(Photograph, FrontAndRightSidePhotosWithReprojectingPoints) {
    const kao::test::ScratchDir dir("right");
    make_inputs(dir);
    const kao::test::ToolRun r = run_photograph(common_args(dir), dir.path);
    ASSERT_EQ(r.code, 0) << r.err;
    const Photo front = read_photo(dir / "photos/front.png"), side = read_photo(dir / "photos/side.png");
    ASSERT_EQ(front.height, 96);
    ASSERT_EQ(side.height, 96);
    EXPECT_NEAR(front.width, 96 * std::sqrt(2.0), 1.0);  // the turned cube is 2 sqrt 2 wide, 2 high
    EXPECT_NEAR(side.width, 96 * std::sqrt(2.0), 1.0);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(front.at(0, 0)[size_t(k)], 127.5, 1);  // grey background

    const json face = json::parse(kao::test::slurp(dir / "photos/face.json"));
    EXPECT_EQ(face["kao_face"], 1);
    EXPECT_EQ(face["name"], "cube");
    const json& f = face["photos"]["front"];
    const json& s = face["photos"]["side"];
    EXPECT_EQ(f["image"], "front.png");
    EXPECT_EQ(s["image"], "side.png");
    EXPECT_EQ(s["color_space"], "sRGB");
    EXPECT_EQ(s["shows"], "right");
    EXPECT_EQ(f["calibration"]["units_per_pixel"], s["calibration"]["units_per_pixel"]);
    EXPECT_EQ(f["calibration"]["origin_px"][1], s["calibration"]["origin_px"][1]);  // y' = y

    EXPECT_EQ(f["points"].size(), 3u) << f["points"].dump();
    for (const char* name : {"ex_r", "sn", "ex_l"}) check_point(f, front, name, 0, 1);
    EXPECT_EQ(s["points"].size(), 3u) << s["points"].dump();
    for (const char* name : {"ex_r", "sn", "se"}) check_point(s, side, name, 2, 1);
    EXPECT_NE(r.err.find("front photo: n is hidden"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("side photo: n is hidden"), std::string::npos) << r.err;
}

TEST(Photograph, LeftSidePhotoMirrorsDepth) {
    const kao::test::ScratchDir dir("left");
    make_inputs(dir);
    const kao::test::ToolRun r = run_photograph(common_args(dir) + " --side left", dir.path);
    ASSERT_EQ(r.code, 0) << r.err;
    const json face = json::parse(kao::test::slurp(dir / "photos/face.json"));
    const json& s = face["photos"]["side"];
    EXPECT_EQ(s["shows"], "left");
    const Photo side = read_photo(dir / "photos/side.png");
    for (const char* name : {"ex_l", "n"}) check_point(s, side, name, 2, -1);
    EXPECT_FALSE(s["points"].contains("ex_r"));
    EXPECT_FALSE(s["points"].contains("se"));  // on the back-right face
    EXPECT_NE(r.err.find("side photo: se is hidden"), std::string::npos) << r.err;
}

TEST(Photograph, AnUnknownLandmarkIsBadInput) {
    const kao::test::ScratchDir dir("unknown");
    make_inputs(dir);
    std::ofstream(dir / "lm.json") << R"({"prn": [0, 0, 1], "prm": [0, 0, 1]})";
    const kao::test::ToolRun r = run_photograph(common_args(dir), dir.path);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("/prm: unknown landmark \"prm\""), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "photos/front.png"));
}

}  // namespace
