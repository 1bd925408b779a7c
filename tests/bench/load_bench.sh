#!/usr/bin/env bash
# Load-time benchmark of the glTF loader: for three sample models, the median over RUNS loads
# of bv_scene_create (wall time) split into the load report's phases, beside tinygltf's own
# default loading of the same file (Debian's libtinygltf: stb_image decoding every image, one
# after another) measured in the same run: the two alternate, one load each (after each
# program's own warm-up load), so that a change in the machine's load hits both alike. Then the
# skipping benchmark: a generated file with a large unused mesh and large unused images beside
# the same file without them.
# usage: tests/bench/load_bench.sh [BUILD_DIR] [RUNS] [ASSETS_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
runs=${2:-9}
assets=${3:-../shared/assets}
bench=$build/tests/bench/load_bench
baseline=$build/tests/bench/bench_tinygltf_default
for program in "$bench" "$baseline"; do
    [ -x "$program" ] || { echo "load_bench.sh: $program is missing: build first" >&2; exit 1; }
done
[ -d "$assets" ] || { echo "load_bench.sh: shared assets not found at $assets" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
field() { sed -n "s/.*\\b$1=\\([^ ]*\\).*/\\1/p" <<< "$2"; }

# One baseline load. Debian's tinygltf has no Draco and refuses a Draco file; for one the figure
# is its default image decoding of the variant's images alone (marked *), a lower bound.
baseline_once() {
    local file=$1
    if [ ! -s "$work/refused" ]; then
        "$baseline" "$file" 1 2> "$work/baseline.err" && return 0
        grep -h -m1 'bench_tinygltf_default:' "$work/baseline.err" | sed 's/^bench_tinygltf_default: [^:]*: //' \
            > "$work/refused"
    fi
    local images
    mapfile -t images < <(find "$(dirname "$file")" -maxdepth 1 \( -name '*.png' -o -name '*.jpg' \) | sort)
    "$baseline" --images 1 "${images[@]}" 2> "$work/baseline.err"
}

# Alternating loads of FILE: bumpview's report lines to $work/bv, the baseline's ms to $work/tiny.
measure() {
    : > "$work/bv"
    : > "$work/tiny"
    : > "$work/refused"
    for ((i = 0; i < runs; i++)); do
        "$bench" "$1" 1 >> "$work/bv"
        baseline_once "$1" >> "$work/tiny"
    done
}

# The median of one field over the lines of $work/bv.
bv_median() { sed -n "s/.*\b$1=\([^ ]*\).*/\1/p" "$work/bv" | median; }

dashes() { printf -- '-%.0s' $(seq "$1"); }
load_row() { printf '| %-22s | %9s | %7s | %12s | %7s | %7s | %8s | %16s | %9s |\n' "$@"; }

echo "bumpview load benchmark: medians of $runs alternating runs, each after a warm-up load, milliseconds ($(nproc) cores)"
echo
load_row file parse Draco "image decode" convert rest total "tinygltf default" "bv / tiny"
printf '|%s|%s|%s|%s|%s|%s|%s|%s|%s|\n' "$(dashes 24)" "$(dashes 11)" "$(dashes 9)" "$(dashes 14)" "$(dashes 9)" \
    "$(dashes 9)" "$(dashes 10)" "$(dashes 18)" "$(dashes 11)"
notes=()
for relative in DamagedHelmet/glTF-Binary/DamagedHelmet.glb NormalTangentTest/glTF-Binary/NormalTangentTest.glb \
                Avocado/glTF-Draco/Avocado.gltf; do
    measure "$assets/$relative"
    total=$(bv_median total)
    parse=$(bv_median parse)
    decode=$(bv_median decode)
    convert=$(bv_median convert)
    draco=$(bv_median draco)
    tiny=$(median < "$work/tiny")
    # convert includes the Draco decoding; the columns shown are disjoint: convert less Draco.
    rest=$(awk -v t="$total" -v p="$parse" -v d="$decode" -v c="$convert" 'BEGIN { printf "%.1f", t - p - d - c }')
    convert=$(awk -v c="$convert" -v k="$draco" 'BEGIN { print c - k }')
    ratio=$(awk -v a="$total" -v b="$tiny" 'BEGIN { printf "%.2f", a / b }')
    star=""
    [ -s "$work/refused" ] && star="*" && cp "$work/refused" "$work/refused.note"
    load_row "$(basename "$relative")" "$(printf %.1f "$parse")" "$(printf %.1f "$draco")" "$(printf %.1f "$decode")" \
        "$(printf %.2f "$convert")" "$rest" "$(printf %.1f "$total")" "$(printf %.1f "$tiny")$star" "$ratio"
    last=$(tail -1 "$work/bv")
    notes+=("$(basename "$relative"): $(field images "$last") images on $(field threads "$last") threads, $(field triangles "$last") triangles; baseline: $(grep -h '^tinygltf' "$work/baseline.err" | head -1)")
done
echo
echo "rest: bv_scene_create outside the three phases (reading a .gltf, or a GLB's header and JSON chunk"
echo "      (its BIN chunk is read in parse), flat normals, tangents)."
if [ -s "$work/refused.note" ]; then
    echo "*: Debian's tinygltf has no Draco and refuses the file ($(cat "$work/refused.note")); the figure is"
    echo "   its default decoding (tinygltf::LoadImageData, stb_image, to RGBA) of the same images alone."
fi
for note in "${notes[@]}"; do
    echo "$note"
done

# The skipping benchmark: the same triangle, with and without the unused parts beside it.
"$bench" --generate "$work" > /dev/null
with=$("$bench" "$work/skip_with.gltf" "$runs")
without=$("$bench" "$work/skip_without.gltf" "$runs")
glb=$("$bench" "$work/skipglb_with.glb" "$runs")
echo
echo "skipping: a triangle with a 4x4 texture, beside a 200,000-vertex mesh (9.6 MB of accessors) and"
echo "two PNGs (1024x1024 in the buffer, 512x512 as a file) that the drawn scene does not reach;"
echo "skipglb_with.glb is skip_with.gltf as a GLB, its buffer in the BIN chunk"
echo
skip_row() { printf '| %-17s | %10s | %8s | %12s | %7s | %8s |\n' "$@"; }
skip_row file "file bytes" parse "image decode" convert total
printf '|%s|%s|%s|%s|%s|%s|\n' "$(dashes 19)" "$(dashes 12)" "$(dashes 10)" "$(dashes 14)" "$(dashes 9)" "$(dashes 10)"
for name in skip_with skip_without skipglb_with; do
    line=$with main=$name.gltf
    [ "$name" = skip_without ] && line=$without
    [ "$name" = skipglb_with ] && line=$glb main=$name.glb
    shopt -s nullglob
    files=("$work/$name".* "$work/${name}_"*) # .gltf, .bin (or .glb) and the external PNG
    shopt -u nullglob
    size=$(cat "${files[@]}" | wc -c)
    skip_row "$main" "$size" "$(field parse "$line")" "$(field decode "$line")" \
        "$(field convert "$line")" "$(field total "$line")"
done
awk -v a="$(field total "$with")" -v b="$(field total "$without")" \
    -v p="$(field parse "$with")" -v q="$(field parse "$without")" \
    'BEGIN { printf "\nwith / without: %.2f (target: within 1.10), %+.3f ms, of which parse %+.3f ms\n", a / b, a - b, p - q }'
awk -v a="$(field total "$glb")" -v b="$(field total "$without")" \
    'BEGIN { printf "GLB with / without: %.2f, %+.3f ms\n", a / b, a - b }'
