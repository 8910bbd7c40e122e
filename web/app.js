// The workbench page: wires the panels, the figure, the run comparison, the
// sweep and the Compare panel to the edited scenario and the server, keeps
// the session across reloads and opens shared links (docs/workbench.md).
import { get, post, received, ApiError } from './api.js';
import { el } from './dom.js';
import { panels as schemaPanels } from './schema.js';
import { createPanels } from './panels.js';
import { catalogue } from './signals.js';
import { createFigure } from './plots.js';
import { defaultLayout, serialise, deserialise } from './layout.js';
import { startRun, cancelRun, forgetRun, ensureSignals, freeHue, newRun } from './runs.js';
import { renderComparison } from './compareview.js';
import { createSweep } from './sweep.js';
import { createComparePanel } from './comparepanel.js';
import { renderResult } from './result.js';
import { toToml } from './toml.js';
import { display, formatDisplay, formatNumber, quantities, setDisplay } from './units.js';
import { linkedSetup, loadSession, savedRun, saveSession, shareLink } from './session.js';
import { flatSummary, runReport } from './report.js';
import { comparisonRows } from './compare.js';
import { rowDisplay } from './compareview.js';
import { csvText, download, fileName } from './export.js';

const $ = (selector) => document.querySelector(selector);
const state = {
  edited: {}, resolved: {}, problems: [], warnings: [], signals: [], catalogue: [], vehicleTarget: 'all',
  runs: [], baseline: null, active: null, runCount: 0, layout: loadLayout(), lastRun: null,
};
window.labrador = state;  // read by the browser tests and the measurement script

function loadLayout() {
  try {
    const saved = localStorage.getItem('labrador.layout');
    if (saved) return deserialise(saved);
  } catch { /* a layout from another version: start from the default */ }
  return defaultLayout();
}

const setStatus = (text, kind = '') => {
  $('#status').textContent = text;
  $('#status').className = kind;
};

let panelView;
let figure;
let checkTimer;
let checking = Promise.resolve(false);

// The banner under the header: every problem and warning in plain words (each
// is also said under its field).
function showProblems() {
  $('#problems').replaceChildren(...state.problems.map((p) => el('li', { class: 'problem' }, p.message)),
    ...state.warnings.map((w) => el('li', { class: 'warning' }, `Warning: ${typeof w === 'string' ? w : w.message}`)));
  $('#banner').hidden = !state.problems.length && !state.warnings.length;
}

// POST /api/check: the resolved scenario (every value, defaults filled in) and
// the signals it records, or the problems, each at its key path.
async function check() {
  try {
    const answer = await post('/api/check', { scenario: state.edited });
    state.resolved = answer.resolved;
    state.problems = [];
    state.warnings = answer.warnings ?? [];
    const before = state.catalogue.map((c) => `${c.id}:${c.count}`).join();
    state.signals = answer.signals;
    state.catalogue = catalogue(answer.signals);
    if (state.catalogue.map((c) => `${c.id}:${c.count}`).join() !== before) figure.render();
    showProblems();
    if (state.warnings.length) setStatus(`scenario OK, ${state.warnings.length} warning${state.warnings.length > 1 ? 's' : ''}`, 'warn');
    else setStatus('scenario OK');
    saveSoon();
    return true;
  } catch (e) {
    if (!(e instanceof ApiError)) throw e;
    state.problems = e.problems.length ? e.problems : [{ path: '', message: e.message }];
    state.warnings = [];
    showProblems();
    setStatus(`${state.problems.length} problem${state.problems.length > 1 ? 's' : ''} in the scenario`, 'bad');
    return false;
  } finally {
    panelView.refresh();
  }
}

// After an edit: check (debounced), then re-run if auto-run is on.
function changed() {
  setStatus('checking…');
  clearTimeout(checkTimer);
  checking = new Promise((resolve) => {
    checkTimer = setTimeout(async () => {
      const ok = await check();
      resolve(ok);
      if (ok && $('#autorun').checked) run();
    }, 250);
  });
}

