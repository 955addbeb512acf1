#!/usr/bin/env bash
# Merges the results of many run folders (for example one per seed of a parameter sweep) into
# one CSV on standard output: the folder, the settings a sweep varies, and the last
# generation's statistics. Usage: scripts/summarize-runs.sh RUN_FOLDER...
# See docs/performance.md, "Past one machine".
set -euo pipefail
if [ "$#" -eq 0 ]; then
    echo "usage: $0 RUN_FOLDER..." >&2
    exit 2
fi
setting() { # setting KEY FILE: the value of KEY in a run.properties file
    sed -n "s/^$1=//p" "$2"
}
echo "folder,seed,population,crossover-rate,mutation-rate,lifespan,generations-done,min,mean,max,failed"
for folder in "$@"; do
    props="$folder/run.properties"
    stats="$folder/stats.csv"
    if [ ! -f "$props" ] || [ ! -f "$stats" ]; then
        echo "$0: $folder: not a run folder (needs run.properties and stats.csv)" >&2
        exit 2
    fi
    last=$(tail -n 1 "$stats")
    if [ "$last" = "generation,min,mean,max,failed" ]; then
        echo "$0: $stats: no generation finished yet" >&2
        exit 2
    fi
    IFS=, read -r generation min mean max failed <<< "$last"
    printf '%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s\n' "$folder" "$(setting seed "$props")" \
        "$(setting population "$props")" "$(setting crossover-rate "$props")" \
        "$(setting mutation-rate "$props")" "$(setting lifespan "$props")" \
        "$((generation + 1))" "$min" "$mean" "$max" "$failed"
done
