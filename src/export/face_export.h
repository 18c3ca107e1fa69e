// The face export [issue 7]: a shot's faces as one glTF 2.0 binary for review in any glTF viewer
// and for comparison in Blender. What goes in:
// - each face's skin, oral cavity and teeth as meshes, diced in the neutral pose for the shot's
//   camera at its first exported frame (the dicing rate in pixels), per-patch vertices with the
//   patch's (u, w) in a PatchAtlas as TEXCOORD_0;
// - one base-colour texture (sRGB PNG) per face: every patch's shader albedo baked into the atlas
//   (for the skin, the photo projection [S4.8]; teeth and cavity their own colours);
// - every expression the shot's faces use as a morph target named after it (POSITION and NORMAL
//   deltas: the mesh's vertices on the face rebuilt with that expression alone at weight 1 [S5.1]
//   minus the neutral ones), the names in the mesh's extras.targetNames (as Blender reads them);
// - the shot's expression weights at every exported frame as a LINEAR `weights` animation (the
//   first frame's also as the meshes' default weights, so a single frame shows its pose); glTF
//   blends targets linearly, kao rebuilds (jaw and lid rotations are not linear), so in-between
//   poses are close, not equal;
// - the eyeballs as UV spheres with their iris baked, each on a node at its centre turned by a
//   `rotation` animation as the shot's gaze and eye angles turn it, the camera as an animated
//   perspective camera node, distant and sphere lights
//   as KHR_lights_punctual (rect and environment lights have no glTF form and are left out).
// glTF is metres, +Y up, right-handed: kao's world units and axes as they are.
#pragma once
#include "io/decoded_photos.h"
#include "scene/shot.h"
#include "tessellate/mesh_vertices.h"
#include "tessellate/triangle_mesh.h"
#include <string>
#include <vector>

namespace kao {

struct FaceExportOptions {
    std::vector<int> frames;     // the animation's frames (empty: the shot's frames)
    double dicing_rate_px = 4;   // triangle edge length on the shot's film
    int texture_px = 2048;       // the baked atlas, per face
    int eye_rings = 24;          // latitude rings of an eyeball's UV sphere (twice as many segments)
};

// The export's surface geometry: what the glTF's meshes and morph targets are made of.
struct FaceExportGeometry {
    WorldSurfaces neutral;              // the faces alone (no other surfaces), neutral pose
    TriangleMesh mesh;                  // neutral.network diced
    std::vector<std::string> targets;   // morph target names, sorted
    std::vector<MeshVertices> on_target;  // the mesh's vertices on each target's rebuilt faces
};

// The shot without its other surfaces and props, every animated face posed by `weights` alone
// (no keys, speech or gaze): the faces' surfaces for one morph target (empty: neutral).
Shot posed_faces(const Shot& shot, const std::map<std::string, double>& weights);

FaceExportGeometry face_export_geometry(const Shot& shot, const FaceExportOptions& options);

struct FaceExportSummary {
    size_t triangles = 0, vertices = 0, morph_targets = 0, frames = 0;
};

// Writes the .glb to `path` (the caller makes it atomic).
// The faces' photos come from `photos` (those load_shot decoded for the head fit, read again).
FaceExportSummary write_face_gltf(const Shot& shot, const FaceExportOptions& options, const std::string& path,
                                  DecodedPhotos& photos);

}  // namespace kao
