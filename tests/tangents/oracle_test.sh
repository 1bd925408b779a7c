#!/usr/bin/env bash
# ctest: our tangents against the reference MikkTSpace (npm package mikktspace, installed into
# tests/tangents/node_modules by scripts/setup) on the shared assets and generated meshes.
# usage: oracle_test.sh TANGENT_DUMP ASSETS_DIR WORK_DIR
set -u
dump=$1 assets=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
source "$here/require_node.sh"
require_node mikktspace
if [ ! -d "$assets" ]; then
    echo "shared assets not found at $assets; comparing generated meshes only"
    [ "${CI:-}" = "true" ] && exit 1
    assets=""
fi
rm -rf "$work" && mkdir -p "$work" || exit 1
"$dump" "$work" ${assets:+"$assets"} || exit 1
NODE_PATH="$here/node_modules" node "$here/oracle.cjs" "$work"
