#!/usr/bin/env python3
"""Writes PNGs of every kind libpng's transforms must handle into OUT_DIR, for test_codecs to
decode through our codec and OpenImageIO: 1/2/4/8/16-bit grey, grey+alpha, RGB and RGBA at 8 and
16 bits, palettes with and without transparency, RGB with a tRNS colour key, and Adam7
interlacing. Made from first principles (zlib + CRC), so no image library is involved.
usage: make_png_kinds.py OUT_DIR"""
import os
import random
import struct
import sys
import zlib


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def pack_row(samples, depth):
    if depth >= 8:
        return b"".join(s.to_bytes(depth // 8, "big") for s in samples)
    out, bits, acc = bytearray(), 0, 0
    for s in samples:
        acc = (acc << depth) | s
        bits += depth
        if bits == 8:
            out.append(acc)
            bits, acc = 0, 0
    if bits:
        out.append(acc << (8 - bits))
    return bytes(out)


ADAM7 = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)]


def png(width, height, color_type, depth, pixel, extra=b"", interlace=False):
    """pixel(x, y) -> tuple of samples."""
    raw = bytearray()
    passes = ADAM7 if interlace else [(0, 0, 1, 1)]
    for x0, y0, dx, dy in passes:
        for y in range(y0, height, dy):
            xs = range(x0, width, dx)
            if not xs:
                continue
            raw += b"\x00" + pack_row([s for x in xs for s in pixel(x, y)], depth)
    header = struct.pack(">IIBBBBB", width, height, depth, color_type, 0, 0, 1 if interlace else 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + extra +
            chunk(b"IDAT", zlib.compress(bytes(raw))) + chunk(b"IEND", b""))


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    rng = random.Random(7)
    noise = {}

    def n(x, y, i, top):
        key = (x, y, i, top)
        if key not in noise:
            noise[key] = rng.randrange(top + 1)
        return noise[key]

    palette = chunk(b"PLTE", bytes(rng.randrange(256) for _ in range(16 * 3)))
    kinds = {
        "grey1": (0, 1, lambda x, y: (n(x, y, 0, 1),), b""),
        "grey2": (0, 2, lambda x, y: (n(x, y, 0, 3),), b""),
        "grey4": (0, 4, lambda x, y: (n(x, y, 0, 15),), b""),
        "grey8": (0, 8, lambda x, y: (n(x, y, 0, 255),), b""),
        "grey16": (0, 16, lambda x, y: (n(x, y, 0, 65535),), b""),
        "grey8_trns": (0, 8, lambda x, y: (n(x, y, 0, 3) * 85,), chunk(b"tRNS", struct.pack(">H", 85))),
        "grey_alpha8": (4, 8, lambda x, y: (n(x, y, 0, 255), n(x, y, 1, 255)), b""),
        "grey_alpha16": (4, 16, lambda x, y: (n(x, y, 0, 65535), n(x, y, 1, 65535)), b""),
        "rgb8": (2, 8, lambda x, y: tuple(n(x, y, i, 255) for i in range(3)), b""),
        "rgb16": (2, 16, lambda x, y: tuple(n(x, y, i, 65535) for i in range(3)), b""),
        "rgb8_trns": (2, 8, lambda x, y: tuple(n(x, y, 0, 1) * 200 for i in range(3)),
                      chunk(b"tRNS", struct.pack(">HHH", 200, 200, 200))),
        "rgba8": (6, 8, lambda x, y: tuple(n(x, y, i, 255) for i in range(4)), b""),
        "rgba16": (6, 16, lambda x, y: tuple(n(x, y, i, 65535) for i in range(4)), b""),
        "palette4": (3, 4, lambda x, y: (n(x, y, 0, 15),), palette),
        "palette8_trns": (3, 8, lambda x, y: (n(x, y, 0, 15),),
                          palette + chunk(b"tRNS", bytes(rng.randrange(256) for _ in range(10)))),
    }
    for name, (color_type, depth, pixel, extra) in kinds.items():
        for interlace in (False, True):
            data = png(13, 7, color_type, depth, pixel, extra, interlace)
            suffix = "_adam7" if interlace else ""
            with open(os.path.join(out, name + suffix + ".png"), "wb") as f:
                f.write(data)


if __name__ == "__main__":
    main()
