#!/usr/bin/env bash
# The installers' test (docs/install.md): builds the .deb and the app image once with
# scripts/package.sh, installs the .deb with apt-get and runs the installed program as a user
# would (the command on the PATH, a short run, its exact replay, every other command at a small
# size, the examples, the window on a private Xvfb display, at the desktop's scale too, the menu
# entry and its icons), removes it and checks the program is gone and the runs stay; then the
# same with the app image unpacked in a temporary folder and run with no Java on the PATH, its
# menu entry added for the user by its menu-entry.sh and removed again. Needs root (it installs
# and removes a package, and what the build needs: fakeroot, Xvfb, xwininfo); else it is skipped.
# Usage: scripts/package-test.sh [JAR] (default: target/genetic-reanimation.jar, built by mvn package)
set -eEuo pipefail
cd "$(dirname "$0")/.."
jar=$(realpath "${1:-target/genetic-reanimation.jar}")
name=genetic-reanimation

skip() {
    echo "package test skipped: $*"
    exit 0
}
fail() {
    echo "package test FAILED: $*" >&2
    exit 1
}
[ "$(id -u)" -eq 0 ] || skip "it needs root, to install and remove the .deb"
command -v apt-get >/dev/null || skip "it needs apt-get to install the .deb"
[ -f "$jar" ] || fail "no $jar; build it first (mvn package)"
installed() {
    [ "$(dpkg-query -W -f='${Status}' "$name" 2>/dev/null)" = "install ok installed" ]
}
if installed; then
    fail "$name is installed on this machine already; the test installs and removes it, so remove it first"
fi
. scripts/apt.sh
# An earlier test killed while installing leaves the package half-installed, and apt refuses
# every install until it is gone.
apt_mend "package test" "$name"

missing=()
for pair in fakeroot:fakeroot dpkg-deb:dpkg Xvfb:xvfb xwininfo:x11-utils; do
    command -v "${pair%%:*}" >/dev/null || missing+=("${pair#*:}")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "package test: installing ${missing[*]}"
    apt_install "package test" "$(mktemp /tmp/package-apt.XXXXXX)" "${missing[@]}"
fi

# A step that fails without a message of its own still says where.
trap 'echo "package test FAILED at line $LINENO: $BASH_COMMAND" >&2' ERR
work=$(mktemp -d /tmp/package-test.XXXXXX)
xvfb=
app=
stop() {
    [ -z "$app" ] || kill "$app" 2>/dev/null || true
    [ -z "$xvfb" ] || kill "$xvfb" 2>/dev/null || true
    # Purged, whatever state it was left in: the next run starts from a machine without it.
    if dpkg-query -W "$name" >/dev/null 2>&1; then
        dpkg --purge --force-remove-reinstreq "$name" >/dev/null 2>&1 || true
    fi
    rm -rf "$work"
}
trap stop EXIT

start=$SECONDS
scripts/package.sh "$jar" > "$work/package.log" 2>&1 || { cat "$work/package.log" >&2; fail "scripts/package.sh failed"; }
version=$(java -Djava.awt.headless=true -jar "$jar" --version | sed -n 's/^genetic-reanimation //p')
deb=$(ls target/installers/${name}_"$version"-*.deb)
image=$(ls target/installers/$name-"$version"-linux-*.tar.gz)
echo "package test: built $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB) and $(basename "$image")" \
    "($(du -k "$image" | cut -f1) KiB) in $((SECONDS - start)) s"

# A private display, large enough for the window at twice the scale.
Xvfb -displayfd 3 -screen 0 2560x2048x24 -nolisten tcp 3>"$work/display" 2>/dev/null &
xvfb=$!
for _ in $(seq 1 100); do [ -s "$work/display" ] && break; sleep 0.1; done
[ -s "$work/display" ] || fail "Xvfb did not start"
display=":$(cat "$work/display")"

check_picture() {
    java packaging/test/PictureCheck.java "$@" || fail "picture check of $1"
}

