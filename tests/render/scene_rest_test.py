#!/usr/bin/env python3
"""What a scene holds beyond triangles and default materials (docs/loading.md), through the
command line on the shared Khronos models. Standard library only.
usage: scene_rest_test.py CASE BUMPVIEW ASSETS_DIR WORK_DIR   (77 when the assets are absent)

variants    SheenChair (KHR_materials_variants): the two variants render differently; the default
            shot equals a copy of the file whose primitives name variant 1's materials as their
            own (written here from the extension's mappings, the extension removed), compared
            with --variant 1; the default equals --variant 0 (its mappings name the defaults);
            a name and its index give the same bytes; an unknown variant is a usage error (2)
            naming the file and listing the variants; inspect lists them.
instancing  SimpleInstancing (EXT_mesh_gpu_instancing, 125 instances): the shot's coverage is
            several times that of the same file without the extension (one mesh), over several
            times its extent, and the shot framed on the bounds holds the whole block inside.
modes       MeshPrimitiveModes: points, lines, line loop, line strip, triangles, strip and fan,
            one per node on a 1-3-3 grid: every occupied cell of the grid shows pixels, the two
            empty ones none."""
import copy
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "encode"))
import dds_check  # noqa: E402  (its PNG reader: zlib, no image library)

failures = []


def fail(message):
    failures.append(message)
    print("FAIL: " + message, file=sys.stderr)


def run(*args):
    return subprocess.run([BUMPVIEW] + list(args), capture_output=True, text=True)


def shot(gltf, out, *args):
    result = run("shot", gltf, "--output", out, "--size", "320x240", *args)
    if result.returncode != 0:
        fail("%s %s: exit %d: %s" % (os.path.basename(gltf), " ".join(args), result.returncode, result.stderr))
        return b""
    with open(out, "rb") as f:
        return f.read()


def alpha(path):
    width, height, channels, pixels = dds_check.read_png(path)
    if channels != 4:
        fail("%s: not RGBA" % path)
        return width, height, [[0] * width for _ in range(height)]
    return width, height, [[pixels[(y * width + x) * 4 + 3] for x in range(width)] for y in range(height)]


def copy_folder(source, work):
    os.makedirs(work, exist_ok=True)
    for name in os.listdir(source):
        shutil.copy(os.path.join(source, name), work)


def check_variants(assets, work):
    source = os.path.join(assets, "SheenChair", "glTF")
    copy_folder(source, work)
    gltf = os.path.join(work, "SheenChair.gltf")
    default = shot(gltf, os.path.join(work, "default.png"))
    first = shot(gltf, os.path.join(work, "v0.png"), "--variant", "0")
    second = shot(gltf, os.path.join(work, "v1.png"), "--variant", "1")
    by_name = shot(gltf, os.path.join(work, "peacock.png"), "--variant", "Peacock Velvet")
    if not default or default == second:
        fail("variants: --variant 1 draws the same bytes as the default")
    if default != first:
        fail("variants: the default differs from --variant 0, whose mappings name the default materials")
    if second != by_name:
        fail("variants: --variant 'Peacock Velvet' differs from --variant 1")
    # The reference for variant 1: its materials made the primitives' own, the extension gone.
    with open(gltf) as f:
        model = json.load(f)
    swapped = copy.deepcopy(model)
    changed = 0
    for mesh in swapped["meshes"]:
        for primitive in mesh["primitives"]:
            ext = primitive.pop("extensions", {}).get("KHR_materials_variants")
            for mapping in (ext or {}).get("mappings", []):
                if 1 in mapping["variants"]:
                    primitive["material"] = mapping["material"]
                    changed += 1
    swapped.pop("extensions", None)
    for key in ("extensionsUsed", "extensionsRequired"):
        if key in swapped:
            swapped[key] = [e for e in swapped[key] if e != "KHR_materials_variants"]
    reference = os.path.join(work, "SheenChair_variant1.gltf")
    with open(reference, "w") as f:
        json.dump(swapped, f)
    if changed == 0 or shot(reference, os.path.join(work, "reference1.png")) != second:
        fail("variants: --variant 1 differs from the file with variant 1's materials as defaults (%d swapped)" % changed)
    wrong = run("shot", gltf, "--output", os.path.join(work, "wrong.png"), "--variant", "Nope")
    text = wrong.stderr
    if wrong.returncode != 2 or "SheenChair.gltf" not in text or "Mango Velvet" not in text or "Peacock Velvet" not in text:
        fail("variants: an unknown variant: exit %d, %r" % (wrong.returncode, text))
    listed = run("inspect", gltf)
    if listed.returncode != 0 or '"Peacock Velvet": 2 primitives' not in listed.stdout or \
            "KHR_materials_variants: supported" not in listed.stdout:
        fail("variants: inspect does not list the variants: %s" % listed.stdout[-800:])
    # A batch job's "variant" loads the asset with that variant (each its own scene).
    jobs = {"output_dir": "batch", "defaults": {"size": "160x120", "asset": "SheenChair.gltf"},
            "jobs": [{"asset": "SheenChair.gltf", "name": n, "output": n + ".png", **extra}
                     for n, extra in (("plain", {}), ("first", {"variant": 0}), ("peacock", {"variant": "Peacock Velvet"}))]}
    with open(os.path.join(work, "jobs.json"), "w") as f:
        json.dump(jobs, f)
    batch = run("batch", os.path.join(work, "jobs.json"))
    outputs = {}
    for n in ("plain", "first", "peacock"):
        path = os.path.join(work, "batch", n + ".png")
        outputs[n] = open(path, "rb").read() if os.path.exists(path) else b""
    if batch.returncode != 0 or not outputs["plain"] or outputs["plain"] != outputs["first"] or \
            outputs["plain"] == outputs["peacock"]:
        fail("variants: batch \"variant\": exit %d, default == 0: %s, default != Peacock: %s; %s" % (
            batch.returncode, outputs["plain"] == outputs["first"], outputs["plain"] != outputs["peacock"], batch.stderr))
    print("variants: default == --variant 0, --variant 1 == its reference, the two differ; batch likewise")


