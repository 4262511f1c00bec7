'use strict';
// mpcg view's page (docs/view.md). Live: one EventSource on /api/events
// brings every sample the viewer took; replay: /api/replay once, and a time
// slider. Everything received is kept (bounded); what is drawn is
// decimated and throttled, so 100 vehicles at 8 Hz stay responsive.

const COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#8c564b', '#e377c2', '#17becf', '#bcbd22'];
const KEEP = 2400;           // samples per live vehicle in the page, as the viewer keeps
const TRAIL_DRAWN = 150;     // points of a trail drawn (the selected vehicle: 4x)
const BIG_FLEET = 20;        // beyond it only the selected vehicle is labelled, trails are shorter
const PLOT_POINTS = 600;     // points of a plot drawn
const PLOT_WINDOW_S = 120;   // s of history in the live plots
const MAP_INTERVAL_MS = 100; // the map at most 10 times a second
const PLOT_INTERVAL_MS = 250;
const TABLE_INTERVAL_MS = 1000; // the fleet table: 100 rows rebuilt once a second
const FIELDS = ['t', 'x', 'y', 'psi', 'r', 'd', 'beta', 'r_ref', 'solve_ms', 'iterations', 'line'];
const DEG = 180 / Math.PI;
const SVG = 'http://www.w3.org/2000/svg';

const fleet = new Map();
const page = { mode: 'live', selected: null, time: 0, t0: 0, t1: 0, playing: false,
               mapDirty: true, plotsDirty: true, bounds: null, delays: [], busy: 0 };
// Times f into page.busy: the page's own script work, per second in #stats.
function timed(f) {
  return (...a) => {
    const t = performance.now();
    try { return f(...a); } finally { page.busy += performance.now() - t; }
  };
}
const $ = (id) => document.getElementById(id);

function svgElement(tag, attrs, parent) {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

// ------------------------------------------------------------- the fleet

function vehicleOf(id) {
  let v = fleet.get(id);
  if (v) return v;
  const color = COLORS[fleet.size % COLORS.length];
  v = { id, color, cols: Object.fromEntries(FIELDS.map((f) => [f, []])), info: {}, segments: [],
        prediction: [], r_max: NaN, received: [] };
  v.pathGroup = svgElement('g', { 'data-id': id }, $('paths'));
  v.trail = svgElement('polyline', { class: 'trail', stroke: color, 'data-id': id }, $('trails'));
  v.predicted = svgElement('polyline', { class: 'prediction', 'data-id': id }, $('predictions'));
  v.marker = svgElement('g', { class: 'vehicle', 'data-id': id }, $('markers'));
  svgElement('path', { d: 'M 1 0 L -0.6 0.5 L -0.6 -0.5 Z', fill: color }, v.marker);
  v.label = svgElement('text', { x: 1.2, y: 0, transform: 'scale(1,-1)' }, v.marker);
  v.label.textContent = id;
  v.marker.addEventListener('click', () => select(id));
  fleet.set(id, v);
  const option = document.createElement('option');
  option.value = id;
  option.textContent = id;
  $('vehicle').appendChild(option);
  if (page.selected === null) select(id);
  $('stats').dataset.vehicles = fleet.size;
  return v;
}

function select(id) {
  page.selected = id;
  $('vehicle').value = id;
  for (const v of fleet.values()) v.marker.classList.toggle('selected', v.id === id);
  page.mapDirty = page.plotsDirty = true;
}

function append(v, sample) {
  for (const f of FIELDS) v.cols[f].push(sample[f]);
  v.received.push(sample.received_ms);
  if (page.mode === 'live' && v.cols.t.length > KEEP) {
    for (const f of FIELDS) v.cols[f].shift();
    v.received.shift();
  }
}

function setSegments(v, segments) {
  v.segments = segments || [];
  v.pathGroup.replaceChildren();
  v.activeLine = undefined;
  v.segmentLines = v.segments.map((points) =>
    svgElement('polyline', { class: 'path', points: points.join(' ') }, v.pathGroup));
  for (const points of v.segments) for (const p of points) grow(p[0], p[1]);
}

// One event of the stream: for each vehicle, the samples this page has
// not had yet, its latest state, and its path when it changed.
function onEvent(message) {
  for (const update of message.vehicles) {
    const v = vehicleOf(update.id);
    if (update.segments) setSegments(v, update.segments);
    for (const s of update.samples) {
      // Live stamps are wall-clock seconds: plot them from the first one seen.
      if (page.tOrigin === undefined) page.tOrigin = s.t;
      append(v, { ...s, t: s.t - page.tOrigin });
    }
    v.info = update;
    v.prediction = update.prediction || [];
    v.r_max = update.r_max;
  }
  page.mapDirty = page.plotsDirty = true;
}

// ----------------------------------------------------------- the map

function grow(x, y) {
  const b = page.bounds || { x0: x, x1: x, y0: y, y1: y };
  const out = x < b.x0 || x > b.x1 || y < b.y0 || y > b.y1;
  page.bounds = { x0: Math.min(b.x0, x), x1: Math.max(b.x1, x), y0: Math.min(b.y0, y), y1: Math.max(b.y1, y) };
  if (out || !b) fitView();
}

// Equal aspect: the viewBox is in metres (y up through the world's flip) and
// preserveAspectRatio "meet" keeps one metre the same both ways.
function fitView() {
  const b = page.bounds;
  const margin = 0.1 * Math.max(b.x1 - b.x0, b.y1 - b.y0, 10);
  const w = b.x1 - b.x0 + 2 * margin;
  const h = b.y1 - b.y0 + 2 * margin;
  $('map').setAttribute('viewBox', `${b.x0 - margin} ${-(b.y1 + margin)} ${w} ${h}`);
  page.markerScale = Math.max(w, h) / 50;
}

// Every n-th of the points from..to-1, and the last one.
function decimated(xs, ys, from, to, most) {
  const step = Math.max(1, Math.ceil((to - from) / most));
  const out = [];
  for (let i = from; i < to; i += step) out.push(`${xs[i].toFixed(2)},${ys[i].toFixed(2)}`);
  if (to > from) out.push(`${xs[to - 1].toFixed(2)},${ys[to - 1].toFixed(2)}`);
  return out.join(' ');
}

// The index one past the last sample at or before the page's time.
function endIndex(v) {
  if (page.mode === 'live') return v.cols.t.length;
  const t = v.cols.t;
  let lo = 0;
  let hi = t.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (t[mid] <= page.time) lo = mid + 1; else hi = mid;
  }
  return Math.max(lo, 1);
}

