#!/usr/bin/env bash
# Command-line tests of bumpview: cli_test.sh CASE BUMPVIEW WORK_DIR
# Each case runs the command, checks exit code, messages and files, and exits non-zero on failure.
set -u
case_name=$1
bumpview=$2
work=$3/$case_name
rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1

failures=0
fail() { echo "FAIL [$case_name]: $*" >&2; failures=$((failures + 1)); }

# run ARGS...: runs bumpview, leaving the exit code in $rc and the output in out.txt / err.txt.
run() { "$bumpview" "$@" >out.txt 2>err.txt; rc=$?; }
expect_rc() { [ "$rc" -eq "$1" ] || fail "exit code $rc, expected $1; stderr: $(cat err.txt)"; }
expect_err() { grep -q -- "$1" err.txt || fail "stderr lacks '$1': $(cat err.txt)"; }
expect_out() { grep -q -- "$1" out.txt || fail "stdout lacks '$1': $(cat out.txt)"; }

# The commands that the top-level help lists: the word after two spaces on each line of its
# "commands:" section.
listed_commands() {
    "$bumpview" --help | sed -n '/^commands:/,/^$/p' | sed -n 's/^  \([a-z][a-z]*\) .*/\1/p'
}

# listed_options HELP: "NAME [VALUE]" for each option a command's help lists, short names too.
# Options are on the lines that begin with "  -": one with its help after two spaces ("-o,
# --output PATH  ..."), or several (names only) separated by ", "; a placeholder holds no ", "
# (AZ,EL).
listed_options() {
    grep -E '^  -' "$1" |
        sed -E 's/^  //; s/  .*//; s/^(-[a-zA-Z]), (--[a-z0-9-]+)( [^ ]+)?$/\1\3, \2\3/; s/,$//; s/, /\n/g'
}

# A value that the placeholder of a help takes.
value_for() {
    case $1 in
    WxH) echo 16x16 ;; N) echo 1 ;; DEG | DB) echo 30 ;; D | EXP) echo 2 ;; AZ,EL) echo 10,20 ;;
    R,G,B) echo 0,0,0 ;; F) echo rgb8 ;; S) echo phong ;; V) echo normal ;; T) echo generate ;;
    P) echo auto ;; MIB) echo 64 ;; PIXELS) echo 1024 ;; C) echo 0.5 ;; THETA,PHI,R) echo 30,60,2 ;; TM) echo aces ;; EV) echo 1 ;;
    X,Y,Z) echo 0,1,0 ;; K) echo 2 ;; ENV) echo none ;; SECONDS) echo 1 ;; "all|N|NAME") echo all ;;
    START:END:STEP) echo 0:1:0.5 ;; *) echo some-file ;;
    esac
}

# A triangle, nothing else: a file without cameras.
write_triangle() {
    cat > "$1" <<'JSON'
{"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
 "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
 "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                "min": [0, 0, 0], "max": [1, 1, 0]}],
 "bufferViews": [{"buffer": 0, "byteLength": 36}],
 "buffers": [{"byteLength": 36,
              "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]}
JSON
}

# PNG width and height from the IHDR chunk (bytes 16..23, big-endian).
png_size() {
    local b
    b=($(od -An -tu1 -j16 -N8 "$1"))
    echo "$(( (b[0] << 24) | (b[1] << 16) | (b[2] << 8) | b[3] ))x$(( (b[4] << 24) | (b[5] << 16) | (b[6] << 8) | b[7] ))"
}

# Batch jobs light with the neutral environment unless they say otherwise; those compared with a
# shot say "environment": "none", and the shot says so too where it has the option.
environment_none=""
if "$bumpview" shot --help | grep -q -- '--environment'; then environment_none="--environment none"; fi

case $case_name in
help)
    run --help; expect_rc 0; expect_out "exit codes"; expect_out "3  bad input file" ;;
version)
    run --version; expect_rc 0; expect_out "^bumpview [0-9]" ;;
no_arguments)
    run; expect_rc 2; expect_err "usage:" ;;
unknown_command)
    run frobnicate; expect_rc 2; expect_err "unknown command 'frobnicate'"; expect_err "usage:" ;;
unknown_option)
    run shot --output a.png --bogus; expect_rc 2; expect_err "unknown option '--bogus'"; expect_err "usage:"
    [ ! -e a.png ] || fail "a usage error still wrote a.png" ;;
