# tools/blender_gltf_check.py: run by Blender (blender -b --factory-startup -P this -- FILE.glb):
# imports a kao export with Blender's own glTF importer and prints one line
# `KAO_BLENDER {json}`: the meshes with their shape keys, the cameras, lights and actions, so a
# test can check what Blender made of the file.
import json
import sys

import numpy

numpy.bool = bool  # Blender 3.4's glTF importer still uses the alias NumPy removed
import bpy

path = sys.argv[sys.argv.index("--") + 1]
bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_scene.gltf(filepath=path)
meshes = {}
for ob in bpy.data.objects:
    if ob.type != "MESH":
        continue
    keys = ob.data.shape_keys
    meshes[ob.name] = {
        "vertices": len(ob.data.vertices),
        "polygons": len(ob.data.polygons),
        "shape_keys": [k.name for k in keys.key_blocks][1:] if keys else [],
        "shape_key_animated": bool(keys and keys.animation_data and keys.animation_data.action),
        "materials": [m.name for m in ob.data.materials if m],
    }
print("KAO_BLENDER " + json.dumps({
    "meshes": meshes,
    "cameras": [ob.name for ob in bpy.data.objects if ob.type == "CAMERA"],
    "lights": [ob.name for ob in bpy.data.objects if ob.type == "LIGHT"],
    "actions": [a.name for a in bpy.data.actions],
    "images": [i.name for i in bpy.data.images],
}))
