'use strict';
// The browser test of mpcg view (tests/browser/CMakeLists.txt):
//   node view_test.js live|live-ros2|replay --mpcg BIN --chromium BIN --out DIR --domain N
// live: a real-time `mpcg launch` on its own domain, `mpcg view` beside it,
// headless chromium on the page: the DOM names the vehicle, its marker moves
// on the page between two moments, the +-r_max lines are drawn in the yaw
// rate plot; a client that drops the event stream leaves the viewer up.
// live-ros2: the same with `mpcg launch --ros2` and `mpcg view --ros2`
// (the ROS 2 profile's topics: odom, cmd_vel, mpc/predicted_path, ...).
// replay: `mpcg compare` (mpc, ilos), `mpcg view --replay` of both logs,
// the slider moves both vehicles; a file that is not a log and a port in
// use are refused with exit 2 naming the flag.
const { spawn, spawnSync } = require('child_process');
const fs = require('fs');
const http = require('http');
const path = require('path');
const { chromium } = require('playwright-core');

const args = { mode: process.argv[2] };
for (let i = 3; i < process.argv.length; i += 2) args[process.argv[i].slice(2)] = process.argv[i + 1];
fs.rmSync(args.out, { recursive: true, force: true });
fs.mkdirSync(args.out, { recursive: true });
const children = [];
const browsers = [];
const pageErrors = [];

