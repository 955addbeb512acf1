#!/usr/bin/env bash
# Evolution's rate in the window against evolve's, measured in one run on one machine, with the
# machine's own drift taken out: the same run (seed 5, 10 worms, life span 4000, 2 threads)
# runs headless with evolve and in the window (scripted by --exit-when-done, which starts it at
# once: the 1x replay speed, following the newest generation, the whole generation shown)
# side by side but never at once: each in turn runs for SLICE seconds while the other is
# stopped (SIGSTOP), so both see the same machine, minute by minute. The speed of this machine
# drifts by 10 % and more from one minute to the next (the same deterministic evolve run took
# 47 to 59 evaluations/s), which makes runs one after the other (window-rate.sh) a noisy
# comparison.
#
# A program's rate is the generations it finished inside its own slices, times the 9
# evaluations of each (10 worms, one elite kept), divided by the time its slices lasted. The
# first WARM slices of each are left out (start-up and the JIT's warm-up: in the window's first
# minute its JIT compiles Swing, Java2D and JFreeChart). A generation begun in one slice and
# finished in the next counts in the second: over many slices that averages out. Both runs'
# stats.csv must agree line for line as far as both got.
#
# Usage: scripts/window-rate-alternating.sh [JAR] [SLICES] [SLICE] [WARM]
#        defaults: target/genetic-reanimation.jar, 40 measured slices of 4 s each, 15 warm-up
#        slices. Needs a display: DISPLAY, or Xvfb installed. WINDOW_JAVA_OPTIONS, if set, go
#        to the window's JVM only, and WINDOW_SHOW replaces the views shown (to compare).
set -euo pipefail
cd "$(dirname "$0")/.."
jar=${1:-target/genetic-reanimation.jar}
slices=${2:-40}
slice=${3:-4}
warm=${4:-15}
settings=(--seed 5 --population 10 --generations 5000 --lifespan 4000 --threads 2)
work=$(mktemp -d)
cleanup() {
    for pid in ${evolve:-} ${window:-}; do kill -CONT "$pid" 2>/dev/null || true; kill "$pid" 2>/dev/null || true; done
    [ -n "${xvfb:-}" ] && kill "$xvfb" 2>/dev/null
    rm -rf "$work"
}
trap cleanup EXIT
. scripts/virtual-display.sh "$work"

java -jar "$jar" evolve "${settings[@]}" --out "$work/evolve" >/dev/null 2>&1 &
evolve=$!
kill -STOP "$evolve"
java ${WINDOW_JAVA_OPTIONS:-} -jar "$jar" gui "${settings[@]}" --show "${WINDOW_SHOW:-generation}" --exit-when-done --out "$work/window" >/dev/null 2>&1 &
window=$!

# Runs $1 for one slice, the other stopped; appends "start end" to $work/$2.slices.
run_slice() {
    local pid=$1 name=$2 start end
    start=$(date +%s.%N)
    kill -CONT "$pid"
    sleep "$slice"
    kill -STOP "$pid"
    end=$(date +%s.%N)
    echo "$start $end" >>"$work/$name.slices"
}

for i in $(seq 1 $((warm + slices))); do
    run_slice "$window" window
    run_slice "$evolve" evolve
done

# Evaluations per second inside the measured slices of program $1.
rate() {
    local name=$1
    stat -c %.9Y "$work/$name"/generation-*.txt | sort -n >"$work/$name.done"
    tail -n +$((warm + 1)) "$work/$name.slices" | awk -v done="$work/$name.done" '
        BEGIN { while ((getline t < done) > 0) times[n++] = t }
        { seconds += $2 - $1; for (i = 0; i < n; i++) if (times[i] >= $1 && times[i] <= $2) finished++ }
        END { printf "%.2f %d %.1f", finished * 9 / seconds, finished, seconds }'
}

read -r e eg es <<<"$(rate evolve)"
read -r w wg ws <<<"$(rate window)"
common=$(( $(wc -l <"$work/evolve/stats.csv") < $(wc -l <"$work/window/stats.csv")
    ? $(wc -l <"$work/evolve/stats.csv") : $(wc -l <"$work/window/stats.csv") ))
if ! cmp -s <(head -n "$common" "$work/evolve/stats.csv") <(head -n "$common" "$work/window/stats.csv"); then
    echo "runs differ" >&2
    exit 1
fi
echo "program evaluations_per_s generations seconds"
echo "evolve $e $eg $es"
echo "window $w $wg $ws"
echo "share $(awk -v e="$e" -v w="$w" 'BEGIN { printf "%.3f", w / e }') ($common stats lines alike)"
