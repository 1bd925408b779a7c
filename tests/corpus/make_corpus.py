#!/usr/bin/env python3
"""Writes the malformed-input corpus: make_corpus.py OUT_DIR

Every case is derived from one small valid model built here (a textured triangle: a .gltf with a
.bin buffer and a PNG, or the same as a .glb), so that each case differs from a file that loads
in exactly the way its name says. Each case gets its own folder OUT_DIR/cases/NAME/ holding
NAME.gltf or NAME.glb and whatever files it needs; a folder OUT_DIR/cases/_outside/ holds the
files that escaping URIs and links point at. OUT_DIR/manifest.txt lists "NAME<TAB>MAIN FILE"
(relative to OUT_DIR/cases), one case a line, valid cases (named valid_*) included.

Standard library only; nothing here is committed as binary.
"""

import base64
import json
import os
import random
import shutil
import struct
import sys
import zlib

# ---- the valid base model ---------------------------------------------------------------------

# One triangle facing +Z with UVs; indices first so that every view starts 4-byte aligned.
INDICES = [0, 1, 2]
POSITIONS = [(-1.0, -1.0, 0.0), (1.0, -1.0, 0.0), (0.0, 1.0, 0.0)]
UVS = [(0.0, 1.0), (1.0, 1.0), (0.5, 0.0)]

UNSIGNED_BYTE, UNSIGNED_SHORT, FLOAT = 5121, 5123, 5126
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963


def pad4(data, fill=b"\0"):
    return data + fill * (-len(data) % 4)


def base_bin():
    """The buffer: indices (6 bytes + 2 padding), positions (36), UVs (24): 68 bytes."""
    data = pad4(struct.pack("<3H", *INDICES))
    data += b"".join(struct.pack("<3f", *p) for p in POSITIONS)
    data += b"".join(struct.pack("<2f", *uv) for uv in UVS)
    return data


def base_gltf(buffer_uri="base.bin", textured=True, image_uri="tex.png"):
    """The JSON of the valid model as a dict; `buffer_uri` None leaves the buffer to a GLB."""
    gltf = {
        "asset": {"version": "2.0", "generator": "bumpview make_corpus.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": "triangle"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 1}, "indices": 0, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.3, 0.2, 1.0]}}],
        "accessors": [
            {"bufferView": 0, "componentType": UNSIGNED_SHORT, "count": 3, "type": "SCALAR"},
            {"bufferView": 1, "componentType": FLOAT, "count": 3, "type": "VEC3",
             "min": [-1.0, -1.0, 0.0], "max": [1.0, 1.0, 0.0]},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 6, "target": ELEMENT_ARRAY_BUFFER},
            {"buffer": 0, "byteOffset": 8, "byteLength": 36, "target": ARRAY_BUFFER},
        ],
        "buffers": [{"byteLength": len(base_bin())}],
    }
    if buffer_uri is not None:
        gltf["buffers"][0]["uri"] = buffer_uri
    if textured:
        gltf["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 2
        gltf["accessors"].append({"bufferView": 2, "componentType": FLOAT, "count": 3, "type": "VEC2"})
        gltf["bufferViews"].append({"buffer": 0, "byteOffset": 44, "byteLength": 24, "target": ARRAY_BUFFER})
        gltf["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
        gltf["textures"] = [{"source": 0, "sampler": 0}]
        gltf["samplers"] = [{"magFilter": 9729, "minFilter": 9729}]
        gltf["images"] = [{"uri": image_uri}]
    return gltf


def png(width, height, seed=1):
    """A small RGB PNG (one zlib stream, filter 0 on every row) with a checker pattern."""
    def chunk(kind, payload):
        return (struct.pack(">I", len(payload)) + kind + payload +
                struct.pack(">I", zlib.crc32(kind + payload) & 0xFFFFFFFF))
    rows = b""
    for y in range(height):
        row = bytearray([0])
        for x in range(width):
            on = ((x // 4) + (y // 4) + seed) % 2
            row += bytes([200, 40, 40]) if on else bytes([240, 240, 240])
        rows += bytes(row)
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)  # 8-bit RGB
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows)) +
            chunk(b"IEND", b""))


