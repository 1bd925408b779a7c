#!/usr/bin/env bash
# The malformed-input corpus: run_corpus.sh BUMPVIEW MAKE_CORPUS_PY WORK_DIR [JOBS]
# Generates the cases (make_corpus.py) into WORK_DIR, then renders each with
#   bumpview shot CASE --output OUT.png --size 32x32 [the case's flags]
# under `timeout 20`. A malformed case passes when the command exits 3 and prints nothing but
# one line "bumpview: error: ..." naming the case's file and the problem (the phrase below), and
# leaves no OUT.png, no file beside it, nothing new or changed in the case's folder and nothing in
# the working directory. A valid case (valid_*) passes when it exits 0 and writes OUT.png.
# Prints one line per case and "N passed, N failed"; exits 1 when any case failed.
set -u
bumpview=$1
generator=$2
work=$3
jobs=${4:-$(nproc)}

# case | phrase its error must contain | extra flags
expectations=$(cat <<'END'
valid_plain||
valid_textured||
valid_binary||
valid_utf8_bom||
valid_data_uris||
valid_binary_textured||
valid_draco||
valid_draco_binary||
valid_draco_garbage_unreached||
glb_empty|GLB header: the file is empty|
glb_cut_in_header|shorter than the 12-byte header|
glb_cut_in_json|it is truncated|
glb_cut_in_bin|it is truncated|
glb_bad_magic|not a binary glTF file|
glb_version_1|version 1 is not supported|
glb_length_too_large|it is truncated|
glb_length_too_small|the header gives the length as 1096 bytes, but the file has 1104|
glb_json_chunk_past_end|GLB JSON chunk: its length 2147483632 runs past the end|
glb_bin_chunk_past_end|GLB BIN chunk: its length 76 runs past the end|
glb_no_json_chunk|GLB JSON chunk: missing: the first chunk is of type 42 49 4e 00|
glb_buffer_length_zero|buffers[0].byteLength: must be at least 1|
glb_buffer_longer_than_bin|more than the GLB's BIN chunk of 68 bytes|
glb_image_view_past_buffer|images[0].bufferView: bufferViews[3] (offset 68, length 4096) overruns its buffer|
json_empty|the file is empty|
json_trailing_comma|invalid JSON: parse error at line 5|
json_cut_in_half|invalid JSON: parse error|
json_single_quotes|invalid JSON: parse error at line 2|
json_top_level_array|the JSON is an array, not an object|
json_random_bytes|invalid JSON: parse error at line 1, column 1|
json_deep_nesting|the JSON nests deeper than 100 levels|
json_utf16le_bom|UTF-16 text (it starts with ff fe)|
json_utf16le_no_bom|UTF-16 text (it starts with 7b 00)|
json_no_asset|the required property "asset" is missing|
json_number_overflow|number overflow|
type_accessors_number|accessors: must be an array, not the number 5|
type_count_string|accessors[1].count: must be a non-negative integer, not a string|
type_mesh_index_string|nodes[0].mesh: must be an index|
type_children_not_array|nodes[0].children: must be an array|
type_component_type_unknown|accessors[1].componentType: 5000 is not a glTF component type|
type_index_too_large|nodes[0].mesh: index 4294967296 is too large|
range_accessor_past_view|overrun bufferViews[1] of 36 bytes|
range_view_past_buffer|bufferViews[1] (offset 8, length 64) overruns its buffer of 68 bytes|
range_stride_too_small|byteStride 4 is smaller than the element (12 bytes)|
range_count_stride_overflow|the count overflows|
range_count_2_40_no_view|accessor 1 count 1099511627776 is over the size limit|
range_count_2_40_in_view|1099511627776 elements of 12 bytes every 12 from offset 0 overrun|
range_count_2_62_no_view|accessor 1 count 4611686018427387904 is over the size limit|
range_index_count_2_62|index accessor 0: 4611686018427387904 elements of 2 bytes|
range_index_equals_vertex_count|index 3 at 2 is not below the vertex count 3|
range_sparse_index_out_of_range|sparse.indices[0] = 3 is not below the accessor's count 3|
ref_accessor|attributes.POSITION: accessor 9 does not exist|
ref_index_accessor|primitives[0].indices: accessor 9 does not exist|
ref_buffer_view|bufferView 9 does not exist|
ref_buffer|bufferViews[1].buffer 9 does not exist|
ref_material|primitives[0].material: material 9 does not exist|
ref_texture|baseColorTexture.index: texture 9 does not exist|
ref_image|textures[0].source: image 9 does not exist|
ref_mesh|nodes[0].mesh: mesh 9 does not exist|
ref_node|scenes[0].nodes[0]: node 9 does not exist|
file_missing_bin|buffers[0].uri: nothere.bin: does not exist|
file_missing_image|nothere.png: does not exist|
file_bin_wrong_size|buffers[0].uri: base.bin is 40 bytes, but buffers[0].byteLength is 68|
file_uri_dotdot|buffers[0].uri: ../_outside/secret.bin: resolves to|
file_uri_absolute|buffers[0].uri: /etc/passwd: resolves to /etc/passwd, outside the asset's folder|
file_symlink_outside|buffers[0].uri: link.bin: resolves to|
file_image_symlink_outside|link.png: resolves to|
limit_image_size|image of 64x64 is over the size limit of 16 per side|--max-image-size 16
limit_buffer_size|2097220 bytes, over the limit of 1048576|--max-buffer-size 1
image_not_an_image|not a PNG or JPEG image (it starts with bytes 74 68 69 73)|
image_truncated_png|truncated PNG: its IDAT chunk|
data_uri_not_base64|buffers[0].uri: the data: URI is not base64|
data_uri_bad_base64|the data: URI is not valid base64 (byte 37 is '!')|
data_uri_wrong_length|the data: URI holds 60 bytes, but byteLength is 68|
graph_cycle_two_nodes|the node graph has a cycle through node 0|
graph_own_child|node 0 is its own child|
graph_cycle_unreached|the node graph has a cycle through node 1|
graph_two_parents|node 2 has two parents (nodes 0 and 1)|
scene_index_out_of_range|scene: scene 5 does not exist|
scene_flag_out_of_range|scene 9 does not exist (the file has 1)|--scene 9
ext_required_unsupported|required extension KHR_bogus_extension is not supported|
draco_garbage_payload|the Draco data in bufferView 2 cannot be decoded|
draco_garbage_no_indices|the Draco data in bufferView 2 cannot be decoded|
draco_unknown_attribute_id|the Draco data has no attribute with id 7|
draco_nine_components|the Draco attribute has 9 components, accessor 1 has 3|
draco_indices_too_narrow|300 points are more than accessor 0's 8-bit indices can reach|
draco_buffer_view_out_of_range|KHR_draco_mesh_compression.bufferView: bufferView 40 does not exist|
draco_view_past_buffer|bufferViews[2] (offset 8, length 1073741824) overruns its buffer of 68 bytes|
draco_attribute_accessor_out_of_range|KHR_draco_mesh_compression.attributes.POSITION: accessor 40 does not exist|
valid_unused_tail||
valid_unused_tail_binary||
valid_unused_tail_image_after||
valid_unused_buffer||
range_accessor_past_view_unused_tail|accessor 1: 3 elements of 12 bytes every 12 from offset 8 overrun bufferViews[1] of 36 bytes|
range_view_past_buffer_unused_tail|bufferViews[1] (offset 8, length 2097220) overruns its buffer of 2097220 bytes|
range_view_past_buffer_unused_tail_binary|bufferViews[1] (offset 8, length 2097220) overruns its buffer of 2097220 bytes|
ref_buffer_view_unused_tail|accessor 1: bufferView 9 does not exist|
file_bin_wrong_size_unused_tail|buffers[0].uri: base.bin is 2097216 bytes, but buffers[0].byteLength is 2097220|
file_symlink_outside_unused_tail|buffers[0].uri: link.bin: resolves to|
END
)

