#!/usr/bin/env bash
# Registrars in shards (docs/design.md §5): N shard registrars (--shard I/N) and a fusion node
# (--fuse N) on the 3-site scenario, sites paced at 4x. The estimate on radreg/bias is the
# fusion node's, and it equals radreg-sim's (one whole registrar's) to 1e-9.
#   shards.sh BIN TOP WORK N plain  every shard takes every plot once
#   shards.sh BIN TOP WORK N kill   shard 1 is killed (SIGKILL) and restarted from its checkpoint
#   shards.sh BIN TOP WORK N stop   shard 1 is stopped (SIGSTOP) for 8 s: the fusion node reports
#                                   it and holds the epochs, which are fused once it goes on
BIN=$1 TOP=$2 WORK=$3 N=$4 MODE=$5
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
cfg=$TOP/deploy/config
# The example config, with a checkpoint every second (each shard's file gets -shardI) and the
# missing-shard report after 3 s.
sed -e "s|^  batch_reader_depth: .*|&\n  checkpoint: {file: $WORK/registrar.ckpt, period_s: 1}\n  shards: {missing_report_s: 3}|" \
  "$cfg/three-site-registrar.yaml" >"$WORK/registrar.yaml"
start fusion "$BIN/radreg-registrar" --config "$WORK/registrar.yaml" --domain "$DOMAIN" --fuse "$N"
for i in $(seq 0 $((N - 1))); do
  start "shard$i" "$BIN/radreg-registrar" --config "$WORK/registrar.yaml" --domain "$DOMAIN" --shard "$i/$N"
done
for s in a b c; do
  start "$s" "$BIN/radreg-site" --config "$cfg/three-site-$s.yaml" --domain "$DOMAIN" --speed 4 --run 1
done
# Until the fusion node has published a few estimates (it alone publishes radreg/bias).
deadline=$(( $(date +%s) + 60 ))
until "$BIN/radreg-monitor" --domain "$DOMAIN" --once --json --timeout 2 >"$WORK/first.json" 2>/dev/null &&
  python3 -c "import json,sys; b=json.load(open('$WORK/first.json')); sys.exit(0 if b['publication'] >= 3 else 1)"; do
  [ "$(date +%s)" -lt "$deadline" ] || fail "the fusion node published nothing: $(tail -3 "$WORK/fusion.log")"
  sleep 0.5
done
case $MODE in
  kill)
    still_running a b c
    sleep 2  # a checkpoint of shard 1 with epochs in it
    [ -s "$WORK/registrar.ckpt-shard1" ] || fail "shard 1 wrote no checkpoint"
    kill -KILL "$pid_shard1"
    wait "$pid_shard1" 2>/dev/null || true
    mv "$WORK/shard1.log" "$WORK/shard1-killed.log"
    start shard1 "$BIN/radreg-registrar" --config "$WORK/registrar.yaml" --domain "$DOMAIN" --shard "1/$N"
    ;;
  stop)
    still_running a b c
    kill -STOP "$pid_shard1"
    sleep 8
    kill -CONT "$pid_shard1"
    ;;
esac
for s in a b c; do
  pid=pid_$s
  wait "${!pid}" || fail "site $s: $(tail -5 "$WORK/$s.log")"
done
total=$(cat "$WORK"/[abc].log | grep -o 'source ended, [0-9]* plots published' | awk '{s += $3} END {print s}')
[ "$total" -gt 0 ] || fail "no plots published"
compare_with_sim "$TOP/deploy/scenarios/three-site.yaml" 1 relinearized
case $MODE in
  kill)
    grep -q "checkpoint .* restored" "$WORK/shard1.log" || fail "shard 1 did not restore its checkpoint"
    expect_other_ports "$WORK/shard1-killed.log" "$WORK/shard1.log"
    ;;
  stop)
    grep -q "no part from shard 1 of $N for 3 s" "$WORK/fusion.log" ||
      fail "the fusion node did not report the missing shard: $(grep -i shard "$WORK/fusion.log" | tail -3)"
    grep -q "fused after .* every shard's part came" "$WORK/fusion.log" ||
      fail "the held epoch was never fused"
    ;;
esac
# Every shard judged every plot (the watermark needs them all): a stopped shard says so.
for i in $(seq 0 $((N - 1))); do
  pid=pid_shard$i
  kill -TERM "${!pid}"
  wait "${!pid}" || fail "shard $i did not stop cleanly"
  if [ "$MODE" != kill ] || [ "$i" != 1 ]; then
    grep -q "stopping; $total plots received, $total accepted" "$WORK/shard$i.log" ||
      fail "shard $i: not every plot ($total) accepted once: $(grep stopping "$WORK/shard$i.log")"
  fi
done
grep -h "shard" "$WORK/fusion.log" | grep -v "^\s*$" | tail -4 || true
echo "ok ($N shards, $MODE: $total plots, the fusion node's estimate equals radreg-sim's)"
