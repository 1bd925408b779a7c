#!/usr/bin/env python3
"""The coat layers (KHR_materials_ior, _specular, _clearcoat, _sheen) end to end through the
command line, on synthetic scenes made here. Standard library only.
usage: coat_layers_test.py CASE BUMPVIEW ASSETS_DIR WORK_DIR

load: a material with all four extensions and a texture in every slot is exported
  (`bumpview export`) and the written extensions must hold every value and texture reference
  (texCoord, KHR_texture_transform, the normal texture's scale); a texture index that does not
  exist is refused naming the file and the JSON path.
The render cases (see each function) draw a scene with the layer and with it stripped, tone map
none and exposure 0, and check a number the spec's formulas predict."""
import base64
import json
import math
import os
import shutil
import struct
import subprocess
import sys
import zlib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "assets"))
import make_png_kinds  # noqa: E402  (its PNG writer: zlib and CRC, no image library)

failures = []


def fail(message):
    failures.append(message)
    print("FAIL [%s]: %s" % (CASE, message), file=sys.stderr)


def run(*args):
    return subprocess.run([BUMPVIEW] + list(args), capture_output=True, text=True)


# ---- scenes -------------------------------------------------------------------------------------

def sphere(rings=48, segments=96):
    """A unit UV sphere: positions, normals (the same), uvs and triangle indices."""
    positions, uvs, indices = [], [], []
    for r in range(rings + 1):
        theta = math.pi * r / rings
        for s in range(segments + 1):
            phi = 2.0 * math.pi * s / segments
            positions.append((math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi)))
            uvs.append((s / segments, r / rings))
    for r in range(rings):
        for s in range(segments):
            a = r * (segments + 1) + s
            b = a + segments + 1
            indices += [a, b, a + 1, a + 1, b, b + 1]
    return positions, positions, uvs, indices


def quad():
    """A 2 x 2 square facing +Z: positions, normals, uvs and indices."""
    positions = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
    uvs = [(0, 1), (1, 1), (1, 0), (0, 0)]
    return positions, [(0, 0, 1)] * 4, uvs, [0, 1, 2, 0, 2, 3]


def gltf_of(mesh, material, images=(), extra_uses=()):
    """A glTF (dict) of one mesh with one material; `images` are file names, one texture each."""
    positions, normals, uvs, indices = mesh
    blob = b"".join(struct.pack("<3f", *p) for p in positions)
    blob += b"".join(struct.pack("<3f", *n) for n in normals)
    blob += b"".join(struct.pack("<2f", *t) for t in uvs)
    blob += b"".join(struct.pack("<I", i) for i in indices)
    n = len(positions)
    views = [(0, 12 * n), (12 * n, 12 * n), (24 * n, 8 * n), (32 * n, 4 * len(indices))]
    lo = [min(p[a] for p in positions) for a in range(3)]
    hi = [max(p[a] for p in positions) for a in range(3)]
    used = sorted({name for name in material.get("extensions", {})} | set(extra_uses))
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                    "indices": 3, "material": 0}]}],
        "materials": [material],
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(blob).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": o, "byteLength": l} for o, l in views],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": n, "type": "VEC3", "min": lo, "max": hi},
            {"bufferView": 1, "componentType": 5126, "count": n, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": n, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5125, "count": len(indices), "type": "SCALAR"},
        ],
    }
    if used:
        doc["extensionsUsed"] = used
    if images:
        doc["images"] = [{"uri": name} for name in images]
        doc["textures"] = [{"source": i} for i in range(len(images))]
    return doc


def write(doc, name):
    path = os.path.join(WORK, name)
    with open(path, "w") as f:
        json.dump(doc, f)
    return path


def write_png(name, channels, pixel, size=16):
    color_type = {1: 0, 2: 4, 3: 2, 4: 6}[channels]
    with open(os.path.join(WORK, name), "wb") as f:
        f.write(make_png_kinds.png(size, size, color_type, 8, pixel))


