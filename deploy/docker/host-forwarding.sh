#!/usr/bin/env bash
# Whether this host forwards the traffic of containers on a Docker bridge, and a rule that lets
# one network's traffic through when it does not.
#
# A Docker engine started with its defaults (--iptables=true) sets the FORWARD policy to DROP
# and loads br_netfilter (net.bridge.bridge-nf-call-iptables = 1); both outlive the engine. An
# engine started without touching the firewall (deploy/docker/start-dockerd.sh:
# --iptables=false) then has containers whose packets, even between two containers on one
# bridge, are dropped by the host's FORWARD chain: discovery never happens.
#
#   host-forwarding.sh check             exit 0 if forwarded traffic passes, 3 if it is dropped
#                                        (what holds, and what to do, on stderr)
#   host-forwarding.sh allow SUBNET TAG  insert ACCEPT rules for SUBNET (source or destination:
#                                        multicast discovery leaves the subnet) at the top of
#                                        FORWARD, marked with the comment TAG; the policy stays
#   host-forwarding.sh revoke SUBNET TAG remove exactly those rules
# Works in the network namespace it runs in (the test's own, tests/integration/forward_policy.sh).
set -euo pipefail

sysctl_file=/proc/sys/net/bridge/bridge-nf-call-iptables

# The iptables front ends whose FORWARD chain can hold the policy: the nft one and the legacy
# one are separate tables, and Docker uses whichever iptables points to.
front_ends() {
  command -v iptables-nft >/dev/null 2>&1 && iptables-nft -S FORWARD >/dev/null 2>&1 && echo iptables-nft
  # The legacy tables only where they exist: asking would create them.
  if command -v iptables-legacy >/dev/null 2>&1 && grep -qx filter /proc/net/ip_tables_names 2>/dev/null; then
    echo iptables-legacy
  fi
  return 0
}

policy() {  # policy FRONT_END: ACCEPT or DROP
  "$1" -S FORWARD 2>/dev/null | awk '$1 == "-P" && $2 == "FORWARD" {print $3}'
}

check() {
  local bridged=0 dropped=() t
  [ -r "$sysctl_file" ] && [ "$(cat "$sysctl_file")" = 1 ] && bridged=1
  for t in $(front_ends); do
    [ "$(policy "$t")" = DROP ] && dropped+=("$t")
  done
  if [ "$bridged" -eq 1 ] && [ ${#dropped[@]} -gt 0 ]; then
    cat >&2 <<EOF
host-forwarding: this host drops the traffic of containers on a Docker bridge:
  net.bridge.bridge-nf-call-iptables = 1 (br_netfilter: bridged packets go through iptables)
  and the FORWARD policy is DROP in ${dropped[*]} (left by a Docker engine that ran with
  its default --iptables=true). An engine started with --iptables=false adds no rule for its
  bridges, so containers never hear each other.
What to do, one of:
  - let the network's traffic through: deploy/docker/host-forwarding.sh allow SUBNET TAG
    (an ACCEPT rule for that subnet only; 'revoke SUBNET TAG' removes it);
  - run the engine with its own firewall rules (dockerd's default --iptables=true);
  - if nothing on this host needs it: iptables -P FORWARD ACCEPT, or
    sysctl net.bridge.bridge-nf-call-iptables=0.
EOF
    return 3
  fi
  return 0
}

rules() {  # rules SUBNET TAG: the rule specifications, one per line
  printf '%s\n' "-s $1 -m comment --comment $2 -j ACCEPT" "-d $1 -m comment --comment $2 -j ACCEPT"
}

allow() {
  local t spec
  [ $# -eq 2 ] || { echo "host-forwarding: allow SUBNET TAG" >&2; return 2; }
  for t in $(front_ends); do
    [ "$(policy "$t")" = DROP ] || continue
    while read -r spec; do
      # shellcheck disable=SC2086 # the specification is words
      "$t" -C FORWARD $spec 2>/dev/null || "$t" -I FORWARD 1 $spec
    done < <(rules "$1" "$2")
    echo "host-forwarding: $t FORWARD accepts $1 (rules tagged $2)" >&2
  done
}

revoke() {
  local t spec
  [ $# -eq 2 ] || { echo "host-forwarding: revoke SUBNET TAG" >&2; return 2; }
  for t in $(front_ends); do
    while read -r spec; do
      # shellcheck disable=SC2086
      while "$t" -C FORWARD $spec 2>/dev/null; do "$t" -D FORWARD $spec; done
    done < <(rules "$1" "$2")
  done
}

case ${1:-} in
  check) check ;;
  allow) shift; allow "$@" ;;
  revoke) shift; revoke "$@" ;;
  *) sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2 ;;
esac
