# Sourced by the test scripts that install Debian packages (test.sh, slurm-test.sh,
# package-test.sh). A machine whose package database an earlier, interrupted install left
# unfinished refuses every apt-get install ("dpkg was interrupted", "needs to be reinstalled"),
# so the database is mended first; a failed install is retried after an apt-get update, and
# what apt said on every attempt is kept, not only on the last.

# Replays an interrupted dpkg run's journal and purges a package left half-installed by one.
# Usage: apt_mend LABEL [PACKAGE...] (the packages a caller knows it may have left broken)
apt_mend() {
    local label=$1 package status
    shift
    if [ -n "$(ls -A /var/lib/dpkg/updates 2>/dev/null)" ]; then
        echo "$label: finishing an interrupted package install first (dpkg --configure -a)" >&2
        dpkg --configure -a >&2 || true
    fi
    for package in "$@"; do
        status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
        case "$status" in
            ""|"install ok installed"|*" not-installed") ;;
            *)
                echo "$label: purging $package, left '$status' by an interrupted install" >&2
                dpkg --purge --force-remove-reinstreq "$package" >&2 || true
                ;;
        esac
    done
}

# Installs packages (names or .deb paths), three attempts, appending apt's words to LOG.
# Usage: apt_install LABEL LOG PACKAGE...
apt_install() {
    local label=$1 log=$2 attempt
    shift 2
    apt_mend "$label"
    for attempt in 1 2 3; do
        echo "== attempt $attempt: apt-get install $*" >> "$log"
        if DEBIAN_FRONTEND=noninteractive apt-get install -y -qq -o DPkg::Lock::Timeout=300 "$@" >> "$log" 2>&1; then
            return 0
        fi
        echo "$label: apt-get install $* failed (attempt $attempt of 3)" >&2
        dpkg --configure -a >> "$log" 2>&1 || true
        apt-get update -qq >> "$log" 2>&1 || true
        sleep 5
    done
    cat "$log" >&2
    return 1
}
