#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Multi-host runs on one machine (issue 25): two network namespaces joined by a veth pair stand
# for two hosts on a private lab network (10.213.0.0/24, inside the namespaces only). Host A runs
# the coordinator, plant, autopilot and recorder (`fdisim launch --external sensors --external
# sfdi`), host B the sensors and the diagnoser (`fdisim component`), over
#   1. UDP with multicast discovery (--transport lab --address);
#   2. a Fast DDS discovery server on host A, which also runs members (--discovery-server);
# each must give the fingerprint of `fdisim run`. Then
#   3. (given CYCLONE_DIAGNOSER) Cyclone DDS's external diagnoser on B beside the sensors: the
#      fingerprint of the same diagnoser on one host;
#   4. the sensors on B in a pid namespace of their own (the coordinator cannot check their
#      pid, as on another machine) are SIGKILLed: the run must end "crashed", within the lease.
# The namespaces and everything in them are removed on every exit (trap); `--clean` removes
# the leftovers of a run that was killed before its trap could run (the ctest fixture).
#
# Usage: multihost.sh FDISIM SCENARIO WORKDIR [CYCLONE_DIAGNOSER EXTERNAL_SCENARIO]
#        multihost.sh --clean
# Needs root and iproute2 (`ip netns`); exits 77 (skipped) without them.
set -uo pipefail

readonly PREFIX=fdisim-mh

# Namespaces of a multihost.sh whose pid is gone: kill what runs inside, delete them.
clean_leftovers() {
  local ns pid
  for ns in $(ip netns list 2>/dev/null | awk '{print $1}' | grep "^${PREFIX}-[0-9]*-[ab]$"); do
    pid=${ns#"${PREFIX}-"}
    pid=${pid%-*}
    if [ -d "/proc/$pid" ] && grep -q multihost "/proc/$pid/cmdline" 2>/dev/null; then continue; fi
    echo "multihost: removing the leftover namespace $ns"
    ip netns pids "$ns" 2>/dev/null | xargs -r kill -9 2>/dev/null
    ip netns del "$ns" 2>/dev/null
  done
  return 0
}

if [ "$(id -u)" -ne 0 ] || ! command -v ip >/dev/null || ! ip netns list >/dev/null 2>&1; then
  echo "multihost: needs root and iproute2 (ip netns): skipped"
  exit 77
fi
if [ "${1:-}" = "--clean" ]; then
  clean_leftovers
  exit 0
fi
if [ $# -ne 3 ] && [ $# -ne 5 ]; then
  echo "usage: multihost.sh FDISIM SCENARIO WORKDIR [CYCLONE_DIAGNOSER EXTERNAL_SCENARIO]" \
    "| multihost.sh --clean" >&2
  exit 2
fi
readonly FDISIM=$1 SCENARIO=$2 WORK=$3 CYCLONE=${4:-} EXTERNAL_SCENARIO=${5:-}
readonly A=${PREFIX}-$$-a B=${PREFIX}-$$-b
readonly VA=fdmh$$a VB=fdmh$$b
readonly ADDR_A=10.213.0.1 ADDR_B=10.213.0.2
readonly DOMAIN=7  # the namespaces' networks are private to this test: no other run can hear
started=()         # pids started here (each the leader of its own process group)

cleanup() {
  local pid ns
  for pid in "${started[@]}"; do kill -9 -- "-$pid" 2>/dev/null; done
  for ns in "$A" "$B"; do
    ip netns pids "$ns" 2>/dev/null | xargs -r kill -9 2>/dev/null
  done
  for pid in "${started[@]}"; do wait "$pid" 2>/dev/null; done 2>/dev/null
  ip netns del "$A" 2>/dev/null
  ip netns del "$B" 2>/dev/null
  ip link del "$VA" 2>/dev/null
  return 0
}
trap cleanup EXIT
trap 'exit 130' INT TERM

fail() {
  echo "multihost: FAIL: $*" >&2
  local f
  for f in $(find "$WORK" -name '*.log' 2>/dev/null); do
    echo "---- $f (last lines)" >&2
    tail -n 15 "$f" >&2
  done
  exit 1
}

# Runs "${@:2}" in the background in its own process group, output to the file $1; its pid in
# $last.
spawn() {
  local log=$1
  shift
  setsid "$@" >"$log" 2>&1 &
  last=$!
  started+=("$last")
}

# Waits (bounded) for pid $1; its exit code in $code, 124 when it is still running after $2 s.
wait_pid() {
  local pid=$1 limit=$2 i
  for ((i = 0; i < limit * 10; ++i)); do
    if ! kill -0 "$pid" 2>/dev/null; then
      wait "$pid" 2>/dev/null
      code=$?
      return 0
    fi
    sleep 0.1
  done
  code=124
}

# Waits (bounded) until file $1 holds text $2.
wait_for_text() {
  local i
  for ((i = 0; i < $3 * 10; ++i)); do
    grep -q -- "$2" "$1" 2>/dev/null && return 0
    sleep 0.1
  done
  return 1
}

json() {  # json FILE KEY: a top-level value of summary.json
  python3 -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])" "$1" "$2"
}

