#!/usr/bin/env bash
# The registrar's checkpoint carries what the sites' history cannot: each site keeps only its
# last 150 plots (of the 400 it sends), so a registrar restarted without its state would lose
# the rest. With registrar.checkpoint (every 0.5 s) it is killed with SIGKILL at 3 random
# moments, each after more than the history held, and restarted each time: every plot is
# accepted exactly once over the four processes (the restored counters say so), and the final
# estimate equals radreg-sim's on the whole run. Then a truncated checkpoint is refused, moved
# aside, and the registrar starts clean.
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
history=150
# A status every 0.2 s, so that each kill comes soon after its moment.
sed '/^registrar:/a\  checkpoint: {file: checkpoint.bin, period_s: 0.5}
/^publish:/a\  status_period_s: 0.2' \
  "$TOP/tests/fixtures/registrar-relinearized.yaml" >"$WORK/registrar.yaml"
for s in a b; do
  sed "s|^  history_depth: .*|  history_depth: $history|; s|^  scenario: \.\./|  scenario: $TOP/deploy/|" \
    "$TOP/deploy/config/site-$s.yaml" >"$WORK/site-$s.yaml"
done
grep -q "checkpoint.bin" "$WORK/registrar.yaml" && grep -q "status_period_s: 0.2" "$WORK/registrar.yaml" && grep -q "history_depth: $history" "$WORK/site-a.yaml" ||
  fail "could not derive the test's configs"

start_registrar() {
  start registrar "$BIN/radreg-registrar" --config "$WORK/registrar.yaml" --domain "$DOMAIN"
}
start_registrar
stream_status
sleep 1
start a "$BIN/radreg-site" --config "$WORK/site-a.yaml" --domain "$DOMAIN" --speed 5 --run 2
start b "$BIN/radreg-site" --config "$WORK/site-b.yaml" --domain "$DOMAIN" --speed 5 --run 2

# Three moments at random, each once more plots were accepted than the two histories hold.
read -r k1 k2 k3 < <(python3 -c "
import random
r = random.Random()
print(r.randint(320, 400), r.randint(460, 540), r.randint(600, 680))")
echo "kills after $k1, $k2 and $k3 accepted plots"
n=0
restored=0
since=0  # a status of the registrar now running is published after this (ns)
for k in $k1 $k2 $k3; do
  n=$((n + 1))
  # Each registrar takes new plots of its own before it is killed.
  [ "$k" -gt $((restored + 40)) ] || k=$((restored + 40))
  wait_streamed_status 40 "s['accepted'] >= $k and s['published_ns'] > $since" || fail "registrar $n never reached $k accepted plots"
  # ...and has written a checkpoint since (one every 0.5 s): killed before that, under load, the
  # next registrar found the checkpoint before these plots, and the histories no longer held them.
  reached=$(date +%s%N)
  for _ in $(seq 100); do
    [ "$(python3 -c "import os; print(os.stat('$WORK/checkpoint.bin').st_mtime_ns)" 2>/dev/null || echo 0)" -gt "$reached" ] && break
    sleep 0.05
  done
  # The last restart finds its sites slow to come back (paused 3 s, longer than the idle
  # flush): the restored open epochs must wait for them, not be flushed.
  [ "$n" -lt 3 ] || kill -STOP "$pid_a" "$pid_b"
  kill -KILL "$pid_registrar"
  wait "$pid_registrar" 2>/dev/null || true
  at=$(python3 -c "import json; print(json.load(open('$WORK/status.json'))['accepted'])")
  echo "registrar $n killed with SIGKILL at >= $at accepted plots (2 x $history in the histories)"
  mv "$WORK/registrar.log" "$WORK/registrar-$n.log"
  since=$(date +%s%N)
  start_registrar
  # Started from the checkpoint, not from scratch.
  for _ in $(seq 50); do grep -q "restored" "$WORK/registrar.log" && break; sleep 0.1; done
  grep "checkpoint" "$WORK/registrar.log" | head -2
  grep -q "restored" "$WORK/registrar.log" || fail "restart $n did not restore the checkpoint"
  if [ "$n" -eq 3 ]; then
    sleep 3
    kill -CONT "$pid_a" "$pid_b"
    grep "closing the open epochs" "$WORK/registrar.log" &&
      fail "the restored registrar flushed its open epochs before its sites came back"
  fi
  restored=$(grep -o 'restored: [0-9]* sites, [0-9]* targets, [0-9]* plots' "$WORK/registrar.log" | awk '{print $6}')
done
wait "$pid_a" || fail "site A: $(tail -3 "$WORK/a.log")"
wait "$pid_b" || fail "site B: $(tail -3 "$WORK/b.log")"
wait_streamed_status 30 "s['accepted'] == 800 and s['pairs'] == 400 and s['published_ns'] > $since" ||
  fail "not every plot was accepted exactly once: $(tail -5 "$WORK/registrar.log")"
python3 - "$WORK/status.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
rej = {reason: n for reason, n in s["rejected"].items() if n}
print(f"after 3 kills: {s['received']} received, {s['accepted']} accepted (of 800 sent: 0 lost, "
      f"0 twice), {s['pairs']} pairs; refused again from the histories: {rej}")
bad = {k: v for k, v in rej.items() if k not in ("duplicate_sequence", "stale_sequence")}
assert not bad, f"plots refused for other reasons than being held already: {bad}"
PY
compare_with_sim "$TOP/deploy/scenarios/zhang2013.yaml" 2 relinearized

# A checkpoint cut short (a disk that filled, a copy that stopped) is refused, kept aside, and
# the registrar starts clean: nothing of it is mixed in.
kill -TERM "$pid_registrar"
wait "$pid_registrar" 2>/dev/null || true
size=$(stat -c %s "$WORK/checkpoint.bin")
truncate -s $((size / 2)) "$WORK/checkpoint.bin"
mv "$WORK/registrar.log" "$WORK/registrar-4.log"
start_registrar
wait_status 20 "s['received'] == 0 and s['health'] == 'waiting'" ||
  fail "the registrar did not start clean after a truncated checkpoint"
grep "checkpoint refused" "$WORK/registrar.log" || fail "the truncated checkpoint was not reported"
ls "$WORK"/checkpoint.bin.refused-* >/dev/null || fail "the truncated checkpoint was not moved aside"
echo "ok"