bad_size)
    run shot --output a.png --size 0x10; expect_rc 2; expect_err "WIDTHxHEIGHT"
    run shot --output a.png --size 64; expect_rc 2
    run shot --output a.png --light 10; expect_rc 2; expect_err "AZIMUTH,ELEVATION"
    run shot --output a.png --fov 0; expect_rc 2
    run shot --output a.png --tangents sideways; expect_rc 2; expect_err "file, generate, derivative" ;;
missing_output)
    run shot; expect_rc 2; expect_err "--output PATH is required"; expect_err "usage:" ;;
shot_size)
    run shot --output shot.png --size 200x150; expect_rc 0
    [ -s shot.png ] || fail "shot.png not written"
    [ "$(png_size shot.png)" = "200x150" ] || fail "shot.png is $(png_size shot.png), expected 200x150" ;;
shot_from_other_directory)
    # The shaders are in the binary: it renders from a directory with nothing in it.
    mkdir -p elsewhere && cd elsewhere && run shot -o ../far.png --size 64x48; expect_rc 0
    [ "$(png_size ../far.png)" = "64x48" ] || fail "far.png is $(png_size ../far.png)" ;;
deterministic_files)
    run shot --output one.png --size 160x120; expect_rc 0
    run shot --output two.png --size 160x120; expect_rc 0
    cmp -s one.png two.png || fail "two runs wrote different files" ;;
verbose_info)
    run shot --output v.png --size 64x48 --verbose --egl-platform surfaceless; expect_rc 0
    expect_err "EGL platform: surfaceless"; expect_err "OpenGL [34]\.[0-9]"; expect_err "renderer: "
    expect_err "built shader variant" ;;
platform_device)
    # Mesa exposes its software rasterizer as an EGL device too, so forcing the device platform
    # works on a machine without a GPU.
    run shot --output d.png --size 64x48 --verbose --egl-platform device; expect_rc 0
    expect_err "EGL platform: device"
    BV_EGL_PLATFORM=surfaceless run shot --output e.png --size 64x48 --verbose; expect_rc 0
    expect_err "EGL platform: surfaceless" ;;
platform_bad_environment)
    BV_EGL_PLATFORM=vulkan run shot --output a.png; expect_rc 2; expect_err "BV_EGL_PLATFORM=vulkan" ;;
unwritable_directory)
    run shot --output missing-dir/shot.png --size 32x32; expect_rc 4
    expect_err "missing-dir/shot.png: cannot write"
    [ ! -e missing-dir ] || fail "missing-dir was created"
    : > plainfile
    run shot --output plainfile/shot.png --size 32x32; expect_rc 4; expect_err "plainfile/shot.png" ;;
output_is_directory)
    mkdir adir
    run shot --output adir --size 32x32; expect_rc 4; expect_err "adir: cannot write: it is a directory"
    [ -z "$(ls -A adir)" ] || fail "files left in adir: $(ls -A adir)" ;;
unknown_extension_no_partial)
    mkdir out
    run shot --output out/shot.notanimageformat --size 32x32; expect_rc 4
    expect_err "out/shot.notanimageformat: cannot write"
    [ -z "$(ls -A out)" ] || fail "partial or temporary files left: $(ls -A out)" ;;
oiio_only_when_needed)
    # PNG in and out never loads OpenImageIO (0.5 s of start-up); a TIFF does, and works.
    LD_DEBUG=files run shot --output a.png --size 32x32; expect_rc 0
    ! grep -q "libOpenImageIO" err.txt || fail "a PNG shot loaded OpenImageIO"
    run diff a.png a.png; expect_rc 0
    LD_DEBUG=files run shot --output b.tif --size 32x32; expect_rc 0
    grep -q "libOpenImageIO" err.txt || fail "a TIFF shot did not load OpenImageIO"
    run diff a.png b.tif; expect_rc 0; expect_out "identical" ;;
no_egl_vendor)
    # GLVND finds no vendor library: no display, a hint naming the packages, exit 4.
    __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/vendor.json run shot --output a.png; expect_rc 4
    expect_err "no EGL display"; expect_err "libegl-mesa0"
    [ ! -e a.png ] || fail "a.png written without a context" ;;
reference_same)
    # The same view twice is identical (inf dB): exit 0, the metric printed.
    run shot --output ref.png --size 96x72; expect_rc 0
    run shot --output again.png --size 96x72 --reference ref.png; expect_rc 0
    expect_out "YIQ PSNR inf (identical)"; expect_out ": same" ;;
