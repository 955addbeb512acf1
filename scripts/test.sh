#!/usr/bin/env bash
# Runs the whole test suite on a fresh machine: installs what the build needs, then Maven.
set -euo pipefail
cd "$(dirname "$0")/.."

# The window test draws a real window on a private Xvfb display: it needs Xvfb, a Java with
# the X11 toolkit (a headless JDK cannot open windows) and a font to draw text with.
java_home=$(java -XshowSettings:properties -version 2>&1 | sed -n 's/^ *java.home = //p')
missing=()
command -v Xvfb >/dev/null || missing+=(xvfb)
[ -e "$java_home/lib/libawt_xawt.so" ] || missing+=(openjdk-17-jre)
command -v fc-list >/dev/null && [ -n "$(fc-list 2>/dev/null)" ] || missing+=(fontconfig fonts-dejavu-core)
if [ ${#missing[@]} -gt 0 ]; then
    if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null; then
        echo "installing ${missing[*]} for the window test" >&2
        . scripts/apt.sh
        apt-get update -qq || true
        apt_install "test" "$(mktemp /tmp/test-apt.XXXXXX)" "${missing[@]}" || true
    else
        echo "the window test needs: ${missing[*]}; install them (as root: apt-get install ${missing[*]})" >&2
    fi
fi
mvn -B -ntp verify "$@"
# A real one-node Slurm cluster runs a small experiment as an array job (root only; else skipped).
scripts/slurm-test.sh
# The installers: builds the .deb and the app image, installs, runs and removes each (root only; else skipped).
scripts/package-test.sh