# Opens the window with the command "$@" (an environment, then the program, no argument), sets
# $width to the width in pixels of the window titled "Genetic Reanimation" once it is shown, and
# closes it again.
window_width() {
    env "$@" > "$work/window.log" 2>&1 &
    app=$!
    width=
    for _ in $(seq 1 300); do
        # The first match only, read whole: a reader stopping early would fail the pipeline.
        width=$(DISPLAY=$display xwininfo -root -tree 2>/dev/null \
            | sed -n 's/.*"Genetic Reanimation".* \([0-9][0-9]*\)x[0-9][0-9]*+.*/\1/p' | sed -n 1p || true)
        [ -n "$width" ] && break
        kill -0 "$app" 2>/dev/null || { cat "$work/window.log" >&2; fail "the window's program ended"; }
        sleep 0.2
    done
    kill "$app" 2>/dev/null || true
    wait "$app" 2>/dev/null || true
    app=
    [ -n "$width" ] || { cat "$work/window.log" >&2; fail "no window appeared within 60 s"; }
}

# Runs the installed program ($1: how to start it; $2: its home; then the environment it runs
# in) as a user would, checking each result. Runs go into $work/runs-<label>.
exercise() {
    local label=$1 program=$2 home=$3
    shift 3
    local run=(env -u XDG_DATA_HOME -u JAVA_HOME HOME="$home" "$@")
    local runs=$work/runs-$label
    mkdir -p "$home"

    [ "$("${run[@]}" "$program" --version)" = "$name $version" ] || fail "$label: --version"
    "${run[@]}" "$program" evolve --generations 2 --population 4 --out "$runs" > "$work/evolve.log" \
        || { cat "$work/evolve.log" >&2; fail "$label: evolve"; }
    "${run[@]}" "$program" replay "$runs/best-1.txt" --headless --check > "$work/replay.log" \
        || { cat "$work/replay.log" >&2; fail "$label: replay --check"; }
    grep -q '^  exact match$' "$work/replay.log" || fail "$label: the replay is not exact"

    # No --out: a new folder in the user's data folder, never the installation's.
    "${run[@]}" "$program" evolve --generations 1 --population 4 > "$work/default.log" \
        || { cat "$work/default.log" >&2; fail "$label: evolve without --out"; }
    ls "$home/.local/share/$name/runs/"run-*/best-0.txt > /dev/null \
        || { cat "$work/default.log" >&2; fail "$label: evolve without --out wrote no run under $home/.local/share/$name/runs"; }

    # Every other command, small, so that the runtime is shown to hold every module they use.
    "${run[@]}" "$program" plot "$runs" --out "$work/plot-$label.png" > /dev/null || fail "$label: plot"
    check_picture "$work/plot-$label.png" =800 =400 20
    "${run[@]}" "$program" replay "$runs/best-1.txt" --gif "$work/worm-$label.gif" > /dev/null || fail "$label: replay --gif"
    check_picture "$work/worm-$label.gif" 100 100 3
    printf 'seeds = 1-1\ngenerations = 2\nlifespan = 300\npopulation = 4\n[base]\n[heavy]\ngravity = 100\n' \
        > "$work/experiment.properties"
    "${run[@]}" "$program" experiment "$work/experiment.properties" --out "$work/experiment-$label" --jobs 2 > /dev/null \
        && "${run[@]}" "$program" experiment "$work/experiment.properties" --out "$work/experiment-$label" --report \
            > /dev/null && [ -f "$work/experiment-$label/report.md" ] || fail "$label: experiment and its report"
    "${run[@]}" "$program" bench --genomes 2 --repetitions 1 --warmups 0 --no-scaling --lifespan 100 > "$work/bench.log" \
        || { cat "$work/bench.log" >&2; fail "$label: bench"; }
    "${run[@]}" "$program" soak --generations 2 --population 4 --lifespan 100 --pieces 2 --sample-every 1 \
        > "$work/soak.log" && grep -qx PASS "$work/soak.log" || { cat "$work/soak.log" >&2; fail "$label: soak"; }

    # The examples: listed with their commands, and a shipped worm replays exactly.
    "${run[@]}" "$program" examples > "$work/examples.log" || { cat "$work/examples.log" >&2; fail "$label: examples"; }
    local roller
    roller=$(sed -n 's/^  roller .* replay \(.*\)$/\1/p' "$work/examples.log")
    [ -f "$roller" ] || { cat "$work/examples.log" >&2; fail "$label: examples names no roller"; }
    grep -q 'config/study.properties' "$work/examples.log" || fail "$label: examples names no config files"
    "${run[@]}" "$program" replay "$roller" --headless --check > "$work/roller.log" \
        && grep -q '^  exact match$' "$work/roller.log" \
        || { cat "$work/roller.log" >&2; fail "$label: the shipped roller does not replay exactly"; }

    # The window: a scripted run's screenshot, then opened with no argument, at scale 1 and 2.
    "${run[@]}" DISPLAY="$display" "$program" gui --generations 2 --population 4 --out "$runs-window" \
        --screenshot "$work/window-$label.png" --exit-when-done > "$work/gui.log" 2>&1 \
        || { cat "$work/gui.log" >&2; fail "$label: the window's scripted run"; }
    check_picture "$work/window-$label.png" 900 600 200
    local plain doubled
    window_width "${run[@]}" DISPLAY="$display" "$program"
    plain=$width
    window_width "${run[@]}" DISPLAY="$display" GDK_SCALE=2 "$program"
    doubled=$width
    [ "$doubled" -eq $((2 * plain)) ] || fail "$label: the window is $plain px wide, and $doubled px at GDK_SCALE=2"
    echo "package test: $label: the window opens $plain px wide, $doubled px at the desktop scale 2"
}