reference_different)
    # Moving the light is a real difference: exit 1, metric and threshold printed, diff written,
    # and the render itself still written.
    run shot --output ref.png --size 96x72; expect_rc 0
    run shot --output moved.png --size 96x72 --light 60,10 --reference ref.png --diff diff.png; expect_rc 1
    expect_out "DIFFERENT"; expect_out "threshold 40.00 dB"
    [ "$(png_size diff.png)" = "96x72" ] || fail "diff.png missing or of the wrong size"
    [ -s moved.png ] || fail "the render was not written"
    # A threshold low enough accepts it.
    run shot --output moved.png --size 96x72 --light 60,10 --reference ref.png --threshold 5; expect_rc 0 ;;
reference_size_mismatch)
    run shot --output ref.png --size 96x72; expect_rc 0
    run shot --output small.png --size 48x36 --reference ref.png; expect_rc 3
    expect_err "differ in size: 48x36 against 96x72" ;;
reference_missing)
    run shot --output a.png --size 32x32 --reference nonexistent.png; expect_rc 3
    expect_err "nonexistent.png" ;;
diff_command)
    run shot --output a.png --size 64x48; expect_rc 0
    run shot --output b.png --size 64x48 --shading phong; expect_rc 0
    run diff a.png a.png; expect_rc 0; expect_out "inf (identical)"
    run diff a.png b.png --diff d.png; expect_rc 1; expect_out "DIFFERENT"
    [ "$(png_size d.png)" = "64x48" ] || fail "d.png missing"
    run diff a.png; expect_rc 2; expect_err "usage: bumpview diff"
    run diff a.png b.png --threshold -3; expect_rc 2
    echo "not an image" > bad.png
    run diff a.png bad.png; expect_rc 3; expect_err "bad.png" ;;
batch_run)
    # Four jobs from one entry (2 shadings x 2 formats), references for a second run: the first
    # run writes them, the second compares against them (all identical), and a job given
    # another job's image as its reference is caught.
    mkdir -p ref out
    cat > jobs.json <<'JSON'
{"output_dir": "ref", "defaults": {"size": "64x48"},
 "jobs": [{"name": "s", "shading": ["pbr", "phong"], "normal_format": ["rgb8", "oct8"]}]}
JSON
    run batch jobs.json; expect_rc 0; expect_out "4 jobs, 4 ok"
    [ "$(ls ref | wc -l)" -eq 4 ] || fail "expected 4 images in ref/: $(ls ref)"
    cat > check.json <<'JSON'
{"output_dir": "out", "defaults": {"size": "64x48", "reference": "ref/{name}-{shading}-{format}-{view}-{size}.png"},
 "jobs": [{"name": "s", "shading": ["pbr", "phong"], "normal_format": ["rgb8", "oct8"]},
          {"name": "wrong", "shading": "phong", "reference": "ref/s-pbr-rgb8-lit-64x48.png"}]}
JSON
    run batch check.json --summary summary.json; expect_rc 1; expect_out "5 jobs, 4 ok, 1 different"
    expect_err "wrong-phong-rgb8-lit-64x48: different"
    grep -q '"identical": true' summary.json || fail "summary lacks identical comparisons: $(cat summary.json)"
    grep -q '"status": "different"' summary.json || fail "summary lacks the different job" ;;
batch_bad_jobs)
    echo '{"jobs": [{"shading": "toon"}]}' > bad.json
    run batch bad.json; expect_rc 3; expect_err "bad.json: jobs\[0\]: \"shading\": \"toon\" is not a known name"
    echo '{"jobs": [' > broken.json
    run batch broken.json; expect_rc 3; expect_err "broken.json"
    run batch missing.json; expect_rc 3; expect_err "missing.json: cannot read the jobs file"
    echo '{"jobs": [{"asset": "nonexistent.glb", "size": "32x32"}]}' > noasset.json
    run batch noasset.json; expect_rc 3; expect_err "nonexistent.glb" ;;
