#!/bin/sh
# Counts test classes per package and the share of them that run the whole program.
#
# A test class is a file under src/test/java with a JUnit or jqwik test in it (@Test,
# @ParameterizedTest, @RepeatedTest, @TestFactory, @Property, @Example). It runs the whole
# program when its source:
#   - runs the command line in this JVM: GeneticReanimation.run / assertRefusedInOneLine (also
#     statically imported), Main.run / Main.main, or SmallRuns.evolve (the real evolve command); or
#   - starts a JVM of its own: GeneticReanimation.start / javaCommand, VirtualDisplay.runProgram,
#     SmallRuns.killAfter / assertKilledAndResumedIsUninterrupted, or a "bin/java" command line.
# Helpers that only build values or run the API (SmallRuns.run, SmallRuns.config) do not count.
#
# Usage: scripts/test-shape.sh [--list]   (run from the project folder)
set -eu
root=src/test/java/net/geneticreanimation
main=src/main/java/net/geneticreanimation
tests='@(Test|ParameterizedTest|RepeatedTest|TestFactory|Property|Example)\b'
cli='GeneticReanimation\.(run|assertRefusedInOneLine)\(|import static net\.geneticreanimation\.testing\.GeneticReanimation\.(run|assertRefusedInOneLine);|\bMain\.(run|main)\(|SmallRuns\.evolve\('
jvm='GeneticReanimation\.(start|javaCommand)\(|\bjavaCommand\(|\.runProgram\(|SmallRuns\.killAfter\(|assertKilledAndResumedIsUninterrupted\(|"bin", "java"|Runtime\.getRuntime\(\)\.exec'

classes=$(grep -rlE "$tests" "$root" --include='*.java' | sort)
whole=$(echo "$classes" | xargs grep -lE "$cli|$jvm" | sort)
if [ "${1:-}" = "--list" ]; then
    echo "$whole" | sed "s|^$root/||"
    exit 0
fi
printf '%-12s %6s %6s %6s\n' package main tests whole
for dir in "$root" $(find "$root" -mindepth 1 -type d | sort); do
    name=${dir#"$root"}; name=${name#/}; [ -n "$name" ] || name='(top)'
    t=$(echo "$classes" | grep -c "^$dir/[^/]*$" || true)
    w=$(echo "$whole" | grep -c "^$dir/[^/]*$" || true)
    m=$(find "$main/${dir#"$root"}" -maxdepth 1 -name '*.java' 2>/dev/null | wc -l)
    [ "$t" -eq 0 ] && [ "$name" = testing ] && continue
    printf '%-12s %6s %6s %6s\n' "$name" "$m" "$t" "$w"
done
total=$(echo "$classes" | wc -l)
count=$(echo "$whole" | grep -c . || true)
echo "whole program or a JVM of its own: $count of $total test classes ($((100 * count / total)) %, rounded down)"
