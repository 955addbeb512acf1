#!/usr/bin/env bash
# Builds the installers with the JDK's jpackage, each with its own Java runtime made by jlink
# from only the modules the program uses, so the target machine needs no Java:
#   Linux:   a .deb, and a portable app image as a .tar.gz (unpack anywhere, run bin/genetic-reanimation;
#            menu-entry.sh adds it to the user's menu)
#   macOS:   a .dmg (PACKAGE_TYPES=pkg for a .pkg)
#   Windows (Git Bash): an .msi (PACKAGE_TYPES=exe for an .exe; needs the WiX Toolset 3)
# into target/installers/. Needs a JDK 17 or later (jdeps, jlink, jpackage on the PATH or in
# JAVA_HOME) and the jar (mvn package); the .deb needs dpkg-deb and fakeroot.
# Usage: scripts/package.sh [JAR] (default: target/genetic-reanimation.jar)
set -euo pipefail
cd "$(dirname "$0")/.."
jar=$(realpath "${1:-target/genetic-reanimation.jar}")
[ -f "$jar" ] || { echo "package: no $jar; build it first (mvn -B -ntp package -DskipTests)" >&2; exit 1; }
tool() {
    if [ -n "${JAVA_HOME:-}" ] && [ -x "$JAVA_HOME/bin/$1" ]; then echo "$JAVA_HOME/bin/$1"; else command -v "$1"; fi
}
java=$(tool java) && jdeps=$(tool jdeps) && jlink=$(tool jlink) && jpackage=$(tool jpackage) \
    || { echo "package: needs a JDK with jdeps, jlink and jpackage (17 or later)" >&2; exit 1; }

name=genetic-reanimation
version=$("$java" -Djava.awt.headless=true -jar "$jar" --version | sed -n 's/^genetic-reanimation //p' | tr -d '\r')
out=target/installers
work=$out/work
rm -rf "$work"
mkdir -p "$work/input"

# What the launcher's folder holds (lib/app on Linux): the jar, and the examples it lists.
cp "$jar" "$work/input/$name.jar"
cp -r recordings config reference LICENSE "$work/input/"
# The recordings' GIFs are pictures for the web page (3 MB); the program replays the worms themselves.
find "$work/input/recordings" -name '*.gif' -delete
mkdir "$work/input/icons"
cp packaging/icons/$name-*.png "$work/input/icons/"
cp packaging/linux/$name.desktop "$work/input/"

# The modules the program uses, as jdeps finds them, less java.sql: only JFreeChart's JDBC
# datasets (org.jfree.data.jdbc) use it, and the program never loads them.
modules=$("$jdeps" --print-module-deps --ignore-missing-deps --multi-release 17 "$jar" | tr ',' '\n' \
    | grep -vx java.sql | paste -sd, -)
echo "package: a runtime of $modules"
# --compress=1 shares strings only: the .deb and the .tar.gz compress the rest better than
# jlink's zip would (measured in docs/install.md); no debug symbols, headers, manuals or java command.
"$jlink" --add-modules "$modules" --strip-debug --no-header-files --no-man-pages --strip-native-commands \
    --compress=1 --output "$work/runtime"

common=(--name "$name" --app-version "$version" --vendor "Genetic Reanimation"
    --description "A 2D worm learns to move: a Hopfield-style brain evolved by a genetic algorithm"
    --copyright "MIT License")
case "$(uname -s)" in
    Linux)
        "$jpackage" --type app-image "${common[@]}" --input "$work/input" --main-jar "$name.jar" \
            --main-class net.geneticreanimation.cli.Main --runtime-image "$work/runtime" \
            --icon "packaging/icons/$name-256.png" --java-options "-D$name.examples=\$APPDIR" --dest "$work/image"
        if [ "${PACKAGE_TYPES:-deb}" = deb ]; then
            for command in dpkg-deb fakeroot; do
                command -v "$command" >/dev/null || { echo "package: a .deb needs $command (apt-get install fakeroot dpkg)" >&2; exit 1; }
            done
            "$jpackage" --type deb "${common[@]}" --app-image "$work/image/$name" --install-dir /opt \
                --resource-dir packaging/linux --linux-package-name "$name" --linux-app-category science \
                --linux-deb-maintainer "genetic-reanimation@users.noreply.github.com" --license-file LICENSE \
                --dest "$out"
        fi
        # The portable image, with what adds it to its user's menu (the .deb has its postinst).
        cp packaging/linux/menu-entry.sh "$work/image/$name/"
        tar -C "$work/image" -czf "$out/$name-$version-linux-$(uname -m).tar.gz" "$name"
        ;;
    Darwin)
        "$jpackage" --type "${PACKAGE_TYPES:-dmg}" "${common[@]}" --input "$work/input" --main-jar "$name.jar" \
            --main-class net.geneticreanimation.cli.Main --runtime-image "$work/runtime" \
            --icon "packaging/icons/$name.icns" --java-options "-D$name.examples=\$APPDIR" \
            --mac-package-name "Genetic Reanimation" --license-file LICENSE --dest "$out"
        ;;
    MINGW* | MSYS* | CYGWIN*)
        # The window's launcher has no console; a second one, with a console, runs the commands.
        printf 'win-console=true\n' > "$work/console.properties"
        "$jpackage" --type "${PACKAGE_TYPES:-msi}" "${common[@]}" --input "$work/input" --main-jar "$name.jar" \
            --main-class net.geneticreanimation.cli.Main --runtime-image "$work/runtime" \
            --icon "packaging/icons/$name.ico" --java-options "-D$name.examples=\$APPDIR" \
            --add-launcher "$name-console=$work/console.properties" \
            --win-menu --win-shortcut --win-dir-chooser --license-file LICENSE --dest "$out"
        ;;
    *)
        echo "package: no installer for $(uname -s); jpackage makes them on Linux, macOS and Windows" >&2
        exit 1
        ;;
esac
rm -rf "$work"
ls -l "$out"
