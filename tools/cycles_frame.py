# tools/cycles_frame.py: renders the scene that kao_bench --export-cycles wrote (DIR/scene.json and
# its PLY meshes and EXR textures: tools/src/cycles_scene.h) with Blender's Cycles, for
# tools/bench --vs-cycles. With a face.glb in DIR (kao export, tools/bench --vs-cycles --gltf) the
# faces and eyes come from it instead, through Blender's glTF importer (its camera and lights are
# dropped for scene.json's). Run as
#   blender -b --factory-startup -P tools/cycles_frame.py -- DIR OUT_DIR THREADS N1,N2,... [SEED]
# It renders the frame once per sample count N into OUT_DIR/cycles_<N>spp.exr (float RGBA,
# scene-linear) and prints a line "KAO_CYCLES {json}" for each: the seconds of
# bpy.ops.render.render (scene sync, BVH build and sampling; Blender's start-up, the imports, the
# one-time setup of images and the background's importance map (setup_seconds, below) and the
# EXR's writing are not counted), the count and the mesh's size. SEED is Cycles' sampling
# seed (0 by default; the equal-error reference renders with another, so that it shares no
# samples with the counts).
# Settings follow kao's integrator: direct light only (no bounces), camera samples per pixel as
# kao's samples, no adaptive sampling, no denoising, a Blackman-Harris filter whose standard
# deviation is kao's tent's (cycles_scene.h), CPU, the given threads. The materials are kao's lobes as
# Cycles nodes: a Lambert diffuse under the albedo texture, mixed by Schlick's Fresnel of kao's
# f0 at the view's angle with a GGX glossy of kao's roughness (alpha = roughness^2 in both). Not reproduced:
# the wrap of kao's skin and teeth past the terminator (no surface shader in Cycles sees the
# light's direction), and kao's several samples per light (Cycles 3.4 picks lights per sample).
import json
import math
import os
import sys
import time

import numpy

numpy.bool = bool  # Blender 3.4's glTF importer still uses the alias NumPy removed
import bpy
from mathutils import Matrix, Vector

args = sys.argv[sys.argv.index("--") + 1:]
folder, out_dir, threads = args[0], args[1], int(args[2])
counts = [int(n) for n in args[3].split(",")]
seed = int(args[4]) if len(args) > 4 else 0
scene_desc = json.load(open(folder + "/scene.json"))

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene


def node_material(name, desc):
    """kao's lobe as Cycles nodes: Mix(Fresnel(f0); Diffuse(albedo), Glossy GGX(roughness))."""
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    nt = m.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    diffuse = nt.nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Roughness"].default_value = 0.0  # Lambert
    albedo = (*desc["albedo"], 1.0)
    if desc["texture"]:
        tex = nt.nodes.new("ShaderNodeTexImage")
        tex.image = bpy.data.images.load(os.path.join(folder, desc["texture"]))
        tex.image.colorspace_settings.name = "Linear"  # written in the working space, Rec.709 linear
        tex.interpolation = "Closest" if desc["nearest"] else "Linear"
        tex.extension = "EXTEND" if desc["clamp_to_edge"] else "REPEAT"
        color = tex.outputs["Color"]
        if any(abs(c - 1.0) > 1e-6 for c in desc["albedo"]):
            mul = nt.nodes.new("ShaderNodeMixRGB")
            mul.blend_type = "MULTIPLY"
            mul.inputs["Fac"].default_value = 1.0
            nt.links.new(color, mul.inputs["Color1"])
            mul.inputs["Color2"].default_value = albedo
            color = mul.outputs["Color"]
        nt.links.new(color, diffuse.inputs["Color"])
    else:
        diffuse.inputs["Color"].default_value = albedo
    shader = diffuse.outputs["BSDF"]
    f0 = desc["f0"]
    if f0 > 0:
        glossy = nt.nodes.new("ShaderNodeBsdfGlossy")
        glossy.distribution = "GGX"
        glossy.inputs["Color"].default_value = (1, 1, 1, 1)
        glossy.inputs["Roughness"].default_value = desc["roughness"]
        # Schlick's Fresnel at the view's angle, as kao weighs its diffuse (shaders/microfacet.h),
        # built from math nodes: Cycles' Fresnel node turns total-internal on back faces, and
        # kao's triangles need not face outward (kao turns normals toward the viewer; so does
        # Cycles, but not its Fresnel node's IOR).
        geometry = nt.nodes.new("ShaderNodeNewGeometry")
        cos = nt.nodes.new("ShaderNodeVectorMath")
        cos.operation = "DOT_PRODUCT"
        nt.links.new(geometry.outputs["Normal"], cos.inputs[0])
        nt.links.new(geometry.outputs["Incoming"], cos.inputs[1])
        value = cos.outputs["Value"]
        for op, operand, first in (("ABSOLUTE", None, True), ("SUBTRACT", 1.0, False), ("POWER", 5.0, True),
                                   ("MULTIPLY", 1.0 - f0, True), ("ADD", f0, True)):
            node = nt.nodes.new("ShaderNodeMath")
            node.operation = op
            node.use_clamp = op == "ADD"
            # first: the running value is the first operand; else the second (1 - value).
            nt.links.new(value, node.inputs[0 if first else 1])
            if operand is not None:
                node.inputs[1 if first else 0].default_value = operand
            value = node.outputs["Value"]
        fresnel_fac = value
        mix = nt.nodes.new("ShaderNodeMixShader")
        nt.links.new(fresnel_fac, mix.inputs["Fac"])
        nt.links.new(shader, mix.inputs[1])
        nt.links.new(glossy.outputs["BSDF"], mix.inputs[2])
        shader = mix.outputs["Shader"]
    nt.links.new(shader, out.inputs["Surface"])
    return m


