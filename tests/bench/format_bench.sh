#!/usr/bin/env bash
# Normal-map storage formats on the shared assets' normal maps: GPU bytes, encode and upload time
# (medians of RUNS runs), mean / p99 / max error at level 0 and over the whole chain, and the GPU
# check (largest angle between the GPU's and the CPU's decode of the same texel).
#   tests/bench/format_bench.sh [BUMPVIEW] [RUNS] [ASSETS]
# Prints figures, never pass/fail. Errors and the GPU check are deterministic; times are not.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
bumpview=${1:-$here/../../build/bumpview}
runs=${2:-5}
assets=${3:-$here/../../../shared/assets}
maps=("$assets/DamagedHelmet/glTF/Default_normal.jpg" "$assets/NormalTangentTest/glTF/NormalTangentTest_Normal.png")
for map in "${maps[@]}"; do
    [ -f "$map" ] || { echo "format_bench: $map is missing (the shared assets)" >&2; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for map in "${maps[@]}"; do
    for format in rgb8 rg8 bc5 bc5-driver oct8 rgb16f; do
        for run in $(seq "$runs"); do
            "$bumpview" encode "$map" --format "$format" --json > "$work/$(basename "$map").$format.$run.json"
        done
    done
done

python3 - "$work" "$runs" "${maps[@]}" <<'PY'
import json, os, statistics, sys
work, runs, maps = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
formats = ["rgb8", "rg8", "bc5", "bc5-driver", "oct8", "rgb16f"]
for path in maps:
    name = os.path.basename(path)
    reports = {f: [json.load(open(os.path.join(work, "%s.%s.%d.json" % (name, f, r + 1))))
                   for r in range(runs)] for f in formats}
    first = reports["rgb8"][0]
    print("%s (%dx%d, %d channels): median of %d runs; errors in degrees against the float chain"
          % (name, first["width"], first["height"], first["channels"], runs))
    s = first["source"]
    print("  source: %d texels, %d below the horizon, %d far from unit length, grey %s"
          % (s["texels"], s["below_horizon"], s["far_from_unit"], s["grey"]))
    print("  %-10s %10s %8s %8s   %-23s   %-23s %9s" % ("format", "GPU bytes", "encode", "upload",
          "level 0 mean/p99/max", "chain mean/p99/max", "GPU-CPU"))
    for f in formats:
        r = [report["formats"][0] for report in reports[f]]
        t = lambda key: statistics.median(x["timings_ms"][key] for x in r)
        l0, chain = r[0]["levels"][0], r[0]["chain"]
        print("  %-10s %10d %6.1fms %6.1fms   %6.3f %6.3f %7.3f   %6.3f %6.3f %7.3f %9.2g"
              % (f, r[0]["gpu_bytes"], t("encode"), t("upload"), l0["mean_deg"], l0["p99_deg"],
                 l0["max_deg"], chain["mean_deg"], chain["p99_deg"], chain["max_deg"],
                 r[0]["gpu_check_max_deg"]))
    r = reports["rgb8"]
    print("  shared by every format (median over rgb8's runs): decode %.1f ms, chain %.1f ms (%d threads)"
          % (statistics.median(x["formats"][0]["timings_ms"]["decode"] for x in r),
             statistics.median(x["formats"][0]["timings_ms"]["chain"] for x in r), r[0]["formats"][0]["threads"]))
    print()
PY
