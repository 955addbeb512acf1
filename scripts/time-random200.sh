#!/usr/bin/env bash
# The per-core speed against the 2009 program (docs/performance.md, "Against the original"):
# the whole process of `replay reference/original-random200.txt --headless --all`, pinned to one
# core (taskset), ROUNDS times for each model in turn, so that what else the machine does falls
# on both alike. Prints each run's wall and processor seconds, then the medians per model. The
# 2009 program, rebuilt headless, took 12.8 s for the same 200 genomes on one core of a machine
# of this kind. Measure on a quiet machine: the two models' ratio holds under load, their
# seconds do not.
#
# Usage: scripts/time-random200.sh [JAR] [ROUNDS]   (default: target/genetic-reanimation.jar, 3)
set -euo pipefail
cd "$(dirname "$0")/.."
jar=${1:-target/genetic-reanimation.jar}
rounds=${2:-3}
[ -f "$jar" ] || { echo "time-random200: no $jar; build it first (mvn package)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf 'model=1\n' > "$work/model-1.properties"
printf 'model=2\n' > "$work/model-2.properties"
for round in $(seq 1 "$rounds"); do
    for model in 2 1; do
        /usr/bin/time -f "%e %U %S" -o "$work/time" taskset -c 0 java -Djava.awt.headless=true -jar "$jar" \
            replay reference/original-random200.txt --headless --all --config "$work/model-$model.properties" \
            --csv "$work/out.csv" > /dev/null
        read -r wall user system < "$work/time"
        processor=$(awk -v u="$user" -v s="$system" 'BEGIN {print u + s}')
        echo "round $round model $model: wall $wall s, processor $processor s"
        echo "$wall" >> "$work/wall-$model"
        echo "$processor" >> "$work/processor-$model"
    done
done
median() {
    sort -n "$1" | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2}'
}
for model in 2 1; do
    wall=$(median "$work/wall-$model")
    echo "model $model: median wall $wall s (processor $(median "$work/processor-$model") s);" \
        "the 2009 program: 12.8 s; ratio $(awk -v m="$wall" 'BEGIN {printf "%.2f", 12.8 / m}')x"
done
