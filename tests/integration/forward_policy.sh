#!/usr/bin/env bash
# deploy/docker/host-forwarding.sh on a host whose firewall drops forwarded traffic, as one
# where a Docker engine ran with its defaults is left: a "host" network namespace with a bridge,
# br_netfilter on and its own FORWARD policy DROP, and two "containers" (namespaces on veths
# into the bridge). The check says the traffic is dropped (and ping agrees), `allow` lets the
# subnet through without touching the policy, `revoke` takes exactly its rules back; with the
# policy ACCEPT the check passes.
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
if [ "$(id -u)" -ne 0 ] || ! command -v ip >/dev/null || ! command -v iptables >/dev/null ||
  ! command -v ping >/dev/null; then
  echo "SKIP: needs root, iproute2, iptables and ping"
  exit 77
fi
fw=$TOP/deploy/docker/host-forwarding.sh
host=rr-fwh-$DOMAIN c1=rr-fw1-$DOMAIN c2=rr-fw2-$DOMAIN
subnet=198.51.100.240/29 tag=radreg-forward-test-$DOMAIN
teardown() {
  cleanup
  for n in "$host" "$c1" "$c2"; do ip netns del "$n" 2>/dev/null || true; done
}
trap teardown EXIT
for n in "$host" "$c1" "$c2"; do ip netns add "$n" && ip -n "$n" link set lo up; done
ip -n "$host" link add br0 type bridge
ip -n "$host" link set br0 up
i=1
for c in "$c1" "$c2"; do
  ip link add "fw$i-$DOMAIN" type veth peer name "fh$i-$DOMAIN"
  ip link set "fw$i-$DOMAIN" netns "$c"
  ip link set "fh$i-$DOMAIN" netns "$host"
  ip -n "$host" link set "fh$i-$DOMAIN" master br0 up
  ip -n "$c" addr add "198.51.100.24$i/29" dev "fw$i-$DOMAIN"
  ip -n "$c" link set "fw$i-$DOMAIN" up
  i=$((i + 1))
done
in_host() { ip netns exec "$host" "$@"; }
reaches() { ip netns exec "$c1" ping -c 1 -W 1 198.51.100.242 >/dev/null 2>&1; }

in_host sysctl -qw net.bridge.bridge-nf-call-iptables=1 ||
  { echo "SKIP: br_netfilter is not loaded (no net.bridge.bridge-nf-call-iptables)"; exit 77; }
in_host iptables -P FORWARD ACCEPT
reaches || fail "the two namespaces do not reach each other even with FORWARD ACCEPT"
in_host "$fw" check || fail "check: forwarded traffic passes, but the check says it is dropped"

in_host iptables -P FORWARD DROP
reaches && fail "FORWARD DROP with br_netfilter: ping went through, the setup is not what a Docker host is left with"
code=0
in_host "$fw" check 2>"$WORK/check.txt" || code=$?
[ "$code" = 3 ] || fail "check exited $code on a host that drops forwarded traffic"
grep -q "FORWARD policy is DROP" "$WORK/check.txt" && grep -q "host-forwarding.sh allow" "$WORK/check.txt" ||
  fail "check does not say what holds and what to do: $(cat "$WORK/check.txt")"
before=$(in_host iptables -S FORWARD | wc -l)

in_host "$fw" allow "$subnet" "$tag" || fail "allow failed"
in_host "$fw" allow "$subnet" "$tag" || fail "allow a second time failed"
reaches || fail "allow: ping still dropped"
[ "$(in_host iptables -S FORWARD | awk '$1 == "-P" {print $3}')" = DROP ] || fail "allow changed the policy"
[ "$(in_host iptables -S FORWARD | grep -c -- "$tag")" = 2 ] || fail "allow twice did not leave exactly 2 rules: $(in_host iptables -S FORWARD)"

in_host "$fw" revoke "$subnet" "$tag" || fail "revoke failed"
reaches && fail "revoke: ping still goes through"
[ "$(in_host iptables -S FORWARD | wc -l)" = "$before" ] || fail "revoke left rules behind: $(in_host iptables -S FORWARD)"
echo "ok: check says dropped (exit 3) and why; allow passes $subnet with the policy DROP; revoke leaves FORWARD as it was"