orbit_target)
    # --orbit THETA,PHI,R is --yaw THETA --pitch 90-PHI --distance R, in shot and in batch jobs;
    # --target moves the orbit's centre; malformed values are usage errors (exit 2, 3 in jobs).
    run shot -o orbit.png --size 64x48 --orbit 30,70,4; expect_rc 0
    run shot -o yaw.png --size 64x48 --yaw 30 --pitch 20 --distance 4; expect_rc 0
    cmp -s orbit.png yaw.png || fail "--orbit 30,70,4 differs from --yaw 30 --pitch 20 --distance 4"
    run shot -o target.png --size 64x48 --orbit 30,70,4 --target 0.5,0,0 $environment_none; expect_rc 0
    ! cmp -s orbit.png target.png || fail "--target 0.5,0,0 drew the same image as the bounds' centre"
    run shot -o x.png --orbit 1,2; expect_rc 2; expect_err "THETA,PHI,RADIUS"
    run shot -o x.png --orbit 0,200,1; expect_rc 2; expect_err "phi from 0 to 180"
    run shot -o x.png --orbit 0,90,0; expect_rc 2; expect_err "radius positive"
    run shot -o x.png --target 1,2; expect_rc 2; expect_err "X,Y,Z"
    run shot -o x.png --target nan,0,0; expect_rc 2; expect_err "X,Y,Z"
    mkdir -p jobs-out
    cat > camera.json <<'JSON'
{"output_dir": "jobs-out", "defaults": {"size": "64x48", "environment": "none"},
 "jobs": [{"name": "orbit", "orbit": [30, 70, 4]},
          {"name": "yaw", "yaw": 30, "pitch": 20, "distance": 4},
          {"name": "target", "orbit": [30, 70, 4], "target": [0.5, 0, 0], "fov": 45}]}
JSON
    run batch camera.json; expect_rc 0; expect_out "3 jobs, 3 ok"
    cmp -s jobs-out/orbit-pbr-rgb8-lit-64x48.png jobs-out/yaw-pbr-rgb8-lit-64x48.png ||
        fail "the job's orbit differs from its yaw, pitch and distance"
    cmp -s jobs-out/target-pbr-rgb8-lit-64x48.png target.png ||
        fail "the job's target differs from shot --target"
    echo '{"jobs": [{"orbit": [1, 2]}]}' > bad-orbit.json
    run batch bad-orbit.json; expect_rc 3; expect_err '"orbit": \[1,2\] is not \[number, number, number\]'
    echo '{"jobs": [{"target": "middle"}]}' > bad-target.json
    run batch bad-target.json; expect_rc 3; expect_err '"target"'
    echo '{"jobs": [{"orbit": [0, 90, -1]}]}' > bad-radius.json
    run batch bad-radius.json; expect_rc 3; expect_err "radius positive" ;;
tone_map_options)
    # --tonemap and --exposure in shot and in batch jobs draw the same bytes; bad values are
    # usage errors (exit 2, 3 in a jobs file) naming what is wrong.
    run shot -o neutral.png --size 64x48; expect_rc 0
    run shot -o aces.png --size 64x48 --tonemap aces --exposure 0.5 $environment_none; expect_rc 0
    ! cmp -s neutral.png aces.png || fail "--tonemap aces --exposure 0.5 drew the default image"
    run shot -o zero.png --size 64x48 --tonemap pbr-neutral --exposure 0; expect_rc 0
    cmp -s neutral.png zero.png || fail "--tonemap pbr-neutral --exposure 0 is not the default"
    run shot -o x.png --tonemap filmic; expect_rc 2; expect_err "'filmic' is not one of pbr-neutral, aces, agx, none"
    run shot -o x.png --exposure 100; expect_rc 2; expect_err "stops from -64 to 64"
    mkdir -p tone-out
    echo '{"output_dir": "tone-out", "jobs": [{"name": "a", "size": "64x48", "tonemap": "aces", "exposure": 0.5, "environment": "none"}]}' > tone.json
    run batch tone.json; expect_rc 0
    cmp -s tone-out/a-pbr-rgb8-lit-64x48.png aces.png || fail "the job's tonemap and exposure differ from shot's"
    echo '{"jobs": [{"tonemap": "filmic"}]}' > bad-tone.json
    run batch bad-tone.json; expect_rc 3; expect_err '"tonemap": "filmic" is not a known name' ;;
