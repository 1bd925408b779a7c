#!/usr/bin/env python3
"""Colour textures keep only the channels their uses read, and grey images read as (L, L, L)
(viewer/src/gpu/color_layout.c). Standard library only.
usage: color_layouts_test.py BUMPVIEW ASSETS_DIR WORK_DIR   (exits 77 when the assets are absent)

1. DamagedHelmet with its occlusion read from the metallic-roughness image: once as one image used
   both ways (stored whole, rgb8), once as two images of the same file (occlusion stored r8,
   metallic-roughness rg8). Shots from several views and both shading models must be
   byte-identical, and -v must name the layouts (or the test would show nothing).
2. BoxTextured with a generated grey texture against the same texels as RGB (L, L, L), and grey +
   alpha (blended) against RGBA (L, L, L, A), as base colour and as metallic-roughness: the shots
   must be byte-identical (OpenGL alone would read a grey texture as (L, 0, 0))."""
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "assets"))
import make_png_kinds  # noqa: E402  (its PNG writer: zlib and CRC, no image library)

failures = []


def fail(message):
    failures.append(message)
    print("FAIL: " + message, file=sys.stderr)


def shot(gltf, out, *args):
    result = subprocess.run([BUMPVIEW, "shot", gltf, "--output", out, "--size", "256x192", "-v"] + list(args),
                            capture_output=True, text=True)
    if result.returncode != 0:
        fail("%s %s: exit %d: %s" % (os.path.basename(gltf), " ".join(args), result.returncode, result.stderr))
    return result.stderr


def same_file(a, b):
    with open(a, "rb") as fa, open(b, "rb") as fb:
        return fa.read() == fb.read()


def layouts(log):
    """{image index: layout} from the -v lines 'colour image N (...) as LAYOUT, ...'."""
    found = {}
    for line in log.splitlines():
        if "colour image " in line and ") as " in line:
            index = int(line.split("colour image ")[1].split(" ")[0])
            found[index] = line.split(") as ")[1].split(",")[0]
    return found


def check_helmet(assets, work):
    source = os.path.join(assets, "DamagedHelmet", "glTF")
    for name in os.listdir(source):
        shutil.copy(os.path.join(source, name), work)
    with open(os.path.join(source, "DamagedHelmet.gltf")) as f:
        base = json.load(f)
    material = base["materials"][0]
    mr_texture = material["pbrMetallicRoughness"]["metallicRoughnessTexture"]["index"]

    packed = json.loads(json.dumps(base))  # occlusion from the metallic-roughness texture itself
    packed["materials"][0]["occlusionTexture"] = {"index": mr_texture}
    separate = json.loads(json.dumps(base))  # the same file as an image of its own
    mr_image = separate["textures"][mr_texture]["source"]
    separate["images"].append(dict(separate["images"][mr_image]))
    separate["textures"].append({"sampler": 0, "source": len(separate["images"]) - 1})
    separate["materials"][0]["occlusionTexture"] = {"index": len(separate["textures"]) - 1}
    paths = {}
    for name, gltf in (("packed", packed), ("separate", separate)):
        paths[name] = os.path.join(work, name + ".gltf")
        with open(paths[name], "w") as f:
            json.dump(gltf, f)

    seen = {"packed": set(), "separate": set()}
    views = [[], ["--yaw", "60", "--pitch", "20"], ["--shading", "phong"], ["--yaw", "-120", "--distance", "2"]]
    for i, view in enumerate(views):
        images = {}
        for name in ("packed", "separate"):
            images[name] = os.path.join(work, "%s-%d.png" % (name, i))
            seen[name].update(layouts(shot(paths[name], images[name], *view)).values())
        if not same_file(images["packed"], images["separate"]):
            fail("DamagedHelmet %s: occlusion and metallic-roughness stored apart (r8, rg8) differ "
                 "from stored together" % (" ".join(view) or "front"))
    if not {"r8", "rg8"} <= seen["separate"]:
        fail("the separate images were stored as %s, not r8 and rg8: nothing was shown" % sorted(seen["separate"]))
    if "rgb8" not in seen["packed"]:
        fail("the packed image was stored as %s, not rgb8" % sorted(seen["packed"]))
    if not failures:
        print("DamagedHelmet, %d views: r8 + rg8 textures give the bytes of one rgb8 texture" % len(views))


def grey_value(x, y):
    return (x * 7 + y * 13) % 256


def check_grey(assets, work):
    failed_before = len(failures)
    source = os.path.join(assets, "BoxTextured", "glTF")
    for name in os.listdir(source):
        shutil.copy(os.path.join(source, name), work)
    size = 64
    kinds = {
        "grey": (0, lambda x, y: (grey_value(x, y),)),
        "rgb": (2, lambda x, y: (grey_value(x, y),) * 3),
        "grey-alpha": (4, lambda x, y: (grey_value(x, y), (x * 4) % 256)),
        "rgba": (6, lambda x, y: (grey_value(x, y),) * 3 + ((x * 4) % 256,)),
    }
    for name, (color_type, pixel) in kinds.items():
        with open(os.path.join(work, name + ".png"), "wb") as f:
            f.write(make_png_kinds.png(size, size, color_type, 8, pixel))
    with open(os.path.join(source, "BoxTextured.gltf")) as f:
        base = json.load(f)

    def variant(image, role, blend):
        gltf = json.loads(json.dumps(base))
        gltf["images"] = [{"uri": image + ".png"}]
        pbr = gltf["materials"][0]["pbrMetallicRoughness"]
        if role == "metallic-roughness":
            pbr.pop("baseColorTexture")
            pbr["metallicRoughnessTexture"] = {"index": 0}
            pbr["metallicFactor"] = 1.0
        if blend:
            gltf["materials"][0]["alphaMode"] = "BLEND"
        path = os.path.join(work, "%s-%s.gltf" % (image, role))
        with open(path, "w") as f:
            json.dump(gltf, f)
        return path

    cases = [("grey", "rgb", "base-colour", False), ("grey-alpha", "rgba", "base-colour", True),
             ("grey", "rgb", "metallic-roughness", False), ("grey-alpha", "rgb", "metallic-roughness", False)]
    for grey, colour, role, blend in cases:
        outputs = []
        for image in (grey, colour):
            outputs.append(os.path.join(work, "%s-%s.png" % (image, role)))
            shot(variant(image, role, blend), outputs[-1], "--yaw", "30", "--pitch", "20")
        if not same_file(*outputs):
            fail("BoxTextured: a %s image as %s draws differently from the same texels as %s" % (grey, role, colour))
    if len(failures) == failed_before:
        print("BoxTextured: grey and grey + alpha textures read as (L, L, L) and (L, L, L, A), %d cases" % len(cases))


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    BUMPVIEW, ASSETS, WORK = sys.argv[1:]
    if not os.path.isdir(os.path.join(ASSETS, "DamagedHelmet")):
        print("skipped: the shared assets are not at %s" % ASSETS)
        sys.exit(77)
    for part, check in (("helmet", check_helmet), ("grey", check_grey)):
        directory = os.path.join(WORK, part)
        shutil.rmtree(directory, ignore_errors=True)
        os.makedirs(directory)
        check(ASSETS, directory)
    sys.exit(1 if failures else 0)
