#!/usr/bin/env bash
# The interactive viewer in a real window: window_test.sh CASE BUMPVIEW WORK_DIR ASSETS_DIR
# HEADLESS_VIEWS (tests/window/headless_views.c), run by
# with_xvfb.sh (a virtual X server, Mesa's llvmpipe). Keys and the mouse come from xdotool (real
# X input events through the server) or from a --script; screenshots are compared with
# `bumpview diff` against each other and against `bumpview shot` renders of the same settings.
set -u
case_name=$1
bumpview=$2
work=$3/$case_name
assets=$4
headless_views=$5
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work/shots"
cd "$work" || exit 1

failures=0
fail() { echo "FAIL [$case_name]: $*" >&2; failures=$((failures + 1)); }
note() { echo "[$case_name] $*"; }

pid=""
wid=""
cleanup() { [ -n "$pid" ] && kill "$pid" 2>/dev/null; }
trap cleanup EXIT

# wait_for PATTERN FILE [COUNT]: until FILE has COUNT (default 1) lines matching PATTERN, 20 s at most.
wait_for() {
    local count=${3:-1}
    for _ in $(seq 1 400); do
        [ "$(grep -c -- "$1" "$2" 2>/dev/null)" -ge "$count" ] && return 0
        sleep 0.05
    done
    fail "timed out waiting for '$1' (x$count) in $2: $(tail -n 5 "$2")"
    return 1
}

# start_viewer ARGS...: the viewer in the background, its window found, drawn once and focused.
start_viewer() {
    "$bumpview" view --size 320x240 --screenshot-dir shots --timings "$@" >out.log 2>err.log &
    pid=$!
    wid=$(timeout 20 xdotool search --sync --onlyvisible --pid "$pid" 2>/dev/null | head -n1)
    if [ -z "$wid" ]; then
        fail "no window appeared: $(cat err.log)"
        exit 1
    fi
    wait_for "^frame 1:" out.log || exit 1
    xdotool windowfocus --sync "$wid"
}

# stop_viewer: q closes the window; the viewer must exit 0.
stop_viewer() {
    xdotool key --window "$wid" q 2>/dev/null || xdotool key q
    local rc=0
    wait "$pid" || rc=$?
    pid=""
    [ "$rc" -eq 0 ] || fail "viewer exit code $rc: $(cat err.log)"
}

shots_taken=0
shot=""
# screenshot: presses s and waits until the viewer saved shots/bumpview-NNN.png, left in $shot.
screenshot() {
    shots_taken=$((shots_taken + 1))
    shot=$(printf 'shots/bumpview-%03d.png' "$shots_taken")
    xdotool key s
    wait_for "^saved $shot" out.log
}

# reference NAME SHOT-OPTIONS...: a headless render of the same view.
reference() {
    local name=$1
    shift
    "$bumpview" shot --size 320x240 --output "ref-$name.png" "$@" >/dev/null 2>ref.err ||
        fail "shot $*: $(cat ref.err)"
    echo "ref-$name.png"
}

# same A B WHAT: the same pixels. The PNG encoder is deterministic, so equal bytes are the quick
# proof; unequal bytes are compared pixel by pixel.
same() {
    cmp -s "$1" "$2" && return 0
    "$bumpview" diff "$1" "$2" >diff.out 2>&1 && grep -q "inf (identical)" diff.out ||
        fail "$3: $1 and $2 should be identical: $(cat diff.out)"
}
# changed A B WHAT: not the same pixels (the bytes of a deterministic encoder differ).
changed() {
    cmp -s "$1" "$2" && fail "$3: $1 and $2 are the same image"
}
# differ A B WHAT: the change is visible (below the 40 dB threshold of "the images differ").
differ() {
    "$bumpview" diff "$1" "$2" >diff.out 2>&1
    [ $? -eq 1 ] || fail "$3: $1 and $2 should differ: $(cat diff.out)"
    note "$3: $(grep -o 'YIQ PSNR [^,]*' diff.out)"
}

drag() { # drag X0 Y0 X1 Y1 [BUTTON]
    xdotool mousemove --window "$wid" "$1" "$2" mousedown "${5:-1}" mousemove --window "$wid" "$3" "$4" mouseup "${5:-1}"
}

