// The workbench in a real browser (issue #9 §3 and "Done when"): node
// tests/e2e/workbench.test.mjs LABRADOR_EXE [SCREENSHOT.png [COMPARE.png]]
// (COMPARE.png: the Compare panel's screenshot). Every step is
// done through the page as a user does it; results are compared with
// `labrador run` of the same scenario, saved from the page.
import test from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startServer, openBrowser, openPanel, setField, setCell, settled, run } from './browser.mjs';
import { formatNumber } from '../../web/units.js';

const [labrador, screenshot, compareScreenshot] = process.argv.slice(2);
const work = mkdtempSync(join(tmpdir(), 'labrador-e2e-'));
let server;
let browser;
let page;
let url;
let address;
const pageErrors = [];  // uncaught in the page: each fails the test it happened in

// `labrador run` of a TOML file: its summary.json.
function cliSummary(file) {
  const out = join(work, `run-${Math.random().toString(36).slice(2)}`);
  execFileSync(labrador, ['run', file, '-o', out, '--force', '-q']);
  return JSON.parse(readFileSync(join(out, 'summary.json'), 'utf8'));
}

async function saveScenario() {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#save')]);
  const file = join(work, `saved-${Date.now()}.toml`);
  await download.saveAs(file);
  return file;
}

// Types a kept run's label in the comparison table, as a user does.
async function label(id, text) {
  await page.locator(`th[data-run="${id}"] input.label`).fill(text);
  await page.locator(`th[data-run="${id}"] input.label`).press('Tab');
}

const shownValue = (measure, run) => page.textContent(`td[data-measure="${measure}"][data-run="${run}"] .value`);
const plotData = (index) => page.locator('.plot').nth(index).evaluate((e) => ({ ...e.dataset }));

test.before(async () => {
  ({ server, url, address } = await startServer(labrador));
  browser = await openBrowser();
  page = await browser.newPage({ viewport: { width: 1500, height: 1100 }, acceptDownloads: true });
  page.on('pageerror', (e) => pageErrors.push(e.stack));
  await page.goto(address);
  await page.waitForSelector('body[data-ready=true]');
});

test.afterEach(() => assert.deepEqual(pageErrors.splice(0), []));

test.after(async () => {
  await browser?.close();
  server?.kill('SIGTERM');
});

test('Class 158 at 75 mph over a wet segment stops where labrador run stops', async () => {
  await page.selectOption('#start', 'class158-tare');
  await settled(page);
  await setField(page, 'environment.initial_speed', '75 mph');
  assert.match(await page.textContent('[data-field="environment.initial_speed"] .hint'), /33\.53 m\/s/);
  // WSP on every vehicle ("apply to all"), as the default scenario has it.
  await openPanel(page, 'wsp');
  await page.locator('[data-field="train.vehicles[].wsp.enabled"] input').check();
  await settled(page);
  // The wet segment: dry to 300 m, wet (μ0 0.06) to 600 m, dry after.
  await page.click('[data-table="environment.adhesion"] .add-row');
  await page.click('[data-table="environment.adhesion"] .add-row');
  await settled(page);
  await setCell(page, 'environment.adhesion[0].to', '300 m');
  await setCell(page, 'environment.adhesion[1].from', '300 m');
  await setCell(page, 'environment.adhesion[1].to', '600 m');
  await setCell(page, 'environment.adhesion[1].condition', 'wet');
  await setCell(page, 'environment.adhesion[1].mu0', '0.06');
  await setCell(page, 'environment.adhesion[2].from', '600 m');
  assert.equal(await page.locator('#problems li.problem').count(), 0, await page.textContent('#problems'));

  const first = await run(page);
  const summary = await page.evaluate(() => window.labrador.runs.at(-1).summary);
  // The saved (edited) scenario and the run's resolved scenario.toml both give,
  // through the CLI, the page's stopping distance to the last bit.
  const cli = cliSummary(await saveScenario());
  assert.equal(summary.stopping_distance_m, cli.stopping_distance_m);
  const resolved = join(work, 'resolved.toml');
  const response = await page.request.get(`${url}api/runs/${first.id}/files/scenario.toml`);
  execFileSync('tee', [resolved], { input: await response.text(), stdio: ['pipe', 'ignore', 'inherit'] });
  assert.equal(cliSummary(resolved).stopping_distance_m, cli.stopping_distance_m);
  // The comparison table shows it (5 significant digits).
  assert.equal(Number(await shownValue('Stopping distance', first.id)), Number(cli.stopping_distance_m.toPrecision(5)));
  assert.ok(summary.wsp.cycles > 0, 'the wet segment makes the WSP work');
});

