// radreg-web's page: the latest estimate, its history and the registrars' health, from the
// JSON API; "update" events on /api/events say when to read again. Wall-clock times are UTC;
// an epoch's time is event time, the radars' clock, shown as UTC only when it is a date.
"use strict";

const state = { bias: null, history: [], overview: null, fetchedAt: 0, selected: null,
                charts: {}, map: null, mapLayers: null, mapSites: "" };
window.radreg = { epoch: null, publication: null, renderedAt: 0, noData: false,
                  targetsShown: 0, targetsUsed: 0 };

const mrad = (rad) => rad * 1000;
const utc = (ns) => new Date(ns / 1e6).toISOString().replace("T", " ").replace(/\.\d+Z$/, "Z");
// Event time: a simulation or replay counts from 0, a live radar stamps UTC. Before 2000 it is
// no date: seconds since the run's start.
const kYear2000Ns = 946684800e9;
const isDate = (ns) => ns >= kYear2000Ns;
const eventTime = (ns) => isDate(ns) ? utc(ns) : `t = ${(ns / 1e9).toFixed(1)} s`;
const eventTick = (ns) => isDate(ns) ? utc(ns).slice(11, 19) : (ns / 1e9).toFixed(0);
const fmt = (v, digits) => Number.isFinite(v) ? v.toFixed(digits) : "–";

async function getJson(path) {
  const r = await fetch(path, { cache: "no-store" });
  if (r.status === 404 && path === "/api/bias") return null;
  if (!r.ok) throw new Error(`${path}: HTTP ${r.status}`);
  return r.json();
}

async function refresh() {
  try {
    const overview = await getJson("/api/overview");
    // Before the first estimate /api/bias answers 404, which a browser logs as an error.
    const [bias, history, targets] = await Promise.all(
      [overview.bias_received_ns === null ? null : getJson("/api/bias"), getJson("/api/history"),
       getJson("/api/targets")]);
    state.targets = targets;
    state.overview = overview;
    state.bias = bias;
    state.history = history.estimates;
    state.changes = history.changes;
    state.fetchedAt = Date.now();
    render();
  } catch (e) {
    // The service itself is gone: say so instead of showing stale values as live.
    setState("nodata", `radreg-web unreachable (${e.message})`);
  }
}

function setState(cls, text) {
  const el = document.getElementById("state");
  el.className = "state " + cls;
  el.textContent = text;
}

// Seconds since the last estimate came, on the server's clock.
function dataAge() {
  const o = state.overview;
  if (!o || o.bias_received_ns === null) return null;
  return (o.now_ns - o.bias_received_ns) / 1e9 + (Date.now() - state.fetchedAt) / 1000;
}

function renderState() {
  const age = dataAge();
  const limit = state.overview ? state.overview.no_data_after_s : 5;
  if (age === null) {
    setState("waiting", "waiting for the first estimate");
    window.radreg.noData = true;
  } else if (age > limit) {
    setState("nodata", `no data for ${Math.floor(age)} s`);
    window.radreg.noData = true;
  } else {
    setState("ok", "live");
    window.radreg.noData = false;
  }
  document.getElementById("clock").textContent = utc(Date.now() * 1e6);
}

function observable(site) {
  return site.information_ratio >= 1;
}

function renderSites() {
  const tbody = document.querySelector("#sites tbody");
  const b = state.bias;
  if (!b) return;
  if (state.selected === null && b.sites.length > 0) state.selected = b.sites[0].site_id;
  const rows = b.sites.map((s) => {
    const id = s.site_id;
    return `<tr id="site-${id}" data-site="${id}" class="${id === state.selected ? "selected" : ""}">
      <td>${id}</td>
      <td id="site-${id}-range" data-value="${s.range_m}">${fmt(s.range_m, 1)} ± ${fmt(s.sd_range_m, 1)}</td>
      <td id="site-${id}-azimuth" data-value="${s.azimuth_rad}">${fmt(mrad(s.azimuth_rad), 3)} ± ${fmt(mrad(s.sd_azimuth_rad), 3)}</td>
      <td id="site-${id}-elevation" data-value="${s.elevation_rad}">${fmt(mrad(s.elevation_rad), 3)} ± ${fmt(mrad(s.sd_elevation_rad), 3)}</td>
      <td class="${observable(s) ? "yes" : "no"}">${observable(s) ? "yes" : "weak"} (${fmt(s.information_ratio, 1)})</td></tr>`;
  });
  tbody.innerHTML = rows.join("");
  for (const tr of tbody.querySelectorAll("tr")) {
    tr.addEventListener("click", () => { state.selected = tr.dataset.site; render(); });
  }
  document.getElementById("converged").textContent =
    `${b.converged ? "Converged" : "Not converged yet"}: epoch ${b.epoch_index} (event time ${eventTime(b.stamp_ns)} at its end), ` +
    `${b.targets_used} targets, ${b.pairs_used} co-observations, estimator ${b.estimator}.`;
  document.getElementById("epoch").textContent = `epoch ${b.epoch_index} · publication ${b.publication} · ${b.registrar_id}`;
  window.radreg.epoch = b.epoch_index;
  window.radreg.publication = b.publication;
}