clean_leftovers
rm -rf "$WORK"
mkdir -p "$WORK"

# Two "hosts": lo up in each (members of one host also talk over loopback), a veth pair between
# them, a multicast route for SPDP.
ip netns add "$A" || fail "ip netns add (root with CAP_SYS_ADMIN is needed)"
ip netns add "$B" || fail "ip netns add"
ip link add "$VA" type veth peer name "$VB" || fail "ip link add veth"
ip link set "$VA" netns "$A"
ip link set "$VB" netns "$B"
ip -n "$A" addr add "$ADDR_A/24" dev "$VA"
ip -n "$B" addr add "$ADDR_B/24" dev "$VB"
for ns in "$A" "$B"; do ip -n "$ns" link set lo up; done
ip -n "$A" link set "$VA" up multicast on
ip -n "$B" link set "$VB" up multicast on
ip -n "$A" route add 224.0.0.0/4 dev "$VA"
ip -n "$B" route add 224.0.0.0/4 dev "$VB"

# The reference: in one process, and launched on one host (the default transport).
"$FDISIM" run "$SCENARIO" --out "$WORK/run" -q >"$WORK/run.log" 2>&1 || fail "fdisim run: $(cat "$WORK/run.log")"
expected=$(json "$WORK/run/summary.json" fingerprint)
spawn "$WORK/one-host.log" "$FDISIM" launch "$SCENARIO" --out "$WORK/one-host" -q
wait_pid "$last" 120
[ "$code" -eq 0 ] || fail "fdisim launch on one host exited $code"
echo "multihost: one host:      fingerprint $(json "$WORK/one-host/summary.json" fingerprint)," \
  "real-time factor $(json "$WORK/one-host/summary.json" real_time_factor)"

# The "--credentials DIR" a launch (log $1) printed for its external member $2: members started
# by hand authenticate with the identity the launch made for them (docs/SECURITY.md).
credentials_of() {
  wait_for_text "$1" "$2 is external" 30 || fail "the launch printed no line for $2"
  grep -A1 "\] $2 is external" "$1" | grep -o -- "--credentials [^ ]*" | head -n 1
}

launch_extra=()  # options of the launch alone (e.g. --secure)

# A run over the two hosts; $1 its name, then the options every process gets besides --address.
two_hosts() {
  local name=$1
  shift
  local dir=$WORK/$name
  mkdir -p "$dir"
  spawn "$dir/launch.log" ip netns exec "$A" "$FDISIM" launch "$SCENARIO" --out "$dir/out" \
    --domain "$DOMAIN" --external sensors --external sfdi --transport lab --address "$ADDR_A" \
    "$@" --join-timeout 40 "${launch_extra[@]}"
  local launch=$last
  for member in sensors sfdi; do
    local credentials
    read -r -a credentials <<<"$(credentials_of "$dir/launch.log" "$member")"
    spawn "$dir/$member.log" ip netns exec "$B" "$FDISIM" component "$member" "$SCENARIO" \
      --domain "$DOMAIN" --transport lab --address "$ADDR_B" "$@" --join-timeout 45 \
      "${credentials[@]}"
  done
  wait_pid "$launch" 150
  [ "$code" -eq 0 ] || fail "$name: the launch on host A exited $code"
  local got
  got=$(json "$dir/out/summary.json" fingerprint)
  [ "$got" = "$expected" ] || fail "$name: fingerprint $got, fdisim run gives $expected"
  echo "multihost: $name: fingerprint $got (= fdisim run)," \
    "real-time factor $(json "$dir/out/summary.json" real_time_factor)"
}

two_hosts udp

# The discovery server on host A, beside the coordinator and its members.
spawn "$WORK/discovery-server.log" ip netns exec "$A" fast-discovery-server -i 0 -l "$ADDR_A" \
  -p 11811
server=$last
sleep 0.5
kill -0 "$server" 2>/dev/null || fail "the discovery server did not start"
# Fast DDS's discovery server has no identity of the run: a --secure launch is refused with that
# reason (docs/SECURITY.md).
"$FDISIM" launch "$SCENARIO" --out "$WORK/refused" --transport lab --address "$ADDR_A" \
  --discovery-server "$ADDR_A:11811" --secure >"$WORK/refused.log" 2>&1 &&
  fail "a secure launch took a discovery server"
grep -q "discovery server" "$WORK/refused.log" ||
  fail "the refusal says nothing of the server: $(cat "$WORK/refused.log")"
two_hosts discovery-server --discovery-server "$ADDR_A:11811"
kill -9 -- "-$server" 2>/dev/null
wait "$server" 2>/dev/null