test('a plot of ws1 creepage against distance has data', async () => {
  await page.click('.add-plot');
  const plot = page.locator('.plot').last();
  await plot.locator('.x-axis').selectOption('position');
  await plot.locator('.quantity').selectOption('wheelset:creepage');
  await plot.locator('.which').fill('1');
  await plot.locator('.add-series').click();
  await page.waitForFunction(() => Number(document.querySelector('.plot:last-of-type')?.dataset.points) > 0);
  const data = await plotData(2);
  assert.equal(data.x, 'position');
  assert.equal(data.series, '1');
  assert.ok(Number(data.points) > 100, `${data.points} points`);
  assert.equal(await plot.locator('.chip').textContent(), 'ws[1].creepage✕');
  assert.equal(await plot.locator('canvas').count(), 1);
});

// Each chart's x range and, at its cursor, the index, x and legend readouts.
const charts = () => page.evaluate(() => [...window.labrador.charts.values()].map(({ plot, chart }) => ({
  x: plot.x,
  min: chart.scales.x.min,
  max: chart.scales.x.max,
  width: chart.over.clientWidth,
  idx: chart.cursor.idx,
  at: chart.cursor.idx === null || chart.cursor.idx === undefined ? null : chart.data[0][chart.cursor.idx],
  names: chart.series.slice(1).map((s) => s.label.replace(/^.*: /, '')),
  shown: [...chart.root.querySelectorAll('.u-legend .u-series .u-value')].map((e) => e.textContent),
})));
const overPlot = async (index) => page.locator('.plot').nth(index).locator('.u-over').boundingBox();

test('zoom and pan on one plot move the plots with the same x axis', async () => {
  // Plots 1 and 3 are against distance, plot 2 against time.
  const before = await charts();
  assert.deepEqual(before.map((c) => c.x), ['position', 'time', 'position']);
  // Drag-select a part of plot 1's x axis: plot 3 shows the same range, plot 2 keeps its own.
  const box = await overPlot(0);
  await page.mouse.move(box.x + box.width * 0.3, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.6, box.y + box.height / 2, { steps: 5 });
  await page.mouse.up();
  const zoomed = await charts();
  assert.ok(zoomed[0].max - zoomed[0].min < 0.5 * (before[0].max - before[0].min), `${zoomed[0].min}–${zoomed[0].max}`);
  assert.equal(zoomed[2].min, zoomed[0].min);
  assert.equal(zoomed[2].max, zoomed[0].max);
  assert.deepEqual([zoomed[1].min, zoomed[1].max], [before[1].min, before[1].max]);
  // The wheel zooms out about the cursor, on both distance plots.
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.wheel(0, 100);
  const wheeled = await charts();
  assert.ok(wheeled[0].max - wheeled[0].min > zoomed[0].max - zoomed[0].min);
  assert.deepEqual([wheeled[2].min, wheeled[2].max], [wheeled[0].min, wheeled[0].max]);
  // Shift-drag on plot 3 pans: the same width, moved, and plot 1 follows.
  const third = await overPlot(2);
  await page.keyboard.down('Shift');
  await page.mouse.move(third.x + third.width * 0.6, third.y + third.height / 2);
  await page.mouse.down();
  await page.mouse.move(third.x + third.width * 0.4, third.y + third.height / 2, { steps: 5 });
  await page.mouse.up();
  await page.keyboard.up('Shift');
  const panned = await charts();
  const width = wheeled[2].max - wheeled[2].min;
  assert.ok(Math.abs(panned[2].max - panned[2].min - width) < 1e-9 * width, `width ${panned[2].max - panned[2].min}, was ${width}`);
  assert.ok(panned[2].min > wheeled[2].min, 'dragging left moves the view to larger distances');
  assert.deepEqual([panned[0].min, panned[0].max], [panned[2].min, panned[2].max]);
  // Double-click resets the zoom.
  await page.mouse.dblclick(box.x + box.width / 2, box.y + box.height / 2);
  const reset = await charts();
  assert.deepEqual([reset[0].min, reset[0].max], [before[0].min, before[0].max]);
});