const components = [
  { key: "range", field: "range_m", sd: "sd_range_m", scale: 1, unit: "m" },
  { key: "azimuth", field: "azimuth_rad", sd: "sd_azimuth_rad", scale: 1000, unit: "mrad" },
  { key: "elevation", field: "elevation_rad", sd: "sd_elevation_rad", scale: 1000, unit: "mrad" },
];

function makeChart(c) {
  // Readable on a control-room screen: Chart.js's 12 px default is too small.
  Chart.defaults.font.size = 14;
  const ctx = document.getElementById("chart-" + c.key);
  return new Chart(ctx, {
    type: "line",
    data: { labels: [], datasets: [
      { label: "+2 sd", data: [], borderWidth: 0, pointRadius: 0, fill: "+2", backgroundColor: "#2563eb22" },
      { label: `${c.key} (${c.unit})`, data: [], borderColor: "#2563eb", borderWidth: 1.5, pointRadius: 0, fill: false },
      { label: "-2 sd", data: [], borderWidth: 0, pointRadius: 0, fill: false },
      // The bias changes of the site: a triangle at the epoch that detected each, a circle at
      // its onset (radreg/status's recent_bias_changes).
      { label: "bias change", data: [], showLine: false, borderColor: "#b42318", backgroundColor: "#b42318",
        pointStyle: "triangle", pointRadius: 8 },
      { label: "onset", data: [], showLine: false, borderColor: "#b42318", backgroundColor: "#ffffff",
        pointStyle: "circle", pointRadius: 5 },
    ] },
    options: { animation: false, responsive: true, maintainAspectRatio: false,
               plugins: { legend: { display: false }, title: { display: true, text: `${c.key} bias (${c.unit}), ± 2 sd` } },
               scales: { x: { ticks: { maxTicksLimit: 6 }, title: { display: true, text: "event time" } },
                         y: { title: { display: true, text: c.unit } } } },
  });
}

function renderCharts() {
  if (typeof Chart === "undefined") return;
  document.getElementById("chart-site").textContent = state.selected ? `site ${state.selected}` : "no site";
  for (const c of components) {
    if (!state.charts[c.key]) state.charts[c.key] = makeChart(c);
    const chart = state.charts[c.key];
    const labels = [], hi = [], mid = [], lo = [], stamps = [];
    for (const e of state.history) {
      const s = e.sites.find((x) => x.site_id === state.selected);
      if (!s) continue;
      labels.push(eventTick(e.stamp_ns));
      stamps.push(e.stamp_ns);
      state.eventIsDate = isDate(e.stamp_ns);
      const v = s[c.field] * c.scale, sd = s[c.sd] * c.scale;
      hi.push(v + 2 * sd); mid.push(v); lo.push(v - 2 * sd);
    }
    // Each change of the selected site at the first estimate at or after its time.
    const detected = stamps.map(() => null), onsets = stamps.map(() => null);
    const mark = (series, ns) => {
      const i = stamps.findIndex((t) => t >= ns);
      if (i >= 0) series[i] = mid[i];
    };
    window.radreg.changesShown = 0;
    for (const ch of state.changes || []) {
      if (ch.kind !== "bias change" || ch.site_id !== state.selected) continue;
      mark(detected, ch.detected_stamp_ns);
      mark(onsets, ch.onset_stamp_ns);
      window.radreg.changesShown++;
    }
    chart.data.datasets[3].data = detected;
    chart.data.datasets[4].data = onsets;
    // For the browser test: the marks drawn on this chart (detections, onsets).
    window.radreg.changeMarks = [detected.filter((v) => v !== null).length,
                                 onsets.filter((v) => v !== null).length];
    chart.options.scales.x.title.text = state.eventIsDate ? "event time (UTC)" : "event time (s from the start)";
    chart.data.labels = labels;
    chart.data.datasets[0].data = hi;
    chart.data.datasets[1].data = mid;
    chart.data.datasets[2].data = lo;
    chart.update("none");
  }
}

