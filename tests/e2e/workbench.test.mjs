// The workbench in a real browser (issue #9 §3 and "Done when"): node
// tests/e2e/workbench.test.mjs LABRADOR_EXE [SCREENSHOT.png]. Every step is
// done through the page as a user does it; results are compared with
// `labrador run` of the same scenario, saved from the page.
import test from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { startServer, openBrowser, openPanel, setField, setCell, settled, run } from './browser.mjs';

const [labrador, screenshot] = process.argv.slice(2);
const work = mkdtempSync(join(tmpdir(), 'labrador-e2e-'));
let server;
let browser;
let page;
let url;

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

const shownValue = (measure, run) => page.textContent(`td[data-measure="${measure}"][data-run="${run}"] .value`);
const plotData = (index) => page.locator('.plot').nth(index).evaluate((e) => ({ ...e.dataset }));

test.before(async () => {
  ({ server, url } = await startServer(labrador));
  browser = await openBrowser();
  page = await browser.newPage({ viewport: { width: 1500, height: 1100 }, acceptDownloads: true });
  page.on('pageerror', (e) => { throw e; });
  await page.goto(url);
  await page.waitForSelector('body[data-ready=true]');
});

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
  const label = async (id, text) => {
    await page.locator(`th[data-run="${id}"] input.label`).fill(text);
    await page.locator(`th[data-run="${id}"] input.label`).press('Tab');
  };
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