def import_ply(path):
    """A mesh from kao's binary PLY (cycles_meshes.cpp: x y z nx ny nz s t floats, triangles), with
    kao's own normals as custom split normals (Blender's PLY importer drops normals and would
    average face normals instead, splitting the shading at every patch border) and its texture
    coordinates."""
    data = open(path, "rb").read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().split("\n")
    count = lambda element: int(next(l.split()[2] for l in header if l.startswith("element " + element)))
    nv, nf = count("vertex"), count("face")
    v = numpy.frombuffer(data, dtype="<f4", count=nv * 8, offset=end).reshape(nv, 8)
    faces = numpy.frombuffer(data, dtype=numpy.dtype([("n", "u1"), ("i", "<i4", 3)]), count=nf, offset=end + nv * 32)
    corners = faces["i"].reshape(-1)
    mesh = bpy.data.meshes.new(os.path.basename(path))
    mesh.vertices.add(nv)
    mesh.vertices.foreach_set("co", v[:, 0:3].ravel())
    mesh.loops.add(3 * nf)
    mesh.loops.foreach_set("vertex_index", corners)
    mesh.polygons.add(nf)
    mesh.polygons.foreach_set("loop_start", numpy.arange(0, 3 * nf, 3, dtype=numpy.int32))
    mesh.polygons.foreach_set("loop_total", numpy.full(nf, 3, dtype=numpy.int32))
    mesh.polygons.foreach_set("use_smooth", numpy.ones(nf, dtype=bool))
    mesh.update(calc_edges=True)  # the edges split normals are made over
    mesh.uv_layers.new(name="UVMap").data.foreach_set("uv", v[corners][:, 6:8].ravel())
    mesh.use_auto_smooth = True
    mesh.auto_smooth_angle = math.pi
    mesh.normals_split_custom_set_from_vertices(v[:, 3:6].tolist())
    ob = bpy.data.objects.new(os.path.basename(path), mesh)
    scene.collection.objects.link(ob)
    return ob


glb = folder + "/face.glb"
use_glb = os.path.exists(glb)
meshes = []
if use_glb:
    # kao export's meshes (skin, cavity, teeth, eyes) with their baked textures and the frame's
    # morph weights; its camera and lights are the same as scene.json's, which are used instead.
    bpy.ops.import_scene.gltf(filepath=glb)
    for ob in list(bpy.data.objects):
        if ob.type in ("CAMERA", "LIGHT"):
            bpy.data.objects.remove(ob)
    meshes = [ob for ob in bpy.data.objects if ob.type == "MESH"]
for desc in scene_desc["meshes"]:
    if use_glb and desc["source"] in ("face", "eye"):
        continue
    ob = import_ply(os.path.join(folder, desc["ply"]))
    ob.data.materials.clear()
    ob.data.materials.append(node_material("kao_slot%d" % desc["slot"], desc))
    ob.is_shadow_catcher = desc["shadow_catcher"]
    meshes.append(ob)

# The camera: kao's horizontal-fit film camera.
cam_data = bpy.data.cameras.new("kao_camera")
cam_data.sensor_fit = "HORIZONTAL"
cam_data.sensor_width = scene_desc["camera"]["sensor_width_mm"]
cam_data.lens = scene_desc["camera"]["focal_mm"]
cam_data.clip_start = 0.01
cam = bpy.data.objects.new("kao_camera", cam_data)
cam.matrix_world = Matrix(scene_desc["camera"]["matrix"])
scene.collection.objects.link(cam)
scene.camera = cam


def add_light(name, data, matrix=None, location=None):
    ob = bpy.data.objects.new(name, data)
    if matrix is not None:
        ob.matrix_world = Matrix(matrix)
    if location is not None:
        ob.location = location
    ob.visible_camera = False  # kao's lights are not seen by camera rays
    scene.collection.objects.link(ob)
    return ob


