// The EXR writer: one finished Film as a scanline OpenEXR file for compositing: R, G, B, A half and
// every AOV the film holds as FLOAT channels (io/aov_channels.h names them), over the film's data
// window (the display window plus overscan), with the camera, frame rate, timecode, colour space
// and provenance in the header. Under DWAA/DWAB the AOVs go into a second, ZIP-compressed part
// (see exr_writer.cpp for why).
#pragma once
#include "base/math.h"
#include "image/film.h"
#include "scene/exr_compression.h"
#include "scene/frame_rate.h"
#include "scene/timecode.h"
#include <map>
#include <optional>
#include <string>

namespace kao {

// Header metadata. The matrices follow OpenEXR's documented conventions (ImfStandardAttributes.h
// in OpenEXR 3.1: "the same as in Pixar's RenderMan"), with Imath row vectors (p * M):
//
// worldToCamera: world -> camera space. Camera space is LEFT-handed: origin at the camera, +x
//   right and +y up in the image, +z the viewing direction (objects in front have positive z).
//   kao's CameraState looks down -Z (right-handed), so fill it with
//   camera.world_to_camera() * scale(1, 1, -1).
// worldToNDC: world -> Normalized Device Coordinates, "multiply the 3D point by the worldToNDC
//   matrix and discard the z coordinate" (homogeneous: divide by w, as Imath multVecMatrix does).
//   NDC is 2D over the image plane, +x right and +y DOWN; (0, 0) is the upper-left and (1, 1) the
//   lower-right corner of the display window. For kao's horizontal-fit film camera (focal f and
//   horizontal filmback W in mm, display aspect a = width * pixel_aspect / height) that is
//   worldToNDC = worldToCamera (left-handed, above) * P with
//       P = [ f/W   0      0  0 ]     so x_ndc = 0.5 + (f/W)     * x/z
//           [ 0    -f*a/W  0  0 ]        y_ndc = 0.5 - (f*a/W)   * y/z
//           [ 0.5   0.5    0  1 ]        (w = z; the third column is free: z is discarded)
//           [ 0     0      1  0 ]
struct ExrMetadata {
    FrameRate rate;                              // framesPerSecond, exact
    Mat4d world_to_camera;                       // worldToCamera (written as M44f)
    Mat4d world_to_ndc;                          // worldToNDC (written as M44f)
    double pixel_aspect = 1;                     // pixelAspectRatio: pixel width / pixel height
    std::string software;                        // "software" string attribute (not an OpenEXR standard one)
    std::map<std::string, std::string> strings;  // more string attributes, e.g. "kao/shotFile"
    std::map<std::string, double> numbers;       // more attributes written as floats, e.g. "kao/samples"
    // The working space whose primaries and white go into `chromaticities` ("Linear Rec.709",
    // "ACES2065-1" or "CIE-XYZ-D65"); another space's are not known, and are not written.
    std::string working_space = "Linear Rec.709";
    std::optional<Timecode> timecode;  // timeCode (SMPTE), when the shot gives one
    double overscan_percent = 0;       // kao/overscanPercent: the shot's overscan, per side
};

// A compression by its lower-case name (none rle zips zip piz pxr24 b44 b44a dwaa dwab; any case
// accepted). `source` names where the name came from, for the InputError listing the choices.
ExrCompression parse_exr_compression(const std::string& name, const std::string& source);
std::string exr_compression_name(ExrCompression c);

// Whether `c` compresses some channels lossily by their names (DWAA, DWAB): the AOVs then get their
// own lossless part.
bool exr_compression_is_dwa(ExrCompression c);

// Writes the film to `path`: every AOV buffer that is not empty, Z included (an empty depth buffer
// writes no Z). On failure removes what it wrote and throws RenderError with the path and
// OpenEXR's message (also for a film whose buffers do not match its size). Frames reach their
// final paths through batch::write_atomically (temporary file, fsync, rename).
void write_exr(const std::string& path, const Film& film, const ExrMetadata& meta, ExrCompression c);

// How many threads OpenEXR compresses scanline blocks with (its process-wide pool; 0: none). The
// render's threads are idle while a frame is written, so a batch gives it the same count.
void set_exr_threads(int threads);

}  // namespace kao
