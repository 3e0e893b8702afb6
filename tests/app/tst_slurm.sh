#!/usr/bin/env bash
# A real one-node SLURM cluster on this machine: munged (as the munge user, with a generated
# key), slurmctld and slurmd with a slurm.conf written into a temporary folder (private ports,
# state, spool, logs and pid files there). scripts/slurm/submit sends a small sharded experiment
# (a 3-task array and its afterok merge job), requeues one task while it runs (as preemption
# does), and the merged results.json must equal a single-process run's byte for byte. Every
# daemon started here is stopped by its pid file at the end.
# Usage: tst_slurm.sh FAILURESPOT_CLI SOURCE_DIR. Exit 77 (skipped) without root or SLURM.
set -euo pipefail
cli="$1" source="$2"

if [ "$(id -u)" -ne 0 ]; then echo "SKIP: a one-node SLURM cluster needs root here (SlurmUser=root)"; exit 77; fi
for tool in munged slurmctld slurmd sbatch squeue sinfo; do
  command -v "$tool" >/dev/null || { echo "SKIP: $tool not installed (scripts/setup installs slurm-wlm and munge)"; exit 77; }
done

tmp="$(mktemp -d /tmp/fs-slurm.XXXXXX)"
chmod 755 "$tmp"
stop_daemons() {
  for pid in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munge/run/munged.pid"; do
    if [ -s "$pid" ]; then
      p="$(cat "$pid")"
      kill "$p" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$p" 2>/dev/null || true
    fi
  done
}
dump_logs() {
  for f in "$tmp"/*.log "$tmp"/out/slurm/*.log "$tmp/munge/log/munged.log"; do
    [ -f "$f" ] && { echo "---- $f"; tail -n 30 "$f"; }
  done
}
finish() {
  rc=$?
  [ $rc -ne 0 ] && [ $rc -ne 77 ] && dump_logs
  stop_daemons
  rm -rf "$tmp"
  exit $rc
}
trap finish EXIT

free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
host="$(hostname -s)"

# munge: its own key, socket and files, owned by the munge user and with the modes munged
# insists on (the key's folder private, the socket's open to every client).
mkdir -p "$tmp/munge/etc" "$tmp/munge/run" "$tmp/munge/lib" "$tmp/munge/log"
dd if=/dev/urandom of="$tmp/munge/etc/munge.key" bs=1024 count=1 status=none
chown -R munge:munge "$tmp/munge"
chmod 755 "$tmp/munge" "$tmp/munge/run"
chmod 700 "$tmp/munge/etc" "$tmp/munge/lib" "$tmp/munge/log"
chmod 400 "$tmp/munge/etc/munge.key"
runuser -u munge -- munged --key-file="$tmp/munge/etc/munge.key" --socket="$tmp/munge/run/munge.socket" \
  --pid-file="$tmp/munge/run/munged.pid" --log-file="$tmp/munge/log/munged.log" --seed-file="$tmp/munge/lib/munged.seed"

mkdir -p "$tmp/state" "$tmp/spool"
cat >"$tmp/slurm.conf" <<CONF
ClusterName=failurespot-test
SlurmctldHost=$host
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/run/munge.socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
NodeName=$host CPUs=2 RealMemory=2048 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 120); do
  state="$(sinfo -h -n "$host" -o %T 2>/dev/null || true)"
  [ "$state" = "idle" ] && break
  sleep 0.5
done
[ "$state" = "idle" ] || { echo "FAIL: the node did not come up (state '$state')"; exit 1; }
echo "one-node cluster up: $host"

# The data and the single-process reference.
"$cli" simulate --policy pi0 --rollouts 6 --feature-dim 16 --no-frames -o "$tmp/pi0.h5" >/dev/null
"$cli" simulate --policy pi0-fast --rollouts 6 --feature-dim 16 --no-frames -o "$tmp/pi0-fast.h5" >/dev/null
args=(--data "$tmp/pi0.h5" --data "$tmp/pi0-fast.h5" --methods MLP,FailureSpot-MLP,STAC,FailureSpot-LSTM --seeds 2 --epochs 0.5)
"$cli" experiment "${args[@]}" --jobs 1 --no-figures -o "$tmp/single" >/dev/null 2>&1

submitted="$("$source/scripts/slurm/submit" --shards 3 --cpus-per-task 1 --mem 256M --cli "$cli" -- "${args[@]}" -o "$tmp/out")"
echo "$submitted"
read -r array merge <"$tmp/out/slurm/jobs"
# scontrol can answer a query with an error while slurmctld is splitting the array into tasks
# (seen once in a fresh clone), so a job's record is read until it answers, and shown on failure.
job_record() {
  local record=""
  for _ in $(seq 20); do
    record="$(scontrol show job "$1" 2>&1)" && [ -n "$record" ] && break
    sleep 0.2
  done
  printf '%s\n' "$record"
}
array_record="$(job_record "$array")"
grep -q "Requeue=1" <<<"$array_record" || { echo "FAIL: the array's tasks are not requeued when they die"; echo "$array_record"; exit 1; }
merge_record="$(job_record "$merge")"
grep -q "Dependency=afterok:$array" <<<"$merge_record" || { echo "FAIL: the merge job does not wait for the array (afterok)"; echo "$merge_record"; exit 1; }

# Preemption: task 1 is requeued while it runs. SLURM makes a requeued job wait about two
# minutes before it is eligible again; StartTime=now lifts that, so the test does not wait.
for _ in $(seq 600); do
  state="$(squeue -h -j "${array}_1" -o %T 2>/dev/null || true)"
  [ "$state" = RUNNING ] || [ -z "$state" ] && break
  sleep 0.1
done
[ "$state" = RUNNING ] || { echo "FAIL: array task 1 was never seen running (state '$state'), so it could not be requeued"; exit 1; }
scontrol requeue "${array}_1"
for _ in $(seq 100); do
  [ "$(squeue -h -j "${array}_1" -o %T 2>/dev/null || true)" = PENDING ] && break
  sleep 0.1
done
scontrol update JobId="${array}_1" StartTime=now
echo "requeued array task 1 while it ran"
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ] && break
  sleep 1
done
[ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ] || { echo "FAIL: jobs still queued after 10 minutes"; squeue; exit 1; }
for k in 1 2 3; do
  grep -q "shard $k/3" "$tmp/out/slurm/shard-$k.log" || { echo "FAIL: array task $k did not run its shard"; exit 1; }
done
grep -q "shard 1/3 .* restart 1" "$tmp/out/slurm/shard-1.log" || { echo "FAIL: the requeued task 1 did not run again"; exit 1; }
grep -q "merged 16 cells" "$tmp/out/slurm/merge.log" || { echo "FAIL: the merge job did not merge the 16 cells (2 datasets x 4 methods x 2 seeds)"; exit 1; }
cmp "$tmp/single/results.json" "$tmp/out/results.json" || { echo "FAIL: merged results.json differs from the single-process run's"; exit 1; }
[ -f "$tmp/out/tables.md" ] || { echo "FAIL: no tables.md"; exit 1; }
echo "PASS: 3 shards on SLURM, one of them requeued mid-run, merged into the single-process results"
