#!/usr/bin/env python3
"""`bumpview inspect` end to end: inspect_test.py CASE BUMPVIEW MAP_VARIANT ASSETS WORK_DIR.

The shared Khronos models are inspected in place (no false alarms: the warnings each may have are
listed below with the reason); broken variants are made from them at test time in WORK_DIR (the
model's folder copied, then one thing broken: JSON edited, buffer bytes rewritten, or a map
rewritten by MAP_VARIANT) and each problem must be found. Standard library only."""
import glob
import json
import math
import os
import shutil
import struct
import subprocess
import sys
import zlib

failures = []

# Warnings that the shared models legitimately get, by file (relative to ASSETS).
# TextureTransformMultiTest's TestMap_Normal.png writes blue as z = b / 255 instead of glTF's
# 2b / 255 - 1: decoded as glTF says, 18% of its texels point below the surface and 17% are
# further than 0.1 from unit length (read the other way they are unit to within 0.002).
# Files that require an extension bumpview does not draw yet are refused (exit 3) with the
# extension named; each leaves this list when its extension is supported (ClearCoatCarPaint left
# it with KHR_materials_clearcoat: EXPECTED_DRAWN below).
EXPECTED_REFUSED = {}

# Extensions that the shared models use and bumpview draws: inspect lists each as supported,
# with its required flag as the file has it, and no effect text.
EXPECTED_DRAWN = {
    "ClearCoatCarPaint/glTF-Binary/ClearCoatCarPaint.glb": {"KHR_materials_clearcoat": True},
    "ClearCoatTest/glTF/ClearCoatTest.gltf": {"KHR_materials_clearcoat": False},
    "TextureTransformMultiTest/glTF/TextureTransformMultiTest.gltf": {"KHR_materials_clearcoat": False},
}

EXPECTED_WARNINGS = {
    "TextureTransformMultiTest/glTF/TextureTransformMultiTest.gltf": {"below-horizon", "not-unit-texels"},
}

# Notes that must be there (a sample of the facts each model is known for).
EXPECTED_NOTES = {
    # The mirror test's point: half its cells are laid out mirrored.
    "NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf": {"mirrored-uv-islands"},
    "NormalTangentMirrorTest/glTF-Binary/NormalTangentMirrorTest.glb": {"mirrored-uv-islands"},
    # The helmet's texture covers half the model; the other half samples it mirrored. Its map is
    # inconsistent in convention from part to part (KhronosGroup/glTF-Sample-Assets issue 59,
    # "Inconsistent normal map of DamagedHelmet.gltf"): undetermined is the right answer.
    "DamagedHelmet/glTF/DamagedHelmet.gltf": {"mirrored-uv-islands", "green-convention"},
    "DamagedHelmet/glTF-Binary/DamagedHelmet.glb": {"mirrored-uv-islands", "green-convention"},
    "ClearCoatTest/glTF/ClearCoatTest.gltf": {"green-convention"},
    # Its targets move positions alone: the base normals are shaded on the moved surface.
    "MorphPrimitivesTest/glTF/MorphPrimitivesTest.gltf": {"morph-without-normals"},
    "SimpleSparseAccessor/glTF/SimpleSparseAccessor.gltf": {"missing-normals"},
}

# Per INDEX.md: whether the normal-mapped primitives supply TANGENT.
TANGENTS_SUPPLIED = {
    "NormalTangentMirrorTest/glTF-Binary/NormalTangentMirrorTest.glb": True,
    "Avocado/glTF-Draco/Avocado.gltf": True,
    "DamagedHelmet/glTF-Binary/DamagedHelmet.glb": False,
    "NormalTangentTest/glTF-Binary/NormalTangentTest.glb": False,
    "Box With Spaces/glTF/Box With Spaces.gltf": False,
}

# Normal maps whose convention is known: glTF's +Y, made from height fields or baked by Blender,
# as their renders in the Khronos sample viewer (and ours, golden.batch) show. Not listed:
# DamagedHelmet's (inconsistent, see above) and ClearCoatTest's RibsNormal.png, whose ribs run
# along one axis only, so that both readings integrate (its score is 0: undetermined).
KNOWN_OPENGL = [
    ("NormalTangentTest/glTF/NormalTangentTest.gltf", "NormalTangentTest_Normal.png"),
    ("NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf", "NormalTangentTest_Normal.png"),
    ("Box With Spaces/glTF/Box With Spaces.gltf", "Normal%20Map.png"),
    ("Avocado/glTF-Draco/Avocado.gltf", "Avocado_normal.png"),
    ("TextureTransformMultiTest/glTF/TextureTransformMultiTest.gltf", "TestMap_Normal.png"),
    ("ClearCoatTest/glTF/ClearCoatTest.gltf", "PlasticWrap_normals.jpg"),
]
UNDETERMINED = [("ClearCoatTest/glTF/ClearCoatTest.gltf", "RibsNormal.png")]


