// The face file's `texture` object [S4.8]: how the photos are projected back (face/photo_choice.h
// does the choosing). Every mistake is an InputError at its JSON pointer (exit code 2):
//   texture?: {
//     blend?: "normal" | "front" | "side"         per patch by its normal (default), or one photo
//     band_patches?: 1..12                       the blend band's half width in patches (3)
//     regions?: [                                overrides, a later one winning
//       {region: "neck" | "back_of_head" | "face", photo},                         a named box, or
//       {u?: [u0, u1], w?: [w0, w1], photo}       a box of the layout's parameters (each 0..1,
//                                                 default the whole range; u0 > u1 wraps through
//                                                 the back of the head, w0 < w1)
//     ]                                          photo: "front" | "side" | "blend" | "normal"
//   }
#pragma once
#include "face/face_parameters.h"
#include "io/json_document.h"

namespace kao {

TextureParameters read_face_texture(const JsonField& texture);

}  // namespace kao
