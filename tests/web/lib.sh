# Sourced by the tests that drive radreg-web's page in headless Chromium (after
# tests/integration/lib.sh, for fail). use_puppeteer NODE_DIR: puppeteer-core from npm, installed
# once into NODE_DIR, and page_test.mjs copied there so that its import finds it.
use_puppeteer() {
  local dir=$1
  command -v chromium >/dev/null || fail "chromium is not installed (deploy/install-deps.sh)"
  if [ ! -d "$dir/node_modules/puppeteer-core" ]; then
    mkdir -p "$dir"
    npm install --prefix "$dir" --no-audit --no-fund --loglevel=error puppeteer-core@24.43.1 >&2 ||
      fail "npm could not install puppeteer-core"
  fi
  export NODE_PATH=$dir/node_modules
  cp "$TOP/tests/web/page_test.mjs" "$dir/page_test.mjs"
}

# The topology the page tests watch: a registrar and the paper's sites A and B at 2x real time.
start_demo_topology() {
  start registrar "$BIN/radreg-registrar" --config "$TOP/tests/fixtures/registrar-relinearized.yaml" --domain "$DOMAIN"
  start a "$BIN/radreg-site" --config "$TOP/deploy/config/site-a.yaml" --domain "$DOMAIN" --speed 2 --run 1
  start b "$BIN/radreg-site" --config "$TOP/deploy/config/site-b.yaml" --domain "$DOMAIN" --speed 2 --run 1
}
# Until both sites ended and the registrar took their 800 plots; its idle flush closes the last
# epochs, then nothing changes.
wait_demo_topology() {
  local s pid
  for s in a b; do
    pid=pid_$s
    wait "${!pid}" || fail "site $s: $(tail -5 "$WORK/$s.log")"
  done
  wait_status 30 "s['accepted'] == 800 and s['epochs_closed'] >= 100" || fail "the registrar did not take every plot"
  sleep 4
}
