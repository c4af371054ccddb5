#!/usr/bin/env bash
# A real Slurm run of a study: sets up a one-node Slurm cluster on this machine (Debian's
# slurm-wlm and munge), runs tests/cluster/tiny_sweep.xml once locally with `blocksim sweep` and
# twice as a 3-task job array with its merge job (by `sweep --slurm 3 --submit`, and by the
# submit line `sweep --slurm 3` prints, as docs/cluster.md shows both), then one shard again with
# the merge after it, and checks that each merge gives the local run's files (runs.csv,
# summary.json, kept signals, figures) byte for byte.
#
# Run as root on Debian 12; it can be run again. It installs the packages when missing, starts
# munged (unless one runs), slurmctld and slurmd directly (no systemd: this runs in containers)
# and stops on exit what it started. The cluster keeps to itself: its configuration, state and
# logs are in $cluster below, it listens on ports of its own, and only on 127.0.0.1.
#
# Usage: bash scripts/test-cluster.sh
#   BLOCKSIM=path/to/blocksim  test that executable (default: build/apps/blocksim, built first)
#   TEST_CLUSTER_TIMEOUT=S     seconds to wait for the node and then for the jobs (default 120)
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
started_at=$SECONDS
timeout_s=${TEST_CLUSTER_TIMEOUT:-120}

say() { echo "test-cluster: $*"; }
fail() {
  echo "test-cluster: FAILED: $*" >&2
  exit 1
}

[ "$(id -u)" -eq 0 ] || fail "run as root: it installs Slurm and starts its daemons"

# --- Packages: apt-get only when one is missing, so that a second run needs no network.
installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'install ok installed'; }
if ! installed slurm-wlm || ! installed munge; then
  say "installing slurm-wlm and munge"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends slurm-wlm munge > /dev/null
fi