function renderMap() {
  if (typeof L === "undefined" || !state.overview) return;
  const sites = state.overview.sites;
  const key = JSON.stringify(sites.map((s) => [s.site_id, s.lat_deg, s.lon_deg]));
  if (!state.map) {
    // No tiles: operational networks have no internet. The sites and their coverage only.
    state.map = L.map("map", { attributionControl: false, zoomSnap: 0.25 });
    state.mapLayers = L.layerGroup().addTo(state.map);
    state.map.setView([0, 0], 2);
  }
  // The targets: where their latest plot put them; filled when their co-observations are used.
  if (!state.targetLayer) state.targetLayer = L.layerGroup().addTo(state.map);
  state.targetLayer.clearLayers();
  let used = 0;
  for (const t of state.targets || []) {
    if (t.used) used++;
    L.circleMarker([t.lat_deg, t.lon_deg], { radius: 3, weight: 1, color: t.used ? "#1d4ed8" : "#6b7280",
                                             fillOpacity: t.used ? 0.9 : 0 })
      .bindTooltip(`target ${t.target_id} (seen by ${t.site_id} ${t.age_s.toFixed(0)} s ago)${t.used ? ", used" : ""}`)
      .addTo(state.targetLayer);
  }
  window.radreg.targetsShown = (state.targets || []).length;
  window.radreg.targetsUsed = used;
  document.getElementById("map-legend").textContent =
    `${sites.length} sites, ${window.radreg.targetsShown} targets (${used} used: filled)`;
  if (key === state.mapSites) return;
  state.mapSites = key;
  state.mapLayers.clearLayers();
  const radius = state.overview.coverage_radius_km * 1000;
  const bounds = [];
  for (const s of sites) {
    const circle = L.circle([s.lat_deg, s.lon_deg], { radius, weight: 1, color: "#2563eb", fillOpacity: 0.06 });
    circle.addTo(state.mapLayers);
    L.circleMarker([s.lat_deg, s.lon_deg], { radius: 5, color: "#b42318", fillOpacity: 1 })
      .bindTooltip(s.site_id, { permanent: true, direction: "right", className: "site-label" })
      .addTo(state.mapLayers);
    bounds.push(circle.getBounds());
  }
  if (bounds.length > 0) {
    let all = bounds[0];
    for (const b of bounds.slice(1)) all = all.extend(b);
    state.map.fitBounds(all, { padding: [10, 10] });
  }
}

function renderRegistrars() {
  const o = state.overview;
  if (!o) return;
  const tbody = document.querySelector("#registrars tbody");
  const rows = [];
  for (const [id, s] of Object.entries(o.registrars)) {
    const rejected = Object.entries(s.rejected || {}).filter(([, n]) => n > 0)
      .map(([r, n]) => `${r} ${n}`).join(", ") || "none";
    const age = (o.now_ns - s.received_ns) / 1e9;
    rows.push(`<tr id="registrar-${id}"><td>${id}</td><td>${s.alive ? s.health : "gone"}</td>
      <td>${s.publishing && s.alive ? "yes" : "no"}</td><td>${s.accepted} / ${s.received}</td>
      <td>${rejected}</td><td>${s.epochs_closed}</td><td>${s.queue_depth}</td><td>${fmt(age, 1)} s</td></tr>`);
  }
  tbody.innerHTML = rows.join("");
  document.getElementById("publisher").textContent =
    o.publishing ? `(radreg/bias from ${o.publishing})` : "(nobody publishes radreg/bias)";
  // A located change at its event times, as the charts' axis gives them.
  const eventText = (ns) => isDate(ns) ? utc(ns) : `t = ${(ns / 1e9).toFixed(1)} s`;
  const describe = (c) => c.detected_stamp_ns === undefined ? c.text
    : `site ${c.site_id} at ${eventText(c.detected_stamp_ns)} (epoch ${c.detected_epoch}), onset ` +
      `${eventText(c.onset_stamp_ns)} (epoch ${c.onset_epoch}), ` +
      `${(c.components || []).join("+") || "no component beyond 3 sd"}, GLR ${fmt(c.statistic, 1)}`;
  const changes = (state.changes || []).slice(-50).reverse()
    .map((c) => `<li>${utc(c.received_ns)} · ${c.registrar_id}: ${c.kind}: ${describe(c)}</li>`);
  document.getElementById("changes").innerHTML = changes.join("") || "<li>none</li>";
}

function render() {
  renderSites();
  renderCharts();
  renderMap();
  renderRegistrars();
  renderState();
  window.radreg.renderedAt = Date.now();
}

function listen() {
  const events = new EventSource("/api/events");
  events.addEventListener("update", () => refresh());
  events.onerror = () => setState("nodata", "connection to radreg-web lost; retrying");
}

setInterval(renderState, 500);
// The overview's clock also ticks without events (ages, "no data for N s").
setInterval(refresh, 5000);
refresh().then(listen);
