#!/usr/bin/env python3
"""xwd_to_ppm.py IN.xwd OUT.ppm: what `xwd` read from the X server (a TrueColor ZPixmap, as Xvfb
gives at depth 24) as a binary PPM, so that bumpview diff can compare it with a screenshot."""
import struct
import sys


def main():
    data = open(sys.argv[1], "rb").read()
    # The header is 25 CARD32 in big-endian order (xwd writes it so), then the window's name.
    fields = struct.unpack(">25I", data[:100])
    (header_size, version, pixmap_format, depth, width, height, _xoffset, byte_order, _unit,
     _bit_order, _pad, bits_per_pixel, bytes_per_line, _visual_class, red_mask, green_mask,
     blue_mask, _bits_per_rgb, _colormap_entries, ncolors) = fields[:20]
    if version != 7 or pixmap_format != 2 or bits_per_pixel not in (24, 32):
        sys.exit(f"{sys.argv[1]}: not a 24/32-bit ZPixmap XWD (version {version}, "
                 f"format {pixmap_format}, {bits_per_pixel} bits per pixel)")
    at = header_size + 12 * ncolors  # the colour map entries are 12 bytes each
    step = bits_per_pixel // 8
    order = "little" if byte_order == 0 else "big"

    def shift(mask):
        return (mask & -mask).bit_length() - 1

    shifts = [shift(m) for m in (red_mask, green_mask, blue_mask)]
    out = bytearray()
    for y in range(height):
        row = data[at + y * bytes_per_line: at + y * bytes_per_line + width * step]
        for x in range(width):
            pixel = int.from_bytes(row[x * step: x * step + step], order)
            out += bytes((pixel >> s) & 0xFF for s in shifts)
    with open(sys.argv[2], "wb") as f:
        f.write(b"P6\n%d %d\n255\n" % (width, height))
        f.write(out)


main()
