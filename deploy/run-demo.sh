#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the distributed service on the
# paper's scenario: a registrar, sites A and B publishing Monte Carlo run 0 at 3.5x real time
# (100 s of radar data in about 30 s), and a monitor showing the fused bias converging. Ends with
# the estimate +- sd against the scenario's true bias, stops everything it started, exits 0.
# While it runs, the web view (radreg-web) is at http://127.0.0.1:8080/.
#   RADREG_DOMAIN=N   DDS domain to use (default 42)
#   RADREG_WEB=A:P    the web view's address (default 127.0.0.1:8080; "off": none)
#   --secure          the same with DDS-Security: a demo PKI is made under build/demo/pki by
#                     deploy/security/make-pki.sh, every process gets its own identity
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
secure=0
for arg in "$@"; do
  case $arg in
    --secure) secure=1 ;;
    -h|--help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "run-demo.sh: unknown argument $arg (--secure or nothing)" >&2; exit 2 ;;
  esac
done
bash deploy/install-deps.sh demo
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target radreg-registrar radreg-site radreg-monitor \
  radreg-web

bin=build/release/bin
domain=${RADREG_DOMAIN:-42}
logs=build/demo/logs
mkdir -p "$logs"
registrar_cfg=deploy/config/registrar.yaml site_a_cfg=deploy/config/site-a.yaml
site_b_cfg=deploy/config/site-b.yaml monitor_opts=()
if [ $secure -eq 1 ]; then
  pki=$top/build/demo/pki cfg=$top/build/demo/config
  echo "==> DDS-Security: identities in $pki (deploy/security/make-pki.sh)"
  bash deploy/security/make-pki.sh "$pki" registrar:registrar site:A site:B display:display |
    sed 's/^/    /'
  mkdir -p "$cfg"
  # Each config as shipped, with a dds.security section for its process's identity (paths
  # in the configs are relative to them, so the derived ones name the scenario absolutely).
  secure_config() {  # secure_config IN OUT IDENTITY
    sed -e "s|^  scenario: \.\./|  scenario: $top/deploy/|" \
        -e "/^dds:/a\\  security: {identity_ca: $pki/identity_ca.pem, certificate: $pki/$3/cert.pem, private_key: $pki/$3/key.pem, permissions_ca: $pki/permissions_ca.pem, governance: $pki/governance.p7s, permissions: $pki/$3/permissions.p7s, identity_crl: $pki/identity_crl.pem}" \
        "$1" >"$2"
    grep -q "^  security: " "$2" || { echo "run-demo.sh: could not derive $2" >&2; exit 1; }
  }
  secure_config deploy/config/registrar.yaml "$cfg/registrar.yaml" registrar
  secure_config deploy/config/site-a.yaml "$cfg/site-a.yaml" A
  secure_config deploy/config/site-b.yaml "$cfg/site-b.yaml" B
  printf 'dds:\n  domain: 0\n' >"$cfg/display.yaml.in"
  secure_config "$cfg/display.yaml.in" "$cfg/display.yaml" display
  registrar_cfg=$cfg/registrar.yaml site_a_cfg=$cfg/site-a.yaml site_b_cfg=$cfg/site-b.yaml
  monitor_opts=(--config "$cfg/display.yaml")
fi
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -INT "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT

echo "==> registrar, sites A and B, monitor on DDS domain $domain$([ $secure -eq 1 ] && echo ", DDS-Security") (logs in $logs)"
$bin/radreg-registrar --config "$registrar_cfg" --domain "$domain" >"$logs/registrar.log" 2>&1 &
pids+=($!)
web=${RADREG_WEB:-127.0.0.1:8080}
if [ "$web" != off ]; then
  $bin/radreg-web "${monitor_opts[@]}" --domain "$domain" --listen "$web" >"$logs/web.log" 2>&1 &
  web_pid=$!
  pids+=($web_pid)
  sleep 0.5
  if kill -0 "$web_pid" 2>/dev/null; then
    echo "==> web view: http://$web/ (until the demo ends)"
  else
    echo "==> no web view: $(tail -1 "$logs/web.log") (RADREG_WEB=ADDRESS:PORT chooses another)"
  fi
fi
$bin/radreg-monitor "${monitor_opts[@]}" --domain "$domain" --every 5 &
pids+=($!)
monitor_pid=$!
$bin/radreg-site --config "$site_a_cfg" --domain "$domain" --speed 3.5 >"$logs/site-a.log" 2>&1 &
site_a=$!
$bin/radreg-site --config "$site_b_cfg" --domain "$domain" --speed 3.5 >"$logs/site-b.log" 2>&1 &
site_b=$!
status=0
wait "$site_a" || { echo "site A failed:"; cat "$logs/site-a.log"; status=1; }
wait "$site_b" || { echo "site B failed:"; cat "$logs/site-b.log"; status=1; }
# The registrar closes the last epoch once no plot came for idle_flush_s (2 s).
sleep 3
kill -INT "$monitor_pid" 2>/dev/null || true
wait "$monitor_pid" 2>/dev/null || true
echo
$bin/radreg-monitor "${monitor_opts[@]}" --domain "$domain" --once --timeout 10 --truth deploy/scenarios/zhang2013.yaml || status=1
[ $status -eq 0 ] || { echo "registrar log:"; cat "$logs/registrar.log"; }
exit $status
