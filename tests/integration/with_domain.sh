#!/usr/bin/env bash
# Runs a command with two DDS domains no other test run holds, written where it says @DOMAIN@
# and @DOMAIN2@.
#   with_domain.sh WORK CMD ARGS...
WORK=$1
shift
mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
first=$DOMAIN
claim_domain
args=()
for a in "$@"; do a=${a//@DOMAIN2@/$DOMAIN}; args+=("${a//@DOMAIN@/$first}"); done
trap - EXIT
exec "${args[@]}"
