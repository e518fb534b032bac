#!/usr/bin/env bash
# Issue 6: a 4-shard sweep through a real single-node Slurm merges to the result of a local run.
#   scripts/slurm/test_slurm.sh M2M_BINARY
# Starts its own munged, slurmctld and slurmd on loopback (private key, socket, ports, spool and
# state dirs in a temp dir; /etc/slurm and the system munge are never touched), submits
# tests/slurm/tiny.yaml with scripts/slurm/sweep.sbatch, runs the same config locally, and compares
# both with the timing fields removed, as `without_timings` (experiments/results.cpp) does.
# Exit: 0 equal, 1 different or a step failed, 77 Slurm or munge unavailable (ctest's
# SKIP_RETURN_CODE).
# Everything is bounded by M2M_SLURM_TEST_TIMEOUT seconds (default 300) and a trap always stops the
# daemons and removes the temp dir.
set -euo pipefail

root="$(cd "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/../.." && pwd)"
m2m="$(realpath "${1:?usage: test_slurm.sh M2M_BINARY}")"
config="$root/tests/slurm/tiny.yaml"
shards=4
budget_s="${M2M_SLURM_TEST_TIMEOUT:-300}"
deadline=$((SECONDS + budget_s))
export PATH="$PATH:/usr/sbin:/sbin"

say() { echo "test_slurm: $*" >&2; }
skip() { say "SKIP: $*"; exit 77; }
fail() { say "FAIL: $*"; exit 1; }
# Seconds left of the overall budget, at least 1 (for `timeout`).
remaining() { local r=$((deadline - SECONDS)); echo $((r > 0 ? r : 1)); }
[[ -x "$m2m" ]] || fail "$m2m is not an executable"
[[ -f "$config" ]] || fail "$config is missing"

# slurmd must run as root to start job steps; re-run under sudo if that needs no password.
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null && sudo -n true 2>/dev/null; then
    exec sudo -n env M2M_SLURM_TEST_TIMEOUT="$budget_s" bash "${BASH_SOURCE[0]}" "$m2m"
  fi
  skip "not root and no password-less sudo: slurmd must run as root"
fi

tools=(munged munge unmunge slurmctld slurmd sbatch sinfo scontrol scancel)
have_tools() {
  local t
  for t in "${tools[@]}"; do command -v "$t" >/dev/null || return 1; done
}
if ! have_tools; then
  command -v apt-get >/dev/null || skip "Slurm/munge missing and no apt-get to install them"
  say "installing slurm-wlm and munge"
  apt_install() {
    timeout "$(remaining)" env DEBIAN_FRONTEND=noninteractive \
      apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
  }
  # A fresh machine may have no package lists yet.
  apt_install || { timeout "$(remaining)" apt-get update -qq && apt_install; } ||
    skip "apt-get install slurm-wlm munge failed"
  have_tools || skip "slurm-wlm and munge installed but ${tools[*]} not all on PATH"
fi
say "$(slurmd -V), $(munged -V 2>&1 | head -n 1)"

tmp="$(mktemp -d "${TMPDIR:-/tmp}/m2m-slurm.XXXXXX")"
# Every process this script starts carries this variable (slurmd passes it on to slurmstepd, and
# sbatch to the jobs), so the cleanup finds stragglers by it and by nothing broader.
export M2M_SLURM_TEST_DIR="$tmp"
munged_pid="" ctld_pid="" slurmd_pid=""

