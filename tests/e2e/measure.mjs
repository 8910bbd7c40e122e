// Measures, in the browser, the time from clicking Run to the plots redrawn
// and the bytes the page received for it (issue #9 §4; a script, not a test):
//   node tests/e2e/measure.mjs build/labrador [REPEATS [SCENARIO…]]
// for the default 2-car scenario and the 12-car benchmark stop, with the
// default figure layout (speed against distance, ws1 creepage against time).
// Prints the median and the range of REPEATS runs (default 7) and the load.
import { readdirSync, readFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { startServer, openBrowser, settled } from './browser.mjs';

const [labrador, repeats = '7', ...only] = process.argv.slice(2);
const { server, address } = await startServer(labrador);
const browser = await openBrowser();
const page = await browser.newPage({ viewport: { width: 1500, height: 1000 } });
await page.goto(address);
await page.waitForSelector('body[data-ready=true]');

// CPU seconds (user + system) of a process and all its descendants, from
// /proc: the machine is shared, so wall-clock times depend on its load.
function cpuSeconds(root) {
  const parent = new Map();
  const cpu = new Map();
  for (const pid of readdirSync('/proc').filter((d) => /^\d+$/.test(d))) {
    try {
      const fields = readFileSync(`/proc/${pid}/stat`, 'utf8').replace(/^.*\) /, '').split(' ');
      parent.set(Number(pid), Number(fields[1]));
      cpu.set(Number(pid), (Number(fields[11]) + Number(fields[12])) / 100);
    } catch { /* ended meanwhile */ }
  }
  const within = (pid) => { for (let p = pid; p > 1; p = parent.get(p)) if (p === root) return true; return false; };
  return [...cpu].filter(([pid]) => within(pid)).reduce((sum, [, c]) => sum + c, 0);
}
// The server and chromium are this script's children; its own CPU is left out.
const cpuNow = () => { const own = process.cpuUsage(); return cpuSeconds(process.pid) - (own.user + own.system) / 1e6; };

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
// The targets of Run → plots (docs/performance.md, "Workbench: Run → plots").
const targets = { default: 50, 'benchmark/stop-12car': 150 };
for (const scenario of only.length ? only : ['default', 'benchmark/stop-12car']) {
  await page.selectOption('#start', scenario);
  await settled(page);
  const times = [];
  const computed = [];
  const bytes = [];
  const cpu0 = cpuNow();
  const server0 = cpuSeconds(server.pid);
  for (let i = 0; i < Number(repeats); ++i) {
    // Clicked and awaited inside the page: Playwright's own polling (each
    // animation frame, over the DevTools protocol) would be counted as the page's CPU.
    const last = await page.evaluate(() => new Promise((resolve) => {
      const before = window.labrador.lastRun?.id;
      document.querySelector('#run').click();
      const poll = setInterval(() => {
        if (window.labrador.lastRun && window.labrador.lastRun.id !== before) {
          clearInterval(poll);
          resolve(window.labrador.lastRun);
        }
      }, 5);
    }));
    times.push(last.ms);
    computed.push(last.computedMs);
    bytes.push(last.bytes);
  }
  const cpu = ((cpuNow() - cpu0) / Number(repeats)) * 1000;
  const serverCpu = ((cpuSeconds(server.pid) - server0) / Number(repeats)) * 1000;
  const signals = await page.evaluate(() => window.labrador.signals.length);
  console.log(`${scenario}: Run → plots ${median(times).toFixed(0)} ms median (${Math.min(...times).toFixed(0)}–${Math.max(...times).toFixed(0)} ms, ${repeats} runs), ` +
    `CPU of server and browser ${cpu.toFixed(0)} ms a run (server ${serverCpu.toFixed(0)} ms), ` +
    `of which until the run is done ${median(computed).toFixed(0)} ms; ${median(bytes)} bytes received, ${signals} signals recorded, 2 plotted`);
  if (scenario in targets) {
    const met = median(times) <= targets[scenario];
    console.log(`  target Run → plots ≤ ${targets[scenario]} ms: ${met ? 'PASS' : 'MISS'} (${median(times).toFixed(0)} ms)`);
  }
}
console.log(`load average during the measurement: ${loadavg().map((x) => x.toFixed(1)).join(' ')} on ${(await import('node:os')).cpus().length} cores`);
await browser.close();
server.kill('SIGTERM');
