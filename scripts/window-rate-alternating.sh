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
# first WARM slices of each are left out (start-up and the JIT's warm-up: for the window's
# first minutes its JIT compiles Swing, Java2D and JFreeChart, at 2 to 3 % of the machine). A generation begun in one slice and
# finished in the next counts in the second: over many slices that averages out. Both runs'
# stats.csv must agree line for line as far as both got.
#
# It also says where each program's processor time went in its measured slices, thread by
# thread from /proc (in 1/100 s): the evaluation threads, the Swing thread, the JIT compilers,
# the rest, and the X server when the script started it. On two cores, what is not spent
# evaluating is what the window takes from evolution.
#
# Usage: scripts/window-rate-alternating.sh [JAR] [SLICES] [SLICE] [WARM]
#        defaults: target/genetic-reanimation.jar, 40 measured slices of 4 s each after 45
#        warm-up slices (3 minutes of each program's own time); about 15 minutes in all.
#        Needs a display: DISPLAY, or Xvfb installed. WINDOW_JAVA_OPTIONS, if set, go to the
#        window's JVM only, and WINDOW_SHOW replaces the views shown (to compare).
set -euo pipefail
# A hang-up (the terminal or the shell that started this closing) must not end the programs
# midway: ignored here, it stays ignored in them. That is what ended earlier measurements
# early with a bare "No such process".
trap '' HUP
cd "$(dirname "$0")/.."
jar=${1:-target/genetic-reanimation.jar}
slices=${2:-40}
slice=${3:-4}
warm=${4:-45}
settings=(--seed 5 --population 10 --generations 5000 --lifespan 4000 --threads 2)
work=$(mktemp -d)
cleanup() {
    for pid in ${evolve:-} ${window:-}; do kill -CONT "$pid" 2>/dev/null || true; kill "$pid" 2>/dev/null || true; done
    [ -n "${xvfb:-}" ] && kill "$xvfb" 2>/dev/null
    if [ -n "${keep:-}" ]; then echo "kept $work for a look" >&2; else rm -rf "$work"; fi
}
trap cleanup EXIT
. scripts/virtual-display.sh "$work"

java -jar "$jar" evolve "${settings[@]}" --out "$work/evolve" >"$work/evolve.log" 2>&1 &
evolve=$!
kill -STOP "$evolve"
java ${WINDOW_JAVA_OPTIONS:-} -jar "$jar" gui "${settings[@]}" --show "${WINDOW_SHOW:-generation}" --exit-when-done --out "$work/window" >"$work/window.log" 2>&1 &
window=$!

# Processor time so far of process $1 by kind of thread: "evaluators swing jit rest x-server".
cpu() {
    local threads
    threads=$(for task in /proc/"$1"/task/*; do
        echo "$(tr ' ' _ <"$task/comm") $(awk '{ print $14 + $15 }' "$task/stat")"
    done)
    awk -v x="$(if [ -n "${xvfb:-}" ]; then awk '{ print $14 + $15 }' /proc/"$xvfb"/stat; else echo 0; fi)" '
        $1 ~ /^evaluator/ { e += $2; next }
        $1 ~ /^AWT-EventQueue/ { s += $2; next }
        $1 ~ /CompilerThre/ { j += $2; next }
        { r += $2 }
        END { print e + 0, s + 0, j + 0, r + 0, x }' <<<"$threads"
}

# Program $1 (called $2) ended by itself: say how, keep its folder and output to look at, and stop.
ended() {
    local status=0
    wait "$1" 2>/dev/null || status=$?
    echo "the $2 program ended by itself after $(cat "$work/$2.slices" 2>/dev/null | wc -l) slices," \
        "exit status $status; the last lines it wrote:" >&2
    tail -n 20 "$work/$2.log" >&2
    keep=1
    exit 1
}

# Runs $1 for one slice, the other stopped; appends "start end" to $work/$2.slices and the
# slice's processor time (as cpu gives it) to $work/$2.cpu.
run_slice() {
    local pid=$1 name=$2 start end before status
    kill -0 "$pid" 2>/dev/null || ended "$pid" "$name"
    before=$(cpu "$pid")
    start=$(date +%s.%N)
    kill -CONT "$pid"
    sleep "$slice"
    kill -STOP "$pid" 2>/dev/null || ended "$pid" "$name"
    end=$(date +%s.%N)
    echo "$start $end" >>"$work/$name.slices"
    paste -d' ' <(echo "$before") <(cpu "$pid") >>"$work/$name.cpu"
}

# Processor time of program $1 in its measured slices, by kind of thread.
cpu_report() {
    tail -n +$((warm + 1)) "$work/$1.cpu" | awk -v name="$1" -v x="${xvfb:+1}" '
        { for (i = 1; i <= 5; i++) d[i] += $(i + 5) - $i }
        END { printf "cpu %s: evaluators %d, swing %d, jit %d, rest %d", name, d[1], d[2], d[3], d[4];
              if (x && name == "window") printf ", x-server %d", d[5]; printf " (1/100 s)\n" }'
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
cpu_report evolve
cpu_report window
