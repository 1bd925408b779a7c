#!/usr/bin/env python3
"""`bumpview batch --scenarios` on a small Render Fidelity config of our own (config.json beside
this file, in the generator's format), as a user runs it:
scenarios_check.py BUMPVIEW ASSETS ENVIRONMENTS WORK_DIR.

With every scenario lit by --environment none: one PNG per scenario with the config's size, RGBA
with alpha 0 in the corners and 255 at the centre (the target, on the model) where the sky is off,
RGB where it is on; each image byte for byte the `bumpview shot` of the same camera (--orbit,
--target, --fov, written here from the config, not by the code under test) and of the Sample
Viewer's tone mapping; the scenario whose model is missing listed as skipped (an error with
--strict); a model written as another variant found in the one at hand. With the scenarios' own
environments: each resolved under ENVIRONMENTS by its file name, a missing one skipped. A config
with a bad field is refused naming the scenario and the field. The real config of the Render
Fidelity generator is run too when $BV_FIDELITY_CONFIG names it (every scenario rendered at its
size or skipped; a model that needs an extension this build does not draw may fail). Exits 77 when the shared assets are absent."""
import importlib.machinery
import json
import math
import os
import shutil
import struct
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
bumpview, assets, environments, work = (os.path.abspath(p) for p in sys.argv[1:5])
config_path = os.path.join(HERE, "config.json")
if not os.path.isfile(os.path.join(assets, "Box/glTF-Binary/Box.glb")):
    print("skipped: the shared assets are not at %s" % assets)
    sys.exit(77)
png = importlib.machinery.SourceFileLoader(
    "fidelity_compare", os.path.join(HERE, "../../scripts/fidelity-compare")).load_module()
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []


def fail(text):
    failures.append(text)
    print("FAIL: " + text, file=sys.stderr)


def run(*args):
    result = subprocess.run([bumpview] + list(args), capture_output=True, text=True, cwd=work)
    return result.returncode, result.stdout, result.stderr


with open(config_path) as f:
    config = json.load(f)
scenarios = {s["name"]: s for s in config["scenarios"]}
rendered = ["khronos-Box", "khronos-Duck", "khronos-BoxTextured-sky"]
missing = "khronos-NoSuchModel"


def shot_arguments(s):
    """The shot with the scenario's camera, from the generator's defaults and the config."""
    size = s.get("dimensions", {})
    orbit = dict({"theta": 0, "phi": 90, "radius": 1}, **s.get("orbit", {}))
    target = dict({"x": 0, "y": 0, "z": 0}, **s.get("target", {}))
    args = ["--size", "%dx%d" % (size.get("width", 768), size.get("height", 768)),
            "--orbit", "%r,%r,%r" % (orbit["theta"], orbit["phi"], orbit["radius"]),
            "--target", "%r,%r,%r" % (target["x"], target["y"], target["z"]),
            "--fov", repr(s.get("verticalFoV", 45)),
            # The Sample Viewer's ACES_HILL_EXPOSURE_BOOST: the colour / 0.6, then Hill's ACES fit.
            "--tonemap", "aces", "--exposure", repr(-math.log2(0.6))]
    if not s.get("renderSkybox", False):
        args += ["--background", "transparent"]
    return args


shot_help = run("shot", "--help")[1]
none_environment = ["--environment", "none"] if "--environment" in shot_help else []

# ---- every scenario without image-based lighting -------------------------------------------------
rc, out, err = run("batch", "--scenarios", config_path, "--models", assets, "--environments", environments,
                   "--environment", "none", "-o", "none")
if rc != 0 or "3 jobs, 3 ok, 0 different, 0 failed, 1 skipped" not in out:
    fail("batch --scenarios: exit %d, stdout %r, stderr %r" % (rc, out, err))
if missing + ": skipped" not in err:
    fail("the missing model's scenario is not reported as skipped: %r" % err)
with open(os.path.join(work, "none/summary.json")) as f:
    summary = json.load(f)
if [s["name"] for s in summary["skipped"]] != [missing] or "NoSuchModel" not in summary["skipped"][0]["reason"]:
    fail("summary's skipped list: %r" % summary["skipped"])
if sorted(j["name"] for j in summary["jobs"]) != sorted(rendered) or any(j["status"] != "ok" for j in summary["jobs"]):
    fail("summary's jobs: %r" % summary["jobs"])
duck = [j for j in summary["jobs"] if j["name"] == "khronos-Duck"]
if duck and not duck[0]["asset"].endswith("Duck/glTF/Duck.gltf"):
    fail("the Duck written as glTF-Binary was not found as the glTF variant: %s" % duck[0]["asset"])
if os.path.exists(os.path.join(work, "none", missing + ".png")):
    fail("a skipped scenario wrote an image")

