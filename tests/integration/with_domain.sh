#!/usr/bin/env bash
# Runs a command with DDS domains no other test run holds, written where it says @DOMAIN@,
# @DOMAIN2@, @DOMAIN3@ and @DOMAIN4@ (only as many are claimed as the command names).
#   with_domain.sh WORK CMD ARGS...
WORK=$1
shift
mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
domains=("$DOMAIN")
for n in 2 3 4; do
  if [[ "$*" == *@DOMAIN$n@* ]]; then claim_domain; domains+=("$DOMAIN"); fi
done
args=()
for a in "$@"; do
  for n in 4 3 2; do a=${a//@DOMAIN$n@/${domains[$((n - 1))]:-}}; done
  args+=("${a//@DOMAIN@/${domains[0]}}")
done
trap - EXIT
exec "${args[@]}"