transparent_background)
    # --background transparent (and "background": "transparent" in a job) writes RGBA PNGs
    # (colour type 6 at byte 25), everything else RGB (2); the job's image is shot's.
    run shot -o clear.png --size 64x48 --background transparent $environment_none; expect_rc 0
    [ "$(od -An -tu1 -j25 -N1 clear.png | tr -d ' ')" = 6 ] || fail "--background transparent did not write RGBA"
    run shot -o grey.png --size 64x48 --background 0.5,0.5,0.5 $environment_none; expect_rc 0
    [ "$(od -An -tu1 -j25 -N1 grey.png | tr -d ' ')" = 2 ] || fail "an opaque background did not write RGB"
    run shot -o x.png --background see-through; expect_rc 2; expect_err "transparent, environment or blurred"
    mkdir -p clear-out
    echo '{"output_dir": "clear-out", "defaults": {"environment": "none"}, "jobs": [{"name": "c", "size": "64x48", "background": "transparent"}, {"name": "g", "size": "64x48", "background": [0.5, 0.5, 0.5]}]}' > clear.json
    run batch clear.json; expect_rc 0
    cmp -s clear-out/c-pbr-rgb8-lit-64x48.png clear.png || fail "the job's transparent image differs from shot's"
    cmp -s clear-out/g-pbr-rgb8-lit-64x48.png grey.png || fail "the job's background differs from shot's"
    echo '{"jobs": [{"background": [2, 0, 0]}]}' > bad-bg.json
    run batch bad-bg.json; expect_rc 3; expect_err "outside 0 to 1" ;;
batch_lighting)
    # The lighting fields of a job: unknown values are errors naming the job and the field (exit
    # 3); an environment file is resolved against the jobs file's folder and its load failure is
    # the job's error; a job with "environment": "none" is the shot with the same options.
    bad_job() { echo "{\"jobs\": [{\"size\": \"32x32\", $1}]}" > bad.json; run batch bad.json; expect_rc 3; expect_err "bad.json: jobs\[0\]: $2"; }
    bad_job '"environment": 5' '"environment": 5 is not "neutral", "none" or a file'
    bad_job '"environment": ""' '"environment"'
    bad_job '"environment_intensity": -1' '"environment_intensity" must be a positive number'
    bad_job '"environment_rotation": "left"' '"environment_rotation": "left" is not a number'
    bad_job '"background": "cloudy"' '"background": "cloudy" is not \[r, g, b\], "transparent", "environment" or "blurred"'
    bad_job '"background": "blurred", "environment": "none"' '"background": "blurred" needs an environment'
    bad_job '"light": "sideways"' '"light": "sideways" is not "none" or \[azimuth, elevation\]'
    bad_job '"light": [0, 100]' '"light": \[0,100\] is not "none"'
    mkdir -p sub
    echo '{"jobs": [{"name": "e", "size": "32x32", "environment": "maps/nowhere.hdr"}]}' > sub/env.json
    run batch sub/env.json; expect_rc 3; expect_err "e-pbr-rgb8-lit-32x32: error: environment sub/maps/nowhere.hdr"
    run shot -o lit.png --size 64x48 --light 30,40 --tonemap aces --exposure 1 --background transparent $environment_none
    expect_rc 0
    mkdir -p lit-out
    cat > lit.json <<'JSON'
{"output_dir": "lit-out", "jobs": [{"name": "n", "size": "64x48", "environment": "none", "light": [30, 40],
  "tonemap": "aces", "exposure": 1, "background": "transparent", "environment_intensity": 2,
  "environment_rotation": 90}]}
JSON
    run batch lit.json --summary lit-summary.json; expect_rc 0; expect_out "1 jobs, 1 ok"
    cmp -s lit-out/n-pbr-rgb8-lit-64x48.png lit.png || fail "the job with environment none differs from shot's"
    grep -q '"environment": "none"' lit-summary.json || fail "the summary does not name the job's environment"
    if "$bumpview" shot --help | grep -q -- '--light AZ,EL' && "$bumpview" shot -o nolight.png --size 64x48 --light none $environment_none 2>/dev/null; then
        echo '{"output_dir": "lit-out", "jobs": [{"name": "d", "size": "64x48", "environment": "none", "light": "none"}]}' > dark.json
        run batch dark.json; expect_rc 0
        cmp -s lit-out/d-pbr-rgb8-lit-64x48.png nolight.png || fail "the job with light none differs from shot --light none"
    fi ;;
batch_scenarios_usage)
    # --scenarios needs its folders, and its options go with it only.
    echo '{"scenarios": []}' > empty.json
    run batch --scenarios empty.json; expect_rc 2; expect_err "needs --models DIR and --environments DIR"
    run batch jobs.json --models .; expect_rc 2; expect_err "go with --scenarios"
    run batch jobs.json --scenarios empty.json --models .; expect_rc 2; expect_err "not both"
    run batch --scenarios empty.json --models . --environment none -o out; expect_rc 0
    expect_out "0 jobs, 0 ok, 0 different, 0 failed, 0 skipped"
    [ -f out/summary.json ] || fail "no out/summary.json"
    echo '{"scenarios": [{"name": "../up", "model": "m.glb"}]}' > badname.json
    run batch --scenarios badname.json --models . --environment none; expect_rc 3
    expect_err 'scenarios\[0\] (../up): "name": "../up" is not a name for a file'
    run batch --scenarios missing.json --models . --environment none; expect_rc 3
    expect_err "missing.json: cannot read the scenarios file" ;;
