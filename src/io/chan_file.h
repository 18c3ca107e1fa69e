// Nuke .chan camera files: one line per frame of whitespace-separated numbers
// `frame tx ty tz rx ry rz [vfov_deg]` (translation in world units, rotation in degrees, the
// vertical field of view in degrees as Nuke's Camera export writes it). Lines that are empty or
// start with '#' are skipped.
#pragma once
#include "base/math.h"
#include <string>
#include <vector>

namespace kao {

struct ChanSample {
    double frame = 0;
    Vec3d translate{0, 0, 0};
    Vec3d rotate_deg{0, 0, 0};  // Euler angles; the file does not say their order (kao: ZXY)
    double vfov_deg = 0;        // 0 when the file has no eighth column
    int line = 0;               // 1-based, for messages
};

struct ChanFile {
    std::vector<ChanSample> samples;  // frames strictly increasing, at least one
    bool has_vfov = false;            // every line has the eighth column
};

// Reads the file at `path`. Throws InputError(path, "line N", what) for a line with another number
// of columns than 7 or 8 (or than the first line), a column that is not a finite number, a frame
// not after the previous line's, a vfov outside (0, 180); InputError(path, "", what) for a file
// that cannot be read or has no lines.
ChanFile load_chan_file(const std::string& path);

}  // namespace kao
