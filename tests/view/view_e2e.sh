#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The live view end to end (docs/VIEW.md): view_e2e.sh FDISIM SOURCE_DIR
#  1. `fdisim run --view` writes the same files and fingerprint as without.
#  2. `fdisim view` of the recorded run: its API with curl (runs, meta, status, files read
#     from an offset, only complete lines, no names outside the run, server-sent events); two
#     runs overlaid on the page.
#  3. report.html, written by the run and by `fdisim report-run`, loaded from the file in
#     headless Chromium, draws.
#  4. `fdisim launch --view` of swap-smac-emmae at real time (30 s): the page in headless Chromium draws and
#     advances while the run goes on; a stopped (never reading) event client does not hold the
#     run; the launched run's fingerprint is the in-process one.
# Every wait is bounded; the servers and the run are killed on any exit.
set -euo pipefail
fdisim=$1
src=$2
scenario=$src/deploy/scenarios/swap-smac-emmae.yaml
check_page=(node "$src/tests/view/page_check.mjs")
work=$(mktemp -d "${TMPDIR:-/tmp}/fdisim-view-e2e-XXXXXX")
pids=()
cleanup() {
  for p in "${pids[@]}"; do
    kill -CONT "$p" 2>/dev/null || true
    kill "$p" 2>/dev/null || true
  done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$p" 2>/dev/null || true
  done
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "view_e2e: FAIL: $*" >&2; exit 1; }
# The URL a server printed into file $1 (bounded wait).
url_of() {
  for _ in $(seq 100); do
    local u
    u=$(grep -o 'http://127\.0\.0\.1:[0-9]*/' "$1" | head -1 || true)
    if [ -n "$u" ]; then echo "$u"; return 0; fi
    sleep 0.1
  done
  cat "$1" >&2
  fail "no URL printed in $1"
}
fingerprint() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["fingerprint"])' "$1"; }

echo "--- 1. run with and without --view"
"$fdisim" run "$scenario" --out "$work/plain" -q
"$fdisim" run "$scenario" --out "$work/viewed" -q --view --view-linger 0 > "$work/viewed.out"
grep -q 'view: http://127.0.0.1:' "$work/viewed.out" || fail "run --view printed no URL"
[ "$(fingerprint "$work/plain/summary.json")" = "$(fingerprint "$work/viewed/summary.json")" ] ||
  fail "run --view changed the fingerprint"
