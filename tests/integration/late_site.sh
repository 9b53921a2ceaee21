#!/usr/bin/env bash
# Site B announces itself 3 s after site A has published everything: the startup hold holds A's
# plots until B is there, and the idle flush (2 s) must not close the epochs the moment the
# gate releases them, before B's plots arrive. Every plot is accepted and the estimate equals
# radreg-sim's. (It did not: under load B came late and all its plots were `late`.)
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
start registrar "$BIN/radreg-registrar" --config "$TOP/tests/fixtures/registrar-relinearized.yaml" --domain "$DOMAIN"
sleep 1
start a "$BIN/radreg-site" --config "$TOP/deploy/config/site-a.yaml" --domain "$DOMAIN" --speed max --run 2
sleep 3
grep -q "source ended, 400 plots published" "$WORK/a.log" || fail "site A had not published everything: $(cat "$WORK/a.log")"
# B paced (4x real time): its descriptor comes first, its first plot 0.25 s later.
"$BIN/radreg-site" --config "$TOP/deploy/config/site-b.yaml" --domain "$DOMAIN" --speed 4 --run 2 >"$WORK/b.log" 2>&1 || fail "site B: $(cat "$WORK/b.log")"
wait "$pid_a" || fail "site A: $(cat "$WORK/a.log")"
wait_status 20 "s['received'] == 800 and s['accepted'] == 800 and s['pairs'] == 400" ||
  fail "site B's plots were not all accepted: $(grep -c late "$WORK/registrar.log" || true) late lines in the log"
compare_with_sim "$TOP/deploy/scenarios/zhang2013.yaml" 2 relinearized
echo "ok"