# --- The test cluster's own folder; SLURM_CONF points every Slurm command, daemon and job at
# its slurm.conf, so that a Slurm the machine may have is neither used nor changed.
cluster=/var/spool/blocksim-test-cluster
export SLURM_CONF=$cluster/slurm.conf
mkdir -p "$cluster/slurmctld" "$cluster/slurmd" "$cluster/log"
rm -f "$cluster"/log/*

# What this run started, for stop() to end: daemon pids and names (slurmctld's pid also on its
# own), and a scratch folder.
daemons=()
names=()
slurmctld_pid=""
work=""
controller_runs() { [ -n "$slurmctld_pid" ] && kill -0 "$slurmctld_pid" 2> /dev/null; }
stop() {
  local status=$? pid
  trap '' INT TERM # the clean-up is not to be cut short
  # Jobs still queued or running (after a failure) first, while the controller is there to
  # cancel them, as slurmd leaves its jobs running; all of this private cluster's jobs are this
  # run's.
  if controller_runs; then timeout 10 scancel --quiet --user=root 2> /dev/null || true; fi
  for pid in "${daemons[@]}"; do kill "$pid" 2> /dev/null || true; done
  for pid in "${daemons[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
  done
  if [ -n "$work" ]; then
    if [ "$status" -eq 0 ]; then rm -rf "$work"; else echo "test-cluster: outputs kept in $work" >&2; fi
  fi
}
trap stop EXIT
# Interrupted: exit with the signal's code, through stop().
trap 'exit 130' INT
trap 'exit 143' TERM

# Polls `$2...` every 0.5 s until it succeeds; fails, with the logs, after timeout_s or as soon as
# a daemon this run started has died, saying what $1 waited for.
wait_for() {
  local what=$1
  shift
  local deadline=$((SECONDS + timeout_s)) i
  until "$@"; do
    for i in "${!daemons[@]}"; do
      if ! kill -0 "${daemons[i]}" 2> /dev/null; then
        show_logs
        fail "${names[i]} exited while waiting for $what"
      fi
    done
    if [ $SECONDS -ge $deadline ]; then
      show_logs
      fail "no $what after ${timeout_s} s"
    fi
    sleep 0.5
  done
}

# The end of the daemons' logs, the jobs' logs that say anything, and what Slurm says of the
# node and the queue.
show_logs() {
  local logs=("$cluster"/log/*.log) log
  if [ -n "$work" ]; then logs+=("$work"/*/tiny_sweep/slurm/*.out "$work"/*/tiny_sweep/slurm/*.err); fi
  for log in "${logs[@]}"; do
    [ -s "$log" ] || continue
    echo "----- $log" >&2
    tail -n 30 "$log" >&2
  done
  if controller_runs; then
    sinfo -N -l >&2 || true
    squeue >&2 || true
  fi
}

# --- MUNGE, which Slurm authenticates with. Debian 12's munge makes its key with mungekey (its
# create-munge-key is gone); the package's setup normally has made one already.
if [ ! -s /etc/munge/munge.key ]; then
  say "creating the munge key"
  runuser -u munge -- mungekey --create --keyfile=/etc/munge/munge.key
fi
munge_works() { munge -n < /dev/null 2> /dev/null | unmunge > /dev/null 2>&1; }
if ! munge_works; then
  # As the munge user, as its service runs it; munged forks, and says where in its pid file.
  install -d -o munge -g munge -m 0755 /run/munge
  rm -f /run/munge/munged.pid
  runuser -u munge -- munged
  wait_for "munged pid file" test -s /run/munge/munged.pid
  daemons+=("$(cat /run/munge/munged.pid)")
  names+=(munged)
  wait_for "answer from munged" munge_works
fi

# --- Daemons that an interrupted earlier run left (named by their pid files here, and still
# running as slurmctld or slurmd) go first, so that this run's daemons start from this configuration.
for name in slurmctld slurmd; do
  pidfile=$cluster/$name.pid
  if [ -s "$pidfile" ] && [ "$(cat "/proc/$(cat "$pidfile")/comm" 2> /dev/null)" = "$name" ]; then
    say "stopping the $name an earlier run left"
    pid=$(cat "$pidfile")
    kill "$pid"
    for _ in $(seq 100); do [ -e "/proc/$pid" ] || break; sleep 0.1; done
    [ ! -e "/proc/$pid" ] || fail "the $name an earlier run left (pid $pid) does not stop"
  fi
  rm -f "$pidfile"
done

# --- slurm.conf for one node, this machine, with its CPUs and a little less than its memory
# (slurmd drains a node that has less than configured). No cgroups, which a container may not
# let Slurm use: processes are tracked through /proc and tasks are not bound.
host=$(hostname -s)
memory=$(free -m | awk '/^Mem:/ { print int($2 * 0.9) }')
cat > "$SLURM_CONF" << EOF
# Written by scripts/test-cluster.sh: a one-node test cluster on 127.0.0.1.
ClusterName=blocksim-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
# Root runs the daemons, as this script does, and the jobs.
SlurmUser=root
AuthType=auth/munge
StateSaveLocation=$cluster/slurmctld
SlurmdSpoolDir=$cluster/slurmd
SlurmctldPidFile=$cluster/slurmctld.pid
SlurmdPidFile=$cluster/slurmd.pid
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
# Nothing to mail; the default /usr/bin/mail may not exist.
MailProg=/bin/true
# Finished jobs stay listed (by scontrol) for this script's checks.
MinJobAge=3600
# A node back after a restart takes jobs again.
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$memory State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF

# --- The daemons, in the foreground of background jobs so that their pids are known, logging
# to stderr (from their first message on, a bad configuration included); -c: no jobs from an
# earlier run. Each in a session of its own, so that a signal to this script's process group
# (Ctrl-C, a CI time-out) reaches only the script, whose stop() cancels the jobs before it ends
# the daemons.
setsid slurmctld -D -c > "$cluster/log/slurmctld.log" 2>&1 &
slurmctld_pid=$!
daemons+=($!)
names+=(slurmctld)
setsid slurmd -D > "$cluster/log/slurmd.log" 2>&1 &
daemons+=($!)
names+=(slurmd)
node_idle() { [ "$(sinfo -h -N -o %t 2> /dev/null)" = idle ]; }
wait_for "idle node in sinfo" node_idle
say "cluster up: node $host idle, $(nproc) CPUs ($((SECONDS - started_at)) s)"

# --- blocksim, and the study copied into a folder whose name has a space, as the scripts must
# quote every path.
if [ -n "${BLOCKSIM:-}" ]; then
  blocksim=$(realpath "$BLOCKSIM")
else
  if [ -f build/build.ninja ]; then cmake --build build -j2 --target blocksim; else bash scripts/build.sh; fi
  blocksim=$repo/build/apps/blocksim
fi
work=$(mktemp -d /tmp/blocksim-test-cluster.XXXXXX)
mkdir "$work/the study"
cp tests/cluster/tiny_sweep.xml tests/cluster/ramp.xml "$work/the study/"
study="$work/the study/tiny_sweep.xml"

"$blocksim" sweep "$study" -o "$work/local" -q

queue_empty() { [ -z "$(squeue -h -o %i)" ]; }

# Waits for the queue to empty, then checks that Slurm has exactly $1 jobs (array tasks count
# one each), all completed; otherwise prints their id, name, state and reason, and the logs.
jobs_completed() {
  local expected=$1 jobs
  wait_for "end of the jobs in squeue" queue_empty
  jobs=$(scontrol -o show job |
    sed -E 's/^(JobId=[0-9]+( ArrayJobId=[0-9]+ ArrayTaskId=[0-9]+)?) (JobName=[^ ]+).* (JobState=[A-Z_]+ Reason=[^ ]+).*/\1 \3 \4/')
  if [ "$(grep -c 'JobState=COMPLETED' <<< "$jobs")" -ne "$expected" ] ||
    grep -qv 'JobState=COMPLETED' <<< "$jobs"; then
    show_logs
    echo "$jobs" >&2
    fail "expected $expected completed jobs"
  fi
}

