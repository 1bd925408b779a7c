#!/usr/bin/env python3
"""An independent reader of the DDS files `bumpview encode` writes, in the standard library only.

It parses the header (DDS_HEADER and DDS_HEADER_DXT10, per Microsoft's DDS programming guide),
checks the DXGI format, the size and the mip count, decodes every level (BC5 per the Khronos Data
Format Specification's RGTC section, R8G8, R8G8B8A8, R16G16B16A16 half floats) into normals the way
shaders/normal_decode.glsl does, and compares them with a float mip chain built here from the source
image. Nothing of bumpview is imported: the point is a second opinion.

    dds_check.py FILE.dds FORMAT SOURCE.png    # prints each level's error, exit 1 on a failure
"""
import math
import struct
import sys
import zlib

DXGI = {"rgb8": 28, "rg8": 49, "oct8": 49, "bc5": 83, "bc5-driver": 83, "rgb16f": 10}
DXGI_NAMES = {28: "R8G8B8A8_UNORM", 49: "R8G8_UNORM", 83: "BC5_UNORM", 10: "R16G16B16A16_FLOAT"}

# Largest angle (degrees) between a decoded normal and the reference chain's, at level 0 and at
# the levels below it, for maps of unit normals within 60 degrees of +z that vary smoothly (as
# the tests generate them). Level 0 of rgb8 is the source's own bytes, so it is exact; the rest
# is 8-bit quantization (about 0.23 degrees per step of 2/255 at the worst tilt, doubled where
# z is rebuilt from x and y), BC5's 8-level palettes (coarser below level 0, where a 4x4 block
# spans more of the bumps) and half floats' 11-bit mantissas.
BOUNDS = {
    "rgb8": (0.001, 0.6),
    "rg8": (1.5, 1.5),
    "bc5": (2.5, 5.0),
    "bc5-driver": (3.0, 5.0),
    "oct8": (0.7, 0.7),
    "rgb16f": (0.05, 0.05),
}

# How far from unit length the stored vector may be, before the decode normalizes it: the
# quantization of one texel. For the formats that rebuild z this is how far |(x, y)| may pass 1.
UNIT_TOLERANCE = {
    "rgb8": math.sqrt(3) / 255 + 1e-6,
    "rg8": math.sqrt(2) / 255 + 1e-6,
    "bc5": 0.03,
    "bc5-driver": 0.03,
    "oct8": 2 / 255 + 1e-6,
    "rgb16f": 2e-3,
}


class DdsError(Exception):
    pass


def u32s(data, offset, count):
    return struct.unpack_from("<%dI" % count, data, offset)


def mip_count(width, height):
    return int(math.floor(math.log2(max(width, height)))) + 1


def level_size(size, level):
    return max(1, size >> level)


