#!/usr/bin/env python3
"""dds_check.py against DDS files written by hand here: its reader and decoders must be right
before they can judge bumpview's files. Standard library only."""
import math
import os
import struct
import sys
import tempfile

import dds_check

failures = []


def expect(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL: " + message, file=sys.stderr)


def dds_bytes(width, height, dxgi, levels, mips=None, fourcc=b"DX10", extra=b""):
    compressed = dxgi == 83
    mips = len(levels) if mips is None else mips
    flags = 0x1 | 0x2 | 0x4 | 0x1000 | 0x20000 | (0x80000 if compressed else 0x8)
    known = dxgi in dds_check.DXGI_NAMES
    pitch = 0 if not known else dds_check.level_bytes(dxgi, width, height) if compressed else dds_check.level_bytes(dxgi, width, 1)
    header = struct.pack("<7I", 124, flags, height, width, pitch, 0, mips) + b"\0" * 44
    header += struct.pack("<2I", 32, 0x4) + fourcc + b"\0" * 20
    header += struct.pack("<5I", 0x1000 | (0x400008 if mips > 1 else 0), 0, 0, 0, 0)
    header += struct.pack("<5I", dxgi, 3, 0, 1, 0)
    return b"DDS " + header + b"".join(levels) + extra


def write(directory, name, content):
    path = os.path.join(directory, name)
    with open(path, "wb") as f:
        f.write(content)
    return path


def bc4(r0, r1, codes):
    bits = 0
    for i, code in enumerate(codes):
        bits |= code << (3 * i)
    return bytes([r0, r1]) + bits.to_bytes(6, "little")


def main():
    with tempfile.TemporaryDirectory() as work:
        # BC5 palettes, both modes, against the Data Format Specification's formulas by hand.
        red = bc4(200, 100, list(range(8)) * 2)
        green = bc4(40, 90, list(range(8)) * 2)
        values = dds_check.bc4_block(red)
        expected = [200, 100, (6 * 200 + 100) / 7, (5 * 200 + 2 * 100) / 7, (4 * 200 + 3 * 100) / 7,
                    (3 * 200 + 4 * 100) / 7, (2 * 200 + 5 * 100) / 7, (200 + 6 * 100) / 7]
        expect(all(abs(values[i] - expected[i] / 255) < 1e-12 for i in range(8)), "BC4 six-value palette: %s" % values[:8])
        values = dds_check.bc4_block(green)
        expected = [40, 90, (4 * 40 + 90) / 5, (3 * 40 + 2 * 90) / 5, (2 * 40 + 3 * 90) / 5, (40 + 4 * 90) / 5, 0, 255]
        expect(all(abs(values[i] - expected[i] / 255) < 1e-12 for i in range(8)), "BC4 four-value palette: %s" % values[:8])
        # A 5x3 BC5 texture: two blocks across, texel (4, 0) is in the second block's first column.
        flat = bc4(128, 128, [0] * 16)
        tilted = bc4(255, 0, [1] * 16)  # every texel code 1: red_1 = 0
        level0 = flat + flat + tilted + flat
        level1 = flat + flat  # 2x1
        level2 = flat + flat  # 1x1
        path = write(work, "bc5.dds", dds_bytes(5, 3, 83, [level0, level1, level2]))
        dds = dds_check.read_dds(path)
        expect((dds["width"], dds["height"], dds["mips"], dds["dxgi"]) == (5, 3, 3, 83), "BC5 header: %s" % dds)
        raw = dds_check.decode_raw("bc5", 5, 3, level0)
        expect(abs(raw[0][0] - (128 / 255 * 2 - 1)) < 1e-12, "BC5 texel (0, 0): %s" % (raw[0],))
        expect(abs(raw[4][0] + 1) < 1e-12 and abs(raw[4][2]) < 1e-6, "BC5 texel (4, 0) must be (-1, g, 0): %s" % (raw[4],))

        # RG8, RGBA8 and RGBA16F levels of a 2x1 map, and their z and w.
        rg = bytes([255, 128, 128, 128])
        raw = dds_check.decode_raw("rg8", 2, 1, rg)
        expect(abs(raw[0][0] - 1) < 1e-12 and raw[0][2] < 0.1, "RG8 texel 0: %s" % (raw[0],))
        expect(abs(raw[1][2] - 1) < 1e-3, "RG8 texel 1: %s" % (raw[1],))
        raw = dds_check.decode_raw("oct8", 1, 1, bytes([128, 128]))
        expect(abs(dds_check.normalize(raw[0])[2] - 1) < 1e-3, "oct8 centre is +z: %s" % (raw[0],))
        raw = dds_check.decode_raw("oct8", 1, 1, bytes([255, 128]))
        expect(abs(raw[0][0] - 0.5) < 0.01 and abs(raw[0][1] - 0.5) < 0.01 and abs(raw[0][2]) < 0.01,
               "oct8 (255, 128) is the rim between +x and +y: %s" % (raw[0],))
        raw = dds_check.decode_raw("rgb8", 1, 1, bytes([128, 128, 255, 255]))
        expect(abs(raw[0][2] - 1) < 1e-12, "RGBA8 texel: %s" % (raw[0],))
        try:
            dds_check.decode_raw("rgb8", 1, 1, bytes([128, 128, 255, 7]))
            expect(False, "alpha 7 was accepted")
        except dds_check.DdsError:
            pass
        half = struct.pack("<4e", 0.6, -0.8, 0.0, 1.0)
        raw = dds_check.decode_raw("rgb16f", 1, 1, half)
        expect(abs(raw[0][0] - 0.6) < 1e-3 and abs(raw[0][1] + 0.8) < 1e-3, "RGBA16F texel: %s" % (raw[0],))

        # The whole check, on a hand-encoded RG8 file of a 2x2 map and its mips.
        pixels = bytes([128, 128, 255] * 4)
        path = write(work, "rg8.dds", dds_bytes(2, 2, 49, [bytes([128, 128] * 4), bytes([128, 128])]))
        problems, figures = dds_check.check(path, "rg8", 2, 2, 3, pixels)
        expect(not problems and len(figures) == 2, "flat RG8 map: %s %s" % (problems, figures))
        problems, _ = dds_check.check(path, "rgb8", 2, 2, 3, pixels)
        expect(problems and "DXGI format 49" in problems[0], "RG8 taken for RGBA8: %s" % problems)
        bent = write(work, "bent.dds", dds_bytes(2, 2, 49, [bytes([128, 128] * 3 + [200, 128]), bytes([128, 128])]))
        problems, _ = dds_check.check(bent, "rg8", 2, 2, 3, pixels)
        expect(problems and "level 0" in problems[0], "a bent texel passed: %s" % problems)

        # The reference chain of a 3x1 map: level 1 (1x1) is the mean of all three.
        chain = dds_check.reference_chain(3, 1, [(1, 0, 0), (0, 1, 0), (0, 0, 1)])
        expect(len(chain) == 2 and all(abs(c - 1 / math.sqrt(3)) < 1e-12 for c in chain[1][2][0]), "3x1 chain: %s" % chain)
        taps = dds_check.box_taps(5, 2)
        expect(taps == [[(0, 0.4), (1, 0.4), (2, 0.2)], [(2, 0.2), (3, 0.4), (4, 0.4)]], "taps 5 -> 2: %s" % taps)

        # Malformed files: each must be refused with a reason.
        good = dds_bytes(2, 2, 49, [bytes(8), bytes(2)])
        for name, content, reason in [
            ("magic", b"XDS " + good[4:], "not a DDS"),
            ("short", good[:-1], "cut short"),
            ("long", good + b"\0", "after the last level"),
            ("fourcc", dds_bytes(2, 2, 49, [bytes(8), bytes(2)], fourcc=b"DXT5"), "DX10"),
            ("format", dds_bytes(2, 2, 61, [bytes(8), bytes(2)]), "DXGI format 61"),
        ]:
            try:
                dds_check.read_dds(write(work, name + ".dds", content))
                expect(False, "%s: accepted" % name)
            except dds_check.DdsError as error:
                expect(reason in str(error), "%s: '%s' lacks '%s'" % (name, error, reason))

        # PNG round trip of the test maps' writer and reader, filter type 0 and grey.
        dds_check.write_png(os.path.join(work, "g.png"), 3, 2, 1, bytes(range(6)))
        expect(dds_check.read_png(os.path.join(work, "g.png")) == (3, 2, 1, bytes(range(6))), "grey PNG round trip")
    print("dds_check self-test: %d failures" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
