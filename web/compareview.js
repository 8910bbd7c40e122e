// The comparison table of the kept runs (compare.js computes it): one column
// per run with its colour, editable label, baseline choice, keep and remove
// buttons, its files and report; each cell the value and the difference to
// the baseline, in the display units (units.js).
import { el } from './dom.js';
import { comparisonRows } from './compare.js';
import { displayOf, formatNumber } from './units.js';

// The server's files of a run, each named for what it holds.
const files = [['timeseries.csv', 'time series (CSV)'], ['events.csv', 'events (CSV)'],
  ['summary.json', 'summary (JSON)'], ['scenario.toml', 'scenario (TOML)']];

// A comparison row's display: distances travelled are in the distance unit.
export const rowDisplay = (row) => displayOf(row.unit, row.unit === 'm', row.name);

function difference(cell, d) {
  if (cell.difference === undefined) return '';
  const sign = cell.difference > 0 ? '+' : cell.difference < 0 ? '−' : '±';
  const relative = cell.relative === undefined ? '' : ` (${sign}${formatNumber(Math.abs(cell.relative) * 100, 3)} %)`;
  return `${sign}${formatNumber(Math.abs(cell.difference) * d.factor, 4)}${d.unit ? ` ${d.unit}` : ''}${relative}`;
}

// model: {runs, baseline, changed(), relabel(run), keep(run), remove(run), report(run), summaryCsv(run)}
export function renderComparison(table, model) {
  const runs = model.runs;
  if (!runs.length) {
    table.replaceChildren(el('tbody', {}, el('tr', {}, el('td', {}, 'No runs yet: press Run.'))));
    return;
  }
  const rows = comparisonRows(runs, model.baseline);
  const baseline = runs.find((r) => r.id === model.baseline) ?? runs[0];
  const head = el('tr', {}, el('th', {}, 'Run'), runs.map((run) => el('th', { 'data-run': run.id },
    el('span', { class: 'swatch', style: `background:${run.colour}` }),
    el('input', { class: 'label', value: run.label, title: run.label, size: Math.min(60, Math.max(14, run.label.length + 1)),
      oninput: (e) => { e.target.size = Math.min(60, Math.max(14, e.target.value.length + 1)); },
      onchange: (e) => { run.label = e.target.value; e.target.title = run.label; model.relabel(run); } }),
    el('div', { class: 'run-tools' },
      el('label', { title: 'Differences are to this run' }, el('input', { type: 'radio', name: 'baseline', checked: run === baseline,
        onchange: () => { model.baseline = run.id; model.changed(); } }), 'baseline'),
      el('label', { title: 'Keep this run when the next one starts' }, el('input', { type: 'checkbox', class: 'keep', checked: run.kept,
        onchange: (e) => { run.kept = e.target.checked; model.changed(); } }), 'keep'),
      el('button', { class: 'remove-run', title: 'Forget this run', onclick: () => model.remove(run) }, '✕')),
    el('div', { class: 'run-status' }, run.status === 'done' ? [
      ...files.map(([f, name]) => el('a', { href: `/api/runs/${run.id}/files/${f}`, download: `${run.id}-${f}`, 'data-file': f }, name)),
      el('button', { class: 'run-summary-csv export', title: 'Every value of the summary as CSV', onclick: () => model.summaryCsv(run) }, 'summary (CSV)'),
      el('button', { class: 'run-report export', title: 'One HTML page of this run: its plots, summary and scenario', onclick: () => model.report(run) }, 'report (HTML)')]
      : `${run.status}${run.error ? `: ${run.error}` : ''}`))));
  const body = rows.map((row) => {
    const d = rowDisplay(row);
    return el('tr', {}, el('th', {}, row.name, d.unit ? el('small', {}, ` ${d.unit}`) : ''),
      row.cells.map((cell, i) => el('td', { 'data-run': runs[i].id, 'data-measure': row.name },
        el('span', { class: 'value' }, formatNumber(typeof cell.value === 'number' ? cell.value * d.factor + d.offset : cell.value, 5)),
        el('span', { class: 'diff' }, difference(cell, d)))));
  });
  table.replaceChildren(el('thead', {}, head), el('tbody', {}, body));
}