def extent(grid, width, height):
    """The covered pixels' bounding box (x0, y0, x1, y1), or None."""
    xs = [x for y in range(height) for x in range(width) if grid[y][x]]
    ys = [y for y in range(height) for x in range(width) if grid[y][x]]
    return (min(xs), min(ys), max(xs) + 1, max(ys) + 1) if xs else None


def check_instancing(assets, work):
    copy_folder(os.path.join(assets, "SimpleInstancing", "glTF"), work)
    gltf = os.path.join(work, "SimpleInstancing.gltf")
    with open(gltf) as f:
        model = json.load(f)
    for node in model["nodes"]:
        node.pop("extensions", None)
    model.pop("extensionsUsed", None)
    model.pop("extensionsRequired", None)
    single = os.path.join(work, "SimpleInstancing_single.gltf")
    with open(single, "w") as f:
        json.dump(model, f)
    # The same camera for both (framed on the instanced scene's bounds would differ otherwise).
    camera = ["--background", "transparent", "--orbit", "35,65,45", "--target", "5,5,5"]
    shot(gltf, os.path.join(work, "instanced.png"), *camera)
    shot(single, os.path.join(work, "single.png"), *camera)
    w, h, instanced = alpha(os.path.join(work, "instanced.png"))
    _, _, alone = alpha(os.path.join(work, "single.png"))
    covered = sum(1 for row in instanced for a in row if a)
    covered_alone = sum(1 for row in alone for a in row if a)
    box, box_alone = extent(instanced, w, h), extent(alone, w, h)
    print("instancing: coverage %d pixels against %d without instances; extent %s against %s"
          % (covered, covered_alone, box, box_alone))
    if covered < 4 * max(covered_alone, 1):
        fail("instancing: coverage %d is not several times the single mesh's %d" % (covered, covered_alone))
    if not box or not box_alone or (box[2] - box[0]) < 3 * (box_alone[2] - box_alone[0]) or \
            (box[3] - box[1]) < 3 * (box_alone[3] - box_alone[1]):
        fail("instancing: the instances span %s, not several times the one mesh's %s" % (box, box_alone))
    # Framed on its own bounds (those of every instance), the whole block is in the image and fills
    # much of it; bounds of one instance alone would frame one cube, the rest outside the image.
    shot(gltf, os.path.join(work, "framed.png"), "--background", "transparent")
    w, h, framed = alpha(os.path.join(work, "framed.png"))
    box = extent(framed, w, h)
    print("instancing: framed on its bounds, extent %s of %dx%d" % (box, w, h))
    if not box or box[0] == 0 or box[1] == 0 or box[2] == w or box[3] == h or box[3] - box[1] < 0.4 * h:
        fail("instancing: the framed shot's extent %s is not the whole block inside the image" % (box,))


def check_modes(assets, work):
    gltf = os.path.join(assets, "MeshPrimitiveModes", "glTF", "MeshPrimitiveModes.gltf")
    out = os.path.join(work, "modes.png")
    os.makedirs(work, exist_ok=True)
    shot(gltf, out, "--background", "transparent", "--yaw", "0", "--pitch", "0")
    w, h, grid = alpha(out)
    xs = [x for y in range(h) for x in range(w) if grid[y][x]]
    ys = [y for y in range(h) for x in range(w) if grid[y][x]]
    if not xs:
        fail("modes: nothing drawn")
        return
    x0, x1, y0, y1 = min(xs), max(xs) + 1, min(ys), max(ys) + 1
    cells = [[0] * 3 for _ in range(3)]
    for y in range(y0, y1):
        for x in range(x0, x1):
            if grid[y][x]:
                cells[min(2, 3 * (y - y0) // (y1 - y0))][min(2, 3 * (x - x0) // (x1 - x0))] += 1
    print("modes: pixels per grid cell (rows top to bottom) %s" % cells)
    expected = [[False, True, False], [True, True, True], [True, True, True]]
    for r in range(3):
        for c in range(3):
            if expected[r][c] and cells[r][c] == 0:
                fail("modes: row %d column %d (a primitive's place) is empty" % (r, c))
            if not expected[r][c] and cells[r][c] != 0:
                fail("modes: row %d column %d has %d pixels where nothing stands" % (r, c, cells[r][c]))


if __name__ == "__main__":
    case, BUMPVIEW, assets, work = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
    needed = {"variants": "SheenChair", "instancing": "SimpleInstancing", "modes": "MeshPrimitiveModes"}[case]
    if not os.path.isdir(os.path.join(assets, needed)):
        print("skipped: %s not in %s" % (needed, assets))
        sys.exit(77)
    {"variants": check_variants, "instancing": check_instancing, "modes": check_modes}[case](assets, os.path.join(work, case))
    sys.exit(1 if failures else 0)
