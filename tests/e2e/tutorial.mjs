// docs/tutorial.md section 5, done through the page as it says: start from
// the leaf patch, make it 250–400 m, a sander on vehicle 1's first wheelset,
// run and keep it; a sander on vehicle 2's as well, run and keep; the runs
// table compares them. Fails where a step no longer works as written; ends
// with the screenshot the tutorial shows.
//
//   node tests/e2e/tutorial.mjs LABRADOR_EXE SCREENSHOT.png
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { startServer, openBrowser, openPanel, setField, setCell, settled, run } from './browser.mjs';

// Names a run in the runs table, as a user types it.
async function label(page, id, text) {
  const input = page.locator(`th[data-run="${id}"] input.label`);
  await input.fill(text);
  await input.press('Tab');
}

const [labrador, screenshot] = process.argv.slice(2);
if (!labrador || !screenshot) {
  console.error('usage: node tests/e2e/tutorial.mjs LABRADOR_EXE SCREENSHOT.png');
  process.exit(2);
}
const { server, address } = await startServer(labrador);
const browser = await openBrowser();
try {
  const page = await (await browser.newContext({ viewport: { width: 1500, height: 1250 } })).newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.stack));
  await page.goto(address);
  await page.waitForSelector('body[data-ready=true]');

  // 1–3. Start from the leaf patch, 250–400 m; one sander on vehicle 1; run, keep.
  await page.selectOption('#start', 'class158-leaf-patch');
  await settled(page);
  await openPanel(page, 'environment');
  await setCell(page, 'environment.adhesion[1].to', '400 m');
  await setCell(page, 'environment.adhesion[2].from', '400 m');
  await openPanel(page, 'sander');
  await page.locator('[data-panel=sander] .vehicle-target').selectOption('1');
  await setField(page, 'train.vehicles[].sander.wheelsets', '1');
  const one = await run(page);
  await page.locator(`th[data-run="${one.id}"] .keep`).check();
  await label(page, one.id, 'one sander');

  // 4. A sander on vehicle 2 (its wheelset 1) as well; run, keep.
  await page.locator('[data-panel=sander] .vehicle-target').selectOption('2');
  await setField(page, 'train.vehicles[].sander.wheelsets', '1');
  const two = await run(page);
  await page.locator(`th[data-run="${two.id}"] .keep`).check();
  await label(page, two.id, 'two sanders');

  // 5. The runs table has both, the second with its difference to the first.
  const runs = await page.evaluate(() => window.labrador.runs.filter((r) => r.kept).map((r) => r.summary.stopping_distance_m));
  assert.equal(runs.length, 2, 'two kept runs');
  assert.ok(runs[1] < runs[0] - 1, `the second sander shortens the stop (${runs})`);
  assert.equal(await page.locator(`#compare-table th[data-run="${two.id}"]`).count(), 1);
  assert.deepEqual(errors, []);
  // The figures the tutorial quotes are those the page shows.
  const quoted = `${runs[0].toFixed(1)} m against ${runs[1].toFixed(1)} m`;
  const tutorial = readFileSync(new URL('../../docs/tutorial.md', import.meta.url), 'utf8');
  assert.ok(tutorial.includes(quoted), `docs/tutorial.md does not say "${quoted}"`);

  assert.deepEqual(await page.evaluate(() => window.labrador.runs.filter((r) => r.kept).map((r) => r.label)), ['one sander', 'two sanders']);
  await page.locator('#compare-table').scrollIntoViewIfNeeded();
  await page.screenshot({ path: screenshot });
  console.log(`tutorial: the workbench steps work (${runs.map((d) => d.toFixed(1)).join(' m, ')} m); ${screenshot}`);
} finally {
  await browser.close();
  server.kill('SIGTERM');
}
