#!/usr/bin/env bash
# Evolution's rate in the window against evolve's, measured in one run on one machine:
# PAIRS times, interleaved, the same run headless with evolve and in the window (scripted, at
# the 1x replay speed, following the newest generation, with the whole generation shown, so
# every worm of each new generation is replayed and drawn while evolution goes on). A run's
# rate is the evaluations between the end of generation FROM and of its last generation,
# divided by the time between the two, read from the generation files' modification times:
# the window's start-up and its last replay are not counted, and both runs are timed the same
# way. FROM (default 100) leaves out the warm-up: in its first half minute the window's JIT
# compiles Swing, Java2D and JFreeChart, which takes more CPU than drawing does later.
#
# Usage: scripts/window-rate.sh [JAR] [PAIRS] [GENERATIONS] [FROM]
#        (needs a display: DISPLAY, or Xvfb installed)
set -euo pipefail
cd "$(dirname "$0")/.."
jar=${1:-target/genetic-reanimation.jar}
pairs=${2:-3}
generations=${3:-500}
from=${4:-100}
if [ "$from" -ge $((generations - 1)) ]; then
    echo "window-rate.sh: FROM ($from) must be below the last generation ($((generations - 1)))" >&2
    exit 2
fi
settings=(--seed 5 --population 10 --generations "$generations" --lifespan 4000 --threads 2)
work=$(mktemp -d)
trap 'rm -rf "$work"; [ -n "${xvfb:-}" ] && kill "$xvfb"' EXIT
. scripts/virtual-display.sh "$work"

# Evaluations per second between generation FROM's file and the last generation's, in folder $1.
rate() {
    local dir=$1 last first
    last=$(ls "$dir" | sed -n 's/^generation-\([0-9]*\)\.txt$/\1/p' | sort -n | tail -1)
    first=$(stat -c %.9Y "$dir/generation-$from.txt")
    local end
    end=$(stat -c %.9Y "$dir/generation-$last.txt")
    # Every generation after the first evaluates the population but its one elite.
    awk -v g="$((last - from))" -v p=10 -v a="$first" -v b="$end" 'BEGIN { printf "%.2f", g * (p - 1) / (b - a) }'
}

echo "pair evolve_eval_per_s window_eval_per_s share"
for i in $(seq 1 "$pairs"); do
    java -jar "$jar" evolve "${settings[@]}" --out "$work/evolve-$i" >/dev/null
    java -jar "$jar" gui "${settings[@]}" --show generation --out "$work/window-$i" --exit-when-done >/dev/null
    cmp -s "$work/evolve-$i/stats.csv" "$work/window-$i/stats.csv" || { echo "runs differ" >&2; exit 1; }
    e=$(rate "$work/evolve-$i")
    w=$(rate "$work/window-$i")
    echo "$i $e $w $(awk -v e="$e" -v w="$w" 'BEGIN { printf "%.3f", w / e }')"
done
