"""Small normal maps of known normals for the encode tests, written as PNG (standard library only)."""
import math

from dds_check import write_png


def smooth_normal(x, y):
    """A smooth bump field, every normal within about 50 degrees of +z. Its bumps are 64 by 32
    texels whatever the map's size, so that a small map is a gentle patch of it."""
    u, v = (x + 0.5) / 64, (y + 0.5) / 48
    sx = 0.8 * math.sin(2 * math.pi * u) * math.cos(math.pi * v)
    sy = 0.8 * math.cos(3 * math.pi * v + 1.0)
    length = math.sqrt(sx * sx + sy * sy + 1)
    return (-sx / length, -sy / length, 1 / length)


def to_bytes(n):
    return [max(0, min(255, round((c * 0.5 + 0.5) * 255))) for c in n]


def write_map(path, width, height, channels=3):
    """Writes the map (RGB, or RGBA with an alpha ramp that must be ignored); returns the pixels."""
    pixels = []
    for y in range(height):
        for x in range(width):
            texel = to_bytes(smooth_normal(x, y))
            if channels == 4:
                texel.append((x * 37 + y * 11) % 256)
            pixels += texel
    write_png(path, width, height, channels, pixels)
    return bytes(pixels)


def write_grey(path, width, height):
    """A height map: one channel, which glTF would read as (L, L, L)."""
    pixels = bytes((x * 7 + y * 5) % 256 for y in range(height) for x in range(width))
    write_png(path, width, height, 1, pixels)
    return pixels


# name: (width, height, channels)
MAPS = {"bumps64x48": (64, 48, 3), "odd3x5": (3, 5, 4), "single1x1": (1, 1, 3)}
