// The face file's texture object: the blend rule, the band and the region overrides.
#include "io/face_texture.h"
#include "face/photo_regions.h"
#include <string>
#include <tuple>
#include <vector>

namespace kao {

namespace {

const std::vector<std::string> kPhotoNames = {"front", "side", "blend", "normal"};

std::string quoted_list(const std::vector<std::string>& names) {
    std::string out;
    for (size_t k = 0; k < names.size(); ++k)
        out += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + ("\"" + names[k] + "\"");
    return out;
}

// One of `names`, with "did you mean" for a near miss.
size_t read_choice(const JsonField& f, const std::vector<std::string>& names) {
    const std::string v = f.string(quoted_list(names));
    for (size_t k = 0; k < names.size(); ++k)
        if (v == names[k]) return k;
    const std::string near = closest_name(v, names);
    f.fail("expected " + quoted_list(names) + ", got \"" + v + "\"" + (near.empty() ? "" : " (did you mean \"" + near + "\"?)"));
}

// A parameter range [lo, hi] within [0, 1].
std::pair<double, double> read_range(const JsonField& f, const char* what) {
    const std::string expectation = std::string("a range [") + what + "0, " + what + "1] of numbers from 0 to 1";
    f.expect_array(expectation, 2);
    return {f.at(size_t(0)).number_in(0, 1, "a number from 0 to 1"), f.at(size_t(1)).number_in(0, 1, "a number from 0 to 1")};
}

PhotoRegion read_region(const JsonField& r) {
    r.expect_object({"region", "u", "w", "photo"}, "a region {region, photo} or {u, w, photo}");
    PhotoRegion out;
    if (r.has("region")) {
        if (r.has("u") || r.has("w")) r.fail("a region is named or given by u and w, not both");
        const std::vector<std::string> names = photo_region_names();
        out = *named_photo_region(names[read_choice(r.at("region"), names)]);
    } else {
        if (r.has("u")) {
            std::tie(out.u0, out.u1) = read_range(r.at("u"), "u");
            if (out.u0 == out.u1) r.at("u").expected("two different values of u (u0 > u1 wraps through the back)");
        }
        if (r.has("w")) {
            std::tie(out.w0, out.w1) = read_range(r.at("w"), "w");
            if (out.w0 >= out.w1) r.at("w").expected("w0 < w1 (0 the crown, 1 the neck's end)");
        }
    }
    const size_t photo = read_choice(r.required("photo", "the region's photo " + quoted_list(kPhotoNames)), kPhotoNames);
    if (photo < 3) out.photo = PhotoSource(photo);  // in kPhotoNames' order; "normal": by the normal
    return out;
}

}  // namespace

TextureParameters read_face_texture(const JsonField& t) {
    t.expect_object({"blend", "band_patches", "regions"}, "the texture choices {blend, band_patches, regions}");
    TextureParameters p;
    if (t.has("blend")) p.blend = PhotoBlend(read_choice(t.at("blend"), {"normal", "front", "side"}));
    if (t.has("band_patches")) p.band_patches = t.at("band_patches").integer_in(1, 12, "a whole number of patches from 1 to 12");
    if (t.has("regions")) {
        const JsonField list = t.at("regions");
        const size_t n = list.expect_array("a list of regions");
        for (size_t k = 0; k < n; ++k) p.regions.push_back(read_region(list.at(k)));
    }
    return p;
}

}  // namespace kao
