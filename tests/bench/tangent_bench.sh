#!/usr/bin/env bash
# MikkTSpace benchmark: ours on 1 thread and all cores, the sliver variant, and the reference on
# the same triangles in the same run (ratio printed). Further arguments go to tangent_bench: on a
# shared machine, `chrt -f 10 tests/bench/tangent_bench.sh build 5 --hold` (see tangent_bench.c).
# usage: tests/bench/tangent_bench.sh [BUILD] [RUNS] [--hold]
set -euo pipefail
build=${1:-build}
runs=${2:-5}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/tests/bench/tangent_bench" "$runs" 1000 --dump "$work/grid.bin" "${@:3}" | tee "$work/ours.txt"
NODE_PATH="$here/../tangents/node_modules" node "$here/tangent_oracle_time.cjs" "$work/grid.bin" 3 | tee "$work/reference.txt"
ours=$(awk '$1 == "1" && $2 == "thread" && $3 ~ /^[0-9.]+$/ { print $3; exit }' "$work/ours.txt")
reference=$(awk '{ print $5 }' "$work/reference.txt")
awk -v o="$ours" -v r="$reference" 'BEGIN { printf "  ours on 1 thread is %.1fx the reference\n", r / o }'