for name in rendered:
    s = scenarios[name]
    path = os.path.join(work, "none", name + ".png")
    if not os.path.isfile(path):
        fail("%s: no image" % name)
        continue
    image = png.read_png(path)
    want = (s["dimensions"]["width"], s["dimensions"]["height"])
    if (image.width, image.height) != want:
        fail("%s: %dx%d, expected %dx%d" % (name, image.width, image.height, *want))
    sky = s.get("renderSkybox", False)
    if image.has_alpha == sky:
        fail("%s: %s, expected %s" % (name, "RGBA" if image.has_alpha else "RGB", "RGB (sky)" if sky else "RGBA"))
    if not sky:
        w, h = image.width, image.height
        corners = [image.rgba[((y * w) + x) * 4 + 3] for x, y in ((0, 0), (w - 1, 0), (0, h - 1), (w - 1, h - 1))]
        centre = image.rgba[((h // 2) * w + w // 2) * 4 + 3]
        if corners != [0, 0, 0, 0] or centre != 255:
            fail("%s: corner alphas %r and centre alpha %d, expected 0 and 255" % (name, corners, centre))
    shot_path = os.path.join(work, name + "-shot.png")
    model = duck[0]["asset"] if name == "khronos-Duck" and duck else None
    model = model or [j["asset"] for j in summary["jobs"] if j["name"] == name][0]
    rc, out, err = run("shot", model, "-o", shot_path, *shot_arguments(s), *none_environment)
    if rc != 0:
        fail("%s: shot: exit %d: %s" % (name, rc, err))
    else:
        with open(shot_path, "rb") as a, open(path, "rb") as b:
            if a.read() != b.read():
                fail("%s: the scenario's image differs from shot %s" % (name, " ".join(shot_arguments(s))))

# ---- --strict: a missing model fails the run ------------------------------------------------------
rc, out, err = run("batch", "--scenarios", config_path, "--models", assets, "--environment", "none",
                   "-o", "strict", "--strict")
if rc != 3 or "NoSuchModel" not in err or "not found" not in err:
    fail("--strict: exit %d (expected 3), stderr %r" % (rc, err))

# ---- the scenarios' own environments, found by file name ---------------------------------------------
rc, out, err = run("batch", "--scenarios", config_path, "--models", assets, "--environments", environments,
                   "-o", "own")
with open(os.path.join(work, "own/summary.json")) as f:
    own = json.load(f)
skipped = {s["name"]: s["reason"] for s in own["skipped"]}
if "lightroom_14b.hdr not found" not in skipped.get("khronos-Duck", "") or missing not in skipped:
    fail("the Duck's missing environment and the missing model should be skipped: %r" % skipped)
for job in own["jobs"]:
    want = os.path.basename(scenarios[job["name"]]["lighting"])
    if os.path.realpath(job["environment"]) != os.path.realpath(os.path.join(environments, want)):
        fail("%s: environment %s, expected %s under %s" % (job["name"], job["environment"], want, environments))
    if job["status"] == "error" and "environment" not in job.get("error", ""):
        fail("%s: failed for another reason than its environment: %s" % (job["name"], job.get("error")))
    if job["status"] == "ok" and png.read_png(os.path.join(work, job["output"])).rgba == png.read_png(
            os.path.join(work, "none", job["name"] + ".png")).rgba:
        fail("%s: its environment changed nothing" % job["name"])
print("own environments: " + ", ".join("%s %s" % (j["name"], j["status"]) for j in own["jobs"]))

# ---- bad fields are refused, naming the scenario and the field -------------------------------------------
for field, value, words in (("orbit", {"phi": 200}, '"orbit"'), ("dimensions", {"width": "big"}, "dimensions.width"),
                            ("renderSkybox", "yes", '"renderSkybox"')):
    bad = dict(scenarios["khronos-Box"], **{field: value})
    bad_path = os.path.join(work, "bad-%s.json" % field)
    with open(bad_path, "w") as f:
        json.dump({"scenarios": [bad]}, f)
    rc, out, err = run("batch", "--scenarios", bad_path, "--models", assets, "--environment", "none", "-o", "bad")
    if rc != 3 or "scenarios[0] (khronos-Box)" not in err or words not in err:
        fail("bad %s: exit %d, stderr %r" % (field, rc, err))

# ---- the real config, where it is at hand ----------------------------------------------------------
real = os.environ.get("BV_FIDELITY_CONFIG")
if real and os.path.isfile(real):
    with open(real) as f:
        real_scenarios = json.load(f)["scenarios"]
    rc, out, err = run("batch", "--scenarios", real, "--models", assets, "--environment", "none", "-o", "real")
    with open(os.path.join(work, "real/summary.json")) as f:
        real_summary = json.load(f)
    if len(real_summary["jobs"]) + len(real_summary["skipped"]) != len(real_scenarios):
        fail("real config: %d jobs and %d skipped of %d scenarios" % (
            len(real_summary["jobs"]), len(real_summary["skipped"]), len(real_scenarios)))
    sizes = {s["name"]: (s.get("dimensions", {}).get("width", 768), s.get("dimensions", {}).get("height", 768))
             for s in real_scenarios}
    for job in real_summary["jobs"]:
        if job["status"] != "ok" and "not supported" not in job.get("error", ""):
            fail("real config: %s: %s" % (job["name"], job.get("error")))
        elif job["status"] == "ok":
            with open(os.path.join(work, job["output"]), "rb") as f:
                head = f.read(24)
            if struct.unpack(">II", head[16:24]) != sizes[job["name"]]:
                fail("real config: %s: not %dx%d" % (job["name"], *sizes[job["name"]]))
    print("real config %s: %d jobs, %d skipped" % (real, len(real_summary["jobs"]), len(real_summary["skipped"])))
else:
    print("note: $BV_FIDELITY_CONFIG names no Render Fidelity config: the real config was not run")

if failures:
    print("%d failed" % len(failures))
    sys.exit(1)
print("scenarios: all checks passed")