async function run() {
  clearTimeout(checkTimer);
  if (!(await checking) && state.problems.length) return;
  if (state.active) await cancelRun(state.active).catch(() => {});
  const started = performance.now();
  const bytes = received.bytes;
  const label = `#${++state.runCount} ${state.edited.name ?? state.edited.train?.preset ?? 'scenario'}`;
  let run;
  try {
    run = await startRun(state.edited, label, freeHue(state.runs.filter((r) => r.kept)), state.signals, (r, progress) => {
      if (r !== state.active) return;
      $('#progress').value = progress.fraction ?? 0;
      setStatus(`${r.status}${progress.time !== undefined ? `: t = ${formatNumber(progress.time, 3)} s, ${formatDisplay(progress.position, 'm', 4, true)}, ${formatDisplay(progress.speed, 'm/s', 3)}` : ''}`);
    });
  } catch (e) {
    state.problems = e.problems ?? [];
    showProblems();
    panelView.refresh();
    setStatus(e.message, 'bad');
    return;
  }
  // A new run replaces the runs not kept for comparison.
  for (const old of state.runs.filter((r) => !r.kept)) forgetRun(old);
  state.runs = state.runs.filter((r) => r.kept).concat(run);
  if (!state.runs.some((r) => r.id === state.baseline)) state.baseline = state.runs[0].id;
  state.active = run;
  document.body.classList.add('running');
  refreshRuns();
  await run.finished.catch((e) => { run.status = 'failed'; run.error = e.message; });
  if (state.active === run) {
    state.active = null;
    document.body.classList.remove('running');
    $('#progress').value = run.status === 'done' ? 1 : 0;
  }
  if (run.status === 'done') {
    const computed = performance.now() - started;
    await figure.update();
    // The figure of README's workbench section: Run → plots, of which the server's run.
    state.lastRun = { id: run.id, ms: performance.now() - started, computedMs: computed, bytes: received.bytes - bytes };
    setStatus(`done: stopped in ${formatDisplay(run.summary?.stopping_distance_m, 'm', 5, true)}, ${formatNumber(run.summary?.stopping_time_s, 4)} s`, 'good');
    renderResult($('#result'), run, () => state.runs.at(-1) === run);
  } else {
    $('#result').replaceChildren();
    setStatus(`${run.status}${run.error ? `: ${run.error}` : ''}`, run.status === 'cancelled' ? '' : 'bad');
  }
  refreshRuns();
}

function refreshRuns() {
  renderComparison($('#compare-table'), {
    runs: state.runs, baseline: state.baseline,
    changed: () => { state.baseline = $('input[name=baseline]:checked')?.closest('th').dataset.run ?? state.baseline; refreshRuns(); },
    relabel: () => { figure.update(); saveSoon(); },
    remove: (r) => { forgetRun(r); state.runs = state.runs.filter((x) => x !== r); refreshRuns(); figure.update(); },
    report: (r) => report(r),
    summaryCsv: (r) => download(`${fileName(r.label)}-summary.csv`, csvText([['key', 'value'], ...flatSummary(r.summary)]), 'text/csv'),
  });
  panelView.drawProfiles();
  saveSoon();
}

// One run's report: a self-contained HTML page of its plots, summary and scenario.
async function report(run) {
  const scenario = await fetch(`/api/runs/${run.id}/files/scenario.toml`).then((r) => (r.ok ? r.text() : toToml(run.scenario ?? {})));
  download(`${fileName(run.label)}-report.html`, runReport(run, figure.exportSvgs(run), scenario), 'text/html');
}

// The comparison table as CSV: one column per run, values in the display units.
function exportRuns() {
  const rows = comparisonRows(state.runs, state.baseline);
  download('runs-compared.csv', csvText([['measure', 'unit', ...state.runs.map((r) => r.label)],
    ...rows.map((row) => {
      const d = rowDisplay(row);
      return [row.name, d.unit, ...row.cells.map((c) => (typeof c.value === 'number' ? c.value * d.factor + d.offset : ''))];
    })]), 'text/csv');
}

