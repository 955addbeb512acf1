#!/bin/sh
# Adds the unpacked app image to this user's desktop menu, as the .deb does for everyone: the
# menu entry in ~/.local/share/applications, the icon at every size in ~/.local/share/icons.
# With --remove, takes them away again (do that before deleting the folder; runs stay).
# Usage: genetic-reanimation/menu-entry.sh [--remove]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
data=${XDG_DATA_HOME:-$HOME/.local/share}
case "$data" in /*) ;; *) data=$HOME/.local/share ;; esac
entry=$data/applications/genetic-reanimation.desktop
sizes="16 32 48 64 128 256"
if [ "${1:-}" = --remove ]; then
    rm -f "$entry"
    for size in $sizes; do
        rm -f "$data/icons/hicolor/${size}x${size}/apps/genetic-reanimation.png"
    done
    echo "removed $entry and its icons"
    exit 0
fi
[ $# -eq 0 ] || { echo "usage: $0 [--remove]" >&2; exit 2; }
mkdir -p "$data/applications"
# The installed entry, pointed at this folder's launcher.
sed "s|^Exec=.*|Exec=\"$here/bin/genetic-reanimation\"|" "$here/lib/app/genetic-reanimation.desktop" > "$entry.tmp"
mv "$entry.tmp" "$entry"
for size in $sizes; do
    mkdir -p "$data/icons/hicolor/${size}x${size}/apps"
    cp "$here/lib/app/icons/genetic-reanimation-$size.png" "$data/icons/hicolor/${size}x${size}/apps/genetic-reanimation.png"
done
echo "added $entry"
