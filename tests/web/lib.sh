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
