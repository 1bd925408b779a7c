#!/usr/bin/env bash
# Time to screenshot against F3D: process start to PNG written, DamagedHelmet.glb at 1280x720,
# bumpview and F3D (Debian's f3d, which needs an X server: an Xvfb started here, outside the
# timing) run alternately in the same loop, RUNS rounds. Reports medians of wall time, CPU time
# (user + system) and peak memory (max RSS) of each, their ratios, bumpview's phases (--timings)
# and the start-up baseline (`bumpview --version`).
# usage: tests/bench/f3d_bench.sh [BUMPVIEW] [RUNS] [ASSET] [SIZE]
set -euo pipefail
bumpview=${1:-build/bumpview}
runs=${2:-7}
asset=${3:-$(dirname "$0")/../../../shared/assets/DamagedHelmet/glTF-Binary/DamagedHelmet.glb}
size=${4:-1280x720}
for tool in f3d Xvfb /usr/bin/time; do
    command -v "$tool" >/dev/null || { echo "f3d_bench: $tool is missing (apt-get install f3d xvfb time)" >&2; exit 1; }
done
[ -f "$asset" ] || { echo "f3d_bench: $asset is missing" >&2; exit 1; }
work=$(mktemp -d)
display=:$((90 + RANDOM % 400))
Xvfb "$display" -screen 0 1920x1080x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X${display#:}" ] && break; sleep 0.1; done

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
now_ns() { date +%s%N; }
# measure NAME COMMAND...: appends wall ms, cpu ms and max RSS KiB of one run to $work/NAME.
measure() {
    local name=$1; shift
    local t0 t1
    t0=$(now_ns)
    /usr/bin/time -f "%U %S %M" -o "$work/$name.time" "$@" >"$work/$name.out" 2>"$work/$name.err"
    t1=$(now_ns)
    read -r user sys rss < "$work/$name.time"
    echo "$(( (t1 - t0) / 1000 )) $(awk -v u="$user" -v s="$sys" 'BEGIN { print (u + s) * 1000 }') $rss" >> "$work/$name"
}

width=${size%x*}; height=${size#*x}
ours=(env "$bumpview" shot "$asset" --output "$work/ours.png" --size "$size" --timings)
theirs=(env DISPLAY="$display" f3d "$asset" --output "$work/f3d.png" --resolution "$width,$height")
"${ours[@]}" >/dev/null 2>&1; "${theirs[@]}" >/dev/null 2>&1 # warm the file cache
for ((i = 0; i < runs; i++)); do
    measure start "$bumpview" --version
    measure ours "${ours[@]}"
    cat "$work/ours.err" >> "$work/timings"
    measure f3d "${theirs[@]}"
done
[ -s "$work/f3d.png" ] || { echo "f3d_bench: F3D wrote no image" >&2; exit 1; }

column() { awk -v c="$2" '{ print $c }' "$work/$1" | median; }
echo "time to screenshot, $(basename "$asset") at $size, median of $runs alternating rounds"
echo "($(nproc) cores, $(uname -m); load average at the end: $(cut -d' ' -f1-3 /proc/loadavg))"
ours_wall=$(column ours 1); f3d_wall=$(column f3d 1)
ours_cpu=$(column ours 2); f3d_cpu=$(column f3d 2)
ours_rss=$(column ours 3); f3d_rss=$(column f3d 3)
awk -v ow="$ours_wall" -v fw="$f3d_wall" -v oc="$ours_cpu" -v fc="$f3d_cpu" -v orss="$ours_rss" \
    -v frss="$f3d_rss" -v sw="$(column start 1)" 'BEGIN {
    printf "  %-30s %10s %10s %10s\n", "", "bumpview", "F3D", "F3D/ours"
    printf "  %-30s %8.1f ms %8.1f ms %9.2fx\n", "wall, start to PNG written", ow / 1000, fw / 1000, fw / ow
    printf "  %-30s %8.1f ms %8.1f ms %9.2fx\n", "CPU time (user + system)", oc, fc, fc / oc
    printf "  %-30s %7.1f MiB %7.1f MiB %9.2fx\n", "peak memory (max RSS)", orss / 1024, frss / 1024, frss / orss
    printf "  %-30s %8.1f ms\n", "bumpview --version (start-up)", sw / 1000 }'
echo "  bumpview's phases (medians):"
for phase in scene parse convert image-decode tangents context target render texture-prepare \
             texture-upload geometry-upload programs draw read-back encode total; do
    value=$(awk -v p="$phase" '$1 == "timing:" && $2 == p { print $3 }' "$work/timings" | median)
    printf "    %-28s %9.1f ms\n" "$phase" "$value"
done
