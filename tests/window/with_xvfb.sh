#!/usr/bin/env bash
# with_xvfb.sh COMMAND...: runs COMMAND on a virtual X server of its own (Xvfb, on the first free
# display) with Mesa's software OpenGL, and stops the server after. Without Xvfb or xdotool the
# test is skipped (77) on a developer's machine and fails in CI (CI=true), where nothing may skip
# silently.
set -u
missing=()
command -v Xvfb >/dev/null || missing+=(xvfb)
command -v xdotool >/dev/null || missing+=(xdotool)
command -v xwd >/dev/null || missing+=(x11-apps)
if [ ${#missing[@]} -gt 0 ]; then
    echo "window tests need the Debian packages ${missing[*]} (scripts/setup installs them)"
    [ "${CI:-}" = "true" ] && exit 1
    exit 77
fi

run_dir=$(mktemp -d)
trap 'rm -rf "$run_dir"' EXIT
# -displayfd: the server picks a free display and writes its number once it accepts clients.
Xvfb -displayfd 5 -screen 0 1280x1024x24 -nolisten tcp -noreset 5>"$run_dir/display" 2>"$run_dir/xvfb.log" &
xvfb_pid=$!
for _ in $(seq 1 100); do
    [ -s "$run_dir/display" ] && break
    kill -0 "$xvfb_pid" 2>/dev/null || break
    sleep 0.05
done
if [ ! -s "$run_dir/display" ]; then
    echo "Xvfb did not start: $(cat "$run_dir/xvfb.log")"
    kill "$xvfb_pid" 2>/dev/null
    exit 1
fi
export DISPLAY=":$(head -n1 "$run_dir/display")"
export LIBGL_ALWAYS_SOFTWARE=1
"$@"
status=$?
kill "$xvfb_pid" 2>/dev/null
wait "$xvfb_pid" 2>/dev/null
exit $status
