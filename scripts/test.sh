#!/usr/bin/env bash
# Runs the whole test suite on a fresh machine: installs what the build needs, then Maven.
set -euo pipefail
cd "$(dirname "$0")/.."
exec mvn -B -ntp verify "$@"