require_assets() {
    if [ ! -d "$assets" ]; then
        echo "the shared assets ($assets) are missing: skipped"
        [ "${CI:-}" = "true" ] && exit 1
        exit 77
    fi
}

# The toggles in one script: the same steps give the keys case its expected images and the script
# case its images to hold against headless renders.
write_toggle_steps() { # write_toggle_steps FILE PREFIX
    cat >"$1" <<EOF
shot $2base.png
key g
shot $2flip.png
key g
key m
shot $2off.png
key m
key n
shot $2rg8.png
key N
key p
shot $2phong.png
key p
key v
shot $2normal.png
key V
key t
shot $2generate.png
key t
shot $2derivative.png
key t
shot $2ignored.png
key t
EOF
}

case $case_name in
keys)
    # Every toggle through real X key and mouse events (xdotool, through the X server to GLFW),
    # each screenshot against the same view drawn by a script run (which window.script holds
    # against headless renders), and the window's pixels as the X server holds them (xwd).
    write_toggle_steps expected.txt e-
    "$bumpview" view --size 320x240 --script expected.txt >expected.log 2>&1 || fail "script run: $(cat expected.log)"
    start_viewer
    screenshot; base=$shot
    same "$base" e-base.png "the first frame"
    xwd -id "$wid" -silent >window.xwd && python3 "$here/xwd_to_ppm.py" window.xwd window.ppm ||
        fail "xwd could not read the window"
    same window.ppm "$base" "the window's pixels on the X server"
    xdotool key g; screenshot; same "$shot" e-flip.png "flip green (g)"; differ "$base" "$shot" "flip green (g)"
    xdotool key g m; screenshot; same "$shot" e-off.png "normal map off (m)"; differ "$base" "$shot" "normal map off (m)"
    xdotool key m; screenshot; same "$shot" "$base" "normal map on again (m)"
    xdotool key n; screenshot; same "$shot" e-rg8.png "next format (n)"
    xdotool key shift+n p; screenshot; same "$shot" e-phong.png "back (N), phong (p)"
    xdotool key p v; screenshot; same "$shot" e-normal.png "pbr (p), normal view (v)"
    xdotool key shift+v t; screenshot; same "$shot" e-generate.png "lit (V), tangents generated (t)"
    xdotool key t; screenshot; same "$shot" e-derivative.png "tangents from derivatives (t)"
    xdotool key t; screenshot; same "$shot" e-ignored.png "tangents ignored (t)"
    xdotool key t; screenshot; same "$shot" "$base" "the file's tangents again (t)"
    drag 160 120 220 150; screenshot; orbit=$shot; differ "$base" "$orbit" "orbit (left drag)"
    drag 160 120 190 100 3; screenshot; pan=$shot; changed "$orbit" "$pan" "pan (right drag)"
    xdotool click 4 click 4; screenshot; zoom=$shot; changed "$pan" "$zoom" "zoom (wheel)"
    xdotool keydown ctrl; drag 100 100 160 130; xdotool keyup ctrl; screenshot; light=$shot
    changed "$zoom" "$light" "light (ctrl+left drag)"
    xdotool key r; screenshot; changed "$base" "$shot" "reset camera (r) keeps the moved light"
    xdotool key l; screenshot; same "$shot" "$base" "reset camera and light (r l)"
    xdotool key question; wait_for "ctrl+left drag" out.log
    title=$(xdotool getwindowname "$wid")
    echo "$title" | grep -q "^bumpview: built-in sample | rgb8 | pbr | lit | [0-9.]* ms$" || fail "title: '$title'"
    note "title: $title"
    stop_viewer ;;
script)
    # A script drives the same handlers, deterministically: each toggle gives what `bumpview shot`
    # renders with the same settings, a drag and its inverse come back to the same pixels, two
    # runs write the same files, a dropped file opens like `bumpview shot` of it, a broken one
    # keeps the scene.
    echo '{"asset": {"version": "2.0"}, "meshes": [' >broken.gltf
    write_toggle_steps steps.txt s-
    cat >>steps.txt <<EOF
drag left 100 100 180 130
shot s-orbit.png
drag left 180 130 100 100
shot s-back.png
drag shift+left 100 100 130 90
scroll 2
drag ctrl+left 100 100 140 120
shot s-moved.png
key r
key l
shot s-reset.png
EOF
    if [ -d "$assets" ]; then
        cat >>steps.txt <<EOF
