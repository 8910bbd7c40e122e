// The workbench as a brake engineer meets it, comparing sander and WSP
// options on a Class 158: per-vehicle settings, warnings and errors in plain
// words, display units, exports, the session across reloads and share links,
// overlaid and list-valued sweeps. node tests/e2e/workbench-user.test.mjs
// LABRADOR_EXE [SCREENSHOT.png]. Every step is done through the page.
import test from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startServer, openBrowser, openPanel, setField, settled, run } from './browser.mjs';

const [labrador, screenshot] = process.argv.slice(2);
const work = mkdtempSync(join(tmpdir(), 'labrador-e2e-user-'));
let server;
let browser;
let context;
let page;
let url;
let address;
const pageErrors = [];

test.before(async () => {
  ({ server, url, address } = await startServer(labrador));
  browser = await openBrowser();
  context = await browser.newContext({ viewport: { width: 1500, height: 1100 }, acceptDownloads: true });
  page = await context.newPage();
  page.on('pageerror', (e) => pageErrors.push(e.stack));
  await page.goto(address);
  await page.waitForSelector('body[data-ready=true]');
});

test.afterEach(() => assert.deepEqual(pageErrors.splice(0), []));

test.after(async () => {
  await browser?.close();
  server?.kill('SIGTERM');
});

// Clicks what downloads a file and gives the file's bytes and name.
async function downloaded(click) {
  const [download] = await Promise.all([page.waitForEvent('download'), click()]);
  const file = join(work, `${Date.now()}-${download.suggestedFilename()}`);
  await download.saveAs(file);
  return { name: download.suggestedFilename(), bytes: readFileSync(file) };
}

// The resolved scenario.toml of a run, as the server sends it: the sander's
// wheelsets of each vehicle, in train order.
async function sandedWheelsets(id) {
  const toml = await (await page.request.get(`${url}api/runs/${id}/files/scenario.toml`)).text();
  return toml.split('[[train.vehicles]]').slice(1).map((block) => /^\s*wheelsets = \[(.*)\]/m.exec(block)[1].trim());
}

const fieldSelector = (key) => `[data-field="${key}"] input`;

// Waits until the session has been saved after `since` (a Date.now()).
const savedAfter = (since) => page.waitForFunction((t) => Number(document.body.dataset.saved ?? 0) > t, since);

test('a sander on vehicle 2 only: the run\'s scenario has it there alone', async () => {
  await page.selectOption('#start', 'class158-tare');
  await settled(page);
  await setField(page, 'train.units', '2');
  await openPanel(page, 'sander');
  const target = page.locator('[data-panel=sander] .vehicle-target');
  // Every selector of [[train.overrides]]: the train's 4 vehicles, the first
  // and second of every unit, and each vehicle name.
  assert.deepEqual(await target.locator('option').allTextContents(), ['all vehicles',
    'vehicle 1 (DMSL)', 'vehicle 2 (DMS)', 'vehicle 3 (DMSL)', 'vehicle 4 (DMS)',
    'vehicle 1 of every unit (DMSL)', 'vehicle 2 of every unit (DMS)', 'every DMSL', 'every DMS']);
  await target.selectOption('2');
  await setField(page, 'train.vehicles[].sander.wheelsets', '1');
  assert.deepEqual(await page.evaluate(() => window.labrador.edited.train.overrides), [{ vehicle: 2, sander: { wheelsets: [1] } }]);
  assert.match(await page.textContent('[data-panel=sander] .overrides-note'), /vehicle 2: sander\.wheelsets/);
  const sanded = await run(page);
  assert.deepEqual(await sandedWheelsets(sanded.id), ['', '1', '', '']);
  // WSP on the leading vehicle of every unit: vehicles 1 and 3.
  await openPanel(page, 'wsp');
  await page.locator('[data-panel=wsp] .vehicle-target').selectOption('unit_vehicle:1');
  await page.locator('[data-field="train.vehicles[].wsp.enabled"] input').check();
  await settled(page);
  const wsp = await page.evaluate(() => window.labrador.resolved.train.vehicles.map((v) => v.wsp.enabled));
  assert.deepEqual(wsp, [true, false, true, false]);
  // Back to all vehicles: the field shows vehicle 1's value, not the override's.
  await page.locator('[data-panel=sander] .vehicle-target').selectOption('all');
  assert.equal(await page.inputValue(fieldSelector('train.vehicles[].sander.wheelsets')), '');
});