def level_bytes(dxgi, width, height):
    if dxgi == 83:
        return 16 * ((width + 3) // 4) * ((height + 3) // 4)
    return width * height * {28: 4, 49: 2, 10: 8}[dxgi]


def read_dds(path):
    """The header fields and each level's bytes; raises DdsError on anything malformed."""
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 148 or data[:4] != b"DDS ":
        raise DdsError("%s: not a DDS file (magic %r, %d bytes)" % (path, data[:4], len(data)))
    (size, flags, height, width, pitch, depth, mips) = u32s(data, 4, 7)
    if size != 124:
        raise DdsError("%s: DDS_HEADER.dwSize is %d, not 124" % (path, size))
    required = 0x1 | 0x2 | 0x4 | 0x1000  # CAPS, HEIGHT, WIDTH, PIXELFORMAT
    if flags & required != required:
        raise DdsError("%s: dwFlags 0x%x lacks CAPS|HEIGHT|WIDTH|PIXELFORMAT" % (path, flags))
    if mips > 1 and not flags & 0x20000:
        raise DdsError("%s: %d mip levels but no DDSD_MIPMAPCOUNT" % (path, mips))
    (pf_size, pf_flags) = u32s(data, 4 + 72, 2)
    fourcc = data[4 + 80:4 + 84]
    if pf_size != 32 or not pf_flags & 0x4 or fourcc != b"DX10":
        raise DdsError("%s: pixel format is not FourCC DX10 (%d, 0x%x, %r)" % (path, pf_size, pf_flags, fourcc))
    caps = u32s(data, 4 + 104, 1)[0]
    if not caps & 0x1000 or (mips > 1 and caps & 0x400008 != 0x400008):
        raise DdsError("%s: dwCaps 0x%x lacks TEXTURE (or COMPLEX|MIPMAP)" % (path, caps))
    (dxgi, dimension, misc, array_size, misc2) = u32s(data, 128, 5)
    if dxgi not in DXGI_NAMES:
        raise DdsError("%s: DXGI format %d is none of %s" % (path, dxgi, DXGI_NAMES))
    if dimension != 3 or array_size != 1 or misc & 0x4:
        raise DdsError("%s: not one 2D texture (dimension %d, array %d, misc 0x%x)" % (path, dimension, array_size, misc))
    compressed = dxgi == 83
    expected_pitch = level_bytes(dxgi, width, height) if compressed else level_bytes(dxgi, width, 1)
    if pitch != expected_pitch or bool(flags & 0x80000) != compressed or bool(flags & 0x8) == compressed:
        raise DdsError("%s: pitch/linear size %d (flags 0x%x), expected %d" % (path, pitch, flags, expected_pitch))
    levels, offset = [], 148
    for i in range(max(mips, 1)):
        w, h = level_size(width, i), level_size(height, i)
        n = level_bytes(dxgi, w, h)
        if offset + n > len(data):
            raise DdsError("%s: level %d (%dx%d) is cut short" % (path, i, w, h))
        levels.append((w, h, data[offset:offset + n]))
        offset += n
    if offset != len(data):
        raise DdsError("%s: %d bytes after the last level" % (path, len(data) - offset))
    return {"width": width, "height": height, "mips": mips, "dxgi": dxgi, "alpha_mode": misc2 & 7,
            "levels": levels}


def fixed_point_entry(r0, r1, k, steps):
    """Entry k of `steps` (7 or 5) from r0 toward r1 as a decoder in 16- and 8-bit integers may
    compute it (llvmpipe's does; its GPU check figure matches this to 1e-5 degrees): a weight
    floor(floor(255 * 64 / steps) * k / 64), about 255 k / steps, times r1 - r0 taken modulo
    2^16, the high byte of the 16-bit product, added to r0 modulo 256: off the exact value by less
    than 1.6 (of 255)."""
    weight = ((255 * 64) // steps * k) >> 6
    return (r0 + ((((r1 - r0) & 0xFFFF) * weight & 0xFFFF) >> 8)) & 0xFF


def bc4_block(block, to_8_bits=None):
    """The 16 values of one BC4 (RGTC1 unsigned) block as fractions in [0, 1], texel y*4+x.
    `to_8_bits` ("floor", "round" or "fixed") models a decoder that keeps interpolated values in
    8 bits: the exact value truncated, rounded, or as fixed_point_entry computes it."""
    r0, r1 = block[0], block[1]
    bits = int.from_bytes(block[2:8], "little")
    steps = 7 if r0 > r1 else 5
    if to_8_bits == "fixed":
        palette = [r0, r1] + [fixed_point_entry(r0, r1, k, steps) for k in range(1, steps)]
    else:
        palette = [r0, r1] + [((steps - k) * r0 + k * r1) / steps for k in range(1, steps)]
    if steps == 5:
        palette += [0, 255]
    if to_8_bits in ("floor", "round"):
        palette = [math.floor(p) if to_8_bits == "floor" else math.floor(p + 0.5) for p in palette]
    return [palette[(bits >> (3 * i)) & 7] / 255 for i in range(16)]


def decode_raw(fmt, w, h, data, bc5_8_bits=None):
    """Each texel's vector before normalization (z rebuilt where the format does)."""
    out = []
    if fmt in ("bc5", "bc5-driver"):
        bw = (w + 3) // 4
        red, green = {}, {}
        for by in range((h + 3) // 4):
            for bx in range(bw):
                at = 16 * (by * bw + bx)
                red[(bx, by)] = bc4_block(data[at:at + 8], bc5_8_bits)
                green[(bx, by)] = bc4_block(data[at + 8:at + 16], bc5_8_bits)
        for y in range(h):
            for x in range(w):
                k = (y % 4) * 4 + x % 4
                out.append(rebuild_z(red[(x // 4, y // 4)][k], green[(x // 4, y // 4)][k]))
        return out
    for i in range(w * h):
        if fmt == "rgb8":
            r, g, b, a = data[4 * i:4 * i + 4]
            if a != 255:
                raise DdsError("texel %d: alpha %d, not 255" % (i, a))
            out.append((r / 255 * 2 - 1, g / 255 * 2 - 1, b / 255 * 2 - 1))
        elif fmt == "rg8":
            out.append(rebuild_z(data[2 * i] / 255, data[2 * i + 1] / 255))
        elif fmt == "oct8":
            ex, ey = data[2 * i] / 255 * 2 - 1, data[2 * i + 1] / 255 * 2 - 1
            px, py = (ex + ey) / 2, (ex - ey) / 2
            out.append((px, py, 1 - abs(px) - abs(py)))
        elif fmt == "rgb16f":
            x, y, z, wv = struct.unpack_from("<4e", data, 8 * i)
            if wv != 1.0:
                raise DdsError("texel %d: w %g, not 1" % (i, wv))
            out.append((x, y, z))
    return out


def rebuild_z(r, g):
    x, y = r * 2 - 1, g * 2 - 1
    return (x, y, math.sqrt(max(0.0, 1 - x * x - y * y)))


def unit_excess(fmt, raw):
    """How far the stored vector is from unit length, in the sense UNIT_TOLERANCE bounds."""
    x, y, z = raw
    if fmt in ("rg8", "bc5", "bc5-driver"):
        return max(0.0, math.hypot(x, y) - 1)
    if fmt == "oct8":
        return max(0.0, -z)  # |px| + |py| past 1
    return abs(math.sqrt(x * x + y * y + z * z) - 1)


def normalize(v):
    length = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    return (0.0, 0.0, 1.0) if length == 0 else (v[0] / length, v[1] / length, v[2] / length)


def angle_deg(a, b):
    cx, cy, cz = a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]
    return math.degrees(math.atan2(math.sqrt(cx * cx + cy * cy + cz * cz), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]))


def bc5_8_bit_deviation(path):
    """The largest angle between the exact decode of a BC5 file and one that keeps the palette in
    8 bits (truncated, rounded, or in fixed point as fixed_point_entry): how far a GPU's decode may
    fairly stray from the exact one."""
    dds = read_dds(path)
    worst = 0.0
    for (w, h, data) in dds["levels"]:
        exact = decode_raw("bc5", w, h, data)
        for mode in ("floor", "round", "fixed"):
            coarse = decode_raw("bc5", w, h, data, mode)
            worst = max([worst] + [angle_deg(normalize(a), normalize(b)) for a, b in zip(exact, coarse)])
    return worst


# ---- the reference chain ------------------------------------------------------------------------

def source_vectors(width, height, channels, pixels):
    """2c - 1 per channel; one or two channels are grey (and alpha), read as (L, L, L)."""
    out = []
    for i in range(width * height):
        t = pixels[i * channels:(i + 1) * channels]
        c = (t[0], t[0], t[0]) if channels < 3 else t[:3]
        out.append(tuple(v / 255 * 2 - 1 for v in c))
    return out


def box_taps(source_size, size):
    """For each destination texel along an axis: (source index, share) of the interval it covers."""
    scale = source_size / size
    taps = []
    for i in range(size):
        start, end = i * scale, (i + 1) * scale
        row = []
        j = int(math.floor(start))
        while j < source_size and j < end:
            covered = min(end, j + 1) - max(start, j)
            if covered > 0:
                row.append((j, covered / scale))
            j += 1
        taps.append(row)
    return taps


def reference_chain(width, height, vectors):
    """Unit normals per level: level 0 normalized, then the area-weighted mean of the unit normals
    each texel covers, renormalized (means of means, which is the mean over level 0)."""
    means = [normalize(v) for v in vectors]
    levels = [(width, height, means)]
    w, h = width, height
    while w > 1 or h > 1:
        nw, nh = max(1, w // 2), max(1, h // 2)
        tx, ty = box_taps(w, nw), box_taps(h, nh)
        next_means = []
        for y in range(nh):
            for x in range(nw):
                s = [0.0, 0.0, 0.0]
                for (sy, wy) in ty[y]:
                    for (sx, wx) in tx[x]:
                        m = means[sy * w + sx]
                        for c in range(3):
                            s[c] += wy * wx * m[c]
                next_means.append(tuple(s))
        means, w, h = next_means, nw, nh
        levels.append((w, h, means))
    return [(w, h, [normalize(m) for m in ms]) for (w, h, ms) in levels]


# ---- PNG, for the command line --------------------------------------------------------------------

def read_png(path):
    """8-bit, non-interlaced PNG (grey, grey + alpha, RGB, RGBA): (width, height, channels, pixels)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise DdsError("%s: not a PNG file" % path)
    at, idat = 8, b""
    while at < len(data):
        (length,) = struct.unpack_from(">I", data, at)
        kind, body = data[at + 4:at + 8], data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            width, height, depth, color, _, _, interlace = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    channels = {0: 1, 4: 2, 2: 3, 6: 4}.get(color)
    if depth != 8 or channels is None or interlace:
        raise DdsError("%s: only 8-bit non-interlaced grey/RGB(A) PNG is read here" % path)
    raw, stride = zlib.decompress(idat), width * channels
    pixels, previous = bytearray(), bytearray(stride)
    for y in range(height):
        kind, row = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = row[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1:
                row[i] = (row[i] + a) & 255
            elif kind == 2:
                row[i] = (row[i] + b) & 255
            elif kind == 3:
                row[i] = (row[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                row[i] = (row[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        pixels += row
        previous = row
    return width, height, channels, bytes(pixels)


def write_png(path, width, height, channels, pixels):
    raw = b"".join(b"\0" + bytes(pixels[y * width * channels:(y + 1) * width * channels]) for y in range(height))

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    color = {1: 0, 2: 4, 3: 2, 4: 6}[channels]
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, color, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


# ---- the check --------------------------------------------------------------------------------------

def check(dds_path, fmt, width, height, channels, pixels, bounds=None):
    """Returns (failures, per-level figures) for a DDS of `fmt` made from the given source."""
    failures, figures = [], []
    dds = read_dds(dds_path)
    if dds["dxgi"] != DXGI[fmt]:
        failures.append("DXGI format %d (%s), expected %d for %s" % (dds["dxgi"], DXGI_NAMES[dds["dxgi"]], DXGI[fmt], fmt))
        return failures, figures
    if (dds["width"], dds["height"]) != (width, height):
        failures.append("size %dx%d, the source is %dx%d" % (dds["width"], dds["height"], width, height))
        return failures, figures
    if dds["mips"] != mip_count(width, height):
        failures.append("%d mip levels, expected %d" % (dds["mips"], mip_count(width, height)))
        return failures, figures
    reference = reference_chain(width, height, source_vectors(width, height, channels, pixels))
    bound0, bound_rest = bounds or BOUNDS[fmt]
    for i, ((w, h, data), (rw, rh, ref)) in enumerate(zip(dds["levels"], reference)):
        raw = decode_raw(fmt, w, h, data)
        angles = [angle_deg(normalize(v), r) for v, r in zip(raw, ref)]
        worst_unit = max(unit_excess(fmt, v) for v in raw)
        mean, worst = sum(angles) / len(angles), max(angles)
        figures.append((i, w, h, mean, worst, worst_unit))
        bound = bound0 if i == 0 else bound_rest
        if worst > bound:
            at = angles.index(worst)
            failures.append("level %d (%dx%d): texel (%d, %d) is %.4f degrees off the reference, more than %g"
                            % (i, w, h, at % w, at // w, worst, bound))
        if worst_unit > UNIT_TOLERANCE[fmt]:
            failures.append("level %d (%dx%d): a stored vector is %.5f off unit length, more than %.5f"
                            % (i, w, h, worst_unit, UNIT_TOLERANCE[fmt]))
    return failures, figures


def main(argv):
    if len(argv) != 4 or argv[2] not in DXGI:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    try:
        width, height, channels, pixels = read_png(argv[3])
        failures, figures = check(argv[1], argv[2], width, height, channels, pixels)
    except (DdsError, OSError) as error:
        print("dds_check: %s" % error, file=sys.stderr)
        return 1
    for (i, w, h, mean, worst, unit) in figures:
        print("level %2d %5dx%-5d mean %.4f max %.4f degrees; unit length off by %.5f" % (i, w, h, mean, worst, unit))
    for failure in failures:
        print("FAIL: %s: %s" % (argv[1], failure), file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