# Lights, in kao's values converted to Blender's (scene.json carries both: cycles_scene.h).
lights = scene_desc["lights"]
for i, d in enumerate(lights["distant"]):
    sun = bpy.data.lights.new("sun%d" % i, type="SUN")
    sun.energy = d["intensity"]
    sun.color = d["color"]
    sun.angle = math.radians(d["angle_deg"])
    ob = add_light("sun%d" % i, sun)
    ob.rotation_euler = Vector(d["direction"]).to_track_quat("Z", "Y").to_euler()
for i, s in enumerate(lights["spheres"]):
    point = bpy.data.lights.new("sphere%d" % i, type="POINT")
    point.shadow_soft_size = s["radius"]
    point.energy = s["blender_power_w"]
    point.color = s["color"]
    add_light("sphere%d" % i, point, location=s["position"])
for i, r in enumerate(lights["rects"]):
    area = bpy.data.lights.new("rect%d" % i, type="AREA")
    area.shape = "RECTANGLE"
    area.size = r["size_x"]
    area.size_y = r["size_y"]
    area.energy = r["blender_power_w"]
    area.color = r["color"]
    add_light("rect%d" % i, area, matrix=r["matrix"])

world = bpy.data.worlds.new("kao_world")
world.use_nodes = True
background = world.node_tree.nodes["Background"]
if "environment" in lights:
    env = lights["environment"]
    tex = world.node_tree.nodes.new("ShaderNodeTexEnvironment")
    tex.image = bpy.data.images.load(env["image"])
    mapping = world.node_tree.nodes.new("ShaderNodeMapping")
    coords = world.node_tree.nodes.new("ShaderNodeTexCoord")
    mapping.inputs["Rotation"].default_value[2] = math.radians(env.get("blender_rotation_deg", env["rotation_deg"]))
    world.node_tree.links.new(coords.outputs["Generated"], mapping.inputs["Vector"])
    world.node_tree.links.new(mapping.outputs["Vector"], tex.inputs["Vector"])
    world.node_tree.links.new(tex.outputs["Color"], background.inputs["Color"])
    background.inputs["Strength"].default_value = env["intensity"]
    background_visible = env.get("visible", False)
else:
    sky = lights["sky"]
    background.inputs["Color"].default_value = (*sky["color"], 1.0)
    background.inputs["Strength"].default_value = sky["intensity"]
    background_visible = sky.get("visible", False)
scene.world = world

scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.seed = seed
scene.cycles.use_adaptive_sampling = False
scene.cycles.use_denoising = False
scene.cycles.max_bounces = 0
scene.cycles.pixel_filter_type = "BLACKMAN_HARRIS"
scene.cycles.filter_width = scene_desc["blackman_harris_width_px"]
scene.render.film_transparent = not background_visible
scene.render.resolution_x = scene_desc["width"]
scene.render.resolution_y = scene_desc["height"]
scene.render.resolution_percentage = 100
scene.render.threads_mode = "FIXED"
scene.render.threads = threads
scene.render.image_settings.file_format = "OPEN_EXR"
scene.render.image_settings.color_depth = "32"
scene.render.image_settings.exr_codec = "ZIP"

# A frame as kao's frame is timed: the shot's one-time setup outside (kao binds its shaders, decodes
# its photos and builds its environment's importance table before the frame; Cycles, with
# persistent data, loads its images, compiles its shaders and builds the background's importance
# map in an untimed first render of 1 sample), the geometry inside: every mesh is tagged as
# changed before each timed render, so Cycles syncs it and builds its BVH again, as kao dices and
# builds its BVH for every frame of a deforming face.
scene.render.use_persistent_data = True
scene.cycles.samples = 1
t0 = time.perf_counter()
bpy.ops.render.render()
setup_seconds = time.perf_counter() - t0
os.makedirs(out_dir, exist_ok=True)
for n in counts:
    scene.cycles.samples = n
    scene.render.filepath = os.path.join(out_dir, "cycles_%dspp.exr" % n)
    for ob in meshes:
        ob.data.update()
    t0 = time.perf_counter()
    bpy.ops.render.render()
    seconds = time.perf_counter() - t0
    bpy.data.images["Render Result"].save_render(scene.render.filepath)  # not timed, as kao's write is not
    print("KAO_CYCLES " + json.dumps({"samples": n, "seed": seed, "seconds": seconds, "setup_seconds": setup_seconds,
                                      "out": scene.render.filepath,
                                      "triangles": sum(len(m.data.polygons) for m in meshes),
                                      "vertices": sum(len(m.data.vertices) for m in meshes), "threads": threads,
                                      "source": "glTF" if use_glb else "PLY"}), flush=True)
