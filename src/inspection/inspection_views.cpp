// Inspection views: a look-at camera four frame sizes away, one distant light; the face bound
// and rendered through the shot binding.
#include "inspection/inspection_views.h"
#include "batch/shot_binding.h"
#include "image/film_crop.h"
#include "render/frame_renderer.h"
#include "shaders/skin.h"
#include "shaders/zebra.h"

namespace kao {

Vec3d points_centre(const FaceSurface& s) {
    Vec3d centre(0.0);
    for (const FeatureFit& f : s.fits) centre += f.on_surface / double(s.fits.size());
    return centre;
}

Vec3d face_centre(const FaceSurface& s) {
    return (s.fit("zy_l")->on_surface + s.fit("zy_r")->on_surface + s.fit("prn")->on_surface * 2.0) / 4.0;
}

double head_height(const FaceSurface& s) { return (s.fit("v")->on_surface - s.fit("me")->on_surface).length(); }

Shot view_shot(const FaceInstance& face, const FaceSurface& s, const Vec3d& centre, const Vec3d& dir, double height) {
    return view_shot(face, head_height(s), centre, dir, height);
}

Shot view_shot(const FaceInstance& face, double head, const Vec3d& centre, const Vec3d& dir, double height) {
    Shot shot;
    shot.path = face.description().path;
    shot.format = Format{640, 640, 1.0};
    shot.settings.samples = 4;
    const double size = head * height;
    CameraKey key;
    key.position = centre + dir.normalized() * (size * 4.0);
    key.look_at = centre;
    key.focal_mm = 36.0 * 4.0;  // at 4 frame sizes away, `size` fills the frame
    shot.camera = CameraPath({key}, CameraPath::Aim::LookAt, 36, 36);
    shot.lights.distant = {DistantLight{}};
    shot.lights.distant[0].direction = dir.normalized() + Vec3d(0.2, 0.5, 0.0);
    return shot;
}

Image film_image(const Film& frame, const Vec3f& bg) {
    const Film film = crop_to_display(frame);
    Image img{film.width, film.height, std::vector<float>(film.pixels() * 3)};
    for (size_t i = 0; i < film.pixels(); ++i) {
        const float* p = &film.rgba[4 * i];
        for (int c = 0; c < 3; ++c) img.rgb[3 * i + size_t(c)] = p[c] + (1 - p[3]) * bg[c];
    }
    return img;
}

Shot face_view_shot(Shot view, const FaceInstance& face, std::shared_ptr<const FaceSurface> s, SkinShading skin) {
    view.faces = {face};
    view.faces[0].shown = std::move(s);  // the very surface inspected
    view.faces[0].skin = skin;
    return view;
}

Image render_face_view(Shot view, const FaceInstance& face, const FaceSurface& s, SkinShading skin,
                       DecodedPhotos& photos, std::shared_ptr<const PhotoProjection> projection) {
    const Shot shot = face_view_shot(std::move(view), face, std::make_shared<const FaceSurface>(s), skin);
    ShotBinding bound = bind_shot(shot, photos);
    if (projection)
        bound.shaders.owned[face_slot(shot, 0, FacePart::Skin)] =
            std::make_unique<SkinShader>(projection, SkinShader::Mode::Photo);
    return film_image(bound.renderer()->render(1).film);
}

Image render_face_view(const Shot& shot, DecodedPhotos& photos) {
    return film_image(bind_shot(shot, photos).renderer()->render(shot.frame_start).film);
}

Film render_zebra_view(Shot view, const FaceInstance& face, std::vector<BiquarticPatch> patches) {
    view.surfaces = {Surface{"face", std::move(patches), face.transform, {}}};
    const ZebraShader zebra;
    const FrameRenderer renderer(view, {&zebra}, {});
    return renderer.render(1).film;
}

Film render_zebra_view(Shot view, PropMesh mesh) {
    Prop prop;
    prop.file = "mesh";
    mesh.triangle_material.assign(mesh.triangle_count(), 0);
    prop.mesh = std::move(mesh);
    prop.materials = {PropMaterial{}};
    view.props = {std::move(prop)};
    const ZebraShader zebra;
    const FrameRenderer renderer(view, {&zebra}, {});
    return renderer.render(1).film;
}

}  // namespace kao