test('the cursor reads every plot at the hovered instant', async () => {
  const box = await overPlot(1);  // creepage against time
  await page.mouse.move(box.x + box.width * 0.37, box.y + box.height / 2);
  const shown = await charts();
  const run = await page.evaluate(() => {
    const r = window.labrador.runs[0];
    return { time: [...r.time], position: [...r.position], values: Object.fromEntries([...r.signals].map(([n, s]) => [n, [...s.values]])) };
  });
  // The hovered sample of the time plot, and the instant it stands for.
  const k = run.time.indexOf(shown[1].at);
  assert.ok(k > 0, `cursor at t = ${shown[1].at}`);
  shown.forEach((c, i) => {
    assert.notEqual(c.idx, null, `plot ${i + 1} has no cursor`);
    // Every plot's cursor is at that instant (to within a pixel of its own x axis)…
    const sample = run[c.x].indexOf(c.at);
    assert.ok(sample >= 0, `plot ${i + 1}: ${c.at} is not a sample`);
    assert.ok(Math.abs(c.at - run[c.x][k]) <= (1.5 * (c.max - c.min)) / c.width, `plot ${i + 1}: ${c.at}, hovered ${run[c.x][k]}`);
    // … and its readout shows the run's values there.
    c.names.forEach((name, j) => assert.equal(c.shown[j + 1], formatNumber(run.values[name][sample], 4), `plot ${i + 1}, ${name}`));
  });
});

test('a second configuration with sanders is overlaid and compared', async () => {
  const firstId = await page.evaluate(() => window.labrador.runs[0].id);
  await page.locator(`th[data-run="${firstId}"] .keep`).check();
  await openPanel(page, 'sander');
  await setField(page, 'train.vehicles[].sander.wheelsets', '1');
  const second = await run(page);
  const runs = await page.evaluate(() => window.labrador.runs.map((r) => ({ id: r.id, summary: r.summary })));
  assert.equal(runs.length, 2);
  // Every plot overlays both runs.
  for (let i = 0; i < 3; ++i) assert.equal((await plotData(i)).runs, '2', `plot ${i + 1}`);
  assert.ok(runs[1].summary.sanding.sand_used_kg > 0);
  assert.equal(Number(await shownValue('Sand used', firstId)), 0);
  const difference = await page.textContent(`td[data-measure="Stopping distance"][data-run="${second.id}"] .diff`);
  const expected = runs[1].summary.stopping_distance_m - runs[0].summary.stopping_distance_m;
  assert.notEqual(expected, 0);
  assert.match(difference, expected < 0 ? /^−/ : /^\+/);
  assert.equal(Number(difference.replace(/^[−+]/, '').split(' ')[0]), Number(Math.abs(expected).toPrecision(4)));
});

test('mass = -3 t is marked on the field with the server\'s message', async () => {
  await openPanel(page, 'vehicle');
  await setField(page, 'train.vehicles[].mass', '-3 t');
  const field = page.locator('[data-field="train.vehicles[].mass"]');
  assert.match(await field.getAttribute('class'), /invalid/);
  assert.match(await field.locator('.error').textContent(), /expected a value ≥ 1000 kg/);
  await field.locator('.reset').click();
  await settled(page);
  assert.doesNotMatch(await field.getAttribute('class'), /invalid/);
});