def glb(json_bytes, bin_bytes=None):
    """A GLB container: header, JSON chunk (space-padded), optional BIN chunk (zero-padded)."""
    body = pad4(json_bytes, b" ")
    chunks = struct.pack("<I4s", len(body), b"JSON") + body
    if bin_bytes is not None:
        data = pad4(bin_bytes)
        chunks += struct.pack("<I4s", len(data), b"BIN\0") + data
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks


def dumps(gltf):
    return json.dumps(gltf, indent=1).encode()


def base_glb_bytes():
    return glb(dumps(base_gltf(buffer_uri=None, textured=False)), base_bin())


def data_uri(media_type, data):
    return "data:" + media_type + ";base64," + base64.b64encode(data).decode()


def textured_glb(image=None, view_length=None):
    """The textured model as a GLB with its PNG in bufferView 3, right after the geometry."""
    image = png(8, 8) if image is None else image
    data = base_bin() + pad4(image)
    gltf = base_gltf(buffer_uri=None)
    gltf["buffers"][0]["byteLength"] = len(data)
    gltf["bufferViews"].append({"buffer": 0, "byteOffset": len(base_bin()),
                                "byteLength": len(image) if view_length is None else view_length})
    gltf["images"] = [{"bufferView": 3, "mimeType": "image/png"}]
    return glb(dumps(gltf), data)


def draco_mesh(positions, faces, unique_id=0, components=3):
    """A Draco mesh (bitstream 2.2) in its simplest form: sequential encoding, raw indices,
    one float attribute with the generic (uncompressed) decoder."""
    out = b"DRACO" + bytes([2, 2, 1, 0]) + struct.pack("<H", 0)  # version 2.2, mesh, sequential
    out += varint(len(faces)) + varint(len(positions)) + bytes([1])  # counts, raw connectivity
    index = "<3B" if len(positions) < 256 else "<3H"
    out += b"".join(struct.pack(index, *face) for face in faces)
    out += bytes([1]) + varint(1)  # one attributes decoder with one attribute:
    out += bytes([0, 9, components, 0]) + varint(unique_id)  # POSITION, float32, n, not normalized
    out += bytes([0])  # the generic sequential decoder: the values as they are
    return out + b"".join(struct.pack("<%df" % components, *(list(p) + [0.0] * (components - 3)))
                          for p in positions)


def varint(value):
    out = bytearray()
    while True:
        out.append((value & 0x7F) | (0x80 if value > 0x7F else 0))
        value >>= 7
        if not value:
            return bytes(out)


def draco_gltf(payload, buffer_uri="draco.bin", attribute_id=0, index_type=UNSIGNED_SHORT):
    """The plain model with its triangle in a Draco payload: the accessors lose their views."""
    gltf = base_gltf(buffer_uri=buffer_uri, textured=False)
    gltf["extensionsUsed"] = gltf["extensionsRequired"] = ["KHR_draco_mesh_compression"]
    gltf["buffers"][0]["byteLength"] = len(pad4(payload))
    gltf["bufferViews"] = [{"buffer": 0, "byteOffset": 0, "byteLength": len(payload)}]
    for accessor in gltf["accessors"]:
        accessor.pop("bufferView")
    gltf["accessors"][0]["componentType"] = index_type
    prim(gltf)["extensions"] = {"KHR_draco_mesh_compression": {
        "bufferView": 0, "attributes": {"POSITION": attribute_id}}}
    return gltf


def patched(data, offset, value):
    """`data` with the little-endian uint32 at `offset` replaced."""
    out = bytearray(data)
    struct.pack_into("<I", out, offset, value)
    return bytes(out)


# ---- writing cases ----------------------------------------------------------------------------

