#!/usr/bin/env bash
# One executable, one signal: SIGINT or SIGTERM gives a clean exit, code 0, within 2 s.
#   signals.sh BIN TOP WORK NAME SIGNAL
# NAME: registrar, site (publishing), site-lingering (source ended, waiting for a registrar),
# monitor, shard and fusion (radreg-registrar --shard 1/2, --fuse 2), web (with a live page
# open), sim and sim-dump (a long Monte Carlo, without and with --dump: exit 130, since it
# has no result, saying what it wrote).
BIN=$1 TOP=$2 WORK=$3 NAME=$4 SIG=$5
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
want=0
case $NAME in
  registrar) cmd=("$BIN/radreg-registrar" --config "$TOP/tests/fixtures/registrar-relinearized.yaml" --domain "$DOMAIN") ;;
  site) cmd=("$BIN/radreg-site" --config "$TOP/deploy/config/site-a.yaml" --domain "$DOMAIN" --speed 1) ;;
  site-lingering) cmd=("$BIN/radreg-site" --config "$TOP/deploy/config/site-a.yaml" --domain "$DOMAIN" --speed max) ;;
  monitor) cmd=("$BIN/radreg-monitor" --domain "$DOMAIN") ;;
  shard) cmd=("$BIN/radreg-registrar" --config "$TOP/tests/fixtures/registrar-relinearized.yaml" --domain "$DOMAIN" --shard 1/2) ;;
  fusion) cmd=("$BIN/radreg-registrar" --config "$TOP/tests/fixtures/registrar-relinearized.yaml" --domain "$DOMAIN" --fuse 2) ;;
  web)
    port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
    cmd=("$BIN/radreg-web" --domain "$DOMAIN" --listen "127.0.0.1:$port") ;;
  sim) cmd=("$BIN/radreg-sim" --scenario "$TOP/deploy/scenarios/zhang2013.yaml" --runs 10000000 --threads 1 --no-figures --out "$WORK/sim"); want=130 ;;
  sim-dump) cmd=("$BIN/radreg-sim" --scenario "$TOP/deploy/scenarios/zhang2013.yaml" --runs 10000000 --threads 1 --no-figures --dump --out "$WORK/sim"); want=130 ;;
  *) fail "unknown executable $NAME" ;;
esac
"${cmd[@]}" >"$WORK/out.log" 2>&1 &
pid=$!
pids+=($pid)
sleep 1.5
kill -0 $pid 2>/dev/null || fail "$NAME exited before $SIG: $(cat "$WORK/out.log")"
if [ "$NAME" = web ]; then
  # A live page open: its stream must not hold the stop.
  curl -sN "http://127.0.0.1:$port/api/events" >"$WORK/events.txt" 2>&1 &
  pids+=($!)
  sleep 0.5
fi
t0=$(date +%s%N)
kill -"$SIG" $pid
code=0
wait $pid || code=$?
ms=$(( ($(date +%s%N) - t0) / 1000000 ))
[ $code -eq $want ] || fail "$NAME on $SIG: exit code $code, want $want: $(tail -5 "$WORK/out.log")"
[ $ms -le 2000 ] || fail "$NAME on $SIG: took $ms ms"
if [ "$NAME" = sim ]; then
  grep -q "interrupted after .* no output written" "$WORK/out.log" || fail "sim did not say it was interrupted: $(tail -3 "$WORK/out.log")"
fi
if [ "$NAME" = sim-dump ]; then
  # Before: "no output written", with the CSV files full of rows. Now it says how many runs they
  # hold, and that is what they hold (800 plots and 2 x 3 x 5 estimate rows per run and step).
  runs=$(sed -n 's/.*hold the first \([0-9]*\) of .*/\1/p' "$WORK/out.log")
  [ -n "$runs" ] || fail "sim-dump did not say what the CSV files hold: $(tail -3 "$WORK/out.log")"
  rows=$(( $(wc -l <"$WORK/sim/plots.csv") - 1 ))
  [ "$rows" -eq $(( runs * 800 )) ] || fail "plots.csv holds $rows rows, not those of $runs runs"
  rows=$(( $(wc -l <"$WORK/sim/estimates.csv") - 1 ))
  [ "$rows" -eq $(( runs * 100 * 50 )) ] || fail "estimates.csv holds $rows rows, not those of $runs runs"
  echo "sim-dump: the CSV files hold the $runs runs it reported"
fi
echo "$NAME: $SIG -> exit $code in $ms ms"
