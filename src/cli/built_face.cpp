// BuiltFace: the face file's path to a neutral surface.
#include "cli/built_face.h"
#include "face/neutral_input.h"
#include "io/face_file.h"
#include "io/head_model_file.h"
#include <chrono>

namespace kao {

BuiltFace build_face(const std::string& face_path, DecodedPhotos& photos, bool snap_outline, bool head_model) {
    const auto t0 = std::chrono::steady_clock::now();
    BuiltFace b;
    b.face = load_face_file(face_path);
    b.rec = reconstruct_points(b.face.photos, b.face.path);
    const FacePhotos& ph = b.face.photos;
    b.front_silhouette = photos.silhouette(ph.front);
    b.side_silhouette = photos.silhouette(ph.side);
    std::shared_ptr<const FaceHead> head;
    if (head_model) {
        head = face_head(b.face, b.rec, &b.head_fit, b.front_silhouette.get(), b.side_silhouette.get());
        b.rec.warnings.insert(b.rec.warnings.end(), b.head_fit.warnings.begin(), b.head_fit.warnings.end());
    }
    b.input = neutral_input(b.face, b.rec, std::move(head));
    if (snap_outline) {
        b.input.front_silhouette = b.front_silhouette.get();
        b.input.side_silhouette = b.side_silhouette.get();
        b.input.mapping = b.rec.mapping;
        b.input.shows = ph.shows;
    }
    b.surface = build_face_surface(b.input);
    b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return b;
}

FaceInstance face_instance(const BuiltFace& b) {
    FaceInstance f;
    f.id = b.face.name;
    f.description = b.face;
    f.reconstruction = b.rec;
    f.head = b.input.head;
    return f;
}

}  // namespace kao