drop $assets/BoxVertexColors/glTF-Binary/BoxVertexColors.glb
shot s-dropped.png
drop $work/broken.gltf
shot s-kept.png
EOF
    elif [ "${CI:-}" = "true" ]; then
        fail "the shared assets ($assets) are missing"
    fi
    "$bumpview" view --size 320x240 --script steps.txt >out.log 2>err.log; rc=$?
    [ "$rc" -eq 0 ] || fail "script run: exit $rc: $(cat err.log)"
    # The command's own headless render of the first view, then every view headless in one
    # process, each set in the view descriptor directly.
    same s-base.png "$(reference base)" "the first frame"
    mkdir refs && "$headless_views" refs 320x240 || fail "headless_views failed"
    same s-base.png refs/base.png "the first frame"
    same s-flip.png refs/flip.png "g"
    same s-off.png refs/off.png "m"
    same s-rg8.png refs/rg8.png "n"
    same s-phong.png refs/phong.png "N p"
    same s-normal.png refs/normal.png "p v"
    same s-generate.png refs/generate.png "V t"
    same s-derivative.png refs/derivative.png "t"
    same s-ignored.png refs/ignored.png "t"
    differ s-base.png s-orbit.png "orbit"
    same s-base.png s-back.png "orbit and back"
    differ s-base.png s-moved.png "pan, zoom and light"
    same s-base.png s-reset.png "reset camera and light"
    if [ -d "$assets" ]; then
        same s-dropped.png "$(reference box "$assets/BoxVertexColors/glTF-Binary/BoxVertexColors.glb")" "dropped file"
        same s-dropped.png s-kept.png "a broken dropped file keeps the scene"
        grep -q "broken.gltf" err.log || fail "no error naming broken.gltf: $(cat err.log)"
        grep -q "keeping the last good scene" err.log || fail "no 'keeping the last good scene': $(cat err.log)"
    fi
    mkdir again && cp steps.txt again/ && (cd again && "$bumpview" view --size 320x240 --script steps.txt >/dev/null 2>&1)
    for f in s-base s-orbit s-moved s-reset; do cmp -s "$f.png" "again/$f.png" || fail "a second run wrote another $f.png"; done ;;
reload)
    # Edits under a running viewer: a texture rewritten reloads the scene with the camera kept,
    # a broken glTF or texture shows the error and keeps the last good scene, a mended one loads.
    require_assets
    cp -r "$assets/Box With Spaces/glTF" box && chmod -R u+w box
    gltf="box/Box With Spaces.gltf"
    cp "$gltf" good.gltf
    start_viewer "$gltf" --poll-ms 100
    screenshot; first=$shot
    same "$first" "$(reference first "$gltf")" "the first frame"
    drag 160 120 220 140; screenshot; orbited=$shot
    cp "box/glTF Logo With Spaces.png" "box/Normal Map.png"
    wait_for "^reloaded .*Box With Spaces.gltf" out.log
    screenshot; reloaded=$shot
    differ "$orbited" "$reloaded" "the rewritten normal map"
    xdotool key r; screenshot; reset=$shot
    same "$reset" "$(reference changed "$gltf")" "after the reload, as a fresh render of the changed asset"
    changed "$reloaded" "$reset" "the camera was kept through the reload"
    echo '{"asset": {"version": "2.0"}, "broken' >"$gltf"
    wait_for "error: .*Box With Spaces.gltf: invalid JSON" err.log
    wait_for "keeping the last good scene" err.log
    title=$(xdotool getwindowname "$wid")
    echo "$title" | grep -q "ERROR: .*Box With Spaces.gltf" || fail "the title shows no error: '$title'"
    screenshot; s=$shot; same "$s" "$reset" "the last good scene kept after a broken file"
    cp good.gltf "$gltf"
    wait_for "^reloaded .*Box With Spaces.gltf" out.log 2
    title=$(xdotool getwindowname "$wid")
    echo "$title" | grep -q "ERROR" && fail "the error stays in the title after the mend: '$title'"
    screenshot; s=$shot; same "$s" "$reset" "the mended file"
    echo "not a PNG" >"box/Normal Map.png"
    wait_for "error: .*Normal%20Map.png" err.log
    screenshot; s=$shot; same "$s" "$reset" "the last good scene kept after a broken texture"
    stop_viewer ;;
