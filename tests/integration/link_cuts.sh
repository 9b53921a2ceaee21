#!/usr/bin/env bash
# Links that fail, in network namespaces (UDP only, as between hosts): the sites in one, the
# registrar in another, a display (radreg-monitor) in a third, joined through the registrar's
# namespace by two veth pairs inside 198.51.100.0/24. While the sites replay a run in real
# time, each link is cut for 30 s in turn:
#   1. the sites' link: plots written meanwhile stay in the sites' history;
#   2. the registrar's links (both);
#   3. the display's link: afterwards it gets the latest estimate.
# No plot is lost (duplicates re-sent on re-discovery are dropped as such), the final estimate
# equals radreg-sim's, and the time to re-discover after each cut is printed.
BIN=$1 TOP=$2 WORK=$3 CUT_S=${4:-30}
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
if [ "$(id -u)" -ne 0 ] || ! command -v ip >/dev/null; then
  echo "SKIP: network namespaces need root and iproute2"
  exit 77
fi
reg=rl-reg-$DOMAIN site=rl-site-$DOMAIN disp=rl-disp-$DOMAIN
display_group=
teardown() {
  # The display is a pipeline in a session of its own: stop it whole.
  if [ -n "$display_group" ]; then
    kill -TERM -- "-$display_group" 2>/dev/null || true
    sleep 0.5
    kill -KILL -- "-$display_group" 2>/dev/null || true
  fi
  cleanup
  for n in "$reg" "$site" "$disp"; do ip netns del "$n" 2>/dev/null || true; done
}
trap teardown EXIT
for n in "$reg" "$site" "$disp"; do ip netns add "$n"; ip -n "$n" link set lo up; done
# site <-> registrar on 198.51.100.0/26, display <-> registrar on 198.51.100.64/26.
ip link add "ls$DOMAIN" type veth peer name "lr$DOMAIN"
ip link add "ld$DOMAIN" type veth peer name "lq$DOMAIN"
ip link set "ls$DOMAIN" netns "$site"
ip link set "lr$DOMAIN" netns "$reg"
ip link set "ld$DOMAIN" netns "$disp"
ip link set "lq$DOMAIN" netns "$reg"
ip -n "$site" addr add 198.51.100.2/26 dev "ls$DOMAIN"
ip -n "$reg" addr add 198.51.100.1/26 dev "lr$DOMAIN"
ip -n "$disp" addr add 198.51.100.66/26 dev "ld$DOMAIN"
ip -n "$reg" addr add 198.51.100.65/26 dev "lq$DOMAIN"
link_up() {  # link_up NS DEV: up, multicast on, and the multicast route (deleted with the link)
  ip -n "$1" link set "$2" multicast on
  ip -n "$1" link set "$2" up
  ip -n "$1" route replace 224.0.0.0/4 dev "$2"
}
link_down() { ip -n "$1" link set "$2" down; }
link_up "$site" "ls$DOMAIN"; link_up "$reg" "lr$DOMAIN"
link_up "$disp" "ld$DOMAIN"; link_up "$reg" "lq$DOMAIN"
# The registrar forwards nothing: the display talks to the registrar only, as a display does.
export RADREG_DDS_TRANSPORT=udp
# A site cut off must keep holding the epochs open, and a cut is no end of the stream: the
# site timeout and the idle flush above the cut plus the time to re-discover.
sed -e "s/^  idle_flush_s: 2/  idle_flush_s: $(( CUT_S + 15 ))/" \
    -e "s/^  estimator: relinearized/  estimator: relinearized\n  site_timeout_s: $(( CUT_S * 3 ))/" \
    "$TOP/tests/fixtures/registrar-relinearized.yaml" >"$WORK/registrar.yaml"
