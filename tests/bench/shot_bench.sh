#!/usr/bin/env bash
# Benchmark of `bumpview shot` on the built-in sample: median wall time from process start to
# the PNG written, the median of each phase (--timings) and the median peak memory, over RUNS
# runs. The baseline measured in the same run is `bumpview --version`: the cost of starting the
# process (loading its shared libraries) with no work, shown as a share of the whole.
# usage: tests/bench/shot_bench.sh [BUMPVIEW] [RUNS] [SIZE]
set -euo pipefail
bumpview=${1:-build/bumpview}
runs=${2:-11}
size=${3:-640x480}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

now_ns() { date +%s%N; }
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

"$bumpview" shot --output "$work/warm.png" --size "$size" >/dev/null 2>&1 # warm the file cache
: > "$work/wall" ; : > "$work/start" ; : > "$work/timings"
for ((i = 0; i < runs; i++)); do
    t0=$(now_ns)
    "$bumpview" --version >/dev/null
    t1=$(now_ns)
    "$bumpview" shot --output "$work/shot.png" --size "$size" --timings 2>>"$work/timings"
    t2=$(now_ns)
    echo "$(( (t1 - t0) / 1000 ))" >> "$work/start"
    echo "$(( (t2 - t1) / 1000 ))" >> "$work/wall"
done

wall=$(median < "$work/wall")
start=$(median < "$work/start")
echo "bumpview shot, built-in sample, $size, median of $runs runs ($(nproc) cores, $(uname -m))"
awk -v w="$wall" -v s="$start" 'BEGIN {
    printf "  %-28s %9.1f ms\n", "wall, start to PNG written", w / 1000
    printf "  %-28s %9.1f ms  (%.2f of the shot)\n", "baseline: bumpview --version", s / 1000, s / w }'
for phase in context scene target render read-back encode total; do
    value=$(awk -v p="$phase" '$1 == "timing:" && $2 == p { print $3 }' "$work/timings" | median)
    printf "  %-28s %9.1f ms\n" "phase: $phase" "$value"
done
peak=$(awk '$1 == "memory:" { print $3 }' "$work/timings" | median)
printf "  %-28s %9.1f MiB\n" "peak memory (max RSS)" "$(awk -v k="$peak" 'BEGIN { print k / 1024 }')"