# Another vendor on the other host: Cyclone DDS's diagnoser (examples/cyclone_diagnoser) with
# the sensors on B, against the same diagnoser on one host (examples/external_diagnoser's
# scenario: 20 s at 200 Hz, the diagnoser at divider 4).
if [ -n "$CYCLONE" ]; then
  cyclone_args=(--last-step 4000 --rate-divider 4 --join-timeout 45)
  dir=$WORK/cyclone-one-host
  mkdir -p "$dir"
  # On the real host: the launch claims a free domain and prints it with the token.
  spawn "$dir/launch.log" "$FDISIM" launch "$EXTERNAL_SCENARIO" --out "$dir/out"
  launch=$last
  wait_for_text "$dir/launch.log" "is an external diagnoser" 30 || fail "cyclone: no launch"
  line=$(grep "is an external diagnoser" "$dir/launch.log")
  [[ $line =~ domain\ ([0-9]+),\ partition\ fdisim-([0-9]+) ]] || fail "cyclone: '$line'"
  spawn "$dir/ext.log" "$CYCLONE" --domain "${BASH_REMATCH[1]}" --token "${BASH_REMATCH[2]}" \
    "${cyclone_args[@]}"
  wait_pid "$launch" 120
  [ "$code" -eq 0 ] || fail "cyclone, one host: the launch exited $code"
  reference=$(json "$dir/out/summary.json" fingerprint)
  dir=$WORK/cyclone-two-hosts
  mkdir -p "$dir"
  spawn "$dir/launch.log" ip netns exec "$A" "$FDISIM" launch "$EXTERNAL_SCENARIO" \
    --out "$dir/out" --domain "$DOMAIN" --external sensors --transport lab --address "$ADDR_A" \
    --join-timeout 40
  launch=$last
  spawn "$dir/sensors.log" ip netns exec "$B" "$FDISIM" component sensors "$EXTERNAL_SCENARIO" \
    --domain "$DOMAIN" --transport lab --address "$ADDR_B" --join-timeout 45
  spawn "$dir/ext.log" ip netns exec "$B" "$CYCLONE" --domain "$DOMAIN" --interface "$ADDR_B" \
    "${cyclone_args[@]}"
  wait_pid "$launch" 150
  [ "$code" -eq 0 ] || fail "cyclone, two hosts: the launch on host A exited $code"
  got=$(json "$dir/out/summary.json" fingerprint)
  [ "$got" = "$reference" ] || fail "cyclone, two hosts: fingerprint $got, one host gives $reference"
  echo "multihost: Cyclone DDS diagnoser on host B: fingerprint $got (= one host)," \
    "real-time factor $(json "$dir/out/summary.json" real_time_factor)"
fi

# A member killed on the other host: no pid check can see it, only DDS can.
dir=$WORK/crash
mkdir -p "$dir"
spawn "$dir/launch.log" ip netns exec "$A" "$FDISIM" launch "$SCENARIO" --out "$dir/out" \
  --domain "$DOMAIN" --external sensors --transport lab --address "$ADDR_A" --speed 1 \
  --join-timeout 40
launch=$last
read -r -a credentials <<<"$(credentials_of "$dir/launch.log" sensors)"
spawn "$dir/sensors.log" ip netns exec "$B" unshare --pid --fork "$FDISIM" component sensors \
  "$SCENARIO" --domain "$DOMAIN" --transport lab --address "$ADDR_B" --join-timeout 45 \
  "${credentials[@]}"
sensors_group=$last
wait_for_text "$dir/launch.log" "sensors ready" 45 || fail "crash: the sensors did not join"
sleep 1  # stepping at real time
kill -0 "$launch" 2>/dev/null || fail "crash: the launch ended before the kill"
# The member process itself: the newest process in the group that is the fdisim executable.
victim=""
for stat in /proc/[0-9]*/stat; do
  pid=${stat#/proc/}
  pid=${pid%/stat}
  # Field 5 of /proc/PID/stat is the process group (after "pid (comm) state ppid").
  group=$(sed 's/^.*) //' "$stat" 2>/dev/null | awk '{print $3}')
  [ "$group" = "$sensors_group" ] || continue
  [ "$(readlink "/proc/$pid/exe")" = "$(readlink -f "$FDISIM")" ] && victim=$pid
done
[ -n "$victim" ] || fail "crash: no sensors process found"
killed_at=$(date +%s.%N)
kill -9 "$victim"
wait_pid "$launch" 30
ended_at=$(date +%s.%N)
[ "$code" -eq 1 ] || fail "crash: the launch exited $code, expected 1"
python3 - "$dir/out/summary.json" "$killed_at" "$ended_at" <<'EOF' || exit 1
import json, sys
s = json.load(open(sys.argv[1]))
took = float(sys.argv[3]) - float(sys.argv[2])
error = s.get("error", "")
print(f"multihost: crash on the other host: '{error}' after {took:.1f} s (lease 3 s)")
if "component 'sensors' crashed (lost liveliness" not in error:
    sys.exit("multihost: FAIL: the run did not end as the sensors' crash")
if took > 4.5:  # the lease (3 s) and the launch's shutdown; the stall timeout is 5 s
    sys.exit(f"multihost: FAIL: the crash took {took:.1f} s to end the run")
EOF
echo "multihost: ok"