test('a warning is said beside its field and in the banner, in plain words', async () => {
  await setField(page, 'environment.initial_speed', '75');
  assert.equal(await page.textContent('#status'), 'scenario OK, 1 warning');
  assert.ok(await page.locator('#banner').isVisible());
  const banner = await page.textContent('#banner');
  assert.match(banner, /^Warning: 'environment\.initial_speed' = 75: /);
  assert.doesNotMatch(banner, /request scenario|\{"key"/);
  const warning = await page.textContent('[data-field="environment.initial_speed"] .field-warning');
  assert.match(warning, /^Warning: 'environment\.initial_speed' = 75: /);
  // The banner is in view without scrolling, above the panels.
  const box = await page.locator('#banner').boundingBox();
  assert.ok(box.y >= 0 && box.y < 200, `banner at y = ${box.y}`);
});

test('an error replaces the stale hint under its field and has no internal prefix', async () => {
  const field = page.locator('[data-field="environment.initial_speed"]');
  assert.match(await field.locator('.hint').textContent(), /= 75 m\/s/);
  await setField(page, 'environment.initial_speed', '60 mhp');
  assert.match(await field.getAttribute('class'), /invalid/);
  assert.equal(await field.locator('.hint').textContent(), '');
  assert.match(await field.locator('.error').textContent(), /^'environment\.initial_speed' = "60 mhp": .*unknown unit "mhp"/);
  assert.doesNotMatch(await page.textContent('#banner'), /request scenario/);
  assert.match(await page.textContent('#banner'), /unknown unit "mhp"/);
  assert.equal(await field.locator('.field-warning').textContent(), '');
  await setField(page, 'environment.initial_speed', '60 mph');
  assert.doesNotMatch(await field.getAttribute('class'), /invalid/);
  assert.ok(await page.locator('#banner').isHidden());
});

// The display unit of a quantity, chosen in the header.
const chooseUnit = (quantity, unit) => page.selectOption(`#units select[data-quantity=${quantity}]`, unit);

test('display units: km/h in a field, a plot axis and the table; kg/min sand rate; unlimited', async () => {
  const last = await run(page);
  await chooseUnit('speed', 'km/h');
  // A field not edited shows its resolved value in km/h; the edited one as typed.
  await setField(page, 'environment.initial_speed', '');
  assert.equal(await page.inputValue(fieldSelector('environment.initial_speed')), '144.841 km/h');  // 90 mph, the preset's
  assert.equal(await page.textContent('[data-field="environment.initial_speed"] .unit'), 'km/h');
  await setField(page, 'environment.initial_speed', '60 mph');
  assert.equal(await page.inputValue(fieldSelector('environment.initial_speed')), '60 mph');
  // The speed plot's axis and readout.
  const speedPlot = await page.evaluate(() => {
    const { chart } = [...window.labrador.charts.values()][0];
    return { label: chart.axes[1].label, ticks: chart.axes[1].values(chart, [26.8224 / 2, 26.8224]), x: chart.axes[0].label };
  });
  assert.equal(speedPlot.label, 'km/h');
  assert.deepEqual(speedPlot.ticks, ['48.3', '96.6']);
  assert.equal(speedPlot.x, 'distance [m]');
  // The comparison table.
  const summary = await page.evaluate(() => window.labrador.runs.at(-1).summary);
  assert.equal(await page.textContent(`td[data-measure="Initial speed"][data-run="${last.id}"] .value`),
    String(Number((summary.initial_speed_m_s * 3.6).toPrecision(5))));
  assert.match(await page.textContent('#compare-table tbody tr:last-child th'), /Initial speed km\/h/);
  // Sand rate: 1/30 kg/s is 2 kg/min; a bare number typed is in the unit shown.
  await chooseUnit('sandRate', 'kg/min');
  await openPanel(page, 'sander');
  assert.equal(await page.inputValue(fieldSelector('train.vehicles[].sander.rate')), '2 kg/min');
  await setField(page, 'train.vehicles[].sander.rate', '3');
  assert.equal(await page.evaluate(() => window.labrador.edited.train.all_vehicles.sander.rate), '3 kg/min');
  assert.match(await page.textContent('[data-field="train.vehicles[].sander.rate"] .hint'), /= 0\.05 kg\/s/);
  assert.equal(await page.inputValue(fieldSelector('train.vehicles[].sander.max_speed')), 'unlimited');
  // Distances in yards on the distance axis.
  await chooseUnit('distance', 'yd');
  assert.equal(await page.evaluate(() => [...window.labrador.charts.values()][0].chart.axes[0].label), 'distance [yd]');
  await chooseUnit('distance', 'm');
  await setField(page, 'train.vehicles[].sander.rate', '');
});

test('exports: a plot as PNG and SVG, the tables as CSV, a run\'s report', async () => {
  const id = (await run(page)).id;
  const png = await downloaded(() => page.locator('.plot').first().locator('.export-png').click());
  assert.match(png.name, /\.png$/);
  assert.deepEqual([...png.bytes.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  const [width, height] = [png.bytes.readUInt32BE(16), png.bytes.readUInt32BE(20)];
  assert.ok(width >= 300 && height >= 240, `${width}×${height}`);
  assert.ok(png.bytes.length > 5000, `${png.bytes.length} bytes`);
  const svg = await downloaded(() => page.locator('.plot').first().locator('.export-svg').click());
  const parsed = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    return { error: doc.querySelector('parsererror')?.textContent ?? null, root: doc.documentElement.tagName,
      lines: doc.querySelectorAll('polyline').length, text: doc.documentElement.textContent };
  }, svg.bytes.toString());
  assert.equal(parsed.error, null);
  assert.equal(parsed.root, 'svg');
  assert.ok(parsed.lines >= 1);
  assert.match(parsed.text, /km\/h/);
  const csv = (await downloaded(() => page.click('#export-runs'))).bytes.toString().trim().split('\r\n').map((l) => l.split(','));
  const labels = await page.evaluate(() => window.labrador.runs.map((r) => r.label));
  assert.deepEqual(csv[0], ['measure', 'unit', ...labels]);
  assert.deepEqual(csv[1].slice(0, 2), ['Stopping distance', 'm']);
  assert.equal(Number(csv[1].at(-1)), await page.evaluate(() => window.labrador.runs.at(-1).summary.stopping_distance_m));
  const summary = (await downloaded(() => page.locator(`th[data-run="${id}"] .run-summary-csv`).click())).bytes.toString();
  assert.match(summary, /^key,value\r\n/);
  assert.match(summary, /\r\nstopping_distance_m,\d/);
  const report = (await downloaded(() => page.locator(`th[data-run="${id}"] .run-report`).click())).bytes.toString();
  assert.match(report, /^<!doctype html>/);
  assert.doesNotMatch(report, /<script|src="http/);
  assert.ok((report.match(/<svg /g) ?? []).length >= 2, 'the report holds the plots');
  assert.match(report, /<pre class="scenario"># Resolved scenario written by labrador[^]*\[\[train\.vehicles\]\]/);
  assert.match(report, /Stopping distance<\/th><td>\d/);
  // The run's files say what they are.
  assert.deepEqual(await page.locator(`th[data-run="${id}"] .run-status a`).allTextContents(),
    ['time series (CSV)', 'events (CSV)', 'summary (JSON)', 'scenario (TOML)']);
});

test('a long run label is shown whole', async () => {
  const id = await page.evaluate(() => window.labrador.runs.at(-1).id);
  const input = page.locator(`th[data-run="${id}"] input.label`);
  const text = '2 sanders (ws1+ws4 of each car), WSP release at 5 %';
  await input.fill(text);
  await input.press('Tab');
  const shown = page.locator(`th[data-run="${id}"] input.label`);
  assert.equal(await shown.inputValue(), text);
  assert.equal(await shown.getAttribute('title'), text);
  const fits = await shown.evaluate((e) => e.scrollWidth <= e.clientWidth);
  assert.ok(fits, 'the label is not cut');
});

test('reload: the scenario and the kept runs come back; a run the server forgot is run again', async () => {
  const before = await page.evaluate(() => ({ edited: window.labrador.edited, runs: window.labrador.runs.map((r) => ({ id: r.id, label: r.label, d: r.summary.stopping_distance_m })) }));
  assert.ok(before.runs.length >= 1);
  const since = Date.now();
  await page.locator(`th[data-run="${before.runs.at(-1).id}"] .keep`).check();
  await savedAfter(since);
  await page.reload();
  await page.waitForSelector('body[data-ready=true]');
  const after = await page.evaluate(() => ({ edited: window.labrador.edited, runs: window.labrador.runs.map((r) => ({ id: r.id, label: r.label, d: r.summary.stopping_distance_m })) }));
  assert.deepEqual(after.edited, before.edited);
  assert.deepEqual(after.runs, before.runs);
  assert.equal(await page.inputValue(fieldSelector('environment.initial_speed')), '60 mph');
  assert.equal(await page.locator('#units select[data-quantity=speed]').inputValue(), 'km/h');
  await page.waitForFunction(() => Number(document.querySelector('.plot')?.dataset.runs) === window.labrador.runs.length);
  // The server forgets the runs (as after a restart): they are run again, same results.
  for (const r of before.runs) await page.request.delete(`${url}api/runs/${r.id}`);
  await page.reload();
  await page.waitForSelector('body[data-ready=true]');
  const rerun = await page.evaluate(() => window.labrador.runs.map((r) => ({ id: r.id, label: r.label, d: r.summary.stopping_distance_m })));
  assert.deepEqual(rerun.map((r) => [r.label, r.d]), before.runs.map((r) => [r.label, r.d]));
  assert.ok(rerun.every((r, i) => r.id !== before.runs[i].id));
  assert.match(await page.textContent('#status'), /run again: the server no longer had them/);
});

test('after a server restart the runs are run again, even where the new server has a run of their id', async () => {
  const runs = () => page.evaluate(() => window.labrador.runs.map((r) => ({ id: r.id, label: r.label, d: r.summary.stopping_distance_m })));
  const before = await runs();
  const { port } = new URL(url);
  const token = new URL(address).searchParams.get('token');
  const stopped = new Promise((resolve) => { server.once('exit', resolve); });
  server.kill('SIGTERM');
  await stopped;
  ({ server } = await startServer(labrador, ['--token', token], Number(port)));
  // The new server numbers its runs from r1 again: one of them takes the kept run's id.
  const highest = Math.max(...before.map((r) => Number(r.id.slice(1))));
  for (let i = 1; i <= highest; ++i) {
    await page.request.post(`${url}api/runs?wait=10000`, { data: { scenario: { train: { preset: 'class153' } }, label: 'another' } });
  }
  await page.reload();
  await page.waitForSelector('body[data-ready=true]');
  const after = await runs();
  assert.deepEqual(after.map((r) => [r.label, r.d]), before.map((r) => [r.label, r.d]));
  assert.match(await page.textContent('#status'), /run again: the server no longer had them/);
});

test('a share link opens the set-up in a fresh browser', async () => {
  await page.click('#share');
  const link = await page.inputValue('#share-link');
  assert.match(link, /#setup=[A-Za-z0-9_-]+$/);
  const edited = await page.evaluate(() => window.labrador.edited);
  const layout = await page.evaluate(() => window.labrador.layout.map((p) => [p.x, p.series]));
  const fresh = await browser.newContext({ viewport: { width: 1200, height: 900 } });
  try {
    const other = await fresh.newPage();
    await other.goto(address);  // the token, as anyone the link is sent to has it
    await other.waitForSelector('body[data-ready=true]');
    await other.goto(link);
    await other.waitForSelector('body[data-ready=true]');
    assert.deepEqual(await other.evaluate(() => window.labrador.edited), edited);
    assert.deepEqual(await other.evaluate(() => window.labrador.layout.map((p) => [p.x, p.series])), layout);
    assert.equal(await other.locator('#units select[data-quantity=speed]').inputValue(), 'km/h');
    assert.equal(await other.inputValue(fieldSelector('environment.initial_speed')), '60 mph');
    assert.equal(await other.evaluate(() => location.hash), '');
  } finally {
    await fresh.close();
  }
});

const sweepDone = () => page.waitForFunction(() => /^done/.test(document.querySelector('.sweep-status').textContent), null, { timeout: 120000 });

test('a second sweep is overlaid on the first, and both are kept', async () => {
  await page.locator('#sweep-panel').evaluate((d) => { d.open = true; });
  await page.fill('.sweep-key', 'environment.initial_speed');
  await page.fill('.sweep-values', '40 mph, 60 mph');
  await page.click('.run-sweep');
  await sweepDone();
  await page.fill('.sweep-key', 'environment.initial_speed');
  await page.fill('.sweep-values', '50 mph, 70 mph');
  await page.click('.run-sweep');
  await page.waitForFunction(() => document.querySelector('#sweep').dataset.sweeps === '2' && /^done/.test(document.querySelector('.sweep-status').textContent));
  assert.equal(await page.getAttribute('#sweep', 'data-points'), '4');
  assert.equal(await page.locator('.sweep-list li').count(), 2);
  // Two sweeps and their EN 14531-1 estimates.
  assert.equal(await page.locator('.sweep-chart .u-legend .u-series').count(), 5);
  const csv = (await downloaded(() => page.click('.sweep-csv'))).bytes.toString().split('\r\n');
  assert.equal(csv[0], 'sweep,key,value,Stopping distance [m],EN 14531-1 mean value,run');
  assert.equal(csv.filter((l) => l).length, 5);
});

test('a list-valued key and a second key can be swept', async () => {
  while (await page.locator('.remove-sweep').count()) await page.locator('.remove-sweep').first().click();
  await page.fill('.sweep-key', 'train.sanded_axles');
  await page.fill('.sweep-values', '[1], [1, 5]');
  await page.click('.run-sweep');
  await sweepDone();
  assert.equal(await page.getAttribute('#sweep', 'data-points'), '2', await page.textContent('.sweep-status'));
  assert.deepEqual(await page.locator('.sweep-table tr td:nth-child(1)').allTextContents(), ['1', '1, 5']);
  // Stopping distance against initial speed, for a train of 1 and of 2 units.
  await page.fill('.sweep-key', 'environment.initial_speed');
  await page.fill('.sweep-values', '40 mph, 60 mph');
  await page.fill('.sweep-key2', 'train.units');
  await page.fill('.sweep-values2', '1, 2');
  await page.click('.run-sweep');
  await page.waitForFunction(() => document.querySelector('#sweep').dataset.sweeps === '3' && /^done/.test(document.querySelector('.sweep-status').textContent), null, { timeout: 120000 });
  const labels = await page.locator('.sweep-list li').allTextContents();
  assert.match(labels[1], /train\.units = 1/);
  assert.match(labels[2], /train\.units = 2/);
  await page.fill('.sweep-key2', '');
  await page.fill('.sweep-values2', '');
  // Kept with the session: the save that has all three, finished (an
  // earlier save, while the two-key sweep ran, has fewer).
  const savedSweeps = () => page.evaluate(async () => {
    const { loadSession } = await import('/assets/session.js');
    return ((await loadSession())?.sweeps ?? []).filter((w) => w.result.status === 'done').length;
  });
  for (const until = Date.now() + 60000; (await savedSweeps()) !== 3;) {
    assert.ok(Date.now() < until, 'the three sweeps are saved within a minute');
    await page.waitForTimeout(100);
  }
  await page.reload();
  await page.waitForSelector('body[data-ready=true]');
  assert.equal(await page.getAttribute('#sweep', 'data-sweeps'), '3');
  if (screenshot) {
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.screenshot({ path: screenshot });
  }
});