test('a long run can be cancelled', async () => {
  // Coasting down 1 in 50 until the distance limit: tens of seconds of computing.
  await setField(page, 'environment.brake_demand.demand', 'release');
  await openPanel(page, 'simulation');
  await setField(page, 'simulation.time_limit', '86400 s');
  await setField(page, 'simulation.distance_limit', '2000 km');
  await setField(page, 'simulation.output_interval', '10 s');
  await setCell(page, 'environment.gradient[0].gradient', '-0.02');
  await page.click('#run');
  await page.waitForFunction(() => window.labrador.active?.status === 'running');
  await page.click('#cancel');
  await page.waitForFunction(() => !window.labrador.active);
  assert.equal(await page.evaluate(() => window.labrador.runs.at(-1).status), 'cancelled');
});

test('save the scenario: the TOML holds the edits with their units and reads back', async () => {
  const file = await saveScenario();
  const text = readFileSync(file, 'utf8');
  assert.match(text, /^preset = "class158-tare"$/m);
  assert.match(text, /^initial_speed = "75 mph"$/m);
  assert.match(text, /^demand = "release"$/m);
  assert.match(execFileSync(labrador, ['check', file]).toString(), /OK/);
});

test('Done when: a 4-car train with and without sanders on a leaf patch', async () => {
  while (await page.locator('.remove-run').count()) await page.locator('.remove-run').first().click();
  assert.equal(await page.evaluate(() => window.labrador.runs.length), 0);
  await page.selectOption('#start', 'class158-leaf-patch');
  await settled(page);
  await setField(page, 'train.units', '2');
  assert.equal(await page.evaluate(() => window.labrador.resolved.train.vehicles.length), 4);
  const without = await run(page);
  await page.locator(`th[data-run="${without.id}"] .keep`).check();
  await label(without.id, 'no sanders');
  await openPanel(page, 'sander');
  await setField(page, 'train.vehicles[].sander.wheelsets', '1');
  const withSanders = await run(page);
  await label(withSanders.id, 'sanders on ws1 of each car');
  const runs = await page.evaluate(() => window.labrador.runs.map((r) => r.summary));
  assert.equal(runs.length, 2);
  assert.equal(runs[0].sanding?.sand_used_kg ?? 0, 0);
  assert.ok(runs[1].sanding.sand_used_kg > 0);
  // Speed against distance (the first plot) and creepage (the others), both runs each.
  const plots = await page.locator('.plot').evaluateAll((nodes) => nodes.map((n) => ({ ...n.dataset, text: n.textContent })));
  assert.equal(plots[0].x, 'position');
  assert.match(plots[0].text, /speed/);
  assert.match(plots[2].text, /creepage/);
  for (const p of [plots[0], plots[1], plots[2]]) assert.equal(p.runs, '2');
  // Arrange for the screenshot: the two creepage plots side by side.
  for (const i of [1, 2]) await page.locator('.plot').nth(i).locator('button[title="Half or full width"]').click();
  await page.waitForFunction(() => document.querySelectorAll('.plot.half').length === 2 && document.querySelectorAll('.plot canvas').length === 3);
  await page.evaluate(() => window.scrollTo(0, 0));
  if (screenshot) await page.screenshot({ path: screenshot });
  // The saved scenario is the second configuration.
  const cli = cliSummary(await saveScenario());
  assert.equal(cli.stopping_distance_m, runs[1].stopping_distance_m);
});

test('a sweep of initial speed plots stopping distance against it', async () => {
  await page.locator('#sweep-panel').evaluate((d) => { d.open = true; });
  await page.fill('.sweep-key', 'environment.initial_speed');
  await page.fill('.sweep-values', '40 mph, 60 mph, 80 mph');
  await page.click('.run-sweep');
  await page.waitForFunction(() => /^done/.test(document.querySelector('.sweep-status').textContent), null, { timeout: 120000 });
  assert.equal(await page.getAttribute('#sweep', 'data-points'), '3', await page.textContent('.sweep-table'));
  const distances = (await page.locator('.sweep-table tr td:nth-child(2)').allTextContents()).map(Number);
  assert.equal(distances.length, 3);
  assert.ok(distances[0] < distances[1] && distances[1] < distances[2], distances.join(' < '));
  assert.equal(await page.locator('.sweep-chart canvas').count(), 1);
  // The EN 14531-1 mean value is drawn beside the simulated stopping distance (Fig. 9).
  assert.equal(await page.getAttribute('#sweep', 'data-estimate'), 'shown');
});

