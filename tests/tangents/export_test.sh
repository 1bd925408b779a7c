#!/usr/bin/env bash
# ctest: `bumpview export` writes files that Khronos' glTF validator passes with no error, with a
# TANGENT on every normal-mapped primitive, and that bumpview renders again; the built-in sample's
# GLB passes too. usage: export_test.sh BUMPVIEW WRITE_SAMPLE_GLB ASSETS_DIR WORK_DIR
set -u
bumpview=$1 write_sample=$2 assets=$3 work=$4
here=$(cd "$(dirname "$0")" && pwd)
source "$here/require_node.sh"
require_node gltf-validator
if [ ! -d "$assets" ]; then
    echo "shared assets not found at $assets; skipping"
    [ "${CI:-}" = "true" ] && exit 1
    exit 77
fi
rm -rf "$work" && mkdir -p "$work" || exit 1
status=0
export_one() { # NAME SOURCE [FLAGS]
    local name=$1 source=$2
    shift 2
    "$bumpview" export "$assets/$source" --output "$work/$name.glb" "$@" 2>"$work/$name.err" ||
        { echo "FAIL export $source: $(cat "$work/$name.err")"; status=1; return; }
    "$bumpview" shot "$work/$name.glb" --output "$work/$name.png" --size 64x64 2>>"$work/$name.err" ||
        { echo "FAIL render of exported $name: $(cat "$work/$name.err")"; status=1; }
}
export_one helmet DamagedHelmet/glTF-Binary/DamagedHelmet.glb
export_one tangent-test NormalTangentTest/glTF-Binary/NormalTangentTest.glb
export_one mirror-generated NormalTangentMirrorTest/glTF-Binary/NormalTangentMirrorTest.glb --generate-tangents
export_one transforms TextureTransformMultiTest/glTF/TextureTransformMultiTest.gltf
export_one avocado-draco Avocado/glTF-Draco/Avocado.gltf
# Posed geometry baked (no skins, morph targets or animations written).
export_one cesium-posed CesiumMan/glTF-Binary/CesiumMan.glb --time 1.0 --bake-pose
export_one morph-posed AnimatedMorphCube/glTF-Binary/AnimatedMorphCube.glb --time 1.0 --bake-pose
export_one brainstem-posed BrainStem/glTF-Draco/BrainStem.gltf --time 10 --bake-pose
"$write_sample" "$work/sample.glb" || { echo "FAIL write_sample_glb"; status=1; }
NODE_PATH="$here/node_modules" node "$here/validate.cjs" --require-tangents "$work"/helmet.glb \
    "$work"/tangent-test.glb "$work"/mirror-generated.glb "$work"/transforms.glb "$work"/avocado-draco.glb || status=1
NODE_PATH="$here/node_modules" node "$here/validate.cjs" "$work/sample.glb" "$work"/cesium-posed.glb \
    "$work"/morph-posed.glb "$work"/brainstem-posed.glb || status=1
exit $status
