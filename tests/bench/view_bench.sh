#!/usr/bin/env bash
# The interactive viewer's frame time and idle CPU (bumpview view), on a virtual X server with
# Mesa's llvmpipe (tests/window/with_xvfb.sh starts one).
#  - Frame time: a script orbits the model FRAMES times, one frame a step; the medians of the
#    render (bv_render, which ends in glFinish), the present (resolve, blit to the window, swap)
#    and their sum, after 5 warm-up frames. The baseline measured in the same run is the same
#    orbit rendered headless into an EGL target (tests/bench/orbit_bench.c), the median of
#    bv_render's wall time.
#  - Idle CPU: the viewer left alone, the CPU time of all its threads over 5 s, RUNS times.
# usage: tests/bench/view_bench.sh [BUMPVIEW] [FRAMES] [SIZE] [ASSETS] [RUNS]
set -euo pipefail
bumpview=$(realpath "${1:-build/bumpview}")
frames=${2:-40}
size=${3:-960x720}
assets=$(realpath "${4:-../shared/assets}")
runs=${5:-3}
here=$(cd "$(dirname "$0")" && pwd)
orbit_bench=$(dirname "$bumpview")/tests/bench/orbit_bench
if [ -z "${DISPLAY:-}" ] || [ "${BV_VIEW_BENCH_INNER:-}" != 1 ]; then
    BV_VIEW_BENCH_INNER=1 exec bash "$here/../window/with_xvfb.sh" bash "$0" "$bumpview" "$frames" "$size" "$assets" "$runs"
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
warm=5

echo "machine: $(nproc) cores, $(uname -m); load average $(cut -d' ' -f1-3 /proc/loadavg); $size, $frames frames after $warm warm-up"
printf '%-18s %12s %12s %12s %14s %10s %10s\n' model "render ms" "present ms" "frame ms" "headless ms" "frame/hl" "render/hl"
for model in sample DamagedHelmet; do
    file=""
    if [ "$model" != sample ]; then
        file="$assets/DamagedHelmet/glTF-Binary/DamagedHelmet.glb"
    fi
    # One orbit step of 10 pixels (4 degrees) a frame, back and forth.
    : >steps.txt
    for ((i = 0; i < frames + warm; i++)); do
        if (( (i / 10) % 2 == 0 )); then echo "drag left 100 100 110 100" >>steps.txt; else echo "drag left 110 100 100 100" >>steps.txt; fi
    done
    echo quit >>steps.txt
    "$bumpview" view $file --size "$size" --script steps.txt --timings >view.log 2>view.err
    awk -v w="$warm" '$1 == "frame" && $2 + 0 > w + 1 { print $4 }' view.log | median >render.m
    awk -v w="$warm" '$1 == "frame" && $2 + 0 > w + 1 { print $7 }' view.log | median >present.m
    awk -v w="$warm" '$1 == "frame" && $2 + 0 > w + 1 { print $4 + $7 }' view.log | median >frame.m
    # The headless baseline: the same orbit rendered into an EGL target (orbit_bench.c).
    "$orbit_bench" "${file:--}" "$frames" "$size" >headless.m
    awk -v m="$model" -v r="$(cat render.m)" -v p="$(cat present.m)" -v f="$(cat frame.m)" -v h="$(cat headless.m)" \
        'BEGIN { printf "%-18s %12.2f %12.2f %12.2f %14.2f %10.2f %10.2f\n", m, r, p, f, h, f / h, r / h }'
done

echo "idle CPU, built-in sample, $size, 5 s each, $runs runs:"
for ((run = 0; run < runs; run++)); do
    "$bumpview" view --size "$size" --timings >idle.log 2>&1 &
    pid=$!
    for _ in $(seq 1 400); do grep -q "^frame 1:" idle.log 2>/dev/null && break; sleep 0.05; done
    sleep 1
    cpu_ns() { cat /proc/"$pid"/task/*/schedstat | awk '{ s += $1 } END { printf "%d", s }'; }
    c0=$(cpu_ns); w0=$(date +%s%N); f0=$(grep -c "^frame" idle.log)
    sleep 5
    c1=$(cpu_ns); w1=$(date +%s%N); f1=$(grep -c "^frame" idle.log)
    kill "$pid"; wait "$pid" 2>/dev/null || true
    awk -v c=$((c1 - c0)) -v w=$((w1 - w0)) -v f=$((f1 - f0)) \
        'BEGIN { printf "  run %d: %.3f%% of one core (%.1f ms of CPU in %.0f ms), %d frames drawn\n", '"$run"' + 1, 100 * c / w, c / 1e6, w / 1e6, f }' | tee -a idle.txt
done
echo "  median: $(grep -o '[0-9.]*% of one core' idle.txt | tr -d '%' | awk '{print $1}' | median)% of one core"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
