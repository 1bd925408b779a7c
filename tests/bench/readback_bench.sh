#!/usr/bin/env bash
# The read-back of `bumpview shot` (its --timings phase), two builds alternated run by run in one
# loop: a baseline (another build, such as the commit before a change) and the build to measure.
# Three cases at 1280x720: DamagedHelmet with the default 4x MSAA and with --samples 1, and the
# built-in sample. Prints, per case, the median read-back, target and total phases of each build
# and their ratio, and checks every pair of PNGs is byte-identical (a change of speed only).
# usage: tests/bench/readback_bench.sh BASELINE_BUMPVIEW BUMPVIEW [RUNS] [ASSETS_DIR]
set -euo pipefail
baseline=$1
measured=$2
runs=${3:-9}
assets=${4:-$(dirname "$0")/../../../shared/assets}
helmet=$assets/DamagedHelmet/glTF-Binary/DamagedHelmet.glb
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

median() {
    sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}
phase() { awk -v p="$2" '$1 == "timing:" && $2 == p { print $3 }' "$1" | median; }

cases=("helmet-4x" "helmet-1x" "sample-4x")
case_args() {
    case $1 in
        helmet-4x) echo "$helmet" ;;
        helmet-1x) echo "$helmet --samples 1" ;;
        sample-4x) echo "" ;;
    esac
}

echo "load before: $(uptime)"
mismatches=0
for c in "${cases[@]}"; do
    read -r -a args <<< "$(case_args "$c")"
    for build in baseline measured; do # warm the file cache and Mesa's shader cache
        "${!build}" shot "${args[@]}" --output "$work/warm.png" --size 1280x720 >/dev/null 2>&1
    done
    : > "$work/$c-baseline" ; : > "$work/$c-measured"
    for ((i = 0; i < runs; i++)); do
        for build in baseline measured; do
            "${!build}" shot "${args[@]}" --output "$work/$c-$build.png" --size 1280x720 --timings \
                2>>"$work/$c-$build"
        done
        cmp -s "$work/$c-baseline.png" "$work/$c-measured.png" || mismatches=$((mismatches + 1))
    done
done
echo "load after:  $(uptime)"

echo "median of $runs alternated runs, 1280x720 ($(nproc) cores); ms: baseline -> measured (ratio)"
for c in "${cases[@]}"; do
    line=$(printf "  %-10s" "$c")
    for p in read-back target total; do
        old=$(phase "$work/$c-baseline" "$p")
        new=$(phase "$work/$c-measured" "$p")
        line+=$(awk -v p="$p" -v o="$old" -v n="$new" \
            'BEGIN { printf "  %s %.1f -> %.1f (%.2f)", p, o, n, n / o }')
    done
    echo "$line"
done
if ((mismatches > 0)); then
    echo "PNG pairs that differ: $mismatches" >&2
    exit 1
fi
echo "every PNG pair byte-identical"