idle)
    # Nothing is drawn while nothing changes: no frame in 5 s, and the CPU time of the whole
    # process (all its threads, llvmpipe's included) over that time is measured.
    start_viewer --size 640x480
    sleep 1
    frames_before=$(grep -c "^frame" out.log)
    cpu_ns() { cat /proc/"$pid"/task/*/schedstat 2>/dev/null | awk '{s += $1} END {printf "%d", s}'; }
    start_ns=$(cpu_ns); start_wall=$(date +%s%N)
    sleep 5
    end_ns=$(cpu_ns); end_wall=$(date +%s%N)
    frames_after=$(grep -c "^frame" out.log)
    share=$(awk -v c=$((end_ns - start_ns)) -v w=$((end_wall - start_wall)) 'BEGIN {printf "%.3f", 100 * c / w}')
    note "idle CPU: $(( (end_ns - start_ns) / 1000 )) us over $(( (end_wall - start_wall) / 1000000 )) ms = $share% of one core; load: $(cut -d' ' -f1-3 /proc/loadavg)"
    [ "$frames_after" -eq "$frames_before" ] || fail "$((frames_after - frames_before)) frames drawn while nothing changed"
    awk -v s="$share" 'BEGIN {exit !(s < 5)}' || fail "idle CPU $share% of one core, not under 5%"
    # One key, one frame.
    xdotool key g
    wait_for "^frame" out.log $((frames_after + 1))
    sleep 0.5
    [ "$(grep -c "^frame" out.log)" -eq $((frames_after + 1)) ] || fail "one key drew $(( $(grep -c "^frame" out.log) - frames_after )) frames"
    stop_viewer ;;
resize)
    # The window resized: the screenshot has its new size, and reset frames the scene for it as
    # `bumpview shot` does at that size.
    start_viewer
    xdotool windowsize --sync "$wid" 400 300
    wait_for "(400x300)" out.log
    xdotool key r s
    wait_for "^saved shots/bumpview-001.png" out.log
    "$bumpview" shot --size 400x300 --output ref-400.png >/dev/null 2>&1
    same shots/bumpview-001.png ref-400.png "reset after a resize to 400x300"
    stop_viewer ;;
bad_input)
    # Bad input on the command line: a clear error and exit code, and no window at all.
    expect() { # expect CODE PATTERN ARGS...
        local code=$1 pattern=$2
        shift 2
        local started rc=0
        started=$(date +%s)
        timeout 20 "$bumpview" "$@" >out.log 2>err.log || rc=$?
        [ "$rc" -eq "$code" ] || fail "bumpview $*: exit $rc, expected $code: $(cat err.log)"
        grep -q -- "$pattern" err.log || fail "bumpview $*: stderr lacks '$pattern': $(cat err.log)"
        [ $(( $(date +%s) - started )) -lt 10 ] || fail "bumpview $* took $(( $(date +%s) - started )) s"
    }
    expect 3 "missing.glb" view missing.glb
    expect 3 "missing.gltf" missing.gltf
    echo '{"asset": ' >broken.gltf
    expect 3 "broken.gltf: invalid JSON" broken.gltf
    printf 'key g\nwiggle 3\n' >bad.txt
    expect 3 "bad.txt:2: unknown step" view --script bad.txt
    expect 3 "nothing.txt: cannot read the script" view --script nothing.txt
    expect 2 "unknown option '--bogus'" view --bogus
    expect 2 "view: --output is for shot" view --output a.png
    expect 2 "usage: bumpview view" view --poll-ms 0
    DISPLAY= expect 4 "cannot open a window" view
    # Each failed before a window was made: none was ever mapped on this display.
    [ -z "$(xdotool search --name '^bumpview' 2>/dev/null)" ] || fail "a bumpview window exists"
    "$bumpview" view --help >help.txt || fail "view --help failed"
    grep -q "ctrl+left drag" help.txt || fail "view --help lacks the key table" ;;
*)
    fail "unknown case" ;;
esac

[ "$failures" -eq 0 ] && echo "PASS [$case_name]"
exit $((failures > 0))
