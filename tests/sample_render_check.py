#!/usr/bin/env python3
"""samples/render_to_png, run as a user would: sample_render_check.py RENDER_TO_PNG BUMPVIEW ASSETS
GOLDEN_DIR WORK_DIR. Its PNG must be a 160x120 RGB image that `bumpview diff` finds within 40 dB of
the golden of the same asset and view (default, single-sampled as the goldens are), and a missing
file must fail naming it."""
import os
import struct
import subprocess
import sys

render, bumpview, assets, golden_dir, work = sys.argv[1:6]
asset = os.path.join(assets, "DamagedHelmet/glTF-Binary/DamagedHelmet.glb")
if not os.path.exists(asset):
    print("skipped: the shared assets are not at %s" % assets)
    sys.exit(77)
os.makedirs(work, exist_ok=True)
failures = []
out = os.path.join(work, "helmet.png")
if os.path.exists(out):
    os.remove(out)
result = subprocess.run([render, asset, out, "160", "120", "1"], capture_output=True, text=True)
if result.returncode != 0:
    failures.append("render_to_png: exit %d: %s" % (result.returncode, result.stderr))
else:
    with open(out, "rb") as f:
        head = f.read(33)
    width, height, depth, color = struct.unpack(">IIBB", head[16:26])
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR" or (width, height, depth, color) != (160, 120, 8, 2):
        failures.append("not a 160x120 8-bit RGB PNG: %r" % head)
    golden = os.path.join(golden_dir, "DamagedHelmet-pbr-rgb8-lit-160x120.png")
    diff = subprocess.run([bumpview, "diff", out, golden, "--threshold", "40"], capture_output=True, text=True)
    if diff.returncode != 0:
        failures.append("against %s: exit %d: %s%s" % (golden, diff.returncode, diff.stdout, diff.stderr))
    # The comparison can fail: the mirror test's golden is another picture.
    other = os.path.join(golden_dir, "NormalTangentMirrorTest-pbr-rgb8-lit-160x120.png")
    if subprocess.run([bumpview, "diff", out, other, "--threshold", "40"], capture_output=True).returncode != 1:
        failures.append("the render is within 40 dB of another asset's golden too")
missing = os.path.join(work, "missing.glb")
result = subprocess.run([render, missing, os.path.join(work, "never.png")], capture_output=True, text=True)
if result.returncode == 0 or missing not in result.stderr or os.path.exists(os.path.join(work, "never.png")):
    failures.append("missing file: exit %d, stderr %s" % (result.returncode, result.stderr))
for failure in failures:
    print("FAIL: " + failure, file=sys.stderr)
sys.exit(1 if failures else 0)
