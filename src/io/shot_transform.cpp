// A shot file's `transform` object read and checked (io/shot_transform.h).
#include "io/shot_transform.h"
#include "io/json_document.h"
#include <cmath>
#include <string>

namespace kao {

namespace {

Vec3d scale_factors(const JsonField& f) {
    const std::string expectation = "a non-zero number or [sx, sy, sz] of non-zero numbers";
    if (f.value().is_array())
        return f.triple(expectation, [](const JsonField& e) {
            const double s = e.number("a non-zero number");
            if (s == 0) e.expected("a non-zero number");
            return s;
        });
    const double s = f.number(expectation);
    if (s == 0) f.expected(expectation);
    return Vec3d(s, s, s);
}

// 16 numbers, row-major, Imath's row-vector convention (translation in elements 12..14).
Mat4d read_matrix(const JsonField& f) {
    f.expect_array("16 numbers (a row-major 4x4 matrix, Imath row-vector convention)", 16);
    Mat4d m;
    for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = f.at(size_t(i)).number("a number");
    if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0 || m[3][3] != 1)
        f.fail(
            "expected an affine matrix: elements 3, 7, 11, 15 must be 0, 0, 0, 1 (row-major, "
            "row vectors: translation goes in elements 12, 13, 14; is it column-major?)");
    if (std::abs(m.determinant()) < 1e-300) f.fail("expected an invertible matrix, got a singular one");
    return m;
}

}  // namespace

// Scale, then rotate (X, then Y, then Z: Imath's rotate), then translate.
Mat4d read_shot_transform(const JsonField& f) {
    f.expect_object({"translate", "rotate_deg", "scale", "matrix"},
                    "an object {translate, rotate_deg, scale} or {matrix}");
    if (f.has("matrix")) {
        for (const char* other : {"translate", "rotate_deg", "scale"})
            if (f.has(other))
                f.at(other).fail("expected either \"matrix\" or translate/rotate_deg/scale, not both");
        return read_matrix(f.at("matrix"));
    }
    Mat4d scale, rotate, translate;
    if (f.has("scale")) scale.setScale(scale_factors(f.at("scale")));
    if (f.has("rotate_deg"))
        rotate.rotate(f.at("rotate_deg").vec3("angles [x, y, z] in degrees") * (kPi / 180));
    if (f.has("translate")) translate.setTranslation(f.at("translate").vec3("an offset [x, y, z]"));
    return scale * rotate * translate;
}

}  // namespace kao