def fail(message):
    failures.append(message)
    print("FAIL [%s]: %s" % (CASE, message), file=sys.stderr)


def run(*args):
    result = subprocess.run([BUMPVIEW, "inspect"] + list(args), capture_output=True, text=True)
    return result.returncode, result.stdout, result.stderr


def inspect_json(path, *args, expect_code=0):
    code, out, err = run(path, "--json", *args)
    if code != expect_code:
        fail("inspect %s %s: exit %d, not %d: %s" % (path, " ".join(args), code, expect_code, err.strip()))
        return None
    try:
        return json.loads(out)
    except ValueError as error:
        fail("inspect %s: --json output is not JSON (%s): %s" % (path, error, out[:300]))
        return None


def codes(report, severity):
    return {f["code"] for f in report["findings"] if f["severity"] == severity}


def findings_of(report, code):
    return [f for f in report["findings"] if f["code"] == code]


def normal_map_named(report, name):
    for m in report["normal_maps"]:
        if report["images"][m["image"]]["name"] == name:
            return m
    fail("%s: no normal map named %s (normal maps: %s)" % (report["path"], name,
         [report["images"][m["image"]]["name"] for m in report["normal_maps"]]))
    return None


# ---- sizes, independently --------------------------------------------------------------------------

def mip_sizes(width, height):
    while True:
        yield width, height
        if width == 1 and height == 1:
            return
        width, height = max(1, width // 2), max(1, height // 2)


def normal_gpu_bytes(fmt, width, height):
    per_texel = {"rgb8": 3, "rg8": 2, "oct8": 2, "rgb16f": 6}
    total = 0
    for w, h in mip_sizes(width, height):
        if fmt in ("bc5", "bc5-driver"):
            total += 16 * ((w + 3) // 4) * ((h + 3) // 4)
        else:
            total += per_texel[fmt] * w * h
    return total


def check_report_shape(rel, report):
    """What every report must satisfy, whatever the file."""
    for name, count in report["counts"].items():
        if isinstance(count, dict):
            if not (0 <= count["used"] <= count["in_file"] and count["skipped"] == count["in_file"] - count["used"]):
                fail("%s: counts.%s %s out of order" % (rel, name, count))
    images = report["images"]
    if len(images) != report["counts"]["images"]["in_file"]:
        fail("%s: %d images listed, %d in the file" % (rel, len(images), report["counts"]["images"]["in_file"]))
    if sum(i["used"] for i in images) != report["counts"]["images"]["used"]:
        fail("%s: the used images do not add up" % rel)
    for image in images:
        if "normal" in image["uses"]:
            for fmt, got in image["normal_gpu_bytes"].items():
                want = normal_gpu_bytes(fmt, image["width"], image["height"])
                if got != want:
                    fail("%s: images[%d] as %s: %d GPU bytes, computed %d" % (rel, image["index"], fmt, got, want))
        elif image["normal_gpu_bytes"] is not None:
            fail("%s: images[%d] is no normal map but has normal_gpu_bytes" % (rel, image["index"]))
        if image["used"] and image["uses"] and set(image["uses"]) - {"normal"}:
            spaces = bool({"base-color", "emissive"} & set(image["uses"])) + \
                bool({"metallic-roughness", "occlusion"} & set(image["uses"]))
            want = spaces * sum(w * h * image["channels"] for w, h in mip_sizes(image["width"], image["height"]))
            if image["color_gpu_bytes"] != want:
                fail("%s: images[%d]: colour GPU bytes %d, computed %d" % (rel, image["index"], image["color_gpu_bytes"], want))
    if report["warnings"] + report["notes"] != len(report["findings"]):
        fail("%s: %d warnings + %d notes against %d findings" % (rel, report["warnings"], report["notes"], len(report["findings"])))
    severities = [f["severity"] for f in report["findings"]]
    if severities != sorted(severities, key=lambda s: s != "warning"):
        fail("%s: warnings do not come first" % rel)


# ---- variants -----------------------------------------------------------------------------------------

def variant(model_rel, name):
    """Copies the model's folder to WORK/name; returns (folder, gltf path, its JSON)."""
    source = os.path.join(ASSETS, model_rel)
    folder = os.path.join(WORK, name)
    shutil.rmtree(folder, ignore_errors=True)
    shutil.copytree(os.path.dirname(source), folder)
    path = os.path.join(folder, os.path.basename(source))
    with open(path) as f:
        return folder, path, json.load(f)


def save(path, doc):
    with open(path, "w") as f:
        json.dump(doc, f)


def normal_image_uris(doc):
    uris = []
    for material in doc.get("materials", []):
        if "normalTexture" in material:
            uri = doc["images"][doc["textures"][material["normalTexture"]["index"]]["source"]]["uri"]
            if uri not in uris:
                uris.append(uri)
    return uris


def map_variant(mode, source, target):
    result = subprocess.run([MAP_VARIANT, mode, source, target], capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError("map_variant %s %s: %s" % (mode, source, result.stderr))


def uri_path(folder, uri):
    return os.path.join(folder, uri.replace("%20", " "))


class Accessor:
    """A float accessor of a .gltf's first buffer, read and written in place."""

    def __init__(self, folder, doc, index):
        accessor = doc["accessors"][index]
        assert accessor["componentType"] == 5126 and "sparse" not in accessor, "float, dense accessors only"
        view = doc["bufferViews"][accessor["bufferView"]]
        self.components = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[accessor["type"]]
        self.stride = view.get("byteStride", 4 * self.components)
        self.offset = view.get("byteOffset", 0) + accessor.get("byteOffset", 0)
        self.count = accessor["count"]
        self.path = os.path.join(folder, doc["buffers"][view["buffer"]]["uri"])
        with open(self.path, "rb") as f:
            self.data = bytearray(f.read())

    def get(self, i):
        return list(struct.unpack_from("<%df" % self.components, self.data, self.offset + i * self.stride))

    def set(self, i, values):
        struct.pack_into("<%df" % self.components, self.data, self.offset + i * self.stride, *values)

    def save(self):
        with open(self.path, "wb") as f:
            f.write(self.data)


def attribute(doc, name):
    return doc["meshes"][0]["primitives"][0]["attributes"][name]


def insert_png_chunk(path, kind, data):
    """Inserts a chunk right after IHDR (where PNG wants colour-space chunks)."""
    with open(path, "rb") as f:
        png = f.read()
    assert png[12:16] == b"IHDR"
    end = 8 + 12 + struct.unpack(">I", png[8:12])[0]
    chunk = struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)
    with open(path, "wb") as f:
        f.write(png[:end] + chunk + png[end:])


NTT = "NormalTangentTest/glTF/NormalTangentTest.gltf"
NTMT = "NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf"


def expect_warning(report, code, what):
    """The finding `code` is there as a warning, and --strict fails on it."""
    if report is None:
        return
    if code not in codes(report, "warning"):
        fail("%s: no %s warning (%s); findings: %s" % (what, code, report["path"],
             [(f["severity"], f["code"]) for f in report["findings"]]))
    code_strict, _, _ = run(report["path"], "--strict")
    if code_strict != 1:
        fail("%s: --strict exits %d, not 1" % (what, code_strict))


# ---- cases --------------------------------------------------------------------------------------------

def check_drawn_extensions(rel, report):
    listed = {e["name"]: e for e in report["extensions"]}
    for name, required in EXPECTED_DRAWN.get(rel, {}).items():
        e = listed.get(name)
        if not e or not e["supported"] or e["effect"] or e["required"] != required:
            fail("%s: %s should be listed as drawn (supported, required %s): %s" % (rel, name, required, e))
    if rel in EXPECTED_DRAWN and "unsupported-extension" in codes(report, "note"):
        fail("%s: an unsupported-extension note, but every extension it uses is drawn" % rel)


def case_khronos():
    """Every shared model: exit 0, a well-formed report, no warning but those listed above, the
    notes listed above, and tangents as INDEX.md says."""
    files = sorted(glob.glob(os.path.join(ASSETS, "*", "*", "*.gltf")) + glob.glob(os.path.join(ASSETS, "*", "*", "*.glb")))
    if len(files) < 40:
        fail("only %d models under %s" % (len(files), ASSETS))
    for path in files:
        rel = os.path.relpath(path, ASSETS)
        if rel in EXPECTED_REFUSED:
            code, _, err = run(path, "--json")
            if code != 3 or EXPECTED_REFUSED[rel] not in err or path not in err:
                fail("%s: exit %d, expected 3 naming the file and %s: %s" % (rel, code, EXPECTED_REFUSED[rel], err.strip()))
            continue
        report = inspect_json(path)
        if report is None:
            continue
        check_report_shape(rel, report)
        warnings = codes(report, "warning")
        if warnings != EXPECTED_WARNINGS.get(rel, set()):
            fail("%s: warnings %s, expected %s: %s" % (rel, sorted(warnings), sorted(EXPECTED_WARNINGS.get(rel, set())),
                 [f["message"] for f in report["findings"] if f["severity"] == "warning"]))
        missing = EXPECTED_NOTES.get(rel, set()) - codes(report, "note")
        if missing:
            fail("%s: notes %s missing" % (rel, sorted(missing)))
        check_drawn_extensions(rel, report)
        if rel in TANGENTS_SUPPLIED:
            mapped = [p for p in report["primitives"] if p["normal_mapped"]]
            if not mapped or any(p["tangents_supplied"] != TANGENTS_SUPPLIED[rel] for p in mapped):
                fail("%s: tangents_supplied should be %s on every normal-mapped primitive" % (rel, TANGENTS_SUPPLIED[rel]))
        if rel.startswith("NormalTangentMirrorTest"):
            p = report["primitives"][0]
            # Blender's MikkTSpace tangents: ours must agree with them at every corner.
            if p["compared_corners"] != 3 * p["triangles"] or p["tangent_angle_corners"] or p["tangent_w_corners"]:
                fail("%s: supplied tangents against MikkTSpace: %s" % (rel, p))
            if not 0 < p["mirrored_uv_islands"] < p["uv_islands"]:
                fail("%s: %d of %d islands mirrored" % (rel, p["mirrored_uv_islands"], p["uv_islands"]))


def case_green_known():
    """The convention on the Khronos maps where it is known, and the answer flipped on copies
    whose green channel is flipped."""
    for rel, name in KNOWN_OPENGL + UNDETERMINED:
        expected = "undetermined" if (rel, name) in UNDETERMINED else "opengl"
        report = inspect_json(os.path.join(ASSETS, rel))
        m = report and normal_map_named(report, name)
        if m and m["green"] != expected:
            fail("%s %s: green %s (confidence %.2f), not %s" % (rel, name, m["green"], m["green_confidence"], expected))
        folder, path, doc = variant(rel, "flipped-" + os.path.basename(os.path.dirname(os.path.dirname(rel))))
        for uri in normal_image_uris(doc):
            map_variant("flip-green", uri_path(folder, uri), uri_path(folder, uri))
        flipped = inspect_json(path)
        f = flipped and normal_map_named(flipped, name)
        flipped_expected = {"opengl": "directx", "undetermined": "undetermined"}[expected]
        if f and f["green"] != flipped_expected:
            fail("%s %s flipped: green %s (confidence %.2f), not %s" % (rel, name, f["green"], f["green_confidence"], flipped_expected))
        if m and f and expected == "opengl" and abs(f["green_confidence"] - m["green_confidence"]) > 0.1:
            fail("%s %s: confidence %.2f as stored, %.2f flipped: flipping should only swap the readings"
                 % (rel, name, m["green_confidence"], f["green_confidence"]))


def case_flipped_green():
    folder, path, doc = variant(NTT, "flipped-green")
    uri = normal_image_uris(doc)[0]
    map_variant("flip-green", uri_path(folder, uri), uri_path(folder, uri))
    report = inspect_json(path)
    expect_warning(report, "green-convention", "flipped green")
    if report and report["normal_maps"][0]["green"] != "directx":
        fail("flipped green: %s" % report["normal_maps"][0])


def case_height_map():
    """A grey image in the normal map's place: one channel as PNG, and three as JPEG."""
    for name, mode, extension in (("height-png", "grey", "png"), ("height-jpeg", "grey-rgb", "jpg")):
        folder, path, doc = variant(NTT, name)
        uri = normal_image_uris(doc)[0]
        base = [i["uri"] for i in doc["images"] if "BaseColor" in i["uri"]][0]
        map_variant(mode, uri_path(folder, base), os.path.join(folder, "height." + extension))
        for image in doc["images"]:
            if image["uri"] == uri:
                image["uri"] = "height." + extension
                image.pop("mimeType", None)
        save(path, doc)
        report = inspect_json(path)
        expect_warning(report, "height-map", name)
        m = report and report["normal_maps"][0]
        if m and (not m["height_map"] or m["green"] != "undetermined" or m["channels"] != (1 if mode == "grey" else 3)):
            fail("%s: %s" % (name, m))


def case_srgb_tagged():
    """The normal map's PNG given an sRGB chunk, or a gAMA of 1/2.2; a gAMA of 1 claims nothing."""
    for name, kind, data, tagged in (("srgb", b"sRGB", b"\x00", "sRGB chunk"),
                                     ("gamma", b"gAMA", struct.pack(">I", 45455), "gAMA 0.45455"),
                                     ("gamma-linear", b"gAMA", struct.pack(">I", 100000), "")):
        folder, path, doc = variant(NTT, "tagged-" + name)
        insert_png_chunk(uri_path(folder, normal_image_uris(doc)[0]), kind, data)
        report = inspect_json(path)
        if report is None:
            continue
        if report["normal_maps"][0]["color_tag"] != tagged:
            fail("%s: colour tag '%s', not '%s'" % (name, report["normal_maps"][0]["color_tag"], tagged))
        if tagged:
            expect_warning(report, "srgb-tagged", name)
        elif findings_of(report, "srgb-tagged"):
            fail("gAMA 1.0 is linear: no srgb-tagged finding expected")


def case_zero_uvs():
    folder, path, doc = variant(NTT, "zero-uvs")
    uvs = Accessor(folder, doc, attribute(doc, "TEXCOORD_0"))
    for i in range(uvs.count):
        uvs.set(i, [0.0, 0.0])
    uvs.save()
    report = inspect_json(path)
    expect_warning(report, "zero-uv-area", "zeroed UVs")
    p = report and report["primitives"][0]
    if p and (p["zero_uv_area_triangles"] != p["triangles"] - p["degenerate_triangles"] or p["uv_islands"] != 0):
        fail("zeroed UVs: %s" % p)


def case_missing_uvs():
    folder, path, doc = variant(NTT, "missing-uvs")
    del doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"]
    save(path, doc)
    expect_warning(inspect_json(path), "missing-uvs", "missing UVs")


def case_missing_normals():
    """The mirror test without NORMAL: flat normals, and its TANGENTs ignored as glTF says."""
    folder, path, doc = variant(NTMT, "missing-normals")
    del doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"]
    save(path, doc)
    report = inspect_json(path)
    expect_warning(report, "missing-normals", "missing normals")
    p = report and report["primitives"][0]
    if p and (p["normals_supplied"] or not p["tangents_supplied"] or p["tangents"] != "generated"):
        fail("missing normals: %s" % p)


def case_scaled_normals():
    folder, path, doc = variant(NTMT, "scaled-normals")
    normals = Accessor(folder, doc, attribute(doc, "NORMAL"))
    for i in range(0, normals.count, 2):
        normals.set(i, [0.5 * c for c in normals.get(i)])
    normals.save()
    report = inspect_json(path)
    expect_warning(report, "bad-normals", "scaled normals")
    p = report and report["primitives"][0]
    if p and p["non_unit_normals"] != (normals.count + 1) // 2:
        fail("scaled normals: %d not unit, %d scaled" % (p["non_unit_normals"], (normals.count + 1) // 2))


def case_bad_tangents():
    """The mirror test's TANGENTs with w negated (every corner against its UV orientation), and
    rotated 30 degrees about their normals (every corner over the 10-degree threshold)."""
    folder, path, doc = variant(NTMT, "flipped-w")
    tangents = Accessor(folder, doc, attribute(doc, "TANGENT"))
    for i in range(tangents.count):
        t = tangents.get(i)
        tangents.set(i, t[:3] + [-t[3]])
    tangents.save()
    report = inspect_json(path)
    expect_warning(report, "tangent-handedness", "flipped w")
    p = report and report["primitives"][0]
    if p and (p["tangent_w_corners"] != p["compared_corners"] or p["tangent_angle_corners"]):
        fail("flipped w: %s" % p)

    folder, path, doc = variant(NTMT, "rotated-tangents")
    tangents = Accessor(folder, doc, attribute(doc, "TANGENT"))
    normals = Accessor(folder, doc, attribute(doc, "NORMAL"))
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    for i in range(tangents.count):
        t, n = tangents.get(i), normals.get(i)
        cross = [n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2], n[0] * t[1] - n[1] * t[0]]
        tangents.set(i, [c * t[k] + s * cross[k] for k in range(3)] + [t[3]])
    tangents.save()
    report = inspect_json(path)
    expect_warning(report, "tangents-disagree", "rotated tangents")
    p = report and report["primitives"][0]
    if p and (p["tangent_angle_corners"] != p["compared_corners"] or abs(p["tangent_max_angle_deg"] - 30) > 0.5):
        fail("rotated tangents: %s" % p)
    if p and p["non_perpendicular_tangents"]:
        fail("rotated about the normal, the tangents stay perpendicular: %s" % p)


def case_extensions():
    """Extensions the renderer ignores are notes that say what is lost; supported ones none."""
    folder, path, doc = variant(NTT, "extensions")
    doc["extensionsUsed"] = ["KHR_materials_sheen", "KHR_materials_diffuse_transmission",
                             "KHR_texture_transform", "EXT_made_up"]
    save(path, doc)
    report = inspect_json(path)
    if report is None:
        return
    ignored = {e["name"]: e for e in report["extensions"] if not e["supported"]}
    if set(ignored) != {"KHR_materials_diffuse_transmission", "EXT_made_up"}:
        fail("ignored extensions: %s" % sorted(ignored))
    if "diffuse transmission" not in ignored.get("KHR_materials_diffuse_transmission", {}).get("effect", "") or \
            "unknown" not in ignored.get("EXT_made_up", {}).get("effect", ""):
        fail("extension effects: %s" % ignored)
    notes = findings_of(report, "unsupported-extension")
    if len(notes) != 2 or any(f["severity"] != "note" for f in notes):
        fail("unsupported-extension findings: %s" % notes)


def case_text():
    """The text report: every section, the findings with their codes; exit 0 with warnings
    unless --strict; --help."""
    code, out, err = run(os.path.join(ASSETS, "TextureTransformMultiTest/glTF/TextureTransformMultiTest.gltf"))
    if code != 0:
        fail("text: exit %d: %s" % (code, err))
    for needle in ("in file", "images[2] TestMap_Normal.png", "GPU memory with mips", "bc5", "primitives",
                   "normal maps", "green: +Y", "extensions", "KHR_materials_clearcoat",
                   "findings: 2 warnings", "[below-horizon]"):
        if needle not in out:
            fail("text report lacks '%s'" % needle)
    code, out, _ = run("--help")
    if code != 0 or "exit codes" not in out:
        fail("--help: exit %d" % code)


def case_bad_input():
    """Unreadable or bad files: exit 3 with a message naming the file; usage errors exit 2."""
    os.makedirs(WORK, exist_ok=True)
    text = os.path.join(WORK, "not-gltf.gltf")
    with open(text, "w") as f:
        f.write("this is not JSON")
    glb = os.path.join(WORK, "truncated.glb")
    with open(os.path.join(ASSETS, "Box/glTF-Binary/Box.glb"), "rb") as f:
        data = f.read()
    with open(glb, "wb") as f:
        f.write(data[:len(data) // 2])
    for path in (os.path.join(WORK, "missing.gltf"), text, glb):
        code, out, err = run(path)
        if code != 3 or path not in err or out:
            fail("%s: exit %d, stderr '%s', stdout %d bytes: expected 3 and a message naming the file" % (path, code, err.strip(), len(out)))
    for args in ([], ["--json"], ["a.gltf", "b.gltf"], ["--bogus", "a.gltf"], ["--tangent-threshold", "x", "a.gltf"],
                 ["--green-confidence", "2", "a.gltf"]):
        code, _, err = run(*args)
        if code != 2 or "usage" not in err:
            fail("inspect %s: exit %d, expected 2 with the usage" % (" ".join(args), code))


CASES = {
    "khronos": case_khronos,
    "green_known": case_green_known,
    "flipped_green": case_flipped_green,
    "height_map": case_height_map,
    "srgb_tagged": case_srgb_tagged,
    "zero_uvs": case_zero_uvs,
    "missing_uvs": case_missing_uvs,
    "missing_normals": case_missing_normals,
    "scaled_normals": case_scaled_normals,
    "bad_tangents": case_bad_tangents,
    "extensions": case_extensions,
    "text": case_text,
    "bad_input": case_bad_input,
}

if __name__ == "__main__":
    CASE, BUMPVIEW, MAP_VARIANT, ASSETS, WORK = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5]
    if not os.path.isdir(ASSETS):
        print("skipped: the shared assets are not at %s" % ASSETS)
        sys.exit(77)
    WORK = os.path.join(os.path.abspath(WORK), CASE)
    os.makedirs(WORK, exist_ok=True)
    CASES[CASE]()
    if failures:
        print("%d failures" % len(failures), file=sys.stderr)
        sys.exit(1)
    print("ok")
