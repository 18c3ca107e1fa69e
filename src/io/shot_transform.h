// A shot file's `transform` object (io/shot_file.h lists the format): a surface's, a face's or a
// prop's placement in the world. Its own file so that the shot file and the sections it reads
// (io/prop_file) share it without including each other.
#pragma once
#include "base/math.h"

namespace kao {

class JsonField;

// {translate, rotate_deg, scale}: scale, then rotate (X, then Y, then Z: Imath's rotate), then
// translate; or {matrix: 16 numbers}, row-major in Imath's row-vector convention, affine and
// invertible. A mistake is an InputError at the field's JSON pointer.
Mat4d read_shot_transform(const JsonField& f);

}  // namespace kao