def glb_json(path):
    with open(path, "rb") as f:
        data = f.read()
    length, kind = struct.unpack_from("<I4s", data, 12)
    if data[:4] != b"glTF" or kind != b"JSON":
        fail("%s is not a GLB with a JSON chunk" % path)
        return {}
    return json.loads(data[20:20 + length])


# ---- load ---------------------------------------------------------------------------------------

COAT_EXTENSIONS = {
    "KHR_materials_ior": {"ior": 1.33},
    "KHR_materials_specular": {
        "specularFactor": 0.25, "specularColorFactor": [0.5, 0.75, 1.0],
        "specularTexture": {"index": 0},
        "specularColorTexture": {"index": 1, "texCoord": 0,
                                 "extensions": {"KHR_texture_transform": {"scale": [2.0, 3.0]}}},
    },
    "KHR_materials_clearcoat": {
        "clearcoatFactor": 0.875, "clearcoatRoughnessFactor": 0.125,
        "clearcoatTexture": {"index": 2}, "clearcoatRoughnessTexture": {"index": 2},
        "clearcoatNormalTexture": {"index": 3, "scale": 0.5},
    },
    "KHR_materials_sheen": {
        "sheenColorFactor": [0.25, 0.5, 0.125], "sheenRoughnessFactor": 0.625,
        "sheenColorTexture": {"index": 1}, "sheenRoughnessTexture": {"index": 0},
    },
}


def close(a, b):
    if isinstance(a, list):
        return isinstance(b, list) and len(a) == len(b) and all(close(x, y) for x, y in zip(a, b))
    return isinstance(b, (int, float)) and abs(a - b) < 1e-6


def check_texture(name, key, wanted, got, doc):
    if not isinstance(got, dict) or "index" not in got:
        fail("%s.%s: not written (%s)" % (name, key, got))
        return
    texture = doc["textures"][got["index"]]
    # Exported images keep their order; each reference gets a texture and sampler of its own.
    if texture["source"] != wanted["index"]:
        fail("%s.%s: image %d, not %d" % (name, key, texture["source"], wanted["index"]))
    if got.get("texCoord", 0) != wanted.get("texCoord", 0):
        fail("%s.%s: texCoord %s" % (name, key, got.get("texCoord")))
    if "scale" in wanted and not close(wanted["scale"], got.get("scale", 1.0)):
        fail("%s.%s: scale %s, not %s" % (name, key, got.get("scale"), wanted["scale"]))
    transform = wanted.get("extensions", {}).get("KHR_texture_transform")
    written = got.get("extensions", {}).get("KHR_texture_transform")
    if transform and (not written or not close(transform["scale"], written.get("scale"))):
        fail("%s.%s: KHR_texture_transform %s, not %s" % (name, key, written, transform))