class Corpus:
    def __init__(self, root):
        self.root = root
        self.cases = os.path.join(root, "cases")
        self.manifest = []
        self.outside = os.path.join(self.cases, "_outside")

    def folder(self, name):
        path = os.path.join(self.cases, name)
        os.makedirs(path)
        return path

    def write(self, folder, file_name, data):
        with open(os.path.join(folder, file_name), "wb") as f:
            f.write(data)

    def case(self, name, main, files):
        """A case NAME whose main file is NAME + `main` (".gltf" or ".glb"): `files` maps file
        names (the main file's as "") to bytes or dicts (written as JSON)."""
        folder = self.folder(name)
        for file_name, content in files.items():
            if isinstance(content, dict):
                content = dumps(content)
            self.write(folder, file_name or name + main, content)
        self.manifest.append((name, name + "/" + name + main))
        return folder

    def gltf(self, name, gltf, bin_bytes=None, texture=None):
        """A .gltf case with base.bin beside it (other bytes, or none with bin_bytes=False) and
        with tex.png when a texture is given."""
        files = {"": gltf}
        if bin_bytes is not False:
            files["base.bin"] = base_bin() if bin_bytes is None else bin_bytes
        if texture is not None:
            files["tex.png"] = texture
        return self.case(name, ".gltf", files)

    def glb(self, name, data):
        return self.case(name, ".glb", {"": data})

    def finish(self):
        with open(os.path.join(self.root, "manifest.txt"), "w") as f:
            for name, main in self.manifest:
                f.write(name + "\t" + main + "\n")


def edited(change, **base_options):
    """The base model's JSON after `change(gltf)` edited it in place."""
    gltf = base_gltf(**base_options)
    change(gltf)
    return gltf


def prim(gltf):
    return gltf["meshes"][0]["primitives"][0]


# ---- the cases --------------------------------------------------------------------------------

def valid_cases(c):
    """Cases that must render: without them a loader that rejects everything would pass."""
    c.gltf("valid_plain", base_gltf(textured=False))
    c.gltf("valid_textured", base_gltf(), texture=png(8, 8))
    c.glb("valid_binary", base_glb_bytes())
    # glTF 2.0 section 3.2: clients may ignore a UTF-8 byte order mark rather than reject it.
    c.gltf("valid_utf8_bom", b"\xef\xbb\xbf" + dumps(base_gltf(textured=False)))
    # Everything embedded: the buffer and the image as base64 data: URIs...
    gltf = base_gltf(buffer_uri=data_uri("application/octet-stream", base_bin()),
                     image_uri=data_uri("image/png", png(8, 8)))
    c.case("valid_data_uris", ".gltf", {"": gltf})
    # ...and in a GLB, the image in a bufferView after the geometry.
    c.glb("valid_binary_textured", textured_glb())
    triangle = draco_mesh(POSITIONS, [INDICES])
    c.case("valid_draco", ".gltf", {"": draco_gltf(triangle), "draco.bin": pad4(triangle)})
    c.glb("valid_draco_binary", glb(dumps(draco_gltf(triangle, buffer_uri=None)), triangle))