# The .deb.
apt_install "package test" "$work/apt.log" "$(realpath "$deb")" || fail "apt-get install $deb"
[ "$(command -v $name)" = /usr/bin/$name ] || fail "$name is not on the PATH"
entry=/usr/share/applications/$name.desktop
[ -f "$entry" ] || fail "no menu entry $entry"
grep -qx "Icon=$name" "$entry" || fail "$entry names another icon"
exec_path=$(sed -n 's/^Exec=\([^ ]*\).*/\1/p' "$entry")
[ -x "$exec_path" ] || fail "$entry runs $exec_path, which is not there"
for size in 16 32 48 64 128 256; do
    check_picture "/usr/share/icons/hicolor/${size}x${size}/apps/$name.png" "=$size" "=$size" 10
done
exercise deb "$name" "$work/home-deb"
apt-get remove -y -qq "$name" > "$work/apt.log" 2>&1 || { cat "$work/apt.log" >&2; fail "apt-get remove"; }
! command -v $name > /dev/null || fail "$name is still on the PATH after removal"
[ ! -e /opt/$name ] || fail "/opt/$name is still there after removal"
[ ! -e "$entry" ] && [ ! -e "/usr/share/icons/hicolor/48x48/apps/$name.png" ] || fail "the menu entry or icon is still there"
[ -f "$work/runs-deb/best-1.txt" ] && ls "$work/home-deb/.local/share/$name/runs/"run-*/best-0.txt > /dev/null \
    || fail "removing the package removed the user's runs"
echo "package test: the .deb installs, runs every check, and removes cleanly, leaving the runs"

# The app image, unpacked anywhere, with no Java on the PATH.
mkdir "$work/unpacked"
tar -xzf "$image" -C "$work/unpacked"
launcher=$work/unpacked/$name/bin/$name
! PATH=/nonexistent command -v java > /dev/null || fail "java is still found"
home=$work/home-image
mkdir -p "$home"
env -u XDG_DATA_HOME HOME="$home" "$work/unpacked/$name/menu-entry.sh" > /dev/null
entry=$home/.local/share/applications/$name.desktop
[ -f "$entry" ] && grep -qx "Icon=$name" "$entry" || fail "menu-entry.sh made no menu entry $entry"
grep -qx "Exec=\"$launcher\"" "$entry" || fail "$entry does not run $launcher"
for size in 16 32 48 64 128 256; do
    check_picture "$home/.local/share/icons/hicolor/${size}x${size}/apps/$name.png" "=$size" "=$size" 10
done
exercise image "$launcher" "$home" PATH=/nonexistent
env -u XDG_DATA_HOME HOME="$home" "$work/unpacked/$name/menu-entry.sh" --remove > /dev/null
rm -rf "$work/unpacked"
[ ! -e "$entry" ] && [ ! -e "$home/.local/share/icons/hicolor/48x48/apps/$name.png" ] \
    || fail "menu-entry.sh --remove left the menu entry or icon"
[ -f "$work/runs-image/best-1.txt" ] && ls "$home/.local/share/$name/runs/"run-*/best-0.txt > /dev/null \
    || fail "the app image's runs are gone with it"
echo "package test passed: the .deb and the app image in $((SECONDS - start)) s"
