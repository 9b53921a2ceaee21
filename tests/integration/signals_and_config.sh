#!/usr/bin/env bash
# Every executable: SIGINT and SIGTERM give a clean exit, code 0, within 2 s; a bad config gives
# the config exit code (3) and a message naming the file, the key and the line.
BIN=$1 TOP=$2 WORK=$3 DOMAIN=$4
source "$(dirname "$0")/lib.sh"
rm -rf "$WORK" && mkdir -p "$WORK"
stop_within_2s() {  # stop_within_2s NAME SIGNAL CMD...
  local name=$1 sig=$2; shift 2
  "$@" >"$WORK/$name-$sig.log" 2>&1 &
  local pid=$!
  pids+=($pid)
  sleep 1.5
  kill -0 $pid 2>/dev/null || fail "$name exited before $sig: $(cat "$WORK/$name-$sig.log")"
  local t0
  t0=$(date +%s%N)
  kill -"$sig" $pid
  local code=0
  wait $pid || code=$?
  local ms=$(( ($(date +%s%N) - t0) / 1000000 ))
  [ $code -eq 0 ] || fail "$name on $sig: exit code $code: $(tail -5 "$WORK/$name-$sig.log")"
  [ $ms -le 2000 ] || fail "$name on $sig: took $ms ms"
  echo "$name: $sig -> exit 0 in $ms ms"
}
for sig in INT TERM; do
  stop_within_2s registrar $sig "$BIN/radreg-registrar" --config "$TOP/deploy/config/registrar.yaml" --domain "$DOMAIN"
  stop_within_2s site $sig "$BIN/radreg-site" --config "$TOP/deploy/config/site-a.yaml" --domain "$DOMAIN" --speed 1
  stop_within_2s monitor $sig "$BIN/radreg-monitor" --domain "$DOMAIN"
done
# A site whose source ended and that waits for a registrar stops at once too.
stop_within_2s site-lingering INT "$BIN/radreg-site" --config "$TOP/deploy/config/site-a.yaml" --domain "$DOMAIN" --speed max

bad_config() {  # bad_config NAME FILE EXPECTED_TEXT CMD...
  local name=$1 file=$2 expected=$3; shift 3
  local code=0
  "$@" >"$WORK/$name.out" 2>&1 || code=$?
  [ $code -eq 3 ] || fail "$name: bad config gave exit $code, want 3: $(cat "$WORK/$name.out")"
  grep -qF "$expected" "$WORK/$name.out" || fail "$name: message lacks '$expected': $(cat "$WORK/$name.out")"
  echo "$name: exit 3, $(grep -F "$expected" "$WORK/$name.out" | head -1 | sed 's/^.*error //')"
}
sed 's/  epoch_s: 1  /  epoch_s: -1 /' "$TOP/deploy/config/registrar.yaml" >"$WORK/bad-registrar.yaml"
line=$(grep -n 'epoch_s: -1' "$WORK/bad-registrar.yaml" | cut -d: -f1)
bad_config registrar "$WORK/bad-registrar.yaml" "bad-registrar.yaml:$line: engine.epoch_s: value \"-1\"" \
  "$BIN/radreg-registrar" --config "$WORK/bad-registrar.yaml"
sed 's/  speed: 1   /  speed: fast/' "$TOP/deploy/config/site-a.yaml" >"$WORK/bad-site.yaml"
line=$(grep -n 'speed: fast' "$WORK/bad-site.yaml" | cut -d: -f1)
bad_config site "$WORK/bad-site.yaml" "bad-site.yaml:$line: site.speed" \
  "$BIN/radreg-site" --config "$WORK/bad-site.yaml"
printf 'version: 1\ndds:\n  domian: 3\n' >"$WORK/bad-monitor.yaml"
bad_config monitor "$WORK/bad-monitor.yaml" "bad-monitor.yaml:3: dds.domian: unknown key" \
  "$BIN/radreg-monitor" --config "$WORK/bad-monitor.yaml" --once
sed 's|  # qos_profiles: ../qos/radreg-qos.xml   #|  qos_profiles: /nonexistent/qos.xml   #|' "$TOP/deploy/config/registrar.yaml" >"$WORK/bad-qos.yaml"
line=$(grep -n 'qos_profiles: /nonexistent' "$WORK/bad-qos.yaml" | cut -d: -f1)
bad_config registrar-qos "$WORK/bad-qos.yaml" "bad-qos.yaml:$line: dds.qos_profiles: file \"/nonexistent/qos.xml\" does not exist" \
  "$BIN/radreg-registrar" --config "$WORK/bad-qos.yaml"
# Usage errors are not config errors.
code=0; "$BIN/radreg-registrar" --no-such-flag >/dev/null 2>&1 || code=$?
[ $code -eq 2 ] || fail "usage error gave $code, want 2"
echo "ok"