# run_case NAME MAIN_FILE PHRASE FLAGS: prints "PASS name" or "FAIL name: why" (one line). The
# case's folder is compared before and after all cases ran (see the end).
run_case() {
    local name=$1 main=$2 phrase=$3 flags=$4
    local out=$work/out/$name run=$work/run/$name
    mkdir -p "$out" "$run"
    # From an empty working directory, through a relative path, as a user would.
    (cd "$run" && exec timeout 20 "$bumpview" shot "../../cases/$main" --output "$out/OUT.png" \
        --size 32x32 $flags) >"$work/log/$name.out" 2>"$work/log/$name.err"
    local rc=$? err why=
    err=$(<"$work/log/$name.err")
    shopt -s nullglob dotglob
    local beside=("$out"/*) written=("$run"/*)
    if [ "$rc" -eq 124 ]; then
        why="timed out after 20 s"
    elif [ "$rc" -gt 128 ]; then
        why="killed by signal $((rc - 128)) (crash)"
    elif [[ $name == valid_* ]]; then
        [ "$rc" -eq 0 ] || why="exit code $rc, expected 0"
        [ -n "$why" ] || [ -s "$out/OUT.png" ] || why="OUT.png not written"
        [ -n "$why" ] || [ "${beside[*]}" = "$out/OUT.png" ] || why="files left beside OUT.png"
        [ -n "$why" ] || [ -z "$err" ] || why="unexpected output on stderr"
    elif [ "$rc" -ne 3 ]; then
        why="exit code $rc, expected 3"
    elif [[ $err == *$'\n'* || $err != "bumpview: error: "* ]]; then
        why="stderr is not one 'bumpview: error:' line"
    elif [[ $err != *"${main##*/}"* ]]; then
        why="the message does not name ${main##*/}"
    elif [[ $err != *"$phrase"* ]]; then
        why="the message lacks '$phrase'"
    elif [ "${#beside[@]}" -ne 0 ]; then
        why="files left beside the output: ${beside[*]##*/}"
    fi
    [ -n "$why" ] || [ "${#written[@]}" -eq 0 ] || why="files written to the working directory"
    [ -n "$why" ] || [ ! -s "$work/log/$name.out" ] || why="output on stdout"
    if [ -z "$why" ]; then
        echo "PASS $name"
    else
        err=${err//$'\n'/ | }
        echo "FAIL $name: $why${err:+ (stderr: ${err:0:600})}"
    fi
}

# A listing of every file under the cases (links, sizes, times) to find what a run changed.
snapshot() { (cd "$work/cases" && find . -printf '%p %y %s %T@ %l\n' | sort); }

rm -rf "$work"
mkdir -p "$work/log" "$work/out" "$work/run"
if ! python3 "$generator" "$work"; then
    echo "FAIL: make_corpus.py did not run"
    echo "0 passed, 1 failed"
    exit 1
fi

# Every generated case must have an expectation and every expectation a case.
declare -A phrase flags
while IFS='|' read -r name text extra; do
    [ -n "$name" ] || continue
    phrase[$name]=$text
    flags[$name]=$extra
done <<<"$expectations"
declare -A generated
lines=()
while IFS=$'\t' read -r name main; do
    generated[$name]=1
    if [ -z "${phrase[$name]+set}" ]; then
        lines+=("FAIL $name: no expectation in run_corpus.sh")
    else
        printf '%s\0%s\0%s\0%s\0' "$name" "$main" "${phrase[$name]}" "${flags[$name]}"
    fi
done <"$work/manifest.txt" >"$work/jobs"
for name in "${!phrase[@]}"; do
    [ -n "${generated[$name]+set}" ] || lines+=("FAIL $name: expected, but make_corpus.py made no such case")
done

export -f run_case
export bumpview work
before=$(snapshot)
results=$(xargs -0 -n 4 -P "$jobs" bash -c 'run_case "$@"' _ <"$work/jobs")
# A case whose folder changed fails, whatever its run said.
changed=$(diff <(printf '%s\n' "$before") <(snapshot) | sed -n 's|^[<>] \./\([^/ ]*\).*|\1|p' | sort -u)
for name in $changed; do
    results=$(sed "s|^PASS $name\$|FAIL $name: its folder changed|" <<<"$results")
    [ -n "${generated[$name]+set}" ] || lines+=("FAIL $name: a folder changed that no case owns")
done
results=$(printf '%s\n' "$results" "${lines[@]}" | sed '/^$/d' | sort -k2)
printf '%s\n' "$results"
passed=$(grep -c '^PASS ' <<<"$results")
failed=$(grep -c '^FAIL ' <<<"$results")
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