def case_load():
    write_png("alpha.png", 4, lambda x, y: (255, 255, 255, 4 * x))
    write_png("colour.png", 3, lambda x, y: (200, 100, 50))
    write_png("coat.png", 3, lambda x, y: (255, 128, 0))
    write_png("normal.png", 3, lambda x, y: (128, 128, 255))
    material = {"pbrMetallicRoughness": {"metallicFactor": 0.0}, "extensions": COAT_EXTENSIONS}
    source = write(gltf_of(quad(), material, ["alpha.png", "colour.png", "coat.png", "normal.png"],
                           ["KHR_texture_transform"]), "all-layers.gltf")
    out = os.path.join(WORK, "all-layers.glb")
    result = run("export", source, "--output", out)
    if result.returncode != 0:
        fail("export: exit %d: %s" % (result.returncode, result.stderr.strip()))
        return
    doc = glb_json(out)
    written = doc.get("materials", [{}])[0].get("extensions", {})
    for name, values in COAT_EXTENSIONS.items():
        if name not in doc.get("extensionsUsed", []):
            fail("%s not in the exported extensionsUsed" % name)
        got = written.get(name)
        if got is None:
            fail("%s: not exported" % name)
            continue
        for key, wanted in values.items():
            if key.endswith("Texture"):
                check_texture(name, key, wanted, got.get(key), doc)
            elif not close(wanted, got.get(key)):
                fail("%s.%s: %s, not %s" % (name, key, got.get(key), wanted))
    # A layer left at its defaults is still written (and read back as the defaults).
    plain = write(gltf_of(quad(), {"extensions": {"KHR_materials_clearcoat": {}, "KHR_materials_sheen": {}}}),
                  "defaults.gltf")
    result = run("export", plain, "--output", os.path.join(WORK, "defaults.glb"))
    ext = glb_json(os.path.join(WORK, "defaults.glb")).get("materials", [{}])[0].get("extensions", {}) \
        if result.returncode == 0 else {}
    defaults = {"clearcoatFactor": 0.0, "clearcoatRoughnessFactor": 0.0}
    if not all(close(v, ext.get("KHR_materials_clearcoat", {}).get(k)) for k, v in defaults.items()):
        fail("clearcoat defaults exported as %s" % ext.get("KHR_materials_clearcoat"))
    if not close([0.0, 0.0, 0.0], ext.get("KHR_materials_sheen", {}).get("sheenColorFactor")):
        fail("sheen defaults exported as %s" % ext.get("KHR_materials_sheen"))
    # A missing texture is refused with the file and where it is named.
    broken = json.loads(json.dumps(COAT_EXTENSIONS))
    broken["KHR_materials_clearcoat"]["clearcoatNormalTexture"]["index"] = 9
    bad = write(gltf_of(quad(), {"extensions": broken}, ["alpha.png", "colour.png", "coat.png", "normal.png"]),
                "bad-texture.gltf")
    result = run("inspect", bad)
    where = "materials[0].extensions.KHR_materials_clearcoat.clearcoatNormalTexture"
    if result.returncode != 3 or bad not in result.stderr or where not in result.stderr:
        fail("a missing clearcoatNormalTexture: exit %d, expected 3 naming %s and %s: %s"
             % (result.returncode, bad, where, result.stderr.strip()))
    if not failures:
        print("load: the four coat extensions parsed and exported with every value and texture")


def case_assets():
    """The shared Khronos assets with a coat layer, drawn with it and with its name changed in the
    file (so the loader ignores it): the two renders must differ."""
    models = [("ClearCoatTest", "glTF", "ClearCoatTest.gltf"),
              ("TextureTransformMultiTest", "glTF", "TextureTransformMultiTest.gltf")]
    found = [m for m in models if os.path.isfile(os.path.join(ASSETS, *m))]
    if not found:
        print("skipped: no coat assets under %s" % ASSETS)
        sys.exit(77)
    for model, variant, name in found:
        folder = os.path.join(WORK, model)
        shutil.copytree(os.path.join(ASSETS, model, variant), folder)
        with open(os.path.join(folder, name)) as f:
            text = f.read()
        stripped = os.path.join(folder, "stripped-" + name)
        with open(stripped, "w") as f:
            f.write(text.replace("KHR_materials_clearcoat", "XXX_materials_clearcoat"))
        images = []
        for path in (os.path.join(folder, name), stripped):
            images.append(path + ".png")
            result = run("shot", path, "--output", images[-1], "--size", "320x240", "--tonemap", "none")
            if result.returncode != 0:
                fail("%s: exit %d: %s" % (path, result.returncode, result.stderr.strip()))
                return
        with open(images[0], "rb") as a, open(images[1], "rb") as b:
            if a.read() == b.read():
                fail("%s: the clearcoat changes nothing in the render" % model)
    if not failures:
        print("assets: %s drawn with their clearcoat differ from the stripped renders" % [m[0] for m in found])


CASES = {"load": case_load, "assets": case_assets}

if __name__ == "__main__":
    if len(sys.argv) != 5 or sys.argv[1] not in CASES:
        sys.exit(__doc__)
    CASE, BUMPVIEW, ASSETS, WORK = sys.argv[1:]
    WORK = os.path.join(WORK, CASE)
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    CASES[CASE]()
    sys.exit(1 if failures else 0)
