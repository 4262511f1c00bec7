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

// ------------------------------------------------------------- the fleet

function vehicleOf(id) {
  let v = fleet.get(id);
  if (v) return v;
  const color = COLORS[fleet.size % COLORS.length];
  v = { id, color, cols: Object.fromEntries(FIELDS.map((f) => [f, []])), info: {}, segments: [],
        prediction: [], r_max: NaN, received: [] };
  // The marker on the map is drawn on the canvas; this element over it is
  // what a click hits, what names the vehicle, and what a test reads.
  v.marker = document.createElement('div');
  v.marker.className = 'vehicle';
  v.marker.dataset.id = id;
  v.label = document.createElement('span');
  v.label.className = 'label';
  v.label.textContent = id;
  v.marker.appendChild(v.label);
  v.marker.addEventListener('click', () => select(id));
  $('markers').appendChild(v.marker);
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
  if (page.mode === 'replay') makeReplayPlots();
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
  for (const points of v.segments) for (const p of points) grow(p[0], p[1]);
  map.pathsDirty = true;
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
//
// A canvas in metres, y up, one scale both ways: 100 vehicles' paths,
// trails and horizons are a few thousand line segments a frame, which a
// canvas draws in a few milliseconds where an SVG of them had the browser
// re-rasterise the whole scene. The paths, which change only with a mission
// or the view, are drawn once into a layer of their own. Until the user
// zooms (wheel) or pans (drag), the view fits everything seen; a double
// click fits it again.

const map = { scale: 1, cx: 0, cy: 0, userView: false, pathsDirty: true, layer: null,
              width: 0, height: 0, dpr: 1, drag: null };

function grow(x, y) {
  const b = page.bounds || { x0: x, x1: x, y0: y, y1: y };
  const out = !page.bounds || x < b.x0 || x > b.x1 || y < b.y0 || y > b.y1;
  page.bounds = { x0: Math.min(b.x0, x), x1: Math.max(b.x1, x), y0: Math.min(b.y0, y), y1: Math.max(b.y1, y) };
  if (out && !map.userView) fitView();
}

function fitView() {
  const b = page.bounds;
  if (!b || !map.width) return;
  const margin = 0.1 * Math.max(b.x1 - b.x0, b.y1 - b.y0, 10);
  const w = b.x1 - b.x0 + 2 * margin;
  const h = b.y1 - b.y0 + 2 * margin;
  map.scale = Math.min(map.width / w, map.height / h);
  map.cx = (b.x0 + b.x1) / 2;
  map.cy = (b.y0 + b.y1) / 2;
  map.pathsDirty = page.mapDirty = true;
}

const toPx = (x, y) => [map.width / 2 + (x - map.cx) * map.scale, map.height / 2 - (y - map.cy) * map.scale];
const toWorld = (px, py) => [map.cx + (px - map.width / 2) / map.scale, map.cy - (py - map.height / 2) / map.scale];

function resizeMap() {
  const canvas = $('map');
  map.dpr = window.devicePixelRatio || 1;
  map.width = canvas.clientWidth;
  map.height = canvas.clientHeight;
  canvas.width = Math.round(map.width * map.dpr);
  canvas.height = Math.round(map.height * map.dpr);
  map.layer = document.createElement('canvas');
  map.layer.width = canvas.width;
  map.layer.height = canvas.height;
  if (!map.userView) fitView();
  map.pathsDirty = page.mapDirty = true;
}

function polyline(ctx, points) {
  ctx.beginPath();
  points.forEach((p, k) => {
    const [px, py] = toPx(p[0], p[1]);
    if (k === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
  });
  ctx.stroke();
}

function drawPathLayer() {
  const ctx = map.layer.getContext('2d');
  ctx.setTransform(map.dpr, 0, 0, map.dpr, 0, 0);
  ctx.clearRect(0, 0, map.width, map.height);
  ctx.strokeStyle = '#999';
  ctx.lineWidth = 1.5;
  ctx.setLineDash([6, 4]);
  for (const v of fleet.values()) for (const segment of v.segments) polyline(ctx, segment);
  map.pathsDirty = false;
}

// The trail from..to-1, every n-th point and the last one.
function trail(ctx, v, to, most) {
  const c = v.cols;
  const step = Math.max(1, Math.ceil(to / most));
  ctx.beginPath();
  for (let i = 0; i < to; i += step) {
    const [px, py] = toPx(c.x[i], c.y[i]);
    if (i === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
  }
  const [px, py] = toPx(c.x[to - 1], c.y[to - 1]);
  ctx.lineTo(px, py);
  ctx.stroke();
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

function drawVehicle(ctx, v) {
  const end = endIndex(v);
  if (end === 0 || v.cols.t.length === 0) return;
  const c = v.cols;
  const i = end - 1;
  const x = c.x[i];
  const y = c.y[i];
  grow(x, y);
  const selected = v.id === page.selected;
  const big = fleet.size > BIG_FLEET;
  const line = c.line[i];
  if (line >= 0 && v.segments[line]) {
    ctx.setLineDash([]);
    ctx.strokeStyle = '#e60';
    ctx.lineWidth = 2.5;
    polyline(ctx, v.segments[line]);
  }
  ctx.setLineDash([]);
  ctx.strokeStyle = v.color;
  ctx.globalAlpha = 0.8;
  ctx.lineWidth = selected ? 2 : 1.5;
  trail(ctx, v, end, selected ? 4 * TRAIL_DRAWN : big ? TRAIL_DRAWN / 3 : TRAIL_DRAWN);
  ctx.globalAlpha = 1;
  if (page.mode === 'live' && v.prediction.length > 1) {
    ctx.setLineDash([4, 3]);
    ctx.strokeStyle = '#0a0';
    ctx.lineWidth = 2;
    polyline(ctx, v.prediction);
  }
  const [px, py] = toPx(x, y);
  glyph(ctx, px, py, c.psi[i], v.color, selected);
  v.marker.style.transform = `translate(${px.toFixed(1)}px, ${py.toFixed(1)}px)`;
  v.marker.dataset.x = x.toFixed(3);
  v.marker.dataset.y = y.toFixed(3);
  v.marker.dataset.t = c.t[i].toFixed(3);
  v.label.style.display = big && !selected ? 'none' : '';
}

// A triangle along the heading (counter-clockwise from x; the canvas's y
// points down, hence -psi).
function glyph(ctx, px, py, psi, color, selected) {
  ctx.save();
  ctx.translate(px, py);
  ctx.rotate(-psi);
  ctx.beginPath();
  ctx.moveTo(9, 0);
  ctx.lineTo(-5, 5);
  ctx.lineTo(-5, -5);
  ctx.closePath();
  ctx.fillStyle = color;
  ctx.fill();
  if (selected) {
    ctx.setLineDash([]);
    ctx.strokeStyle = '#000';
    ctx.lineWidth = 1.5;
    ctx.stroke();
  }
  ctx.restore();
}

function drawMap() {
  if (!map.width) resizeMap();
  if (map.pathsDirty) drawPathLayer();
  const ctx = $('map').getContext('2d');
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, map.layer.width, map.layer.height);
  ctx.drawImage(map.layer, 0, 0);
  ctx.setTransform(map.dpr, 0, 0, map.dpr, 0, 0);
  ctx.lineJoin = 'round';
  for (const v of fleet.values()) if (v.id !== page.selected) drawVehicle(ctx, v);
  const v = fleet.get(page.selected);
  if (v) drawVehicle(ctx, v);  // on top
  $('map').dataset.scale = map.scale.toFixed(4);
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

function zoomAt(px, py, factor) {
  const [wx, wy] = toWorld(px, py);
  map.scale *= factor;
  map.cx = wx - (px - map.width / 2) / map.scale;
  map.cy = wy + (py - map.height / 2) / map.scale;
  map.userView = true;
  map.pathsDirty = page.mapDirty = true;
}

// The vehicle drawn nearest to a point of the canvas, within 15 px.
function vehicleNear(px, py) {
  let best = null;
  let bestDistance = 15;
  for (const v of fleet.values()) {
    const i = endIndex(v) - 1;
    if (i < 0 || v.cols.t.length === 0) continue;
    const [vx, vy] = toPx(v.cols.x[i], v.cols.y[i]);
    const distance = Math.hypot(vx - px, vy - py);
    if (distance < bestDistance) [best, bestDistance] = [v, distance];
  }
  return best;
}

function mapInteraction() {
  const canvas = $('map');
  new ResizeObserver(() => resizeMap()).observe(canvas);
  const at = (e) => { const r = canvas.getBoundingClientRect(); return [e.clientX - r.left, e.clientY - r.top]; };
  canvas.addEventListener('wheel', (e) => {
    e.preventDefault();
    const [px, py] = at(e);
    zoomAt(px, py, Math.exp(-e.deltaY / 500));
  }, { passive: false });
  canvas.addEventListener('mousedown', (e) => { map.drag = { at: at(e), moved: false }; });
  window.addEventListener('mouseup', (e) => {
    const drag = map.drag;
    map.drag = null;
    if (drag && !drag.moved && e.target === canvas) {
      const v = vehicleNear(...at(e));
      if (v) select(v.id);
    }
  });
  canvas.addEventListener('mousemove', (e) => {
    if (!map.drag) return;
    const [px, py] = at(e);
    const [dx, dy] = [px - map.drag.at[0], py - map.drag.at[1]];
    if (Math.abs(dx) + Math.abs(dy) < 3 && !map.drag.moved) return;
    map.drag = { at: [px, py], moved: true };
    map.cx -= dx / map.scale;
    map.cy += dy / map.scale;
    map.userView = true;
    map.pathsDirty = page.mapDirty = true;
  });
  canvas.addEventListener('dblclick', () => { map.userView = false; fitView(); });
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

// Replay: every run in the same plots (d, r_ref against the bound, solve
// time), the selected one drawn thicker; made again when the selection
// changes, as uPlot's series are fixed when it is made.
function makeReplayPlots() {
  const runs = [...fleet.values()];
  if (!page.plots || runs.length === 0) return;
  for (const plot of Object.values(page.plots)) plot.destroy();
  const each = (label) => runs.map((v) => ({ label: `${v.id} ${label}`, stroke: v.color, spanGaps: true,
                                             width: v.id === page.selected ? 2.5 : 1.25 }));
  page.plots = {
    track: makePlot('plot-track', 'cross-track d (m), every run', each('d m')),
    r: makePlot('plot-r', 'r_ref (deg/s) of every run against the bound',
      [...each('r_ref'), { label: '+r_max', stroke: '#555', dash: [6, 4] },
       { label: '-r_max', stroke: '#555', dash: [6, 4] }]),
    solver: makePlot('plot-solver', 'solve time (ms), every run', each('solve ms')),
  };
  page.plotsDirty = true;
}

// One run's column up to the slider's time, every n-th: [t, values].
function runColumn(v, field, scale) {
  const end = endIndex(v);
  const step = Math.max(1, Math.ceil(end / PLOT_POINTS));
  const t = [];
  const values = [];
  for (let i = 0; i < end; i += step) {
    t.push(v.cols.t[i]);
    values.push(v.cols[field][i] * scale);
  }
  return [t, values];
}

function drawReplayPlots() {
  const runs = [...fleet.values()];
  const selected = fleet.get(page.selected);
  if (!selected || !page.plots) return;
  const joined = (field, scale) => uPlot.join(runs.map((v) => runColumn(v, field, scale)));
  const bound = selected.r_max * DEG;
  const r = joined('r_ref', DEG);
  const upper = r[0].map(() => bound);
  const lower = r[0].map(() => -bound);
  page.plots.track.setData(joined('d', 1));
  page.plots.r.setData([...r, upper, lower]);
  page.plots.solver.setData(joined('solve_ms', 1));
  $('plot-r').dataset.runs = runs.length;
  markBounds(upper, lower, selected.r_max);
  drawStatus(selected);
}

// What the test reads: the bound lines handed to uPlot, and their value.
function markBounds(upper, lower, rMax) {
  const drawn = [upper, lower].filter((s) => s.length > 0 && Number.isFinite(s[0])).length;
  $('plot-r').dataset.boundLines = drawn;
  $('plot-r').dataset.rMax = Number.isFinite(rMax) ? rMax.toFixed(4) : '';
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
  if (page.mode === 'replay') return drawReplayPlots();
  const v = fleet.get(page.selected);
  if (!v || !page.plots) return;
  const c = plotColumns(v);
  const bound = v.r_max * DEG;
  const upper = c.t.map(() => bound);
  const lower = c.t.map(() => -bound);
  page.plots.track.setData([c.t, c.d, c.beta]);
  page.plots.r.setData([c.t, c.r, c.r_ref, upper, lower]);
  page.plots.solver.setData([c.t, c.solve, c.it]);
  markBounds(upper, lower, v.r_max);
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
  makeReplayPlots();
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
  mapInteraction();
  $('vehicle').addEventListener('change', () => select($('vehicle').value));
  frameLoop();
  const mode = await (await fetch('api/mode')).json();
  $('mode').textContent = mode.mode;
  document.body.dataset.mode = mode.mode;
  if (mode.mode === 'replay') startReplay(await (await fetch('api/replay')).json());
  else startLive();
}

main();
