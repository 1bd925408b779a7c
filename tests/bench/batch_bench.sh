#!/usr/bin/env bash
# Batch against one process per job: every model of the shared assets (its glTF-Binary variant,
# else glTF), both shading models, at 640x480, rendered by one `bumpview batch` and by one
# `bumpview shot` per job, alternating, RUNS times each; medians and their ratio.
# usage: tests/bench/batch_bench.sh [BUILD_DIR] [RUNS] [ASSETS_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
runs=${2:-3}
assets=$(realpath "${3:-../shared/assets}")
bumpview=$(realpath "$build/bumpview")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

files=()
for model in "$assets"/*/; do
    for variant in glTF-Binary glTF; do
        found=$(ls "$model$variant"/*.gl[tb]* 2>/dev/null | head -1 || true)
        if [ -n "$found" ]; then files+=("$found"); break; fi
    done
done
{
    echo '{"output_dir": "out", "defaults": {"size": "640x480", "shading": ["pbr", "phong"]}, "jobs": ['
    for i in "${!files[@]}"; do
        printf '  {"asset": "%s"}%s\n' "${files[$i]}" "$([ "$i" -lt $((${#files[@]} - 1)) ] && echo ,)"
    done
    echo ']}'
} > "$work/jobs.json"
jobs=$(( ${#files[@]} * 2 ))

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
now() { date +%s.%N; }
batch_times=() single_times=()
for run in $(seq "$runs"); do
    start=$(now)
    "$bumpview" batch "$work/jobs.json" --output-dir "$work/batch" > /dev/null 2>&1 || true
    batch_times+=("$(echo "$(now) - $start" | bc)")
    start=$(now)
    for file in "${files[@]}"; do
        for shading in pbr phong; do
            "$bumpview" shot "$file" --size 640x480 --shading "$shading" --output "$work/single.png" > /dev/null 2>&1 || true
        done
    done
    single_times+=("$(echo "$(now) - $start" | bc)")
done
b=$(printf '%s\n' "${batch_times[@]}" | median)
s=$(printf '%s\n' "${single_times[@]}" | median)
echo "batch of $jobs jobs (${#files[@]} models x 2 shadings, 640x480), median of $runs runs (2 cores)"
printf '  one batch process      %8.2f s  (%.0f ms per job)\n' "$b" "$(echo "$b * 1000 / $jobs" | bc -l)"
printf '  one process per job    %8.2f s  (%.0f ms per job)\n' "$s" "$(echo "$s * 1000 / $jobs" | bc -l)"
printf '  process per job / batch %7.2fx\n' "$(echo "$s / $b" | bc -l)"
