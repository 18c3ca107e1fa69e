#!/usr/bin/env python3
"""tools/check-layers holds on kao's tree, and fails, naming the file and line, on a tree whose
lower layer includes a header of a layer above it (or of one beside it it does not use)."""
import os
import subprocess
import sys
import tempfile

root = sys.argv[1]
check = os.path.join(root, "tools", "check-layers")


def run(tree):
    return subprocess.run([sys.executable, check, tree], capture_output=True, text=True)


failures = []
real = run(root)
if real.returncode != 0:
    failures.append("kao's own tree breaks its layers:\n" + real.stdout)

with tempfile.TemporaryDirectory() as tree:
    with open(os.path.join(tree, "CMakeLists.txt"), "w") as f:
        f.write("kao_layer(base USES Imath::Imath)\nkao_layer(surface USES kao_base)\n"
                "kao_layer(face USES kao_surface)\nkao_layer(image USES kao_base)\n")
    files = {
        "src/base/math.h": '#include "surface/patch.h"\n',    # upward
        "src/face/ok.cpp": '#include "base/math.h"\n#include "face/ok.h"\n#include <vector>\n',
        "src/surface/patch.h": '#include "image/film.h"\n',   # beside, not used
        "src/surface/patch.cpp": '#include "surface/patch.h"\n#include "support/x.h"\n',
    }
    for rel, text in files.items():
        os.makedirs(os.path.dirname(os.path.join(tree, rel)), exist_ok=True)
        with open(os.path.join(tree, rel), "w") as f:
            f.write(text)
    fake = run(tree)
    if fake.returncode != 1:
        failures.append("an upward include passed: exit %d\n%s" % (fake.returncode, fake.stdout))
    for expected in ("src/base/math.h:1: base includes surface", "src/surface/patch.h:1: surface includes image"):
        if expected not in fake.stdout:
            failures.append("not named: " + expected + "\n" + fake.stdout)
    if "ok.cpp" in fake.stdout or "patch.cpp" in fake.stdout:
        failures.append("a lawful include was named:\n" + fake.stdout)

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("layers hold; the check names upward includes")
