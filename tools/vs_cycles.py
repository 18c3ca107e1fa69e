"""tools/bench --vs-cycles [--gltf] [SHOT] [options] [kao_bench options]: kao against Blender's
Cycles at equal error, on one frame of a shot.

    --reference-spp N   each renderer's reference image (default 1024 samples per pixel)
    --counts a,b,...    the counts measured against it (default 4,8,16,32,64)
    --repeats K         time every count K times, kao and Cycles taking turns, and keep the
                        fastest of each (default 2: two other sessions share the cores)
    --keep DIR          keep the images, the exported scene and the JSON lines in DIR
    --gltf              Cycles gets the faces through `kao export` instead of kao's own triangles
Anything else goes to kao_bench (--width, --height, --frame).

What it does: kao_bench renders the frame at each count and, with another sampling seed (so it
shares no samples with them), at the reference count; it exports the same frame for Cycles
(tools/src/cycles_scene.h: the very triangles kao traces, the eyes, the props, the same lights,
textures, camera, filter width and direct-light-only settings) and tools/cycles_frame.py renders
that at the same counts and its own reference, on the same threads (all the machine's). Each
image's relative error against its own renderer's reference (kao_bench --image-error), the
reference's own noise taken out, gives a curve of seconds against relative RMSE per renderer;
tools/equal_error.py says how the reference's share is estimated and removed (a power law
measured(N) = a (N^-p + N_ref^-p) fitted to the counts) and how the seconds at the common error
are interpolated (log-log between the counts that bracket it). One JSON line on stdout with both
curves and `cycles_seconds_over_kao_seconds_at_equal_error` (a contract name). Seconds are a
frame's own: kao's evaluate + tessellate + BVH + trace and shade; Cycles' bpy.ops.render.render
(sync, BVH, sampling); start-up, imports and image writing left out of both.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import equal_error  # noqa: E402


def usage_error(message):
    """A bad option: one message naming it, exit 2 (the house's exit code for bad input)."""
    sys.stderr.write("tools/bench --vs-cycles: %s\n" % message)
    sys.exit(2)


def parse(argv):
    opts = {"reference_spp": 1024, "counts": [4, 8, 16, 32, 64], "repeats": 2, "keep": None, "gltf": False,
            "shot": "scenes/demo/face.json", "kao": []}
    args, shot_given = list(argv), False
    while args:
        a = args.pop(0)
        value = lambda: args.pop(0) if args else usage_error("%s needs a value" % a)
        number = lambda text: int(text) if text.isdigit() else usage_error("%s: %r is not a whole number" % (a, text))
        if a == "--reference-spp":
            opts["reference_spp"] = number(value())
        elif a == "--counts":
            opts["counts"] = [number(n) for n in value().split(",")]
        elif a == "--repeats":
            opts["repeats"] = max(1, number(value()))
        elif a == "--keep":
            opts["keep"] = value()
        elif a == "--gltf":
            opts["gltf"] = True
        elif not a.startswith("-") and not shot_given:
            opts["shot"], shot_given = a, True
        else:  # a kao_bench option and its value (--width 480)
            opts["kao"].append(a)
            if a.startswith("--") and "=" not in a and args and not args[0].startswith("-"):
                opts["kao"].append(args.pop(0))
    if len(opts["counts"]) < 2 or min(opts["counts"]) < 1 or max(opts["counts"]) >= opts["reference_spp"]:
        usage_error("--counts: two or more counts, each from 1 to below --reference-spp (%d)" % opts["reference_spp"])
    return opts


def json_lines(text, prefix=""):
    return [json.loads(l[len(prefix):]) for l in text.splitlines() if l.startswith(prefix) and l[len(prefix):].startswith("{")]


def run(cmd, env=None):
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if p.returncode == 2:  # kao_bench's bad input (a shot, an option): its one message, exit 2
        sys.stderr.write(p.stderr)
        sys.exit(2)
    if p.returncode != 0:
        sys.stderr.write(p.stderr[-4000:] + p.stdout[-2000:])
        sys.exit("tools/bench --vs-cycles: failed: " + " ".join(cmd))
    return p.stdout


def kao_frames(opts, counts, out_dir, seed, export=None):
    cmd = ["build/kao_bench", opts["shot"], "--sample-counts", ",".join(map(str, counts)), "--out-dir", out_dir,
           "--sample-seed", str(seed)] + opts["kao"]
    if export:
        cmd += ["--export-cycles", export]
    os.makedirs(out_dir, exist_ok=True)
    return json_lines(run(cmd))


def blender_env():
    """The environment for Blender: its embedded Python takes its prefix from the first python3
    on PATH, so a pyenv or virtualenv one before Debian's hides Debian's NumPy (which Blender's
    glTF importer and tools/cycles_frame.py need); PATH without them."""
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join(p for p in env.get("PATH", "").split(os.pathsep)
                                  if "/.pyenv/" not in p and not (env.get("VIRTUAL_ENV") and p.startswith(env["VIRTUAL_ENV"])))
    return env


def cycles_frames(scene, counts, out_dir, seed):
    cmd = ["blender", "-b", "--factory-startup", "-P", "tools/cycles_frame.py", "--", scene, out_dir,
           str(len(os.sched_getaffinity(0))), ",".join(map(str, counts)), str(seed)]
    lines = json_lines(run(cmd, blender_env()), "KAO_CYCLES ")
    if len(lines) != len(counts):
        sys.exit("tools/bench --vs-cycles: Blender did not render every count")
    return lines


def relative_mse(image, reference):
    return json_lines(run(["build/kao_bench", "--image-error", image, "--against", reference]))[0]["relative_mse"]


def kao_seconds(line):
    s = line["seconds"]
    return s["evaluate"] + s["tessellate"] + s["bvh_build"] + s["trace_shade"]


def main():
    opts = parse(sys.argv[1:])
    work = opts["keep"] or tempfile.mkdtemp()
    os.makedirs(work, exist_ok=True)
    scene, counts = os.path.join(work, "scene"), opts["counts"]
    try:
        kao_runs, cycles_runs = [], []
        for r in range(opts["repeats"]):  # kao and Cycles take turns, so both see the machine's load
            kao_runs.append(kao_frames(opts, counts, os.path.join(work, "kao"), 0, scene if r == 0 else None))
            if r == 0 and opts["gltf"]:
                k = kao_runs[0][0]
                shot = json.load(open(opts["shot"]))
                run(["build/kao", "export", opts["shot"], "-o", os.path.join(scene, "face.glb"), "--frames",
                     str(k["frame"]), "--resolution", "%dx%d" % (k["width"], k["height"]), "--dicing-rate",
                     str(shot.get("render", {}).get("dicing_rate_px", 1)), "--texture-size", "4096"])
            cycles_runs.append(cycles_frames(scene, counts, os.path.join(work, "cycles"), 0))
        kao_ref = kao_frames(opts, [opts["reference_spp"]], os.path.join(work, "kao_ref"), 1)[0]
        cycles_ref = cycles_frames(scene, [opts["reference_spp"]], os.path.join(work, "cycles_ref"), 1)[0]

        def curve(runs, seconds_of, ref_out):
            seconds = [min(seconds_of(run[i]) for run in runs) for i in range(len(counts))]
            mse = [relative_mse(line["out"], ref_out) for line in runs[0]]
            c = equal_error.corrected_curve(counts, seconds, mse, opts["reference_spp"])
            for p, all_seconds in zip(c["points"], zip(*[[seconds_of(l) for l in run] for run in runs])):
                p["seconds_each_run"] = list(all_seconds)
            return c

        kao = curve(kao_runs, kao_seconds, kao_ref["out"])
        cycles = curve(cycles_runs, lambda l: l["seconds"], cycles_ref["out"])
        result = equal_error.equal_error(kao["points"], cycles["points"])
        first = kao_runs[0][0]
        version = subprocess.run(["blender", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
        kao.update({"reference_seconds": kao_seconds(kao_ref), "triangles": first["triangles"],
                    "rays_per_second_at_%dspp" % counts[-1]: kao_runs[0][-1]["rays_per_second"]})
        cycles.update({"reference_seconds": cycles_ref["seconds"], "triangles": cycles_ref["triangles"],
                       "source": cycles_ref["source"], "threads": cycles_ref["threads"], "version": version})
        line = {"shot": opts["shot"], "frame": first["frame"], "width": first["width"], "height": first["height"],
                "reference_spp": opts["reference_spp"], "repeats": opts["repeats"],
                "cycles_seconds_over_kao_seconds_at_equal_error": result["cycles_seconds_over_kao_seconds_at_equal_error"],
                "equal_error": result["equal_error"], "curves_overlap": result["curves_overlap"],
                "over_the_overlap": result["over_the_overlap"], "kao": kao, "cycles": cycles}
        print(json.dumps(line))
        if opts["keep"]:
            with open(os.path.join(work, "vs_cycles.json"), "w") as f:
                f.write(json.dumps(line) + "\n")
    finally:
        if not opts["keep"]:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
