// The head model's files (scenes/head-model, vendored from the ICT Face Model Light, MIT): the GLB
// with the neutral head, its 100 identity modes and 53 expression shapes as morph targets
// (`meshes[0].extras.targetNames`), kao's landmark correspondence (kao-landmarks.json, made by
// tools/make-head-landmarks) and the chart of the model's vertices on kao's face layout
// (kao-chart.json, made by tools/make-head-chart). A missing or damaged file is an InputError
// naming it and the place in it.
#pragma once
#include "face/face_description.h"
#include "face/face_head.h"
#include "face/head_fit.h"
#include "face/head_model.h"
#include "face/outline.h"
#include "surface/spline_surface.h"
#include <memory>
#include <string>
#include <vector>

namespace kao {

// The folder of the model kao builds faces with: $KAO_HEAD_MODEL when set, else head-model in
// kao's data folder (base/data_paths).
std::string default_head_model_dir();

// Loads the model from `dir`; without `with_chart` the chart is left empty (for the tool that
// makes it).
HeadModel load_head_model(const std::string& dir, bool with_chart = true);

// The default model, loaded once per process on first use and shared (read-only).
std::shared_ptr<const HeadModel> shared_head_model();

// The fitted head of a reconstructed face (face/face_head: net, eyeballs, dental arch) with the
// shared model, fitted to its feature points and (unless the face file turns it off) its photos'
// outlines; a face the model cannot be fitted to is an InputError naming the face file. `fit`
// receives the fit; the photos' silhouettes are made from the photos unless given.
std::shared_ptr<const FaceHead> face_head(const FaceDescription& face, const PhotoReconstruction& rec,
                                          FittedHead* fit = nullptr, const PhotoSilhouette* front = nullptr,
                                          const PhotoSilhouette* side = nullptr);

// The chart as kao-chart.json holds it: per vertex [u, w], or null where kao's surface does not
// cover the vertex.
void write_head_chart(const std::string& path, const std::vector<Vec2d>& uw, const std::vector<char>& charted);

}  // namespace kao