stop() {  # PID: TERM, up to 10 s to exit, then KILL
  local pid="$1" i
  [[ -n "$pid" ]] || return 0
  kill -TERM "$pid" 2>/dev/null || return 0
  for ((i = 0; i < 100; i++)); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  kill -KILL "$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
}
kill_stragglers() {  # processes started from here that outlived their daemon (job steps, sbatch)
  local p pid
  for p in /proc/[0-9]*; do
    pid="${p#/proc/}"
    [[ "$pid" == "$$" || "$pid" == "$BASHPID" ]] && continue
    grep -qzxF "M2M_SLURM_TEST_DIR=$tmp" "$p/environ" 2>/dev/null && kill -KILL "$pid" 2>/dev/null
  done
  return 0
}
cleanup() {
  local rc=$?
  set +e
  trap - EXIT INT TERM HUP
  if [[ -n "$ctld_pid" ]]; then timeout 10 scancel --quiet --user="$(id -un)" 2>/dev/null; fi
  stop "$slurmd_pid"
  stop "$ctld_pid"
  stop "$munged_pid"
  kill_stragglers
  if [[ $rc -ne 0 && $rc -ne 77 ]]; then
    local f
    # The daemons' stderr (-D/-F: their whole log) and the jobs' output.
    for f in "$tmp"/*.out "$tmp"/merged.parts/*.log; do
      [[ -s "$f" ]] && { say "--- tail of $f"; tail -n 15 "$f" >&2; }
    done
  fi
  rm -rf "$tmp"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP

# bounded COMMAND...: COMMAND limited to the time left. It runs in the background so that a signal
# to this script interrupts `wait` at once (a foreground child would defer the trap until it ends).
bounded() {
  timeout "$(remaining)" "$@" &
  wait $!
}
# poll SECONDS DESCRIPTION COMMAND...: run COMMAND every 0.2 s until it succeeds.
poll() {
  local limit=$((SECONDS + $1)) what="$2"
  shift 2
  until "$@" >/dev/null 2>&1; do
    ((SECONDS < limit && SECONDS < deadline)) || fail "timed out waiting for $what"
    sleep 0.2
  done
}

# munge: a private key (owned by the user munged runs as, root here, mode 0400) and private paths.
mkdir -m 0700 "$tmp/munge" "$tmp/ctld" "$tmp/slurmd"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 0400 "$tmp/munge/munge.key"
sock="$tmp/munge/munge.socket"
munged --foreground --force --socket="$sock" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munge/munged.log" \
  --seed-file="$tmp/munge/munged.seed" >"$tmp/munged.out" 2>&1 &
munged_pid=$!
munge_ok() { munge -n -S "$sock" | unmunge -S "$sock"; }
poll 20 "munged" munge_ok

# Two free TCP ports below the ephemeral range, so no outgoing connection takes them meanwhile.
read -r ctld_port slurmd_port < <(python3 -c '
import random, socket
ports = []
while len(ports) < 2:
    p = random.randrange(20000, 32000)
    with socket.socket() as s:
        try:
            s.bind(("127.0.0.1", p))
        except OSError:
            continue
    if p not in ports:
        ports.append(p)
print(*ports)')

node="$(hostname -s)"
export SLURM_CONF="$tmp/slurm.conf"
sed -e "s|@NODE@|$node|g" -e "s|@CPUS@|$(nproc)|g" -e "s|@USER@|$(id -un)|g" \
  -e "s|@DIR@|$tmp|g" -e "s|@CTLD_PORT@|$ctld_port|g" -e "s|@SLURMD_PORT@|$slurmd_port|g" \
  "$root/scripts/slurm/slurm.conf.in" >"$SLURM_CONF"

slurmctld -D -i -f "$SLURM_CONF" >"$tmp/slurmctld.out" 2>&1 &
ctld_pid=$!
ctld_up() { scontrol ping | grep -q UP; }
poll 60 "slurmctld" ctld_up
slurmd -D -N "$node" -f "$SLURM_CONF" >"$tmp/slurmd.out" 2>&1 &
slurmd_pid=$!
node_idle() { [[ "$(sinfo -h -N -n "$node" -o %t)" == idle ]]; }
poll 60 "node $node to become idle" node_idle
say "node $node idle (ports $ctld_port/$slurmd_port, $(nproc) CPUs) after $SECONDS s"

# The sweep through Slurm: 4 array tasks, then the dependent merge; --wait blocks until it ends.
cd "$tmp"
M2M="$m2m" bounded "$root/scripts/slurm/sweep.sbatch" "$config" "$tmp/merged.json" "$shards" \
  --wait >&2 || fail "the Slurm sweep failed or timed out"
# sbatch --wait exits 0 even when the merge was cancelled because a shard failed
# (kill_invalid_depend in slurm.conf.in); then there is no merged file.
outputs=("$tmp/merged.json")
for ((k = 1; k <= shards; k++)); do outputs+=("$tmp/merged.parts/part$k.json"); done
for f in "${outputs[@]}"; do [[ -f "$f" ]] || fail "the Slurm sweep wrote no $f"; done
say "Slurm sweep done after $SECONDS s"
bounded "$m2m" run "$config" -o "$tmp/local.json" --quiet >/dev/null ||
  fail "the local run failed or timed out"

# Timing fields removed as in without_timings (experiments/results.cpp); every part must hold its
# share of the runs, so the merge really joined 4 shards.
python3 - "$tmp/merged.json" "$tmp/local.json" "$tmp/merged.parts" "$shards" <<'EOF'
import json, sys
merged_path, local_path, parts_dir, shards = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])

def without_timings(doc):
    for run in doc.get("runs", []):
        for key in ("alloc_time_s", "plan_time_s", "wall_time_s", "phase_time_s"):
            run.pop(key, None)
    for table in doc.get("tables", []):
        table.pop("alloc_time_s", None)
    doc.pop("generator", None)
    return doc

merged = without_timings(json.load(open(merged_path)))
local = without_timings(json.load(open(local_path)))
n = len(local["runs"])
sizes = [len(json.load(open(f"{parts_dir}/part{k}.json"))["runs"]) for k in range(1, shards + 1)]
expected = [len(range(k, n + 1, shards)) for k in range(1, shards + 1)]
if sizes != expected:
    sys.exit(f"test_slurm: FAIL: parts hold {sizes} runs, expected {expected}")
if merged != local:
    for i, (a, b) in enumerate(zip(merged["runs"], local["runs"])):
        for key in sorted(set(a) | set(b)):
            if a.get(key) != b.get(key):
                print(f"test_slurm: run {i + 1} {key}: Slurm {a.get(key)}, local {b.get(key)}",
                      file=sys.stderr)
    sys.exit(f"test_slurm: FAIL: the merged Slurm result ({len(merged['runs'])} runs) differs from "
             f"the local run ({n} runs)")
print(f"test_slurm: PASS: {n} runs in {shards} Slurm shards ({sizes}) merge to the local result")
EOF
