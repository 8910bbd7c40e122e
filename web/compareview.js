// The comparison table of the kept runs (compare.js computes it): one column
// per run with its colour, editable label, baseline choice, keep and remove
// buttons and its files; each cell the value and the difference to the baseline.
import { el } from './dom.js';
import { comparisonRows } from './compare.js';
import { formatNumber } from './units.js';

const files = ['scenario.toml', 'timeseries.csv', 'summary.json', 'events.csv'];

function difference(cell, unit) {
  if (cell.difference === undefined) return '';
  const sign = cell.difference > 0 ? '+' : cell.difference < 0 ? '−' : '±';
  const relative = cell.relative === undefined ? '' : ` (${sign}${formatNumber(Math.abs(cell.relative) * 100, 3)} %)`;
  return `${sign}${formatNumber(Math.abs(cell.difference), 4)}${unit ? ` ${unit}` : ''}${relative}`;
}

// model: {runs, baseline, changed(), relabel(run), keep(run), remove(run)}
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
    el('input', { class: 'label', value: run.label, size: 14, onchange: (e) => { run.label = e.target.value; model.relabel(run); } }),
    el('div', { class: 'run-tools' },
      el('label', { title: 'Differences are to this run' }, el('input', { type: 'radio', name: 'baseline', checked: run === baseline,
        onchange: () => { model.baseline = run.id; model.changed(); } }), 'baseline'),
      el('label', { title: 'Keep this run when the next one starts' }, el('input', { type: 'checkbox', class: 'keep', checked: run.kept,
        onchange: (e) => { run.kept = e.target.checked; model.changed(); } }), 'keep'),
      el('button', { class: 'remove-run', title: 'Forget this run', onclick: () => model.remove(run) }, '✕')),
    el('div', { class: 'run-status' }, run.status === 'done' ? files.map((f) => el('a', { href: `/api/runs/${run.id}/files/${f}`, download: `${run.id}-${f}` }, f.split('.')[1]))
      : `${run.status}${run.error ? `: ${run.error}` : ''}`))));
  const body = rows.map((row) => el('tr', {}, el('th', {}, row.name, row.unit ? el('small', {}, ` ${row.unit}`) : ''),
    row.cells.map((cell, i) => el('td', { 'data-run': runs[i].id, 'data-measure': row.name },
      el('span', { class: 'value' }, formatNumber(cell.value, 5)),
      el('span', { class: 'diff' }, difference(cell, row.unit))))));
  table.replaceChildren(el('thead', {}, head), el('tbody', {}, body));
}
