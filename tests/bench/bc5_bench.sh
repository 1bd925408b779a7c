#!/usr/bin/env bash
# BC5 benchmark on every normal map of the shared Khronos sample models (the images that the
# .gltf files name as normalTexture or clearcoatNormalTexture, each distinct file once): ours on 1
# and 2 threads against libsquish, stb_dxt and min/max endpoints, and against the exhaustive
# optimum on 256x256 crops. usage: tests/bench/bc5_bench.sh [BUILD_DIR] [RUNS] [ASSETS_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
runs=${2:-5}
assets=${3:-../shared/assets}
bench=$build/tests/bench/bc5_bench
[ -x "$bench" ] || { echo "bc5_bench.sh: $bench is missing: build first" >&2; exit 1; }
[ -d "$assets" ] || { echo "bc5_bench.sh: shared assets not found at $assets" >&2; exit 1; }

# NAME=PATH per distinct normal map, NAME from the model's folder (and the file when a model has
# several), in the order of the models.
mapfile -t images < <(python3 - "$assets" <<'PY'
import glob, hashlib, json, os, sys, urllib.parse
root = sys.argv[1]
seen, found = set(), []
for gltf in sorted(glob.glob(os.path.join(root, '*', '*', '*.gltf'))):
    with open(gltf) as f:
        document = json.load(f)
    for material in document.get('materials', []):
        refs = [material.get('normalTexture'),
                material.get('extensions', {}).get('KHR_materials_clearcoat', {}).get('clearcoatNormalTexture')]
        for ref in filter(None, refs):
            uri = document['images'][document['textures'][ref['index']]['source']].get('uri', '')
            if not uri or uri.startswith('data:'):
                continue
            path = os.path.join(os.path.dirname(gltf), urllib.parse.unquote(uri))
            with open(path, 'rb') as f:
                digest = hashlib.sha1(f.read()).hexdigest()
            if digest not in seen:
                seen.add(digest)
                found.append((os.path.relpath(gltf, root).split(os.sep)[0], path))
for model, path in found:
    several = sum(1 for m, _ in found if m == model) > 1
    name = model.replace(' ', '') + ('/' + os.path.splitext(os.path.basename(path))[0] if several else '')
    print(f'{name}={path}')
PY
)
[ ${#images[@]} -gt 0 ] || { echo "bc5_bench.sh: no normal maps found under $assets" >&2; exit 1; }
echo "$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load average $(cut -d' ' -f1-3 /proc/loadavg)"
"$bench" --runs "$runs" "${images[@]}"
