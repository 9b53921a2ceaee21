#!/usr/bin/env bash
# The docker-compose topology without Docker: the registrar and the monitor in one network
# namespace, the two sites in another, joined by a veth pair (198.51.100.0/24), UDP only, as
# between containers. The estimate equals radreg-sim's and every plot arrives.
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
if [ "$(id -u)" -ne 0 ] || ! command -v ip >/dev/null; then
  echo "SKIP: network namespaces need root and iproute2"
  exit 77
fi
reg=rr-reg-$DOMAIN site=rr-site-$DOMAIN
teardown() {
  cleanup
  ip netns del "$reg" 2>/dev/null || true
  ip netns del "$site" 2>/dev/null || true
}
trap teardown EXIT
ip netns add "$reg"
ip netns add "$site"
ip link add "vr$DOMAIN" type veth peer name "vs$DOMAIN"
ip link set "vr$DOMAIN" netns "$reg"
ip link set "vs$DOMAIN" netns "$site"
ip -n "$reg" addr add 198.51.100.1/24 dev "vr$DOMAIN"
ip -n "$site" addr add 198.51.100.2/24 dev "vs$DOMAIN"
for ns in "$reg:vr$DOMAIN" "$site:vs$DOMAIN"; do
  n=${ns%%:*} dev=${ns##*:}
  ip -n "$n" link set lo up
  ip -n "$n" link set "$dev" multicast on
  ip -n "$n" link set "$dev" up
  ip -n "$n" route add 224.0.0.0/4 dev "$dev"
done
export RADREG_DDS_TRANSPORT=udp
start registrar ip netns exec "$reg" "$BIN/radreg-registrar" --config "$TOP/deploy/config/registrar.yaml" --domain "$DOMAIN"
sleep 1
ip netns exec "$site" "$BIN/radreg-site" --config "$TOP/deploy/config/site-a.yaml" --domain "$DOMAIN" --speed max --run 5 >"$WORK/a.log" 2>&1 &
a=$!
ip netns exec "$site" "$BIN/radreg-site" --config "$TOP/deploy/config/site-b.yaml" --domain "$DOMAIN" --speed max --run 5 >"$WORK/b.log" 2>&1 || fail "site B: $(cat "$WORK/b.log")"
wait $a || fail "site A: $(cat "$WORK/a.log")"
# The monitor and status queries run in the registrar's namespace.
RUN_MONITOR="ip netns exec $reg"
wait_status 20 "s['accepted'] == 800 and s['pairs'] == 400" ||
  fail "not every plot arrived across the namespaces"
compare_with_sim "$TOP/deploy/scenarios/zhang2013.yaml" 5 relinearized
echo "ok"
