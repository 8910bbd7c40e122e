// Shared by the workbench's browser test and its measurement script: starts
// `labrador serve --port 0`, reads the address it prints — `url`, the
// server's root, and `address`, the page with the token that its first load
// turns into a cookie (docs/workbench.md, "Security") — and opens Debian's
// chromium through playwright-core (web/node_modules; its own browser
// download is never used).
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';

const require = createRequire(new URL('../../web/package.json', import.meta.url));
const { chromium } = require('playwright-core');

// `port`: 0 for any free one; a given port and `--token` in `args` start a
// server where one was (a restart, as the page meets it).
export async function startServer(labrador, args = [], port = 0) {
  const server = spawn(labrador, ['serve', '--port', String(port), ...args], { stdio: ['ignore', 'pipe', 'inherit'] });
  const address = await new Promise((resolve, reject) => {
    let out = '';
    const timer = setTimeout(() => reject(new Error(`labrador serve printed no URL in 20 s: ${out}`)), 20000);
    server.stdout.on('data', (chunk) => {
      out += chunk;
      const m = /http:\/\/\S+/.exec(out);
      if (m) {
        clearTimeout(timer);
        resolve(m[0]);
      }
    });
    server.on('exit', (code) => reject(new Error(`labrador serve exited with ${code}: ${out}`)));
  });
  return { server, url: address.split('?')[0], address };
}

export async function openBrowser() {
  return chromium.launch({ executablePath: process.env.LABRADOR_CHROMIUM ?? '/usr/bin/chromium', args: ['--no-sandbox'] });
}

// The page's state object (web/app.js exposes it as window.labrador).
export const pageState = (page, f) => page.evaluate(f);

// Waits for the check that an edit started (status "checking…") to answer.
export async function settled(page) {
  await page.waitForFunction(() => document.querySelector('#status').textContent !== 'checking…');
}

// Types into a panel field and leaves it, as a user does (the change event).
export async function setField(page, key, text) {
  const input = page.locator(`[data-field="${key}"] input, [data-field="${key}"] select`).first();
  if ((await input.evaluate((e) => e.tagName)) === 'SELECT') await input.selectOption(text);
  else {
    await input.fill(text);
    await input.press('Tab');
  }
  await settled(page);
}

export async function setCell(page, path, text) {
  const input = page.locator(`[data-path="${path}"]`);
  await input.fill(text);
  await input.press('Tab');
  await settled(page);
}

// Clicks Run and waits for the run to finish and the plots to be drawn.
export async function run(page) {
  const before = await page.evaluate(() => window.labrador.lastRun?.id ?? null);
  await page.click('#run');
  await page.waitForFunction((id) => (window.labrador.lastRun && window.labrador.lastRun.id !== id)
    || document.querySelector('#status').className === 'bad', before, { timeout: 60000 });
  const last = await page.evaluate(() => window.labrador.lastRun);
  if (!last || last.id === before) throw new Error(`the run failed: ${await page.textContent('#status')}`);
  return last;
}

export async function openPanel(page, group) {
  await page.locator(`[data-panel=${group}]`).evaluate((d) => { d.open = true; });
}
