# Sourced by the window-rate scripts: without a DISPLAY, starts Xvfb on a free display, exports
# DISPLAY and leaves its pid in $xvfb for the caller's cleanup. $1: a folder for Xvfb's answer.
if [ -z "${DISPLAY:-}" ]; then
    Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$1/display" 2>/dev/null &
    xvfb=$!
    while [ ! -s "$1/display" ]; do sleep 0.1; done
    export DISPLAY=":$(cat "$1/display")"
fi