function drawVehicle(v) {
  const end = endIndex(v);
  if (end === 0) return;
  const c = v.cols;
  const i = end - 1;
  const x = c.x[i];
  const y = c.y[i];
  grow(x, y);
  const big = fleet.size > BIG_FLEET;
  const most = v.id === page.selected ? 4 * TRAIL_DRAWN : big ? TRAIL_DRAWN / 3 : TRAIL_DRAWN;
  v.label.style.display = big && v.id !== page.selected ? 'none' : '';
  v.trail.setAttribute('points', decimated(c.x, c.y, 0, end, most));
  const live = page.mode === 'live';
  v.predicted.setAttribute('points', live ? v.prediction.map((p) => p.join(',')).join(' ') : '');
  const s = page.markerScale || 1;
  v.marker.setAttribute('transform', `translate(${x},${y}) rotate(${c.psi[i] * DEG}) scale(${s})`);
  v.marker.dataset.x = x.toFixed(3);
  v.marker.dataset.y = y.toFixed(3);
  v.marker.dataset.t = c.t[i].toFixed(3);
  const line = c.line[i];
  if (line !== v.activeLine && v.segmentLines) {
    v.segmentLines.forEach((e, k) => e.classList.toggle('active', k === line));
    v.activeLine = line;
  }
}

function drawMap() {
  for (const v of fleet.values()) drawVehicle(v);
  const v = fleet.get(page.selected);
  if (v && page.mode === 'live' && v.received.length) {
    // NavState taken by the viewer -> drawn here (one machine, one clock).
    // And from the NavState's own stamp (wall-clock time in a real-time
    // run): through the guidance's solve and the reference's way back too.
    const last = v.cols.t.length - 1;
    page.delays.push([Date.now() - v.received[last], Date.now() - 1000 * (v.cols.t[last] + page.tOrigin)]);
    if (page.delays.length > 50) page.delays.shift();
    const mean = (k) => page.delays.reduce((a, d) => a + d[k], 0) / page.delays.length;
    $('stats').dataset.delayMs = mean(0).toFixed(1);
    $('stats').dataset.stampDelayMs = mean(1).toFixed(1);
  }
}

// ----------------------------------------------------------- the plots

