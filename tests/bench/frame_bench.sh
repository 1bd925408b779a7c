#!/usr/bin/env bash
# Frame-time benchmark of the renderer (tests/bench/frame_bench.c): DamagedHelmet and
# NormalTangentTest at 1280x720, per shading model and normal-map format, and the debug views'
# cost against the lit view; the median of FRAMES GPU frame times after warm-up renders. The
# machine's load is printed first, since other work on the cores changes llvmpipe's times.
# usage: tests/bench/frame_bench.sh [BUILD] [FRAMES] [SIZE] [ASSETS]
set -euo pipefail
build=${1:-build}
frames=${2:-100}
size=${3:-1280x720}
assets=${4:-../shared/assets}
[ -d "$assets/DamagedHelmet" ] || { echo "frame_bench: $assets/DamagedHelmet is missing (the shared assets)" >&2; exit 1; }
echo "machine: $(nproc) cores, $(uname -m), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'); load average $(cut -d' ' -f1-3 /proc/loadavg)"
"$build/tests/bench/frame_bench" "$assets" "$frames" "$size"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
