#!/usr/bin/env bash
# The goldens: every job of tests/golden/jobs.json rendered in one batch and compared with its
# reference image here (YIQ PSNR, threshold 40 dB: see docs/testing.md, "Goldens").
# usage: golden_test.sh BUMPVIEW ASSETS_DIR WORK_DIR
set -u
bumpview=$1 assets=$2 work=$3
if [ ! -d "$assets" ]; then
    echo "shared assets not found at $assets; skipping"
    exit 77
fi
rm -rf "$work" && mkdir -p "$work"
"$bumpview" batch "$(dirname "$0")/jobs.json" --output-dir "$work" --summary "$work/summary.json"
rc=$?
# Name every job that is not ok, with its metric, so that a failure says what moved.
grep -v '"status": "ok"' "$work/summary.json" | grep '"name"' | sed 's/, "ms".*//' || true
[ "$rc" -eq 0 ] || echo "golden images differ: compare $work with tests/golden (bumpview diff A B --diff D.png); after an intentional change, scripts/update-goldens"
exit "$rc"