start registrar ip netns exec "$reg" "$BIN/radreg-registrar" --config "$WORK/registrar.yaml" --domain "$DOMAIN"
# The display's log, each line stamped with its arrival (ns): a pipeline in its own session
# (setsid), so that teardown can stop all of it, and with no descriptor of this script open.
setsid bash -c 'ip netns exec "$0" "$1" --domain "$2" --json --every 0 |
  while IFS= read -r line; do echo "$(date +%s%N) $line"; done' \
  "$disp" "$BIN/radreg-monitor" "$DOMAIN" >"$WORK/display.log" 2>"$WORK/display.err" </dev/null &
display_group=$!
sleep 1
RUN_MONITOR="ip netns exec $reg"
start a ip netns exec "$site" "$BIN/radreg-site" --config "$TOP/deploy/config/site-a.yaml" --domain "$DOMAIN" --speed 1 --run 4
start b ip netns exec "$site" "$BIN/radreg-site" --config "$TOP/deploy/config/site-b.yaml" --domain "$DOMAIN" --speed 1 --run 4
accepted() { ip netns exec "$reg" "$BIN/radreg-monitor" --domain "$DOMAIN" --once --json --status --timeout 3 2>/dev/null |
  python3 -c "import json,sys; print(json.load(sys.stdin)['accepted'])" 2>/dev/null || echo -1; }
# Seconds from now until the registrar has accepted more than N plots.
until_accepted_above() {
  local n=$1 t0 a
  t0=$(date +%s%N)
  while :; do
    a=$(accepted)
    [ "$a" -gt "$n" ] && break
    [ $(( ($(date +%s%N) - t0) / 1000000000 )) -lt 90 ] || fail "no plot accepted within 90 s of the link coming back"
    sleep 0.2
  done
  python3 -c "print(f'{($(date +%s%N) - $t0) / 1e9:.1f}')"
}
sleep 5
# 1. The sites' link.
before=$(accepted)
link_down "$site" "ls$DOMAIN"
sleep "$CUT_S"
link_up "$site" "ls$DOMAIN"
echo "sites' link cut for $CUT_S s (accepted before: $before): plots again after $(until_accepted_above "$before") s"
sleep 3
# 2. The registrar's links.
before=$(accepted)
link_down "$reg" "lr$DOMAIN"; link_down "$reg" "lq$DOMAIN"
sleep "$CUT_S"
link_up "$reg" "lr$DOMAIN"; link_up "$reg" "lq$DOMAIN"
echo "registrar's links cut for $CUT_S s (accepted before: $before): plots again after $(until_accepted_above "$before") s"
# 3. The display's link, cut while estimates are published.
link_down "$disp" "ld$DOMAIN"
cut_at=$(date +%s%N)
sleep "$CUT_S"
up_at=$(date +%s%N)
link_up "$disp" "ld$DOMAIN"
wait "$pid_a" || fail "site A: $(cat "$WORK/a.log")"
wait "$pid_b" || fail "site B: $(cat "$WORK/b.log")"
wait_status $(( CUT_S + 40 )) "s['accepted'] == 800 and s['pairs'] == 400" || fail "plots were lost across the cuts"
compare_with_sim "$TOP/deploy/scenarios/zhang2013.yaml" 4 relinearized
# The display: an estimate after its link came back, and at the end the final one.
python3 - "$WORK/display.log" "$up_at" "$WORK/bias.json" <<'PY' || fail "the display did not catch up after its link came back"
import json, sys
rows = [(int(l.split(" ", 1)[0]), json.loads(l.split(" ", 1)[1])) for l in open(sys.argv[1]) if " {" in l]
up = int(sys.argv[2])
final = json.load(open(sys.argv[3]))
after = [(t, r) for t, r in rows if t > up]
assert after, "no estimate after the link came back"
print(f"display's link cut: first estimate {(after[0][0] - up) / 1e9:.1f} s after it came back; "
      f"{len(rows)} estimates in all")
assert after[-1][1]["epoch_index"] == final["epoch_index"], (after[-1][1]["epoch_index"], final["epoch_index"])
PY
echo "ok"
