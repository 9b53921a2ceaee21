#!/usr/bin/env bash
# Fusion nodes by rank (docs/operations.md): two shards, two fusion nodes (fusion-0 rank 0,
# fusion-1 rank 1, each with its checkpoint), the 3-site scenario at 2x. fusion-0 publishes;
# it is killed with SIGKILL mid-run: fusion-1's first estimate on radreg/bias comes within 5 s,
# and the shards go on with its fused states. fusion-0 is started again from its checkpoint and
# becomes the publisher again (by rank) without a second publisher at any moment: a monitor
# that reads every estimate sees them from fusion-0, then fusion-1, then fusion-0, never mixed.
# The final estimate equals radreg-sim's (one whole registrar's) to 1e-9.
#   fusion_failover.sh BIN TOP WORK
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
cfg=$TOP/deploy/config
sed -e "s|^  batch_reader_depth: .*|&\n  checkpoint: {file: $WORK/registrar.ckpt, period_s: 1}|" \
  "$cfg/three-site-registrar.yaml" >"$WORK/registrar.yaml"
fusion() {  # fusion RANK: fusion node fusion-RANK, its checkpoint its own
  start "fusion$1" "$BIN/radreg-registrar" --config "$WORK/registrar.yaml" --domain "$DOMAIN" \
    --fuse 2 --id "fusion-$1" --rank "$1" --checkpoint "$WORK/fusion-$1.ckpt"
}
fusion 0
fusion 1
for i in 0 1; do
  start "shard$i" "$BIN/radreg-registrar" --config "$WORK/registrar.yaml" --domain "$DOMAIN" --shard "$i/2"
done
# Every estimate published, as a display sees it.
"$BIN/radreg-monitor" --domain "$DOMAIN" --json --every 0 >"$WORK/stream.jsonl" 2>"$WORK/stream.log" &
monitor=$!
for s in a b c; do
  start "$s" "$BIN/radreg-site" --config "$cfg/three-site-$s.yaml" --domain "$DOMAIN" --speed 2 --run 1
done
publisher() {  # the registrar_id of the newest estimate seen
  tail -1 "$WORK/stream.jsonl" 2>/dev/null | python3 -c "import json,sys; print(json.loads(sys.stdin.read() or '{}').get('registrar_id', ''))" 2>/dev/null
}
deadline=$(( $(date +%s) + 60 ))
until [ "$(grep -c fusion-0 "$WORK/stream.jsonl" 2>/dev/null)" -ge 3 ]; do
  [ "$(date +%s)" -lt "$deadline" ] || fail "fusion-0 published nothing: $(tail -3 "$WORK/fusion0.log")"
  sleep 0.2
done
grep -q "fusion-1" "$WORK/stream.jsonl" && fail "the standby fusion-1 published beside fusion-0"
still_running a b c
sleep 1.5  # a checkpoint of fusion-0 with epochs in it
[ -s "$WORK/fusion-0.ckpt" ] || fail "fusion-0 wrote no checkpoint"
killed_ns=$(date +%s%N)
kill -KILL "$pid_fusion0"
wait "$pid_fusion0" 2>/dev/null || true
mv "$WORK/fusion0.log" "$WORK/fusion0-killed.log"
deadline=$(( $(date +%s) + 10 ))
until [ "$(publisher)" = fusion-1 ]; do
  [ "$(date +%s)" -lt "$deadline" ] || fail "fusion-1 did not take over: $(tail -3 "$WORK/fusion1.log")"
  sleep 0.05
done
python3 - "$WORK/stream.jsonl" "$killed_ns" <<'PY' || fail "fusion-1's first estimate came too late"
import json, sys
first = next(json.loads(l) for l in open(sys.argv[1]) if '"fusion-1"' in l)
after_s = (first["published_ns"] - int(sys.argv[2])) * 1e-9
print(f"fusion-1's first estimate (epoch {first['epoch_index']}) {after_s:.2f} s after fusion-0 was killed")
sys.exit(0 if after_s <= 5.0 else 1)
PY
still_running a b c
sleep 2
fusion 0
for s in a b c; do
  pid=pid_$s
  wait "${!pid}" || fail "site $s: $(tail -5 "$WORK/$s.log")"
done
grep -q "checkpoint .* (of fusion node fusion-0) restored" "$WORK/fusion0.log" ||
  fail "fusion-0 did not restore its checkpoint: $(grep -i checkpoint "$WORK/fusion0.log" | tail -2)"
compare_with_sim "$TOP/deploy/scenarios/three-site.yaml" 1 relinearized
deadline=$(( $(date +%s) + 20 ))
until [ "$(publisher)" = fusion-0 ]; do
  [ "$(date +%s)" -lt "$deadline" ] || fail "the restarted fusion-0 never published again"
  sleep 0.2
done
kill -TERM "$monitor"
wait "$monitor" 2>/dev/null || true
grep -q "fusion node fusion-1 (rank 1) stands by: fusion node fusion-0" "$WORK/fusion1.log" ||
  fail "fusion-1 did not stand by for the restarted fusion-0"
# One publisher at a time: the writers of the estimates seen, in order, runs merged.
python3 - "$WORK/stream.jsonl" <<'PY' || fail "two fusion nodes published at once"
import json, sys
seen = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
runs = []
for b in seen:
    if not runs or runs[-1][0] != b["registrar_id"]:
        runs.append([b["registrar_id"], 0, b["epoch_index"]])
    runs[-1][1] += 1
print("estimates seen, by publisher in order: " +
      ", ".join(f"{r} x{n} (from epoch {e})" for r, n, e in runs))
assert [r[0] for r in runs] == ["fusion-0", "fusion-1", "fusion-0"], [r[0] for r in runs]
PY
for p in fusion0 fusion1 shard0 shard1; do
  pid=pid_$p
  kill -TERM "${!pid}"
  wait "${!pid}" || fail "$p did not stop cleanly"
done
echo "ok (fusion-0 killed and restarted from its checkpoint; fusion-1 took over and gave back)"