// The session, saved a moment after each change (IndexedDB; session.js);
// not before the last one is restored, which it would overwrite.
let saveTimer;
let sessionRestored = false;
function saveSoon() {
  if (!sessionRestored) return;
  clearTimeout(saveTimer);
  saveTimer = setTimeout(() => saveSession({
    edited: state.edited, start: $('#start').value, units: { ...display }, baseline: state.baseline,
    runCount: state.runCount, runs: state.runs.filter((r) => r.status !== 'running' && r.status !== 'queued').map(savedRun),
    sweeps: sweepView?.saved() ?? [],
  }).then(() => { document.body.dataset.saved = String(Date.now()); }).catch(() => {}), 200);
}

// The saved runs, shown again from the server's store, or run again where the
// server no longer has them (it was restarted, or forgot them for room): a run
// is deterministic, so the re-run gives the same result.
async function restoreRuns(saved) {
  const restored = [];
  for (const s of saved) {
    // The signals it records, which the scenario now in the panels may not have.
    const signals = s.available ? s.available.map((name) => ({ name })) : state.signals;
    const answer = await get(`/api/runs/${s.id}`).catch(() => null);
    // A restarted server numbers its runs anew: the same id must hold the same result.
    const same = answer?.status === s.status && JSON.stringify(answer.summary) === JSON.stringify(s.summary);
    if (same) {
      restored.push(Object.assign(newRun(s.id, s.label, s.hue, signals), { kept: s.kept, status: s.status, summary: s.summary,
        scenario: s.scenario, error: s.error }));
      continue;
    }
    // Only a finished run is run again (a cancelled one may have been endless).
    if (!s.scenario || s.status !== 'done') continue;
    try {
      const again = await startRun(s.scenario, s.label, s.hue, signals, () => {});
      again.kept = s.kept;
      again.rerun = true;
      await again.finished;
      restored.push(again);
    } catch { /* a scenario this server refuses: dropped */ }
  }
  return restored;
}

async function start(name) {
  setStatus('checking…');  // at once: an edit made before the check answers waits for it
  const entry = state.library.find((e) => e.name === name);
  state.edited = entry.kind === 'preset' ? { train: { preset: name } } : (await get(`/api/library/${encodeURIComponent(name)}`)).scenario;
  state.vehicleTarget = 'all';
  changed();
  await checking;
}

// Save: the edited scenario as TOML, keeping the user's units and preset
// reference (short and readable; "resolved" on a run gives every value in SI).
function save() {
  const name = (state.edited.name ?? 'scenario').replace(/[^A-Za-z0-9._-]+/g, '-').slice(0, 60) || 'scenario';
  download(`${name}.toml`, toToml(state.edited, 'Saved by the labrador workbench (labrador run FILE runs it).'));
}

// Open: a TOML file becomes its JSON form as written (units and preset
// reference kept), which the panels then edit.
async function open(file) {
  const text = await file.text();
  try {
    const answer = await post('/api/check', { toml: text });
    state.edited = answer.scenario;
    changed();
  } catch (e) {
    state.problems = e.problems?.length ? e.problems : [{ path: file.name, message: e.message }];
    showProblems();
    setStatus(`${file.name}: ${state.problems.length} problem(s)`, 'bad');
  }
}

// The display unit of each quantity, chosen in the header.
function unitChoices() {
  $('#units').replaceChildren(...Object.entries(quantities).map(([q, spec]) => el('label', {}, `${spec.title} `,
    el('select', { 'data-quantity': q, onchange: (e) => { setDisplay({ [q]: e.target.value }); unitsChanged(); } },
      spec.units.map(([name]) => el('option', { value: name, selected: display[q] === name }, name))))));
}