function makePlot(id, title, series, scales) {
  const el = $(id);
  const opts = { title, width: Math.max(300, el.clientWidth), height: 170, scales: scales || { x: { time: false } },
                 series: [{ label: 't s' }, ...series], axes: [{}, { size: 50 }] };
  if (series.some((s) => s.scale === 'it')) opts.axes.push({ side: 1, scale: 'it', grid: { show: false } });
  return new uPlot(opts, [[], ...series.map(() => [])], el);
}

function makePlots() {
  page.plots = {
    track: makePlot('plot-track', 'cross-track d (m), beta (deg)',
      [{ label: 'd m', stroke: '#1f77b4' }, { label: 'beta deg', stroke: '#ff7f0e' }]),
    r: makePlot('plot-r', 'yaw rate (deg/s) against its bound',
      [{ label: 'r', stroke: '#1f77b4' }, { label: 'r_ref', stroke: '#d62728' },
       { label: '+r_max', stroke: '#555', dash: [6, 4] }, { label: '-r_max', stroke: '#555', dash: [6, 4] }]),
    solver: makePlot('plot-solver', 'solver',
      [{ label: 'solve ms', stroke: '#2ca02c' }, { label: 'iterations', stroke: '#9467bd', scale: 'it' }],
      { x: { time: false }, it: {} }),
  };
}

// The selected vehicle's columns over the plotted window, every n-th.
function plotColumns(v) {
  const end = endIndex(v);
  const t = v.cols.t;
  let from = 0;
  if (page.mode === 'live') while (from < end && t[from] < t[end - 1] - PLOT_WINDOW_S) from++;
  const step = Math.max(1, Math.ceil((end - from) / PLOT_POINTS));
  const pick = (col, f) => { const out = []; for (let i = from; i < end; i += step) out.push(f(col[i])); return out; };
  const id = (a) => a;
  const deg = (a) => a * DEG;
  return { t: pick(t, id), d: pick(v.cols.d, id), beta: pick(v.cols.beta, deg), r: pick(v.cols.r, deg),
           r_ref: pick(v.cols.r_ref, deg), solve: pick(v.cols.solve_ms, id), it: pick(v.cols.iterations, id) };
}

function drawPlots() {
  const v = fleet.get(page.selected);
  if (!v || !page.plots) return;
  const c = plotColumns(v);
  const bound = v.r_max * DEG;
  const upper = c.t.map(() => bound);
  const lower = c.t.map(() => -bound);
  page.plots.track.setData([c.t, c.d, c.beta]);
  page.plots.r.setData([c.t, c.r, c.r_ref, upper, lower]);
  page.plots.solver.setData([c.t, c.solve, c.it]);
  // What the test reads: the bound lines handed to uPlot, and their value.
  const drawn = [upper, lower].filter((s) => s.length > 0 && Number.isFinite(s[0])).length;
  $('plot-r').dataset.boundLines = drawn;
  $('plot-r').dataset.rMax = Number.isFinite(v.r_max) ? v.r_max.toFixed(4) : '';
  drawStatus(v);
}

function fmt(value, digits) {
  if (value === null || value === undefined) return 'n/a';
  return typeof value === 'number' ? value.toFixed(digits) : String(value);
}

function drawStatus(v) {
  const i = endIndex(v) - 1;
  const c = v.cols;
  const e = v.info.current_estimate;
  const rows = [
    ['vehicle', v.id], ['law', v.info.law || ''], ['t s', fmt(c.t[i], 2)], ['line', fmt(c.line[i], 0)],
    ['d m', fmt(c.d[i], 3)], ['beta deg', fmt(c.beta[i] * DEG, 2)],
    ['r_ref deg/s', fmt(c.r_ref[i] * DEG, 2)], ['r_max deg/s', fmt(v.r_max * DEG, 1)],
    ['solve ms', fmt(c.solve_ms[i], 2)], ['iterations', fmt(c.iterations[i], 0)],
    ['solver status', v.info.status || 'n/a'], ['deadline misses', fmt(v.info.deadline_misses, 0)],
    ['rejected', fmt(v.info.rejected, 0)], ['solver failures', fmt(v.info.solver_failures, 0)],
    ['current', e ? `(${fmt(e.nu_x, 3)}, ${fmt(e.nu_y, 3)}) m/s ${e.valid ? 'valid' : 'converging'}` : 'none'],
  ];
  $('status').tBodies[0].innerHTML = rows.map(([k, val]) => `<tr><td>${k}</td><td>${val}</td></tr>`).join('');
  $('status').dataset.vehicle = v.id;
}

