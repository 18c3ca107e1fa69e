# tools/cycles_frame.py: renders the scene that kao_bench --export-cycles wrote (mesh.ply and
# scene.json) with Blender's Cycles, for tools/bench --vs-cycles. With a face.glb in DIR (kao
# export, tools/bench --vs-cycles --gltf) the faces and eyes come from it instead, through
# Blender's glTF importer (its camera and lights are dropped for scene.json's). Run as
#   blender -b --factory-startup -P tools/cycles_frame.py -- DIR OUT.exr THREADS
# Prints one JSON line: the seconds of bpy.ops.render.render (scene sync, BVH build and
# sampling; Blender's start-up and the PLY import are not counted) and the mesh's size.
# Settings follow kao's integrator: direct light only (no bounces), the same samples per pixel,
# no adaptive sampling, no denoising, the same pixel filter width, CPU.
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
folder, out_path, threads = args[0], args[1], int(args[2])
scene_desc = json.load(open(folder + "/scene.json"))

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene



def material(name, color_node=None, rgb=(0.8, 0.8, 0.8), roughness=0.55, specular=0.35):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    bsdf = m.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Roughness"].default_value = roughness
    bsdf.inputs["Specular"].default_value = specular
    if color_node:
        vc = m.node_tree.nodes.new("ShaderNodeVertexColor")
        vc.layer_name = color_node
        m.node_tree.links.new(vc.outputs["Color"], bsdf.inputs["Base Color"])
    else:
        bsdf.inputs["Base Color"].default_value = (*rgb, 1.0)
    return m


glb = folder + "/face.glb"
if os.path.exists(glb):
    # kao export's meshes (skin, cavity, teeth, eyes) with their baked textures and the frame's
    # morph weights; its camera and lights are the same as scene.json's, which are used instead.
    bpy.ops.import_scene.gltf(filepath=glb)
    for ob in list(bpy.data.objects):
        if ob.type in ("CAMERA", "LIGHT"):
            bpy.data.objects.remove(ob)
    meshes = [ob for ob in bpy.data.objects if ob.type == "MESH"]
else:
    # The face's tessellation, vertex colours as its albedo.
    bpy.ops.import_mesh.ply(filepath=folder + "/mesh.ply")
    face = bpy.context.selected_objects[0]
    for poly in face.data.polygons:
        poly.use_smooth = True
    colors = face.data.vertex_colors
    face.data.materials.append(material("kao_albedo", colors[0].name if len(colors) else None))
    eye_material = material("eye", rgb=(0.75, 0.72, 0.7), roughness=0.12, specular=0.3)
    for e in scene_desc["eyes"]:
        bpy.ops.mesh.primitive_uv_sphere_add(segments=64, ring_count=32, radius=e["radius"], location=e["center"])
        eye = bpy.context.active_object
        bpy.ops.object.shade_smooth()
        eye.data.materials.append(eye_material)
    meshes = [face]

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

# Lights: a sun per distant light (strength = irradiance, as kao's intensity), the world as the
# uniform sky or the environment image.
lights = scene_desc["lights"]
for i, d in enumerate(lights["distant"]):
    sun_data = bpy.data.lights.new("sun%d" % i, type="SUN")
    sun_data.energy = d["intensity"]
    sun_data.color = d["color"]
    sun_data.angle = math.radians(d["angle_deg"])
    sun = bpy.data.objects.new("sun%d" % i, sun_data)
    sun.rotation_euler = Vector(d["direction"]).to_track_quat("Z", "Y").to_euler()
    scene.collection.objects.link(sun)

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
else:
    sky = lights["sky"]
    background.inputs["Color"].default_value = (*sky["color"], 1.0)
    background.inputs["Strength"].default_value = sky["intensity"]
scene.world = world

scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = scene_desc["samples"]
scene.cycles.use_adaptive_sampling = False
scene.cycles.use_denoising = False
scene.cycles.max_bounces = 0
scene.cycles.filter_width = scene_desc["filter_width_px"]
scene.render.film_transparent = True
scene.render.resolution_x = scene_desc["width"]
scene.render.resolution_y = scene_desc["height"]
scene.render.resolution_percentage = 100
scene.render.threads_mode = "FIXED"
scene.render.threads = threads
scene.render.image_settings.file_format = "OPEN_EXR"
scene.render.filepath = out_path

t0 = time.perf_counter()
bpy.ops.render.render(write_still=True)
seconds = time.perf_counter() - t0
print("KAO_CYCLES " + json.dumps({"seconds": seconds,
                                  "triangles": sum(len(m.data.polygons) for m in meshes),
                                  "vertices": sum(len(m.data.vertices) for m in meshes), "threads": threads,
                                  "source": "glTF" if os.path.exists(glb) else "PLY"}))