function unitsChanged() {
  for (const select of document.querySelectorAll('#units select')) select.value = display[select.dataset.quantity];
  panelView.refresh();
  figure.render();
  refreshRuns();
  sweepView.show();
  saveSoon();
}

// Share link: this set-up (scenario, plots, units) in the page's address.
function share() {
  const link = shareLink(location, { scenario: state.edited, layout: JSON.parse(serialise(state.layout)), units: { ...display } });
  $('#share-link').value = link;
  $('#share-link').hidden = false;
  $('#share-link').select();
  navigator.clipboard?.writeText(link).then(() => setStatus('link copied', 'good'), () => {});
}

let sweepView;

async function main() {
  const [schema, library, version] = await Promise.all([get('/api/schema'), get('/api/library'), get('/api/version')]);
  state.library = library;
  $('#version').textContent = version.version;
  const kinds = [...new Set(library.map((e) => e.kind))];
  $('#start').replaceChildren(...kinds.map((k) => el('optgroup', { label: k },
    library.filter((e) => e.kind === k).map((e) => el('option', { value: e.name, title: e.title }, `${e.name} — ${e.title}`.slice(0, 90))))));
  $('#start').value = 'default';
  $('#start').addEventListener('change', () => start($('#start').value));
  panelView = createPanels($('#panels'), schemaPanels(schema.fields), Object.assign(state, { changed }));
  figure = createFigure($('#plots'), Object.assign(state, {
    ensureSignals,
    layoutChanged: () => localStorage.setItem('labrador.layout', serialise(state.layout)),
  }));
  sweepView = createSweep($('#sweep'), { fields: schema.fields, edited: () => state.edited, changed: saveSoon });
  createComparePanel($('#compare-study'), { edited: () => state.edited, runs: () => state.runs, baseline: () => state.baseline });
  $('#run').addEventListener('click', run);
  $('#cancel').addEventListener('click', () => state.active && cancelRun(state.active));
  $('#save').addEventListener('click', save);
  $('#share').addEventListener('click', share);
  $('#export-runs').addEventListener('click', exportRuns);
  $('#open').addEventListener('change', (e) => e.target.files[0] && open(e.target.files[0]));
  const session = await loadSession();
  const linked = linkedSetup(location.hash);
  setDisplay(session?.units);
  if (linked && !(linked instanceof Error)) {
    setDisplay(linked.units);
    if (Array.isArray(linked.layout)) state.layout = deserialise(JSON.stringify(linked.layout));
    state.layoutChanged();
  }
  unitChoices();
  figure.render();
  refreshRuns();
  if (linked && !(linked instanceof Error)) {
    state.edited = linked.scenario;
    $('#start').value = '';
    changed();
    await checking;
  } else if (session?.edited) {
    $('#start').value = session.start ?? '';
    state.edited = session.edited;
    changed();
    await checking;
  } else {
    await start('default');
  }
  if (linked instanceof Error) setStatus(linked.message, 'bad');
  // The link has been opened: a reload now restores the session it became.
  if (linked) history.replaceState(null, '', location.pathname + location.search);
  if (session?.runs?.length) {
    setStatus('restoring the runs of the last session…');
    state.runs = await restoreRuns(session.runs);
    state.runCount = Math.max(state.runCount, session.runCount ?? 0);
    state.baseline = state.runs.some((r) => r.id === session.baseline) ? session.baseline : state.runs[0]?.id ?? null;
    const rerun = state.runs.filter((r) => r.rerun).length;
    setStatus(`${state.runs.length} run${state.runs.length === 1 ? '' : 's'} of the last session restored${rerun ? ` (${rerun} run again: the server no longer had them)` : ''}`, 'good');
    refreshRuns();
    await figure.update();
  }
  sweepView.restore(session?.sweeps ?? []);
  sessionRestored = true;
  saveSoon();
  document.body.dataset.ready = 'true';
}

main().catch((e) => setStatus(`The workbench could not start: ${e.message}`, 'bad'));