function drawFleetTable() {
  const rows = [];
  for (const v of fleet.values()) {
    const i = endIndex(v) - 1;
    if (i < 0) continue;
    const c = v.cols;
    const sel = v.id === page.selected ? ' class="selected"' : '';
    rows.push(`<tr${sel} data-id="${v.id}"><td>${v.id}</td><td>${fmt(c.t[i], 1)}</td><td>${c.line[i]}</td>` +
      `<td>${fmt(c.d[i], 3)}</td><td>${fmt(c.r_ref[i] * DEG, 2)}</td><td>${fmt(c.solve_ms[i], 2)}</td>` +
      `<td>${v.info.status || ''}</td><td>${fmt(v.info.deadline_misses, 0)}</td></tr>`);
  }
  $('fleet').tBodies[0].innerHTML = rows.join('');
}

// ----------------------------------------------------------- the loop

function frameLoop() {
  let frames = 0;
  let second = performance.now();
  let lastMap = 0;
  let lastPlot = 0;
  let lastTable = 0;
  let last = performance.now();
  const frame = (now) => {
    frames++;
    if (now - second >= 1000) {
      $('stats').dataset.fps = (1000 * frames / (now - second)).toFixed(1);
      $('stats').dataset.scriptMsPerS = (1000 * page.busy / (now - second)).toFixed(0);
      page.busy = 0;
      $('stats').textContent = `${fleet.size} vehicles, ${$('stats').dataset.fps} fps` +
        ($('stats').dataset.delayMs ? `, delay ${$('stats').dataset.delayMs} ms` : '');
      frames = 0;
      second = now;
    }
    if (page.playing) advance((now - last) / 1000);
    last = now;
    if (page.mapDirty && now - lastMap >= MAP_INTERVAL_MS) {
      drawMap();
      page.mapDirty = false;
      lastMap = now;
    }
    if (page.plotsDirty && now - lastPlot >= PLOT_INTERVAL_MS) {
      drawPlots();
      page.plotsDirty = false;
      lastPlot = now;
    }
    if (now - lastTable >= TABLE_INTERVAL_MS) {
      drawFleetTable();
      lastTable = now;
    }
    requestAnimationFrame(timedFrame);
  };
  const timedFrame = timed(frame);
  requestAnimationFrame(timed(frame));
}

// ----------------------------------------------------------- replay

function setTime(t) {
  page.time = Math.min(Math.max(t, page.t0), page.t1);
  $('slider').value = page.time;
  $('replay-time').textContent = `${page.time.toFixed(1)} s`;
  page.mapDirty = page.plotsDirty = true;
}

function advance(dt) {
  setTime(page.time + dt);
  if (page.time >= page.t1) togglePlay(false);
}

function togglePlay(on) {
  page.playing = on;
  $('play').textContent = on ? 'pause' : 'play';
}

function startReplay(data) {
  page.mode = 'replay';
  for (const run of data.runs) {
    const v = vehicleOf(run.id);
    setSegments(v, run.segments);
    v.r_max = run.r_max;
    for (const row of run.rows) append(v, row);
    v.info = { status: run.rows.length ? run.rows[run.rows.length - 1].status : '', law: run.id };
  }
  const starts = data.runs.map((r) => r.rows[0].t);
  const ends = data.runs.map((r) => r.rows[r.rows.length - 1].t);
  page.t0 = Math.min(...starts);
  page.t1 = Math.max(...ends);
  $('slider').min = page.t0;
  $('slider').max = page.t1;
  $('replay').hidden = false;
  $('slider').addEventListener('input', () => { togglePlay(false); setTime(Number($('slider').value)); });
  $('play').addEventListener('click', () => {
    if (page.time >= page.t1) setTime(page.t0);
    togglePlay(!page.playing);
  });
  setTime(page.t1);
}

function startLive() {
  const events = new EventSource('api/events');
  events.addEventListener('state', timed((e) => onEvent(JSON.parse(e.data))));
  events.onopen = () => { $('mode').textContent = 'live'; };
  events.onerror = () => { $('mode').textContent = 'reconnecting'; };
}

async function main() {
  makePlots();
  $('vehicle').addEventListener('change', () => select($('vehicle').value));
  frameLoop();
  const mode = await (await fetch('api/mode')).json();
  $('mode').textContent = mode.mode;
  document.body.dataset.mode = mode.mode;
  if (mode.mode === 'replay') startReplay(await (await fetch('api/replay')).json());
  else startLive();
}

main();