function check(ok, what) {
  if (!ok) throw new Error(`FAILED: ${what}`);
  console.log(`ok: ${what}`);
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// A child whose output goes to OUT/NAME.log; resolves with the URL the viewer prints.
function start(name, argv, env) {
  const log = fs.openSync(path.join(args.out, `${name}.log`), 'w');
  const child = spawn(args.mpcg, argv, { stdio: ['ignore', 'pipe', log], env: { ...process.env, ...env } });
  children.push(child);
  let out = '';
  return new Promise((resolve, reject) => {
    child.stdout.on('data', (d) => {
      fs.writeSync(log, d);
      out += d;
      const m = out.match(/on (http:\/\/127\.0\.0\.1:\d+\/)/);
      if (m) resolve({ child, url: m[1] });
    });
    child.on('exit', (code) => reject(new Error(`${name} exited ${code} before serving`)));
    if (name === 'launch') resolve({ child });
  });
}

async function stopAll() {
  for (const b of browsers) await b.close().catch(() => {});
  for (const c of children) if (c.exitCode === null) c.kill('SIGINT');
}

async function json(url) {
  return (await fetch(url)).json();
}

// Where the vehicle's marker is on the page, and its data-x/data-y.
async function marker(page, id) {
  const m = page.locator(`#markers .vehicle[data-id="${id}"]`);
  const box = await m.boundingBox();
  return { px: box.x + box.width / 2, py: box.y + box.height / 2,
           x: Number(await m.getAttribute('data-x')), y: Number(await m.getAttribute('data-y')) };
}

// The +-r_max lines on the yaw-rate plot's canvas: pixels of their colour
// (#555) along the row of each bound, read back from what uPlot drew.
async function boundPixels(page) {
  return page.evaluate(() => {
    const u = page.plots.r;
    const ctx = u.ctx;
    const count = (value) => {
      const y = Math.round(u.valToPos(value, 'y', true));
      const x0 = Math.round(u.bbox.left);
      const row = ctx.getImageData(x0, y - 1, Math.round(u.bbox.width), 3).data;
      let n = 0;
      for (let i = 0; i < row.length; i += 4) {
        if (Math.abs(row[i] - 85) < 30 && Math.abs(row[i + 1] - 85) < 30 && Math.abs(row[i + 2] - 85) < 30 && row[i + 3] > 100) n++;
      }
      return n;
    };
    const rMax = Number(document.getElementById('plot-r').dataset.rMax) * 180 / Math.PI;
    return { upper: count(rMax), lower: count(-rMax), lines: Number(document.getElementById('plot-r').dataset.boundLines) };
  });
}

async function checkBounds(page, what) {
  const b = await boundPixels(page);
  check(b.lines === 2, `${what}: both bound lines handed to the plot`);
  check(b.upper > 20 && b.lower > 20, `${what}: +-r_max drawn (${b.upper}, ${b.lower} px of the bound colour)`);
}

async function openPage(url) {
  const browser = await chromium.launch({ executablePath: args.chromium, headless: true,
                                          args: ['--no-sandbox', '--disable-gpu'] });
  browsers.push(browser);
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  page.on('pageerror', (e) => pageErrors.push(e.message));
  await page.goto(url);
  return { browser, page };
}

// A client that reads the stream a little and then goes away.
function dropStream(url) {
  return new Promise((resolve, reject) => {
    const req = http.get(`${url}api/events`, (res) => {
      res.once('data', () => { req.destroy(); resolve(res.headers['content-type']); });
    });
    req.on('error', (e) => (e.code === 'ECONNRESET' ? resolve('reset') : reject(e)));
  });
}

async function waitForFile(file, ms) {
  for (let waited = 0; !fs.existsSync(file); waited += 100) {
    if (waited > ms) throw new Error(`FAILED: ${file} did not appear in ${ms} ms`);
    await sleep(100);
  }
}

async function live(ros2) {
  const out = path.join(args.out, 'launch');
  const profile = ros2 ? ['--ros2'] : [];
  await start('launch', ['launch', ...profile, '--domain', args.domain, '--out', out, '--timeout', '200']);
  let viewArgs = ['view', '--domain', args.domain, '--port', '0'];
  if (ros2) {
    // The scenario launch gives the guidance: its turn radius and r_max,
    // which the ROS 2 topics do not carry.
    await waitForFile(path.join(out, 'scenario.yaml'), 20000);
    viewArgs = [...viewArgs, '--ros2', '--namespace', 'asv1', '--config', path.join(out, 'scenario.yaml')];
  }
  // launch --ros2 keeps its processes on loopback (ROS_LOCALHOST_ONLY=1),
  // as a ROS 2 node beside it would be told to.
  const { url } = await start('view', viewArgs, ros2 ? { ROS_LOCALHOST_ONLY: '1' } : {});
  const { browser, page } = await openPage(url);
  const id = ros2 ? 'asv1' : 'asv-1';
  await page.waitForFunction((v) => {
    const m = document.querySelector(`#markers .vehicle[data-id="${v}"]`);
    return m && m.dataset.x !== undefined && Number(document.getElementById('plot-r').dataset.boundLines) === 2;
  }, id, { timeout: 120000 });
  check((await page.locator(`#markers .vehicle[data-id="${id}"] .label`).textContent()) === id, 'the map names the vehicle');
  check((await page.locator('#status').getAttribute('data-vehicle')) === id, 'the status table names it');
  const first = await marker(page, id);
  await sleep(3000);
  const second = await marker(page, id);
  const moved = Math.hypot(second.px - first.px, second.py - first.py);
  check(moved > 1, `its marker moved ${moved.toFixed(1)} px on the page in 3 s (${first.x},${first.y} -> ${second.x},${second.y})`);
  await checkBounds(page, 'live');
  const state = await json(`${url}api/state`);
  const v = state.vehicles.find((x) => x.id === id);
  check(v && v.prediction.length > 1 && v.path.length > 1 && v.r_max > 0, `/api/state: ${v.prediction.length} predicted points, ${v.path.length} path points`);
  check(Number.isFinite(v.d) && Math.abs(v.d) < 20 && v.line >= 0, `/api/state: on line ${v.line}, d = ${v.d.toFixed(2)} m`);
  check(['t', 'x', 'y', 'psi', 'd', 'beta', 'r', 'r_ref', 'line', 'solve_ms', 'iterations', 'status',
         'deadline_misses', 'rejected', 'current_estimate'].every((k) => k in v), '/api/state has the documented fields');
  check((await dropStream(url)).startsWith('text/event-stream'), 'a client read the event stream and dropped it');
  await sleep(1500);
  check((await json(`${url}api/state`)).vehicles.length === 1, 'the viewer still answers after the dropped client');
  const stats = await page.locator('#stats');
  console.log(`page: ${await stats.getAttribute('data-fps')} fps, sample taken by the viewer -> drawn ` +
              `${await stats.getAttribute('data-delay-ms')} ms, NavState stamp -> drawn ${await stats.getAttribute('data-stamp-delay-ms')} ms`);
  await page.screenshot({ path: path.join(args.out, ros2 ? 'view_live_ros2.png' : 'view_live.png') });
  await browser.close();
}

function mpcgSync(argv) {
  return spawnSync(args.mpcg, argv, { encoding: 'utf8', timeout: 120000 });
}

async function replay() {
  const dir = path.join(args.out, 'compare');
  const run = mpcgSync(['compare', 'surface', '--schemes', 'mpc', 'ilos', '--out', dir, '--no-plots']);
  check(run.status === 0, `mpcg compare ran (${run.status})`);
  const logs = ['mpc', 'ilos'].map((s) => path.join(dir, s, 'log.csv'));
  const { url } = await start('view', ['view', '--replay', ...logs, '--port', '0']);
  const port = new URL(url).port;
  const taken = mpcgSync(['view', '--replay', ...logs, '--port', port, '--duration', '1']);
  check(taken.status === 2 && taken.stderr.includes('--port'), `a port in use: exit ${taken.status}, "${taken.stderr.trim()}"`);
  const bad = mpcgSync(['view', '--replay', path.join(dir, 'report.md'), '--port', '0', '--duration', '1']);
  check(bad.status === 2 && bad.stderr.includes('--replay'), `not a log: exit ${bad.status}, "${bad.stderr.trim()}"`);
  const { browser, page } = await openPage(url);
  await page.waitForSelector('#markers .vehicle[data-id="ilos"][data-x]');
  check((await page.locator('#vehicle option').allTextContents()).join(',') === 'mpc,ilos', 'the selector names both runs');
  await page.waitForFunction(() => Number(document.getElementById('plot-r').dataset.runs) === 2);
  check(await page.evaluate(() => page.plots.r.series.length === 1 + 2 + 2), 'the plots draw both runs (r_ref of each, +-r_max)');
  const slide = async (t) => {
    // As a person drags it: the value, then the input event the page listens to.
    await page.locator('#slider').evaluate((e, tt) => {
      e.value = tt;
      e.dispatchEvent(new Event('input'));
    }, t);
    await page.waitForFunction((tt) => Number(document.querySelector('#markers .vehicle[data-id="mpc"]').dataset.t) <= tt + 0.2 &&
      Number(document.querySelector('#markers .vehicle[data-id="mpc"]').dataset.t) >= tt - 0.2, t);
    return { mpc: await marker(page, 'mpc'), ilos: await marker(page, 'ilos') };
  };
  const a = await slide(20);
  const b = await slide(120);
  for (const id of ['mpc', 'ilos']) {
    const moved = Math.hypot(b[id].px - a[id].px, b[id].py - a[id].py);
    check(moved > 5, `${id}: the slider from 20 s to 120 s moved its marker ${moved.toFixed(0)} px`);
  }
  await page.waitForTimeout(500);
  await checkBounds(page, 'replay');
  const state = await json(`${url}api/state?t=120`);
  check(state.vehicles.length === 2 && state.vehicles.every((v) => Math.abs(v.t - 120) < 0.2), '/api/state?t=120 gives both runs at 120 s');
  await page.screenshot({ path: path.join(args.out, 'view_replay.png') });
  await browser.close();
}

const modes = { live: () => live(false), 'live-ros2': () => live(true), replay };
modes[args.mode]()
  .then(() => {
    check(pageErrors.length === 0, `no script error in the page (${pageErrors.join('; ')})`);
    console.log(`browser_view_${args.mode}: passed`);
  })
  .catch((e) => {
    console.error(e.stack || String(e));
    process.exitCode = 1;
  })
  .finally(stopAll);