test('opening a TOML file fills the panels and runs to labrador run\'s stop', async () => {
  const library = await (await page.request.get(`${url}api/library/class158-leaf-patch`)).json();
  const file = join(work, 'opened.toml');
  writeFileSync(file, library.toml.replace('initial_speed = "60 mph"', 'initial_speed = "55 mph"').replace('mu0 = 0.03', 'mu0 = 0.04'));
  await page.setInputFiles('#open', file);
  await page.waitForFunction(() => window.labrador.edited.environment?.initial_speed === '55 mph');
  await settled(page);
  assert.equal(await page.inputValue('[data-field="environment.initial_speed"] input'), '55 mph');
  assert.equal(await page.inputValue('[data-path="environment.adhesion[1].mu0"]'), '0.04');
  assert.equal(await page.inputValue('[data-field="environment.brake_demand.demand"] input, [data-field="environment.brake_demand.demand"] select'), 'notch 3');
  await run(page);
  const summary = await page.evaluate(() => window.labrador.runs.at(-1).summary);
  assert.equal(summary.stopping_distance_m, cliSummary(file).stopping_distance_m);
});

test('auto-run re-runs after an edit and the summary follows', async () => {
  await page.check('#autorun');
  const before = await page.evaluate(() => ({ id: window.labrador.lastRun.id, summary: window.labrador.runs.at(-1).summary }));
  await setField(page, 'environment.initial_speed', '45 mph');
  await page.waitForFunction((id) => window.labrador.lastRun.id !== id, before.id, { timeout: 60000 });
  const after = await page.evaluate(() => window.labrador.runs.at(-1).summary);
  assert.ok(after.stopping_distance_m < before.summary.stopping_distance_m, `${after.stopping_distance_m} m after ${before.summary.stopping_distance_m} m`);
  // The re-run is of the edited scenario: labrador run of the saved file agrees.
  assert.equal(cliSummary(await saveScenario()).stopping_distance_m, after.stopping_distance_m);
  assert.equal(Number(await page.textContent(`td[data-measure="Stopping distance"][data-run="${await page.evaluate(() => window.labrador.lastRun.id)}"] .value`)),
    Number(after.stopping_distance_m.toPrecision(5)));
  // Two edits in one go start one run (debounced), of the last.
  const runs = await page.evaluate(() => window.labrador.runCount);
  const last = await page.evaluate(() => window.labrador.lastRun.id);
  await page.evaluate(() => {
    const input = document.querySelector('[data-field="environment.initial_speed"] input');
    for (const text of ['50 mph', '52 mph']) {
      input.value = text;
      input.dispatchEvent(new Event('change'));
    }
  });
  await page.waitForFunction((id) => window.labrador.lastRun.id !== id, last, { timeout: 60000 });
  await new Promise((resolve) => setTimeout(resolve, 1000));  // a second run would have started by now
  assert.equal(await page.evaluate(() => window.labrador.runCount), runs + 1);
  assert.equal(await page.evaluate(() => window.labrador.edited.environment.initial_speed), '52 mph');
  assert.equal(cliSummary(await saveScenario()).stopping_distance_m, await page.evaluate(() => window.labrador.runs.at(-1).summary.stopping_distance_m));
  await page.uncheck('#autorun');
});

