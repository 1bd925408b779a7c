#!/usr/bin/env bash
# BC5 benchmark on every normal map of the shared Khronos sample models (the images that the
# .gltf files name as normalTexture or clearcoatNormalTexture, each distinct file once): ours on 1
# and 2 threads against libsquish, stb_dxt and min/max endpoints, and against the exhaustive
# optimum on 256x256 crops. usage: tests/bench/bc5_bench.sh [BUILD_DIR] [RUNS] [ASSETS_DIR] [count]
# With "count" it prints instead the instructions per texel of one encoding by ours (AVX2 where
# the processor has it, and SSE2) and by stb_dxt, counted by valgrind's callgrind in bc5_count:
# figures that, unlike times, do not move with the load of a shared machine.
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
if [ "${4:-}" = "count" ]; then
    command -v valgrind >/dev/null || { echo "bc5_bench.sh: count needs valgrind" >&2; exit 1; }
    count=$build/tests/bench/bc5_count
    [ -x "$count" ] || { echo "bc5_bench.sh: $count is missing: build first" >&2; exit 1; }
    echo "instructions per texel of one BC5 encoding, one thread (valgrind --tool=callgrind)"
    echo
    printf '| %-40s | %8s | %10s | %8s | %12s |\n' image ours "ours, SSE2" stb_dxt "ours/stb_dxt"
    printf '|%s|%s|%s|%s|%s|\n' ------------------------------------------ ---------- ------------ ---------- --------------
    for image in "${images[@]}"; do
        declare -A per_texel=()
        for encoder in ours sse2 stb_dxt; do
            out=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null --toggle-collect=count_encoding \
                  "$count" "$encoder" "$image" 2>&1)
            collected=$(sed -n 's/.*Collected : *\([0-9]*\).*/\1/p' <<<"$out")
            size=$(sed -n 's/.* encoded \([0-9]*\)x\([0-9]*\) once.*/\1 \2/p' <<<"$out")
            [ -n "$collected" ] && [ -n "$size" ] || { echo "bc5_bench.sh: no count for $image: $out" >&2; exit 1; }
            read -r width height <<<"$size"
            per_texel[$encoder]=$(awk -v n="$collected" -v p=$((width * height)) 'BEGIN { printf "%.1f", n / p }')
        done
        printf '| %-40s | %8s | %10s | %8s | %12s |\n' "${image%%=*}" "${per_texel[ours]}" "${per_texel[sse2]}" \
            "${per_texel[stb_dxt]}" "$(awk -v a="${per_texel[ours]}" -v b="${per_texel[stb_dxt]}" 'BEGIN { printf "%.2f", a / b }')"
        unset per_texel
    done
    exit 0
fi
echo "$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load average $(cut -d' ' -f1-3 /proc/loadavg)"
"$bench" --runs "$runs" "${images[@]}"
