#!/usr/bin/env bash
# A bad config or command line: the exit code (3 config, 2 usage) and a message naming the
# file, the line, the key path and the value.
#   config_errors.sh BIN TOP WORK CASE
BIN=$1 TOP=$2 WORK=$3 CASE=$4
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
bad=$TOP/tests/fixtures/bad
case $CASE in
  registrar-epoch)
    want=3 cmd=("$BIN/radreg-registrar" --config "$bad/registrar-epoch.yaml")
    expected='registrar-epoch.yaml:4: engine.epoch_s: value "-1" must be in [0.001, 3600] s' ;;
  registrar-tolerance)
    want=3 cmd=("$BIN/radreg-registrar" --config "$bad/registrar-tolerance.yaml")
    expected='registrar-tolerance.yaml:4: engine.pairing_tolerance_s: value "0.5" must be at least 0 and less than the epoch (0.5 s)' ;;
  registrar-workers)
    want=3 cmd=("$BIN/radreg-registrar" --config "$bad/registrar-workers.yaml")
    expected='registrar-workers.yaml:3: engine.workers: value "300" must be in [0, 256]' ;;
  registrar-qos)
    want=3 cmd=("$BIN/radreg-registrar" --config "$bad/registrar-qos.yaml")
    expected='registrar-qos.yaml:3: dds.qos_profiles: file "/nonexistent/qos.xml" does not exist' ;;
  site-speed)
    want=3 cmd=("$BIN/radreg-site" --config "$bad/site-speed.yaml")
    expected='site-speed.yaml:6: site.speed: speed must be "max" or a positive number, got "fast"' ;;
  site-descriptor)
    want=3 cmd=("$BIN/radreg-site" --config "$bad/site-descriptor.yaml")
    expected='site-descriptor.yaml:6: site.descriptor.sigma_range_m: value "-400" must be a positive number' ;;
  site-speed-flag)
    want=2 cmd=("$BIN/radreg-site" --config "$TOP/deploy/config/site-a.yaml" --speed fast)
    expected='--speed: speed must be "max" or a positive number, got "fast"' ;;
  monitor-key)
    want=3 cmd=("$BIN/radreg-monitor" --config "$bad/monitor-key.yaml" --once)
    expected="monitor-key.yaml:3: dds.domian: unknown key 'domian'" ;;
  usage)
    want=2 cmd=("$BIN/radreg-registrar" --config "$TOP/tests/fixtures/registrar-relinearized.yaml" --no-such-flag)
    expected='--no-such-flag' ;;
  *) fail "unknown case $CASE" ;;
esac
code=0
"${cmd[@]}" >"$WORK/out.log" 2>&1 || code=$?
[ $code -eq $want ] || fail "$CASE: exit $code, want $want: $(cat "$WORK/out.log")"
grep -qF -- "$expected" "$WORK/out.log" || fail "$CASE: message lacks '$expected': $(cat "$WORK/out.log")"
echo "$CASE: exit $code: $(grep -F -- "$expected" "$WORK/out.log" | head -1)"
