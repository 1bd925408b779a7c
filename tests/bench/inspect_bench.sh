#!/usr/bin/env bash
# Benchmark of `bumpview inspect` on a file (default DamagedHelmet.glb): median wall time from
# process start to exit and median CPU time (user + system) over RUNS runs, the report's own
# inspect_ms split into loading (parse, conversion, image decoding: the normal map's pixels and
# the other images' sizes) and the measures; the baseline, alternating in the same run, is
# `bumpview --version`: starting the process with no work.
# usage: tests/bench/inspect_bench.sh [BUMPVIEW] [RUNS] [FILE]
set -euo pipefail
bumpview=${1:-build/bumpview}
runs=${2:-11}
file=${3:-../shared/assets/DamagedHelmet/glTF-Binary/DamagedHelmet.glb}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
TIMEFORMAT='%R %U %S'

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

"$bumpview" inspect "$file" >/dev/null # warm the file cache
for ((i = 0; i < runs; i++)); do
    { time "$bumpview" --version >/dev/null; } 2>>"$work/start"
    { time "$bumpview" inspect --json "$file" >"$work/report.json"; } 2>>"$work/inspect"
    python3 -c '
import json, sys
r = json.load(open(sys.argv[1]))
load = r["load"]["parse_ms"] + r["load"]["convert_ms"] + r["load"]["image_decode_ms"]
print(r["inspect_ms"], load, r["inspect_ms"] - load)' "$work/report.json" >>"$work/phases"
done

column() { awk -v c="$1" '{ print $c }' "$2" | median; }
wall=$(column 1 "$work/inspect")
cpu=$(awk '{ print $2 + $3 }' "$work/inspect" | median)
start=$(column 1 "$work/start")
start_cpu=$(awk '{ print $2 + $3 }' "$work/start" | median)
echo "bumpview inspect $(basename "$file"), median of $runs runs ($(nproc) cores, $(uname -m)); load average: $(cut -d' ' -f1-3 /proc/loadavg)"
awk -v w="$wall" -v c="$cpu" -v s="$start" -v sc="$start_cpu" 'BEGIN {
    printf "  %-34s %8.0f ms wall %8.0f ms CPU\n", "bumpview inspect, start to exit", w * 1000, c * 1000
    printf "  %-34s %8.0f ms wall %8.0f ms CPU  (%.2f / %.2f of inspect)\n", "baseline: bumpview --version", s * 1000, sc * 1000, s / w, sc / c }'
printf "  %-34s %8.1f ms\n" "inspect_ms (bv_inspect_file)" "$(column 1 "$work/phases")"
printf "  %-34s %8.1f ms\n" "  of which loading" "$(column 2 "$work/phases")"
printf "  %-34s %8.1f ms\n" "  of which the measures" "$(column 3 "$work/phases")"
