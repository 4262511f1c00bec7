'use strict';
// Not a ctest: measures mpcg view beside bench_fleet's fleet (docs/view.md).
//   node measure_fleet.js URL VIEWER_PID SECONDS
// Opens the page in Debian's chromium for SECONDS, then prints the page's
// frame rate, the NavState-taken-to-drawn delay of the selected vehicle,
// the page's own script time per second (parsing events, drawing), how many
// vehicles the page has, and the viewer's CPU over that time.
const fs = require('fs');
const { chromium } = require('playwright-core');

const [url, pid, seconds] = process.argv.slice(2);
const ticks = () => {
  const f = fs.readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1].split(' ');
  return Number(f[11]) + Number(f[12]);  // utime + stime, clock ticks (100 Hz)
};

(async () => {
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--no-sandbox'] });
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  await page.goto(url);
  await page.waitForTimeout(3000);
  const t0 = Date.now();
  const c0 = ticks();
  const fps = [];
  const delays = [];
  const script = [];
  const stamp = [];
  while (Date.now() - t0 < Number(seconds) * 1000) {
    await page.waitForTimeout(1000);
    const s = await page.evaluate(() => ({ ...document.getElementById('stats').dataset }));
    fps.push(Number(s.fps));
    delays.push(Number(s.delayMs));
    script.push(Number(s.scriptMsPerS));
    stamp.push(Number(s.stampDelayMs));
    console.log(JSON.stringify(s));
  }
  const cpu = (ticks() - c0) / ((Date.now() - t0) / 1000);  // % of one core
  const mean = (a) => a.reduce((x, y) => x + y, 0) / a.length;
  console.log(`viewer CPU ${cpu.toFixed(1)} % of a core; page ${mean(fps).toFixed(1)} fps (min ${Math.min(...fps)}); ` +
              `delay mean ${mean(delays).toFixed(1)} ms (max ${Math.max(...delays)}); ` +
              `NavState stamp -> drawn ${mean(stamp).toFixed(1)} ms; page script ${mean(script).toFixed(0)} ms per s`);
  await page.screenshot({ path: 'fleet.png' });
  await browser.close();
})();
