// Live Link Face CSV takes (Epic's ARKit face capture app): a header row
//   Timecode,BlendShapeCount,EyeBlinkLeft,...,TongueOut,HeadYaw,HeadPitch,HeadRoll,
//   LeftEyeYaw,LeftEyePitch,LeftEyeRoll,RightEyeYaw,RightEyePitch,RightEyeRoll
// (the 52 ARKit names with their first letter capitalised, in any order), then one row per
// sample: a timecode `HH:MM:SS:FF` or `HH:MM:SS:FF.fff` (`.fff` a fraction of a frame; `;` before
// the frames for drop-frame) at the take's frame rate, then numbers. Read into a CaptureTake
// whose times are seconds since midnight of that timecode and whose names are kao's
// (eyeBlinkLeft).
//
// Angles. Live Link Face writes the head's and eyes' rotations normalised, -1..1 for -180..180
// degrees: Unreal's ARKit face support, on which the app is built, divides each rotator angle by
// 180 (AppleARKitFaceMeshConversion's ToBlendShapeMap: "Map the -180..180 range to -1..1"), and
// recorded takes agree (eyes looking up by ARKit's EyeLookUp ~0.47 give EyePitch ~ -0.20, i.e.
// 37 degrees; with radians it would be 12). The same takes fix the signs of the eye curves: yaw
// is negative toward the subject's left (EyeLookOutLeft with EyeLookInRight), pitch positive
// down. kao turns them into its own convention (yaw toward the subject's left, pitch up):
// yaw_deg = -180 Yaw, pitch_deg = -180 Pitch, and, by the same flip Unreal gives yaw and roll,
// roll_deg = -180 Roll (not confirmed by a recorded take). The eyes' roll columns are read and
// not used (an eyeball has no visible roll).
#pragma once
#include "scene/capture_take.h"
#include "scene/frame_rate.h"
#include <string>

namespace kao {

// Reads the CSV at `path`, its timecodes counted at `rate`. Throws InputError(path,
// "line L, column C (Name)", what) for an unknown or repeated column name in the header (with
// the nearest expected name), a cell that is not a finite number, a bad timecode, a row with
// another number of cells than the header, a timecode not after the previous row's;
// InputError(path, "line 1", what) naming a column the header lacks; InputError(path, "", what)
// for a file that cannot be read or has no sample rows.
CaptureTake load_capture_take_csv(const std::string& path, const FrameRate& rate);

}  // namespace kao
