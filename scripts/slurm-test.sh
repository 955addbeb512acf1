#!/usr/bin/env bash
# The Slurm test of docs/experiments.md: starts a one-node Slurm cluster on this machine,
# submits a small experiment as an array job from its --tasks, waits for it, writes its
# report, and checks every run folder is byte-identical to the same experiment run locally.
# Stops the daemons it started. Needs root (it installs Debian's slurmctld, slurmd,
# slurm-client and munge when missing, and runs the daemons); elsewhere it is skipped.
# Usage: scripts/slurm-test.sh [JAR] (default: target/genetic-reanimation.jar, built by mvn package)
set -euo pipefail
cd "$(dirname "$0")/.."
jar=$(realpath "${1:-target/genetic-reanimation.jar}")

skip() {
    echo "slurm test skipped: $*"
    exit 0
}
[ "$(id -u)" -eq 0 ] || skip "it needs root, to install Slurm and munge and run their daemons"
command -v apt-get >/dev/null || skip "it needs apt-get to install Debian's Slurm packages"
[ -f "$jar" ] || { echo "slurm test: no $jar; build it first (mvn package)" >&2; exit 1; }

missing=()
for pair in slurmctld:slurmctld slurmd:slurmd sbatch:slurm-client munged:munge; do
    command -v "${pair%%:*}" >/dev/null || missing+=("${pair#*:}")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "slurm test: installing ${missing[*]}"
    . scripts/apt.sh
    apt_install "slurm test" "$(mktemp /tmp/slurm-apt.XXXXXX)" "${missing[@]}"
fi

work=$(mktemp -d /tmp/slurm-test.XXXXXX)
chmod 755 "$work"
stop() {
    for pid_file in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munge/munged.pid"; do
        if [ -s "$pid_file" ]; then
            kill "$(cat "$pid_file")" 2>/dev/null || true
        fi
    done
    sleep 1
    rm -rf "$work"
}
trap stop EXIT

# munge: a fresh key, its own socket, run as the munge user.
mkdir -p "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1 count=1024 status=none
chown -R munge:munge "$work/munge"
chmod 711 "$work/munge"
chmod 400 "$work/munge/munge.key"
runuser -u munge -- munged --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
    --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed"

# Slurm: one node, this machine, as root, without systemd or cgroups.
host=$(hostname -s)
node=$(slurmd -C | head -n 1 | sed 's/ UpTime=.*//')
mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" <<CONF
ClusterName=test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
$node State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -c
slurmd
for _ in $(seq 1 60); do
    state=$(sinfo -h -n "$host" -o %T 2>/dev/null || true)
    [ "$state" = idle ] && break
    sleep 1
done
[ "$state" = idle ] || { echo "slurm test: the node did not come up ($state)" >&2; tail -5 "$work"/*.log >&2; exit 1; }

# A small experiment: 2 arms x 2 seeds x 3 generations.
cat > "$work/small.properties" <<'EXPERIMENT'
seeds = 1-2
generations = 3
lifespan = 300
population = 4
[base]
[heavy]
gravity = 100
EXPERIMENT
cd "$work"
java -jar "$jar" experiment small.properties --out "$work/cluster" --tasks > tasks.txt
tasks=$(wc -l < tasks.txt)
sbatch --wait --quiet --array=1-"$tasks" "$OLDPWD/scripts/experiment-job.sh"
java -jar "$jar" experiment small.properties --out "$work/cluster" --report
java -jar "$jar" experiment small.properties --out "$work/local" --jobs 2 > /dev/null
for arm in base heavy; do
    diff -r "$work/cluster/$arm" "$work/local/$arm"
done
grep -q '| heavy | gravity=100 | 2 of 2 |' "$work/cluster/report.md"
echo "slurm test passed: $tasks array tasks made the same $tasks run folders as a local run"
