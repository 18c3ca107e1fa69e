#!/usr/bin/python3
"""tests/fuzz/seeds/make_seeds.py: writes the hand-made seed inputs of the readers that scenes/ has
no file for (tools/fuzz also seeds each reader from scenes/ and tests/): a .chan camera, a Live Link
CSV take, glTF files (a camera with an animation, a textured prop, a morph-target take) as text
and as GLB, a small JPEG and PNG, a 16x9 EXR frame (oiiotool) and a short expression cut from the
ARKit library's jawOpen (the library's own files are 124 KB each: slow to mutate), and shots
without faces (a face is built, 40 s under the sanitizers) that name these seeds as the fuzzer's
scratch scenes/ holds them, under scenes/fuzz/ (tests/support/fuzz_readers.cpp). Run from
anywhere; it writes beside itself. Needs python3-pil and openimageio-tools."""
import base64, io, json, os, struct, subprocess, tempfile
from PIL import Image

here = os.path.dirname(os.path.abspath(__file__))


def put(folder, name, data):
    os.makedirs(os.path.join(here, folder), exist_ok=True)
    with open(os.path.join(here, folder, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


# .chan: frame tx ty tz rx ry rz [vfov]
put("chan", "dolly.chan", "".join(f"{f} {0.01 * f:.3f} 1.6 3.0 -2.0 {0.5 * f:.2f} 0.0 28.0\n" for f in range(1, 6)))
put("chan", "no-vfov.chan", "# frame tx ty tz rx ry rz\n1 0 1.6 3 0 0 0\n2 0 1.6 2.9 0 1 0\n")

# Live Link Face CSV: Timecode, BlendShapeCount, 52 curves, head and eye angles.
curves = ["EyeBlinkLeft", "EyeLookDownLeft", "EyeLookInLeft", "EyeLookOutLeft", "EyeLookUpLeft", "EyeSquintLeft",
          "EyeWideLeft", "EyeBlinkRight", "EyeLookDownRight", "EyeLookInRight", "EyeLookOutRight", "EyeLookUpRight",
          "EyeSquintRight", "EyeWideRight", "JawForward", "JawRight", "JawLeft", "JawOpen", "MouthClose",
          "MouthFunnel", "MouthPucker", "MouthRight", "MouthLeft", "MouthSmileLeft", "MouthSmileRight",
          "MouthFrownLeft", "MouthFrownRight", "MouthDimpleLeft", "MouthDimpleRight", "MouthStretchLeft",
          "MouthStretchRight", "MouthRollLower", "MouthRollUpper", "MouthShrugLower", "MouthShrugUpper",
          "MouthPressLeft", "MouthPressRight", "MouthLowerDownLeft", "MouthLowerDownRight", "MouthUpperUpLeft",
          "MouthUpperUpRight", "BrowDownLeft", "BrowDownRight", "BrowInnerUp", "BrowOuterUpLeft", "BrowOuterUpRight",
          "CheekPuff", "CheekSquintLeft", "CheekSquintRight", "NoseSneerLeft", "NoseSneerRight", "TongueOut",
          "HeadYaw", "HeadPitch", "HeadRoll", "LeftEyeYaw", "LeftEyePitch", "LeftEyeRoll", "RightEyeYaw",
          "RightEyePitch", "RightEyeRoll"]
rows = ["Timecode,BlendShapeCount," + ",".join(curves)]
for k in range(4):
    values = [0.0] * len(curves)
    values[curves.index("JawOpen")] = 0.2 * k
    values[curves.index("MouthSmileLeft")] = 0.1 * k
    values[curves.index("HeadYaw")] = 0.05 * k
    rows.append(f"10:00:00:{k:02d}.000,61," + ",".join(f"{v:.3f}" for v in values))
put("take_csv", "take.csv", "\n".join(rows) + "\n")


def png_bytes(fmt):
    im = Image.new("RGB", (4, 4))
    im.putdata([(40 * x, 60 * y, 128) for y in range(4) for x in range(4)])
    out = io.BytesIO()
    im.save(out, format=fmt)
    return out.getvalue()


put("image", "small.jpg", png_bytes("JPEG"))
put("image", "small.png", png_bytes("PNG"))


class Buffer:
    """One glTF buffer with its bufferViews and accessors."""

    def __init__(self):
        self.data, self.views, self.accessors = b"", [], []

    def accessor(self, kind, values, comps, minmax=False):
        packed = struct.pack("<%df" % len(values), *values)
        while len(self.data) % 4:
            self.data += b"\0"
        self.views.append({"buffer": 0, "byteOffset": len(self.data), "byteLength": len(packed)})
        self.data += packed
        a = {"bufferView": len(self.views) - 1, "componentType": 5126, "count": len(values) // comps, "type": kind}
        if minmax:
            a["min"] = [min(values[i::comps]) for i in range(comps)]
            a["max"] = [max(values[i::comps]) for i in range(comps)]
        self.accessors.append(a)
        return len(self.accessors) - 1

    def image_view(self, data):
        while len(self.data) % 4:
            self.data += b"\0"
        self.views.append({"buffer": 0, "byteOffset": len(self.data), "byteLength": len(data)})
        self.data += data
        return len(self.views) - 1


def quad(b):
    pos = b.accessor("VEC3", [-0.5, -0.5, 0, 0.5, -0.5, 0, 0.5, 0.5, 0, -0.5, 0.5, 0], 3, True)
    uv = b.accessor("VEC2", [0, 1, 1, 1, 1, 0, 0, 0], 2)
    idx_data = struct.pack("<6H", 0, 1, 2, 0, 2, 3)
    b.views.append({"buffer": 0, "byteOffset": len(b.data), "byteLength": len(idx_data)})
    b.data += idx_data
    b.accessors.append({"bufferView": len(b.views) - 1, "componentType": 5123, "count": 6, "type": "SCALAR"})
    return pos, uv, len(b.accessors) - 1


def write(name, gltf, b):
    gltf["asset"] = {"version": "2.0", "generator": "kao tests/fuzz/seeds/make_seeds.py"}
    gltf["bufferViews"], gltf["accessors"] = b.views, b.accessors
    text = dict(gltf, buffers=[{"byteLength": len(b.data),
                                "uri": "data:application/octet-stream;base64," + base64.b64encode(b.data).decode()}])
    put("gltf", name + ".gltf", json.dumps(text, indent=1))
    js = json.dumps(dict(gltf, buffers=[{"byteLength": len(b.data)}])).encode()
    js += b" " * (-len(js) % 4)
    bin_ = b.data + b"\0" * (-len(b.data) % 4)
    glb = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(js) + 8 + len(bin_))
    glb += struct.pack("<I4s", len(js), b"JSON") + js + struct.pack("<I4s", len(bin_), b"BIN\0") + bin_
    put("gltf", name + ".glb", glb)


# A camera under a parent node, its parent animated.
b = Buffer()
times = b.accessor("SCALAR", [0.0, 0.04, 0.08], 1, True)
moves = b.accessor("VEC3", [0, 1.6, 3, 0.1, 1.6, 2.9, 0.2, 1.6, 2.8], 3)
write("camera", {"scene": 0, "scenes": [{"nodes": [0]}],
                 "nodes": [{"name": "rig", "children": [1], "translation": [0, 1.6, 3]},
                           {"name": "shotcam", "camera": 0, "rotation": [0, 0, 0, 1]}],
                 "cameras": [{"type": "perspective", "perspective": {"yfov": 0.6, "znear": 0.01, "aspectRatio": 1.7778}}],
                 "animations": [{"name": "take1", "samplers": [{"input": times, "output": moves, "interpolation": "LINEAR"}],
                                 "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}]}]}, b)

# A textured prop.
b = Buffer()
pos, uv, idx = quad(b)
img = b.image_view(png_bytes("PNG"))
write("prop", {"scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"name": "card", "mesh": 0, "scale": [2, 2, 2]}],
               "meshes": [{"primitives": [{"attributes": {"POSITION": pos, "TEXCOORD_0": uv}, "indices": idx, "material": 0}]}],
               "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "roughnessFactor": 0.6}}],
               "textures": [{"source": 0, "sampler": 0}], "samplers": [{"magFilter": 9729}],
               "images": [{"bufferView": img, "mimeType": "image/png"}]}, b)

# A take: a mesh with two ARKit-named morph targets and an animation of its weights.
b = Buffer()
pos, uv, idx = quad(b)
d0 = b.accessor("VEC3", [0, 0, 0.01] * 4, 3, True)
d1 = b.accessor("VEC3", [0, 0.01, 0] * 4, 3, True)
times = b.accessor("SCALAR", [0.0, 0.04, 0.08], 1, True)
weights = b.accessor("SCALAR", [0, 0, 0.5, 0.2, 1, 0.4], 1)
write("take", {"scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"name": "face", "mesh": 0}],
               "meshes": [{"primitives": [{"attributes": {"POSITION": pos}, "indices": idx,
                                           "targets": [{"POSITION": d0}, {"POSITION": d1}]}],
                           "weights": [0, 0], "extras": {"targetNames": ["jawOpen", "mouthSmileLeft"]}}],
               "animations": [{"name": "take", "samplers": [{"input": times, "output": weights, "interpolation": "LINEAR"}],
                               "channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}]}]}, b)

# A 16 x 9 frame with the channels of a finished one (RGBA and Z).
os.makedirs(os.path.join(here, "exr"), exist_ok=True)
with tempfile.TemporaryDirectory() as tmp:
    subprocess.run(["oiiotool", "--pattern", "checker", "16x9", "4", "--ch", "R,G,B,A", "--ch", "R,G,B,A,Z=0",
                    "--eraseattrib", "DateTime", "-o", os.path.join(tmp, "small.exr")], check=True)
    put("exr", "small.exr", open(os.path.join(tmp, "small.exr"), "rb").read())

# Every 600th control row of jawOpen, its angles and points.
library = os.path.join(here, "..", "..", "..", "scenes", "expressions", "arkit", "jawOpen.json")
jaw = json.load(open(library))
cut = {k: jaw[k] for k in ("kao_expression", "length_scale", "angles", "points")}
cut["name"] = "jaw_open_cut"
cut["controls"] = jaw["controls"][::600][:20]
put("expression", "controls.json", json.dumps(cut, indent=1))

# Shots read from scenes/demo/ of the scratch copy; "../fuzz/" there is this folder.
patch = [[x - 2, y - 2, 0.1 * x * y] for y in range(5) for x in range(5)]
base = {"kao_shot": 1, "format": {"width": 320, "height": 180}, "fps": 25, "frames": [1, 3],
        "surfaces": [{"name": "card", "degree": 4, "patches": [patch],
                      "transform": {"translate": [0, 0, -1], "rotate_deg": [0, 10, 0], "scale": 1.5}}]}
keys = dict(base, render={"samples": 4, "dicing_rate_px": 2, "aovs": ["N", "P", "motion", "albedo"],
                          "overscan_percent": 5, "motion_blur": {"shutter": 0.5, "steps": 3}},
            camera={"filmback_mm": [36, 20.25], "keys": [
                {"frame": 1, "position": [0, 0, 8], "look_at": [0, 0, 0], "focal_mm": 40},
                {"frame": 3, "position": [1, 0.5, 7], "look_at": [0, 0, 0], "roll_deg": 2, "focal_mm": 45}]},
            light={"direction": [0.3, 0.5, 1], "color": [1, 0.95, 0.9], "intensity": 1.5},
            sky={"color": [0.2, 0.25, 0.3], "intensity": 0.5, "visible": True}, timecode="10:00:00:00")
put("shot", "keys.json", json.dumps(keys, indent=1))
lights = dict(base, camera={"gltf": "../fuzz/gltf/camera.glb", "start_frame": 1},
              props=[{"gltf": "../fuzz/gltf/prop.gltf", "transform": {"translate": [0, -1, 0]},
                      "material": {"roughness": 0.5, "shadow_catcher": False}}],
              lights=[{"type": "sphere", "position": [2, 3, 4], "radius": 0.5, "color": [1, 1, 1], "intensity": 20},
                      {"type": "rect", "center": [0, 3, 2], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1],
                       "color": [1, 1, 1], "intensity": 10, "samples": 2},
                      {"type": "environment", "image": "../environments/studio.exr", "intensity": 0.5}])
put("shot", "gltf_camera_props_lights.json", json.dumps(lights, indent=1))
chan = dict(base, frames=[1, 5], camera={"chan": "../fuzz/chan/dolly.chan", "filmback_mm": [36, 24]})
put("shot", "chan_camera.json", json.dumps(chan, indent=1))