test('the Compare panel compares kept runs and a configuration typed in, on the same draws', async () => {
  while (await page.locator('.remove-run').count()) await page.locator('.remove-run').first().click();
  await page.selectOption('#start', 'class158-leaf-patch');
  await settled(page);
  // Two kept runs: the leaf patch as it is, and with sanders on the leading wheelset of each car.
  const plain = await run(page);
  await page.locator(`th[data-run="${plain.id}"] .keep`).check();
  await label(plain.id, 'no sanders');
  await openPanel(page, 'sander');
  await setField(page, 'train.vehicles[].sander.wheelsets', '1');
  const sanded = await run(page);
  await page.locator(`th[data-run="${sanded.id}"] .keep`).check();
  await label(sanded.id, 'sanders on ws1');

  const panel = page.locator('#compare-study');
  await page.locator('#compare-panel').evaluate((d) => { d.open = true; });
  await panel.locator('.from-kept-runs').click();
  const items = panel.locator('[data-list=configurations] .compare-item');
  assert.equal(await items.count(), 2);
  assert.equal(await items.nth(0).locator('.item-name').inputValue(), 'no sanders');
  assert.ok(await items.nth(0).locator('.item-baseline').isChecked());
  assert.equal(await items.nth(0).locator('.item-settings').inputValue(), '');
  assert.match(await items.nth(1).locator('.item-settings').inputValue(), /sander\.wheelsets = \[?1\]?/);
  // A third typed in: the WSP releasing at 5 % slide.
  await panel.locator('.add-configuration').click();
  await items.nth(2).locator('.item-name').fill('WSP release at 5 %');
  await items.nth(2).locator('.item-settings').fill('train.all_vehicles.wsp.release_slide = 0.05');
  // The leaf patch's μ0 drawn, the same draws for every configuration.
  const vary = panel.locator('.compare-vary tr').first();
  await vary.locator('.vary-key').fill('environment.adhesion[1].mu0');
  await vary.locator('.vary-distribution').selectOption('uniform');
  await vary.locator('.vary-a').fill('0.02');
  await vary.locator('.vary-b').fill('0.06');
  await panel.locator('.compare-samples').fill('12');
  await panel.locator('.compare-limit').fill('425 m');

  // A mistake is said next to the panel, where it is.
  await items.nth(2).locator('.item-settings').fill('train.all_vehicles.wsp.release_slid = 0.05');
  await panel.locator('.run-compare').click();
  await page.waitForFunction(() => document.querySelector('#compare-study').dataset.state === 'refused');
  assert.match(await panel.locator('.compare-problems').textContent(), /^Configuration “WSP release at 5 %”, train\.all_vehicles\.wsp\.release_slid = 0\.05: .*did you mean 'release_slide'/);
  await items.nth(2).locator('.item-settings').fill('train.all_vehicles.wsp.release_slide = 0.05');

  // A long study is cancelled: its progress stops where it was.
  await panel.locator('.compare-samples').fill('2000');
  await panel.locator('.run-compare').click();
  await page.waitForFunction(() => document.querySelector('#compare-study').dataset.state === 'running');
  await panel.locator('.cancel-compare').click();
  await page.waitForFunction(() => document.querySelector('#compare-study').dataset.state === 'cancelled', null, { timeout: 30000 });
  assert.match(await panel.locator('.compare-status').textContent(), /^cancelled: \d+ of 6000 runs/);

  // Two model variants of what sand does to the rail.
  await panel.locator('.compare-samples').fill('12');
  for (const [name, law] of [['Lawton sand', 'sand_only'], ['sand layer', 'sand_layer']]) {
    await panel.locator('.add-variant').click();
    const variant = panel.locator('[data-list=variants] .compare-item').last();
    await variant.locator('.item-name').fill(name);
    await variant.locator('.item-settings').fill(`environment.conditioning.law = "${law}"`);
  }
  await panel.locator('.run-compare').click();
  await page.waitForFunction(() => document.querySelector('#compare-study').dataset.state === 'done', null, { timeout: 120000 });
  assert.match(await panel.locator('.compare-status').textContent(), /^done: 72 of 72 runs/);

  // The ranking: every configuration under each variant, ranks 1 to 3.
  const ranking = panel.locator('.compare-ranking tbody tr');
  assert.equal(await ranking.count(), 3);
  for (let i = 0; i < 3; ++i) {
    const ranks = (await ranking.nth(i).locator('td.rank').allTextContents()).map(Number);
    assert.equal(ranks.length, 2);
    for (const r of ranks) assert.ok(r >= 1 && r <= 3);
  }
  assert.match(await panel.locator('tr[data-configuration="no sanders"] th').textContent(), /baseline/);
  // A CDF per variant with a curve per configuration, and the interval figures.
  assert.equal(await panel.locator('.compare-cdf canvas').count(), 2);
  assert.equal(await panel.locator('.compare-cdf').first().getAttribute('data-series'), '3');
  assert.equal(await panel.locator('.compare-intervals').count(), 2);
  assert.equal(await panel.locator('.compare-intervals').first().locator('g.interval').count(), 4);
  // Each exports: the CDF as PNG, the intervals as SVG.
  const [cdf] = await Promise.all([page.waitForEvent('download'), panel.locator('.compare-cdf .export-png').first().click()]);
  const png = readFileSync(await cdf.path());
  assert.deepEqual([...png.subarray(0, 4)], [0x89, 0x50, 0x4e, 0x47]);
  assert.ok(png.readUInt32BE(16) >= 300, `${png.readUInt32BE(16)} px wide`);
  const [intervals] = await Promise.all([page.waitForEvent('download'), panel.locator('.compare-intervals .export-svg').first().click()]);
  const svgText = readFileSync(await intervals.path(), 'utf8');
  assert.match(svgText, /^<svg xmlns="http:\/\/www\.w3\.org\/2000\/svg"/);
  assert.equal((svgText.match(/<g class="interval"/g) ?? []).length, 4);
  // report.html downloads, with the study's configurations and its figures.
  const [download] = await Promise.all([page.waitForEvent('download'), panel.locator('a[data-file="report.html"]').click()]);
  const report = join(work, 'report.html');
  await download.saveAs(report);
  const html = readFileSync(report, 'utf8');
  for (const name of ['no sanders', 'sanders on ws1', 'WSP release at 5 %', 'sand layer']) assert.ok(html.includes(name), name);
  assert.ok((html.match(/<svg/g) ?? []).length >= 4);

  if (compareScreenshot) {
    // The whole page's picture, cut to the panel: the sticky header stays at the top, not over it.
    await page.evaluate(() => window.scrollTo(0, 0));
    const box = await page.locator('#compare-panel').boundingBox();
    await page.screenshot({ path: compareScreenshot, fullPage: true, clip: box });
  }
});