for f in "$work"/plain/*.csv; do
  cmp -s "$f" "$work/viewed/$(basename "$f")" || fail "run --view changed $(basename "$f")"
done
expected=$(fingerprint "$work/plain/summary.json")
echo "fingerprint $expected with and without --view; CSVs identical"

echo "--- 2. fdisim view: the API"
"$fdisim" view "$work/plain" --for 120 > "$work/view.out" 2>&1 &
pids+=($!)
url=$(url_of "$work/view.out")
get() { curl -sf --max-time 10 "$url$1"; }
get api/runs | grep -q "\"path\":\"$work/plain\"" || fail "api/runs"
meta=$(get api/run/0/meta)
for want in '"name":"swap-smac-emmae"' '"surfaces":["aileron1","aileron2","elevator1"' \
  '"targets":["aileron1"' '"verdict":"ok"'; do
  grep -qF "$want" <<<"$meta" || fail "meta has no $want"
done
get api/run/0/status | grep -q '"state":"finished"' || fail "status of the finished run"
get api/run/0/file/aircraft_state.csv > "$work/served.csv"
cmp -s "$work/served.csv" "$work/plain/aircraft_state.csv" || fail "file served from 0 differs"
# From an offset: the rest, as the X-Next-Offset of the first part says.
size=$(stat -c %s "$work/plain/fault_truth.csv")
head -c $((size / 2)) "$work/plain/fault_truth.csv" > "$work/half.csv"
mkdir "$work/half" && cp "$work/half.csv" "$work/half/fault_truth.csv"
"$fdisim" view "$work/half" --for 120 > "$work/view-half.out" 2>&1 &
pids+=($!)
half_url=$(url_of "$work/view-half.out")
curl -sf --max-time 10 -D "$work/headers" "${half_url}api/run/0/file/fault_truth.csv" > "$work/part1"
next=$(tr -d '\r' < "$work/headers" | sed -n 's/^X-Next-Offset: //p')
[ "$(tail -c 1 "$work/part1" | od -An -c | tr -d ' ')" = '\n' ] || fail "a half line was served"
[ "$next" = "$(stat -c %s "$work/part1")" ] || fail "X-Next-Offset $next is not the bytes served"
get "api/run/0/file/fault_truth.csv?from=$next" > "$work/part2"
cat "$work/part1" "$work/part2" | cmp -s - "$work/plain/fault_truth.csv" ||
  fail "the two parts are not the file"
for bad in "api/run/0/file/..%2Fplain%2Fsummary.json" "api/run/0/file/report.html" \
  "api/run/7/meta" "api/run/0/file/no_such.csv"; do
  code=$(curl -s -o /dev/null -w '%{http_code}' --max-time 10 "$url$bad")
  [ "$code" = 404 ] || fail "$bad answered $code, not 404"
done
curl -s -N --max-time 2 "${url}api/events" > "$work/events" || true
grep -q '^event: status' "$work/events" || fail "no server-sent status event"
grep -q '"state":"finished"' "$work/events" || fail "the event does not say finished"
code=0
"$fdisim" view "$work/no-such-run" --for 1 > /dev/null 2> "$work/bad.err" || code=$?
[ "$code" = 2 ] && grep -q 'no such run directory' "$work/bad.err" || fail "bad directory: exit $code"
echo "API ok"
# Two runs overlaid: both listed, the page draws the second one's series (legend "B: ...").
"$fdisim" view "$work/plain" "$work/viewed" --for 120 > "$work/view-two.out" 2>&1 &
pids+=($!)
two_url=$(url_of "$work/view-two.out")
curl -sf --max-time 10 "${two_url}api/runs" | grep -q '"index":1' || fail "the second run is not listed"
"${check_page[@]}" "$two_url" --min-plots 20 --expect "B: altitude" --timeout 60

echo "--- 3. report.html"
[ -f "$work/plain/report.html" ] || fail "fdisim run wrote no report.html"
rm "$work/plain/report.html"
"$fdisim" report-run "$work/plain"
report_bytes=$(stat -c %s "$work/plain/report.html")
[ "$report_bytes" -lt 2000000 ] || fail "report.html is $report_bytes bytes"
if grep -q '<script src=\|<link rel="stylesheet" href=' "$work/plain/report.html"; then
  fail "report.html loads a file: it must be self-contained"
fi
"${check_page[@]}" "file://$work/plain/report.html" --min-plots 20 --timeout 60

echo "--- 4. launch --view, paced, the page during the run"
"$fdisim" launch "$scenario" --out "$work/launched" --realtime --view --view-linger 1 \
  > "$work/launch.out" 2>&1 &
launch_pid=$!
pids+=($launch_pid)
live_url=$(url_of "$work/launch.out")
# A client that never reads its events: the run must not wait for it.
curl -s -N --max-time 60 "${live_url}api/events" > /dev/null &
stopped=$!
pids+=($stopped)
kill -STOP "$stopped"
"${check_page[@]}" "$live_url" --min-plots 20 --advance --timeout 40 \
  ${FDISIM_VIEW_SCREENSHOT:+--screenshot "$FDISIM_VIEW_SCREENSHOT"}
code=0
for _ in $(seq 900); do kill -0 "$launch_pid" 2>/dev/null || break; sleep 0.1; done
kill -0 "$launch_pid" 2>/dev/null && fail "the launched run did not end within 90 s"
wait "$launch_pid" || code=$?
[ "$code" = 0 ] || { cat "$work/launch.out" >&2; fail "launch --view exited $code"; }
[ "$(fingerprint "$work/launched/summary.json")" = "$expected" ] ||
  fail "launch --view fingerprint $(fingerprint "$work/launched/summary.json") != $expected"
[ -f "$work/launched/report.html" ] || fail "fdisim launch wrote no report.html"
echo "launched with a viewer (and a stopped client): fingerprint $expected"
echo "view_e2e: ok"