help_names_commands)
    # One line each, every command that the command takes.
    run --help; expect_rc 0
    for command in shot view batch diff export encode inspect; do
        grep -q "^  $command  " out.txt || fail "the help has no line for $command: $(cat out.txt)"
    done
    [ "$(listed_commands | wc -l)" -eq 7 ] || fail "the help lists $(listed_commands | tr '\n' ' ')" ;;
help_not_refused)
    # Every command answers -h and --help, alone or after other arguments, on stdout.
    for command in $(listed_commands) shot view batch diff export encode inspect; do
        for flag in --help -h; do
            run "$command" "$flag"; expect_rc 0
            [ -s out.txt ] || fail "$command $flag printed nothing"
            [ ! -s err.txt ] || fail "$command $flag wrote to stderr: $(cat err.txt)"
            grep -q "^usage: bumpview $command" out.txt || fail "$command $flag: no usage: $(head -n 3 out.txt)"
        done
        run "$command" some-file "--help"; expect_rc 0
    done ;;
command_help)
    # Every option that a command's help lists is one the command takes (the help with it exits
    # 0, an unknown one 2), and the known options are all listed.
    for command in $(listed_commands); do
        "$bumpview" "$command" --help >"help-$command.txt" 2>&1 || fail "$command --help failed"
        listed_options "help-$command.txt" >"options-$command.txt"
        [ -s "options-$command.txt" ] || fail "$command --help lists no options"
        while read -r name placeholder; do
            if [ -n "$placeholder" ]; then
                run "$command" --help "$name" "$(value_for "$placeholder")"
            else
                run "$command" --help "$name"
            fi
            [ "$rc" -eq 0 ] || fail "$command: '$name${placeholder:+ $placeholder}' is in the help but refused: $(cat err.txt)"
        done <"options-$command.txt"
        run "$command" --help --not-an-option; expect_rc 2
    done
    expect_listed() { # COMMAND OPTION...
        local command=$1 option
        shift
        for option in "$@"; do
            cut -d' ' -f1 "options-$command.txt" | grep -qx -- "$option" ||
                fail "$command --help does not list $option"
        done
    }
    expect_listed shot -o --output --size --samples --yaw --pitch --distance --fov --light \
        --normal-format --toksvig --full-textures --shading --view --error-scale --flip-green \
        --ignore-tangents --ortho --camera --background --tangents --generate-tangents --shininess \
        --scene --allow-outside-uris --max-buffer-size --max-image-size --egl-platform --timings \
        -v --verbose --reference --threshold --diff -h --help
    expect_listed view --size --samples --script --screenshot-dir --poll-ms --no-vsync --timings \
        -v --verbose --yaw --normal-format --shading --view --tangents --scene --max-image-size
    expect_listed batch --summary --output-dir -v --verbose
    expect_listed diff --diff --threshold
    expect_listed export -o --output --generate-tangents --scene --allow-outside-uris \
        --max-buffer-size --max-image-size -v --verbose --tangents
    expect_listed encode -f --format -o --output --json --threads --no-gpu --egl-platform
    expect_listed inspect --json --strict --tangent-threshold --green-confidence --threads --scene \
        --allow-outside-uris --max-buffer-size --max-image-size
    # What view refuses is not in its help.
    ! cut -d' ' -f1 options-view.txt | grep -qx -- "--output\|--reference\|--egl-platform" ||
        fail "view --help lists an option that view refuses" ;;
camera_error_names_file)
    # A camera the file does not have: the message names the file (and the sample, without one).
    write_triangle triangle.gltf
    run shot triangle.gltf --camera 99 -o cam.png --size 32x32; expect_rc 2
    expect_err "triangle.gltf: camera 99: the drawn scene has 0 cameras"
    [ ! -e cam.png ] || fail "cam.png written"
    run shot --camera 99 -o cam.png --size 32x32; expect_rc 2
    expect_err "built-in sample: camera 99" ;;
*)
    fail "unknown case" ;;
esac

[ "$failures" -eq 0 ] && echo "PASS [$case_name]"
exit $((failures > 0))
