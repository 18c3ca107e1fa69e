"""tools/cycles_frame.py against kao on a frame whose shading both renderers agree on: a Lambert
floor under a rect light and a sphere light (tests/tools/data/cycles_lights.json), exported by
kao_bench --export-cycles and rendered by Blender's Cycles. If the lights' units, sizes or
orientation, the camera, the colour space or the texture went wrong in the export, the two
frames differ by far more than their noise; the check is their relative RMSE under 5 %.
Needs Blender: skipped (exit 77) with a message without it. Run by CTest (Tools.CyclesFrameMatchesKao)
as: cycles_frame_test.py SOURCE_DIR KAO_BENCH WORK_DIR
"""
import json
import os
import shutil
import subprocess
import sys

source, bench, work = sys.argv[1], sys.argv[2], sys.argv[3]
sys.path.insert(0, os.path.join(source, "tools"))
from vs_cycles import blender_env  # noqa: E402
if not shutil.which("blender"):
    print("Blender is not installed (apt-get install blender): the Cycles comparison is not checked")
    sys.exit(77)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
shot = os.path.join(source, "tests/tools/data/cycles_lights.json")
kao = json.loads(subprocess.run([bench, shot, "--width", "64", "--height", "48", "--samples", "256", "--out",
                                 os.path.join(work, "kao.exr"), "--export-cycles", os.path.join(work, "scene")],
                                check=True, capture_output=True, text=True).stdout.splitlines()[-1])
subprocess.run(["blender", "-b", "--factory-startup", "-P", os.path.join(source, "tools/cycles_frame.py"), "--",
                os.path.join(work, "scene"), work, "2", "256"], check=True, capture_output=True, text=True,
               env=blender_env())
error = json.loads(subprocess.run([bench, "--image-error", os.path.join(work, "cycles_256spp.exr"), "--against",
                                   os.path.join(work, "kao.exr")], check=True, capture_output=True,
                                  text=True).stdout)
rmse = error["relative_mse"] ** 0.5
print("Cycles against kao: relative RMSE %.4f (kao %d triangles)" % (rmse, kao["triangles"]))
sys.exit(0 if rmse < 0.05 else 1)
