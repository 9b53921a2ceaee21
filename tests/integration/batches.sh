#!/usr/bin/env bash
# Plots in batches (radreg/plot_batches) beside single plots (radreg/plots), on the 3-site
# scenario: site A sends batches of up to 64, B one plot per sample, C batches of
# up to 256, all paced at 5x real time (so C's batches leave part-full after max_delay_ms). The
# registrar is killed with SIGKILL mid-run and restarted: it gets every plot again from the
# sites' histories, batches included, on ports other than the killed one's. Every plot accepted
# once, estimate equals radreg-sim's.
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
cfg=$TOP/deploy/config
start registrar "$BIN/radreg-registrar" --config "$cfg/three-site-registrar.yaml" --domain "$DOMAIN"
start a "$BIN/radreg-site" --config "$cfg/three-site-a.yaml" --domain "$DOMAIN" --speed 5 --run 1 --batch 64
start b "$BIN/radreg-site" --config "$cfg/three-site-b.yaml" --domain "$DOMAIN" --speed 5 --run 1 --batch 1
start c "$BIN/radreg-site" --config "$cfg/three-site-c.yaml" --domain "$DOMAIN" --speed 5 --run 1 --batch 256
wait_status 30 "s['accepted'] >= 100" || fail "the registrar never took plots"
still_running a b c
kill -KILL "$pid_registrar"
wait "$pid_registrar" 2>/dev/null || true
mv "$WORK/registrar.log" "$WORK/registrar-killed.log"
start registrar "$BIN/radreg-registrar" --config "$cfg/three-site-registrar.yaml" --domain "$DOMAIN"
for s in a b c; do
  pid=pid_$s
  wait "${!pid}" || fail "site $s: $(tail -5 "$WORK/$s.log"); registrar: $(tail -3 "$WORK/registrar.log")"
done
expect_other_ports "$WORK/registrar-killed.log" "$WORK/registrar.log"
grep -q "in batches of up to 64 within 20 ms on radreg/plot_batches" "$WORK/a.log" || fail "site A did not batch"
grep -q "one per sample on radreg/plots" "$WORK/b.log" || fail "site B did not send single plots"
total=$(cat "$WORK"/[abc].log | grep -o 'source ended, [0-9]* plots published' | awk '{s += $3} END {print s}')
[ "$total" -gt 0 ] || fail "no plots published"
wait_status 30 "s['received'] == $total and s['accepted'] == $total and s['sites'] == 3" ||
  fail "not every plot accepted once ($total sent): $(tail -3 "$WORK/registrar.log")"
compare_with_sim "$TOP/deploy/scenarios/three-site.yaml" 1 relinearized
echo "ok ($total plots from 3 sites, A and C in batches, B single, registrar killed once)"