test('a sanding run shows its model choices, its sanding and its spread under the other choices', async () => {
  await page.selectOption('#start', 'class158-low-adhesion-wsp-sanding');
  await settled(page);
  const sanded = await run(page);
  const summary = await page.evaluate(() => window.labrador.runs.at(-1).summary);
  assert.ok(summary.sanding.sanding_time_s > 0, 'the low-adhesion section makes the sanders lay sand');
  const choices = await page.textContent('#model-choices');
  for (const v of Object.values(summary.model_choices)) assert.ok(choices.includes(v), `${v} in "${choices}"`);
  assert.match(await page.textContent('#sanding'), / g\/m \(wheelset 1\)/);
  assert.equal(Number(await shownValue('Sanding time', sanded.id)), Number(summary.sanding.sanding_time_s.toPrecision(5)));
  // The spread, once the server has rerun the scenario under each alternative.
  await page.waitForFunction(() => /under other model choices \d/.test(document.querySelector('#model-spread').textContent), null, { timeout: 120000 });
  const spread = await (await page.request.get(`${url}api/runs/${sanded.id}/model-spread`)).json();
  assert.equal(spread.status, 'done');
  const shown = await page.textContent('#model-spread');
  const round = (x) => String(Number(x.toPrecision(4)));
  assert.ok(shown.startsWith(`Stopping distance ${round(summary.stopping_distance_m)} m; under other model choices `
    + `${round(spread.smallest_m)}–${round(spread.largest_m)} m (shortest with `), shown);
  assert.ok(spread.smallest_m < spread.largest_m);
});
