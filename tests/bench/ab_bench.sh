#!/usr/bin/env bash
# Two builds of `bumpview shot` alternated run by run in one loop (a baseline, such as the commit
# before a change, and the build to measure): medians of the process's wall time, CPU time (user
# + system) and peak memory (max RSS) for each, their ratio, and whether the images are the same.
# usage: tests/bench/ab_bench.sh BASELINE_BUMPVIEW BUMPVIEW [RUNS] [ASSET] [SIZE]
set -euo pipefail
baseline=$1
measured=$2
runs=${3:-9}
asset=${4:-$(dirname "$0")/../../../shared/assets/DamagedHelmet/glTF-Binary/DamagedHelmet.glb}
size=${5:-1280x720}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for _ in $(seq "$runs"); do
    for which in baseline measured; do
        /usr/bin/time -f "$which %e %U %S %M" -o "$work/time" "${!which}" shot "$asset" \
            --output "$work/$which.png" --size "$size" 2>/dev/null
        cat "$work/time" >> "$work/times"
    done
done
python3 - "$work/times" "$runs" "$asset" "$size" <<'PY'
import statistics, sys
rows = {"baseline": [], "measured": []}
for line in open(sys.argv[1]):
    which, wall, user, system, peak = line.split()
    rows[which].append((float(wall) * 1000, (float(user) + float(system)) * 1000, int(peak) / 1024))
med = {w: [statistics.median(r[i] for r in rows[w]) for i in range(3)] for w in rows}
print("bumpview shot %s --size %s, median of %s alternating runs" % (sys.argv[3].split("/")[-1], sys.argv[4], sys.argv[2]))
print("%-30s %12s %12s %10s" % ("", "baseline", "measured", "ratio"))
for i, (name, unit) in enumerate((("wall, start to exit", "ms"), ("CPU time (user + system)", "ms"), ("peak memory (max RSS)", "MiB"))):
    print("%-30s %9.1f %s %9.1f %s %9.3f" % (name, med["baseline"][i], unit.ljust(3), med["measured"][i], unit.ljust(3), med["measured"][i] / med["baseline"][i]))
PY
# Pixels, not files: a change of PNG writer changes the bytes of the file and none of the image.
if cmp -s "$work/baseline.png" "$work/measured.png"; then
    echo "the two builds wrote the same PNG file"
elif "$measured" diff "$work/baseline.png" "$work/measured.png" | grep -q "(identical)"; then
    echo "the two builds wrote PNG files of the same pixels"
else
    echo "the two builds wrote different images:"
    "$measured" diff "$work/baseline.png" "$work/measured.png" || true
fi
