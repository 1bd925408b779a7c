#!/usr/bin/env python3
"""docs.api_example: the README's C example compiles, links against bumpview_core and renders.

  api_example.py CMAKE BUILD_DIR EXAMPLE BUMPVIEW ASSETS_DIR WORK_DIR

Builds the target docs_api_example (the README's ```c block, extracted at build time; it is not
part of the default build, so that a stale example fails this test and not everyone's build),
runs it in WORK_DIR without arguments (the built-in sample) and, when the shared assets are
there, on DamagedHelmet; each time out.png must be a 640x480 PNG that matches `bumpview shot`
of the same view (--yaw 30, 640x480) within the default threshold."""
import os
import shutil
import struct
import subprocess
import sys


def png_size(path):
    with open(path, "rb") as handle:
        head = handle.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        return None
    return struct.unpack(">II", head[16:24])


def main():
    if len(sys.argv) != 7:
        print(__doc__, file=sys.stderr)
        return 2
    cmake, build, example, bumpview, assets, work = sys.argv[1:]
    built = subprocess.run([cmake, "--build", build, "--target", "docs_api_example"],
                           capture_output=True, text=True)
    if built.returncode != 0:
        print("FAILED: the README's C example does not build:")
        print(built.stdout[-8000:] + built.stderr[-8000:])
        return 1
    print("built: the README's C example (target docs_api_example)")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    cases = [("the built-in sample", [])]
    helmet = os.path.join(assets, "DamagedHelmet", "glTF-Binary", "DamagedHelmet.glb")
    if os.path.isfile(helmet):
        cases.append(("DamagedHelmet", [helmet]))
    else:
        print(f"not run on DamagedHelmet: the shared assets are missing ({assets})")
    failures = 0
    for name, args in cases:
        out = os.path.join(work, "out.png")
        if os.path.exists(out):
            os.remove(out)
        done = subprocess.run([example, *args], cwd=work, capture_output=True, text=True, timeout=120)
        size = png_size(out) if os.path.exists(out) else None
        if done.returncode != 0 or size != (640, 480):
            print(f"FAILED on {name}: exit {done.returncode}, out.png {size or 'missing or not a PNG'}")
            print(done.stdout + done.stderr)
            failures += 1
            continue
        reference = os.path.join(work, "reference.png")
        shot = subprocess.run([bumpview, "shot", *args, "-o", reference, "--size", "640x480", "--yaw", "30"],
                              cwd=work, capture_output=True, text=True, timeout=120)
        diff = subprocess.run([bumpview, "diff", out, reference], cwd=work, capture_output=True,
                              text=True, timeout=60)
        if shot.returncode != 0 or diff.returncode != 0:
            print(f"FAILED on {name}: the example's image is not bumpview shot's of the same view")
            print(shot.stdout + shot.stderr + diff.stdout + diff.stderr)
            failures += 1
            continue
        print(f"ok on {name}: out.png 640x480; against bumpview shot --yaw 30: {diff.stdout.strip()}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