# Fails unless the merge in folder $1 wrote the local sweep's results, byte for byte: runs.csv
# and summary.json, then every other file (kept signals, figures) but the shards and the scripts.
same_as_local() {
  local file
  for file in runs.csv summary.json; do
    cmp "$work/local/tiny_sweep/$file" "$work/$1/tiny_sweep/$file" ||
      fail "$1: $file differs from the local sweep's"
  done
  diff -r -x 'shard-*' -x slurm "$work/local/tiny_sweep" "$work/$1/tiny_sweep" ||
    fail "$1: the merged files differ from the local sweep's"
}

# --- On Slurm: once submitted by blocksim (with a time limit from sbatch's environment, which
# docs/cluster.md shows for passing options), once by the line it prints.
SBATCH_TIMELIMIT=10 "$blocksim" sweep "$study" --slurm 3 --submit -o "$work/slurm submit" |
  tee "$work/submit.txt"
grep -q '^submitted job [0-9]*: .*--dependency=afterany:' "$work/submit.txt" ||
  fail "sweep --slurm --submit submitted no merge job"
"$blocksim" sweep "$study" --slurm 3 -o "$work/slurm by hand" | tee "$work/by-hand.txt"
submit_line=$(sed -n '/^submit them with$/{n;p}' "$work/by-hand.txt")
[ -n "$submit_line" ] || fail "sweep --slurm printed no submit line"
sh -c "$submit_line"
jobs_completed 8
[ "$(scontrol -o show job | grep -c ' TimeLimit=00:10:00 ')" -eq 4 ] ||
  fail "SBATCH_TIMELIMIT did not reach the 3 array tasks and the merge of sweep --submit"
same_as_local "slurm submit"
same_as_local "slurm by hand"
say "2 x (3 array tasks + merge) completed and merged as the local sweep ($((SECONDS - started_at)) s)"

# --- One shard run again, as docs/cluster.md does for a failed one: shard 1 and the merged files
# removed, its array task alone, then the merge, which must give the same results once more.
again="$work/slurm by hand/tiny_sweep"
find "$again" -mindepth 1 -maxdepth 1 ! -name shard-0-of-3 ! -name shard-2-of-3 ! -name slurm \
  -exec rm -r {} +
jobid=$(sbatch --parsable --array=1 "$again/slurm/sweep.sbatch")
sbatch --dependency=afterany:"${jobid%;*}" "$again/slurm/merge.sbatch"
jobs_completed 10
same_as_local "slurm by hand"

# --- A failed run is a result: its array task exits with 1, and the merge (afterany) still runs,
# records the failure in the merged runs.csv and exits with 1 itself.
cp tests/cluster/failing_sweep.xml "$work/the study/"
"$blocksim" sweep "$work/the study/failing_sweep.xml" --slurm 2 --submit -o "$work/failing" -q
wait_for "end of the jobs in squeue" queue_empty
states=$(scontrol -o show job | grep 'JobName=failing_sweep' |
  sed -E 's/.* (JobName=[^ ]+).* (JobState=[A-Z_]+).*/\1 \2/' | sort)
expected_states='JobName=failing_sweep JobState=COMPLETED
JobName=failing_sweep JobState=FAILED
JobName=failing_sweep-merge JobState=FAILED'
[ "$states" = "$expected_states" ] || { show_logs; fail "failing sweep: job states $states"; }
merged="$work/failing/failing_sweep/runs.csv"
[ "$(cut -d, -f2 "$merged" | sort | uniq -c | tr -s ' ')" = " 1 failed
 1 ok
 1 status" ] || fail "the merge did not record one failed and one finished run: $(cat "$merged")"
say "a failed run: its task failed, the merge ran after it and recorded the failure"

runs=$(($(wc -l < "$work/local/tiny_sweep/runs.csv") - 1))
files=$(find "$work/local/tiny_sweep" -type f | wc -l)
say "passed: $runs runs in 3 shards on Slurm, merged three times into the local sweep's $files" \
  "files (runs.csv, summary.json, kept signals, figures) byte for byte, in" \
  "$((SECONDS - started_at)) s"