def glb_cases(c):
    good = base_glb_bytes()
    json_length = struct.unpack_from("<I", good, 12)[0]
    bin_header = 20 + json_length
    c.glb("glb_empty", b"")
    c.glb("glb_cut_in_header", good[:10])
    c.glb("glb_cut_in_json", good[:20 + json_length // 2])
    c.glb("glb_cut_in_bin", good[:bin_header + 8 + 20])
    c.glb("glb_bad_magic", b"glTf" + good[4:])
    c.glb("glb_version_1", patched(good, 4, 1))
    c.glb("glb_length_too_large", patched(good, 8, len(good) + 64))
    c.glb("glb_length_too_small", patched(good, 8, len(good) - 8))
    c.glb("glb_json_chunk_past_end", patched(good, 12, 0x7FFFFFF0))
    # The BIN chunk's length counts its own 8-byte header as data: 8 bytes past the file's end.
    bin_length = len(good) - bin_header
    c.glb("glb_bin_chunk_past_end",
          patched(good, bin_header, bin_length).replace(b'"byteLength": 68', b'"byteLength": %d' % bin_length))
    # A BIN chunk where the JSON chunk must be.
    data = pad4(base_bin())
    c.glb("glb_no_json_chunk",
          struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(data)) + struct.pack("<I4s", len(data), b"BIN\0") + data)
    gltf = base_gltf(buffer_uri=None, textured=False)
    gltf["buffers"][0]["byteLength"] = 0
    c.glb("glb_buffer_length_zero", glb(dumps(gltf), base_bin()))
    gltf["buffers"][0]["byteLength"] = 1000
    c.glb("glb_buffer_longer_than_bin", glb(dumps(gltf), base_bin()))
    c.glb("glb_image_view_past_buffer", textured_glb(view_length=4096))


def json_cases(c):
    text = dumps(base_gltf(textured=False))
    c.gltf("json_empty", b"")
    c.gltf("json_trailing_comma", text.replace(b'"bumpview make_corpus.py"', b'"bumpview make_corpus.py",'))
    c.gltf("json_cut_in_half", text[:len(text) // 2])
    c.gltf("json_single_quotes", text.replace(b'"asset"', b"'asset'"))
    c.gltf("json_top_level_array", b"[" + text + b"]")
    c.gltf("json_random_bytes", random.Random(11).randbytes(512))
    # 100000 nested arrays in a node's extras: parsers that recurse run out of stack.
    c.gltf("json_deep_nesting", text.replace(b'"name": "triangle"',
                                             b'"name": "triangle", "extras": ' + b"[" * 100000 + b"]" * 100000))
    utf16 = dumps(base_gltf(textured=False)).decode()
    c.gltf("json_utf16le_bom", b"\xff\xfe" + utf16.encode("utf-16-le"))
    c.gltf("json_utf16le_no_bom", utf16.encode("utf-16-le"))
    c.gltf("json_no_asset", edited(lambda g: g.pop("asset"), textured=False))
    c.gltf("json_number_overflow", text.replace(b'"count": 3', b'"count": 1e400', 1))


def type_cases(c):
    def g(name, change):
        c.gltf(name, edited(change, textured=False))
    g("type_accessors_number", lambda g: g.update(accessors=5))
    g("type_count_string", lambda g: g["accessors"][1].update(count="3"))
    g("type_mesh_index_string", lambda g: g["nodes"][0].update(mesh="0"))
    g("type_children_not_array", lambda g: g["nodes"][0].update(children=1))
    g("type_component_type_unknown", lambda g: g["accessors"][1].update(componentType=5000))
    g("type_index_too_large", lambda g: g["nodes"][0].update(mesh=1 << 32))  # an int would wrap to 0


def range_cases(c):
    def g(name, change, **options):
        c.gltf(name, edited(change, textured=False), **options)
    g("range_accessor_past_view", lambda g: g["accessors"][1].update(byteOffset=8))
    g("range_view_past_buffer", lambda g: g["bufferViews"][1].update(byteLength=64))
    g("range_stride_too_small", lambda g: g["bufferViews"][1].update(byteStride=4))
    # (2^62 - 1) * 252 wraps around 64 bits: a naive end = offset + count * stride passes.
    g("range_count_stride_overflow", lambda g: (g["bufferViews"][1].update(byteStride=252),
                                                g["accessors"][1].update(count=(1 << 62) + 1)))
    g("range_count_2_40_no_view", lambda g: (g["accessors"][1].pop("bufferView"),
                                             g["accessors"][1].update(count=1 << 40)))
    g("range_count_2_40_in_view", lambda g: g["accessors"][1].update(count=1 << 40))
    # 2^62 VEC3 floats: the byte count 2^62 * 3 * 4 wraps to zero in 64 bits.
    g("range_count_2_62_no_view", lambda g: (g["accessors"][1].pop("bufferView"),
                                             g["accessors"][1].update(count=1 << 62)))
    g("range_index_count_2_62", lambda g: g["accessors"][0].update(count=1 << 62))
    bad = bytearray(base_bin())
    struct.pack_into("<3H", bad, 0, 0, 1, 3)
    g("range_index_equals_vertex_count", lambda g: None, bin_bytes=bytes(bad))
    # A sparse accessor whose one index (3, as an unsigned short at offset 0) is past its count 3.
    sparse = bytearray(base_bin())
    struct.pack_into("<H", sparse, 0, 3)
    g("range_sparse_index_out_of_range", lambda g: g["accessors"][1].update(sparse={
        "count": 1, "indices": {"bufferView": 0, "componentType": UNSIGNED_SHORT},
        "values": {"bufferView": 1}}), bin_bytes=bytes(sparse))


def reference_cases(c):
    def g(name, change, textured=False):
        c.gltf(name, edited(change, textured=textured), texture=png(8, 8) if textured else None)
    g("ref_accessor", lambda g: prim(g)["attributes"].update(POSITION=9))
    g("ref_index_accessor", lambda g: prim(g).update(indices=9))
    g("ref_buffer_view", lambda g: g["accessors"][1].update(bufferView=9))
    g("ref_buffer", lambda g: g["bufferViews"][1].update(buffer=9))
    g("ref_material", lambda g: prim(g).update(material=9))
    g("ref_texture", lambda g: g["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"].update(index=9),
      textured=True)
    g("ref_image", lambda g: g["textures"][0].update(source=9), textured=True)
    g("ref_mesh", lambda g: g["nodes"][0].update(mesh=9))
    g("ref_node", lambda g: g["scenes"][0].update(nodes=[9]))


def file_cases(c):
    os.makedirs(c.outside)
    c.write(c.outside, "secret.bin", base_bin())
    c.write(c.outside, "secret.png", png(8, 8))
    c.gltf("file_missing_bin", base_gltf(buffer_uri="nothere.bin", textured=False), bin_bytes=False)
    c.gltf("file_missing_image", base_gltf(image_uri="nothere.png"))
    c.gltf("file_bin_wrong_size", base_gltf(textured=False), bin_bytes=base_bin()[:40])
    c.gltf("file_uri_dotdot", base_gltf(buffer_uri="../_outside/secret.bin", textured=False), bin_bytes=False)
    c.gltf("file_uri_absolute", base_gltf(buffer_uri="/etc/passwd", textured=False), bin_bytes=False)
    folder = c.gltf("file_symlink_outside", base_gltf(buffer_uri="link.bin", textured=False), bin_bytes=False)
    os.symlink("../_outside/secret.bin", os.path.join(folder, "link.bin"))
    folder = c.gltf("file_image_symlink_outside", base_gltf(image_uri="link.png"))
    os.symlink("../_outside/secret.png", os.path.join(folder, "link.png"))
    # 64x64 against --max-image-size 16; a 2 MiB buffer against --max-buffer-size 1 (MiB).
    c.gltf("limit_image_size", base_gltf(), texture=png(64, 64))
    big = base_bin() + b"\0" * (2 << 20)
    gltf = base_gltf(textured=False)
    gltf["buffers"][0]["byteLength"] = len(big)
    c.gltf("limit_buffer_size", gltf, bin_bytes=big)
    c.gltf("image_not_an_image", base_gltf(), texture=b"this is not a PNG, only text\n" * 8)
    c.gltf("image_truncated_png", base_gltf(), texture=png(16, 16)[:60])
    gltf = base_gltf(buffer_uri=None, textured=False)
    gltf["buffers"][0]["uri"] = "data:application/octet-stream,not base64 at all"
    c.gltf("data_uri_not_base64", gltf, bin_bytes=False)
    gltf["buffers"][0]["uri"] = "data:application/octet-stream;base64,!!!!****????"
    c.gltf("data_uri_bad_base64", gltf, bin_bytes=False)
    gltf["buffers"][0]["uri"] = data_uri("application/octet-stream", base_bin()[:60])
    c.gltf("data_uri_wrong_length", gltf, bin_bytes=False)


def graph_cases(c):
    def two_nodes(g):
        g["nodes"] = [{"mesh": 0, "children": [1]}, {"mesh": 0, "children": [0]}]
    c.gltf("graph_cycle_two_nodes", edited(two_nodes, textured=False))
    c.gltf("graph_own_child", edited(lambda g: g["nodes"][0].update(children=[0]), textured=False))

    def cycle_three(g):
        g["nodes"] = [{"mesh": 0}, {"children": [2]}, {"children": [3]}, {"children": [1]}]
    c.gltf("graph_cycle_unreached", edited(cycle_three, textured=False))

    def two_parents(g):
        g["nodes"] = [{"children": [2]}, {"children": [2]}, {"mesh": 0}]
        g["scenes"][0]["nodes"] = [0, 1]
    c.gltf("graph_two_parents", edited(two_parents, textured=False))

    c.gltf("scene_index_out_of_range", edited(lambda g: g.update(scene=5), textured=False))
    c.gltf("scene_flag_out_of_range", base_gltf(textured=False))  # run with --scene 9


def extension_cases(c):
    def required(g):
        g["extensionsUsed"] = ["KHR_bogus_extension"]
        g["extensionsRequired"] = ["KHR_bogus_extension"]
    c.gltf("ext_required_unsupported", edited(required, textured=False))

    def draco(view):
        def change(g):
            g["extensionsUsed"] = ["KHR_draco_mesh_compression"]
            g["extensionsRequired"] = ["KHR_draco_mesh_compression"]
            g["bufferViews"].append({"buffer": 0, "byteOffset": 8, "byteLength": 60})
            g["accessors"][1].pop("bufferView")
            g["accessors"][0].pop("bufferView")
            prim(g)["extensions"] = {"KHR_draco_mesh_compression": {
                "bufferView": view, "attributes": {"POSITION": 0}}}
        return change
    garbage = base_bin()[:8] + random.Random(5).randbytes(60)
    c.gltf("draco_garbage_payload", edited(draco(2), textured=False), bin_bytes=garbage)

    # The same garbage in a mesh that only a node outside the scene uses: never decoded, so the
    # file renders (the drawn mesh is a plain, unindexed copy whose positions, left without a
    # bufferView by the Draco edit, are zeros).
    def draco_unreached(g):
        plain = json.loads(json.dumps(prim(g)))
        plain.pop("indices")
        draco(2)(g)
        g["meshes"].append({"primitives": [plain]})
        g["nodes"][0]["mesh"] = 1
        g["nodes"].append({"mesh": 0})
    c.gltf("valid_draco_garbage_unreached", edited(draco_unreached, textured=False), bin_bytes=garbage)

    def draco_no_indices(g):
        draco(2)(g)
        prim(g).pop("indices")
    # Without indices nothing else fails: the accessors would be read as zeros.
    c.gltf("draco_garbage_no_indices", edited(draco_no_indices, textured=False), bin_bytes=garbage)
    # Valid Draco data that tinygltf would crash on: an attribute id the data does not hold (it
    # dereferences NULL), 9 components (it copies them into a 4-element array on the stack).
    triangle = draco_mesh(POSITIONS, [INDICES])
    c.case("draco_unknown_attribute_id", ".gltf", {"": draco_gltf(triangle, attribute_id=7),
                                                    "draco.bin": pad4(triangle)})
    nine = draco_mesh(POSITIONS, [INDICES], components=9)
    c.case("draco_nine_components", ".gltf", {"": draco_gltf(nine), "draco.bin": pad4(nine)})
    # 300 points cannot be indexed with the accessor's unsigned bytes.
    many = [(float(i % 20), float(i // 20), 0.0) for i in range(300)]
    wide = draco_mesh(many, [(i, i + 1, i + 2) for i in range(0, 300, 3)])
    c.case("draco_indices_too_narrow", ".gltf", {"": draco_gltf(wide, index_type=UNSIGNED_BYTE), "draco.bin": pad4(wide)})
    c.gltf("draco_buffer_view_out_of_range", edited(draco(40), textured=False), bin_bytes=garbage)

    def draco_overrun(g):
        draco(2)(g)
        g["bufferViews"][2]["byteLength"] = 1 << 30
    c.gltf("draco_view_past_buffer", edited(draco_overrun, textured=False), bin_bytes=garbage)

    def draco_bad_accessor(g):
        draco(2)(g)
        prim(g)["attributes"]["POSITION"] = 40
    c.gltf("draco_attribute_accessor_out_of_range", edited(draco_bad_accessor, textured=False),
           bin_bytes=garbage)


def unused_tail_cases(c):
    """A buffer of which over 1 MiB is not needed is read only in the needed ranges (of its file or
    of a GLB's BIN chunk; see gltf_ranges.h): what it loads and the errors it gives must be the
    same as for a buffer read whole, sizes named as the file gives them."""
    tail = b"\x5a" * (2 << 20)  # after the triangle: 2 MiB that no bufferView of the scene reaches
    big = base_bin() + tail

    def tailed(change=lambda g: None, **options):
        gltf = edited(change, textured=False, **options)
        gltf["buffers"][0]["byteLength"] = len(big)
        # An unreached bufferView and an image no material uses, in the tail.
        gltf["bufferViews"].append({"buffer": 0, "byteOffset": len(base_bin()) + 4096, "byteLength": 4096})
        gltf["images"] = [{"bufferView": len(gltf["bufferViews"]) - 1, "mimeType": "image/png"}]
        return gltf
    c.gltf("valid_unused_tail", tailed(), bin_bytes=big)
    c.glb("valid_unused_tail_binary", glb(dumps(tailed(buffer_uri=None)), big))
    # The PNG of a drawn material after the tail: its bufferView moves in the compacted buffer.
    image = png(8, 8)
    gltf = base_gltf(buffer_uri=None)
    gltf["buffers"][0]["byteLength"] = len(big) + len(image)
    gltf["bufferViews"].append({"buffer": 0, "byteOffset": len(big), "byteLength": len(image)})
    gltf["images"] = [{"bufferView": 3, "mimeType": "image/png"}]
    c.glb("valid_unused_tail_image_after", glb(dumps(gltf), big + image))
    # A second buffer (2 MiB) of which the drawn scene needs nothing: none of it is read.
    gltf = base_gltf(textured=False)
    gltf["buffers"].append({"uri": "unused.bin", "byteLength": len(tail)})
    gltf["bufferViews"].append({"buffer": 1, "byteOffset": 0, "byteLength": len(tail)})
    c.case("valid_unused_buffer", ".gltf", {"": gltf, "base.bin": base_bin(), "unused.bin": tail})
    c.gltf("range_accessor_past_view_unused_tail", tailed(lambda g: g["accessors"][1].update(byteOffset=8)),
           bin_bytes=big)
    c.gltf("range_view_past_buffer_unused_tail",
           tailed(lambda g: g["bufferViews"][1].update(byteLength=len(big))), bin_bytes=big)
    c.glb("range_view_past_buffer_unused_tail_binary",
          glb(dumps(tailed(lambda g: g["bufferViews"][1].update(byteLength=len(big)), buffer_uri=None)), big))
    c.gltf("ref_buffer_view_unused_tail", tailed(lambda g: g["accessors"][1].update(bufferView=9)), bin_bytes=big)
    c.gltf("file_bin_wrong_size_unused_tail", tailed(), bin_bytes=big[:-4])
    folder = c.gltf("file_symlink_outside_unused_tail", tailed(buffer_uri="link.bin"), bin_bytes=False)
    c.write(c.outside, "secret_big.bin", big)
    os.symlink("../_outside/secret_big.bin", os.path.join(folder, "link.bin"))


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_corpus.py OUT_DIR")
    root = sys.argv[1]
    shutil.rmtree(os.path.join(root, "cases"), ignore_errors=True)
    corpus = Corpus(root)
    os.makedirs(corpus.cases)
    for group in (valid_cases, glb_cases, json_cases, type_cases, range_cases, reference_cases,
                  file_cases, graph_cases, extension_cases, unused_tail_cases):
        group(corpus)
    corpus.finish()


if __name__ == "__main__":
    main()
