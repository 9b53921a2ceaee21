// radreg-web in a real browser (Debian's Chromium, headless, driven by puppeteer-core).
//   node page_test.mjs live   URL OUT_DIR   the page loads without a console error, shows every
//                                           site of /api/bias, follows 5 new estimates each
//                                           within 2 s, and a screenshot is written
//   node page_test.mjs final  URL OUT_DIR   the values shown are /api/bias's, to the bit
//   node page_test.mjs nodata URL OUT_DIR   with the registrar stopped, "no data for N s"
//   node page_test.mjs changes URL OUT_DIR SITE  SITE's row clicked: its charts mark each bias
//                                           change /api/history lists for it, a triangle at
//                                           the detection and a circle at the onset
// Prints one JSON line of what it measured; exits 1 with the reason on a failure.
// With RADREG_TOKEN the page and the API are asked with that token (HTTP Basic for the browser,
// which its login prompt would send; Bearer for the API); with RADREG_CERT_SPKI (base64 of the
// SHA-256 of the server's public key) the browser trusts that one self-signed certificate and
// no other (NODE_EXTRA_CA_CERTS makes node trust it for the API calls).
import fs from "node:fs";
import path from "node:path";
import puppeteer from "puppeteer-core";

const [mode, url, out, site] = process.argv.slice(2);
const fail = (why) => { console.error(`FAIL: ${why}`); process.exit(1); };
const token = process.env.RADREG_TOKEN || "";
const headers = token ? { Authorization: `Bearer ${token}` } : {};
const api = async (p) => (await fetch(url + p, { cache: "no-store", headers })).json();
const spki = process.env.RADREG_CERT_SPKI || "";

const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--no-first-run",
         ...(spki ? [`--ignore-certificate-errors-spki-list=${spki}`] : [])],
});
const errors = [];
try {
  const page = await browser.newPage();
  if (token) await page.authenticate({ username: "radreg", password: token });
  await page.setViewport({ width: 1400, height: 1000 });
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("requestfailed", (r) => {
    // The live stream is cut when the page closes; anything else is a fault.
    if (!r.url().endsWith("/api/events")) errors.push(`request failed: ${r.url()}`);
  });
  await page.goto(url + "/", { waitUntil: "load", timeout: 20000 });
  const result = { mode };

  if (mode === "live") {
    await page.waitForFunction(() => window.radreg && window.radreg.publication !== null, { timeout: 30000 });
    const bias = await api("/api/bias");
    for (const s of bias.sites) {
      await page.waitForSelector(`#site-${s.site_id}-range`, { timeout: 5000 });
    }
    result.sites = bias.sites.map((s) => s.site_id);
    // Each new estimate: from the moment radreg-web received it to the moment the page shows it.
    const delays = [];
    let last = bias.publication;
    while (delays.length < 5) {
      const deadline = Date.now() + 20000;
      let overview, now;
      for (;;) {
        const b = await api("/api/bias");
        if (b.publication > last) {
          overview = await api("/api/overview");
          now = b.publication;
          break;
        }
        if (Date.now() > deadline) fail(`no new estimate within 20 s after publication ${last}`);
        await new Promise((r) => setTimeout(r, 50));
      }
      await page.waitForFunction((p) => window.radreg.publication >= p, { timeout: 2000 }, now)
        .catch(() => fail(`publication ${now} not on the page within 2 s`));
      const shownAt = await page.evaluate(() => window.radreg.renderedAt);
      delays.push(Math.max(0, shownAt - overview.bias_received_ns / 1e6));
      last = now;
    }
    result.update_delays_ms = delays.map((d) => Math.round(d));
    if (Math.max(...delays) > 2000) fail(`an update took ${Math.max(...delays)} ms`);
    await new Promise((r) => setTimeout(r, 1000));  // the charts drawn
    await page.screenshot({ path: path.join(out, "radreg-web.png") });
    result.screenshot = path.join(out, "radreg-web.png");
  } else if (mode === "final") {
    await page.waitForFunction(() => window.radreg.publication !== null, { timeout: 10000 });
    const bias = await api("/api/bias");
    await page.waitForFunction((p) => window.radreg.publication === p, { timeout: 5000 }, bias.publication)
      .catch(() => fail("the page does not show the latest publication"));
    let compared = 0;
    for (const s of bias.sites) {
      for (const [key, field] of [["range", "range_m"], ["azimuth", "azimuth_rad"], ["elevation", "elevation_rad"]]) {
        const shown = await page.$eval(`#site-${s.site_id}-${key}`, (el) => el.dataset.value);
        if (Number(shown) !== s[field]) fail(`site ${s.site_id} ${field}: page ${shown}, /api/bias ${s[field]}`);
        compared++;
      }
    }
    result.values_compared = compared;
    // The map: every target of the run placed, those with co-observations drawn as used.
    await page.waitForFunction(() => window.radreg.targetsShown > 0 && window.radreg.targetsUsed > 0,
                               { timeout: 8000 })
      .catch(() => fail("the map shows no target used"));
    result.targets_on_map = await page.evaluate(() => [window.radreg.targetsShown, window.radreg.targetsUsed]);
    result.publication = bias.publication;
    fs.writeFileSync(path.join(out, "page-bias.json"), JSON.stringify(bias));
  } else if (mode === "nodata") {
    await page.waitForFunction(() => /^no data for \d+ s$/.test(document.getElementById("state").textContent),
                               { timeout: 15000 })
      .catch(() => fail("the page never said \"no data for N s\""));
    result.state = await page.$eval("#state", (el) => el.textContent);
    await page.screenshot({ path: path.join(out, "radreg-web-nodata.png") });
  } else if (mode === "changes") {
    const history = await api(`/api/history?site=${site}`);
    const changes = history.changes.filter((c) => c.kind === "bias change" && c.site_id === site);
    if (changes.length === 0) fail(`/api/history lists no bias change of site ${site}`);
    await page.waitForSelector(`#site-${site}`, { timeout: 10000 });
    await page.click(`#site-${site}`);
    await page.waitForFunction((n) => window.radreg.changesShown === n && window.radreg.changeMarks &&
                                      window.radreg.changeMarks[0] === n && window.radreg.changeMarks[1] === n,
                               { timeout: 10000 }, changes.length)
      .catch(async () => fail(`site ${site}: ${changes.length} changes listed, the charts show ` +
                              JSON.stringify(await page.evaluate(() => [window.radreg.changesShown,
                                                                         window.radreg.changeMarks]))));
    result.site = site;
    result.changes = changes.length;
    result.marks = await page.evaluate(() => window.radreg.changeMarks);
    await new Promise((r) => setTimeout(r, 500));  // the charts drawn
    await page.screenshot({ path: path.join(out, "radreg-web-changes.png") });
    result.screenshot = path.join(out, "radreg-web-changes.png");
  } else {
    fail(`unknown mode ${mode}`);
  }
  if (errors.length > 0) fail(`console errors: ${errors.join(" | ")}`);
  result.console_errors = 0;
  console.log(JSON.stringify(result));
} finally {
  await browser.close();
}
