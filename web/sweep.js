// The sweep panel: one key of the scenario (or two: the second's values each
// give a sweep of the first), a list or range of values — numbers, quantities
// or lists such as [1], [1, 5] — run as a batch on the server (POST
// /api/sweeps), and a summary measure plotted against the value (e.g.
// stopping distance against μ0 or initial speed). Sweeps are overlaid, each
// in its colour, until removed, and kept with the session.
import uPlot from './node_modules/uplot/dist/uPlot.esm.js';
import { el } from './dom.js';
import { get, post } from './api.js';
import { measures } from './compare.js';
import { fieldText, parseSweepValues, setPath } from './scenario.js';
import { displayOf, formatNumber, siValue, toDisplay } from './units.js';
import { canvasPng, chartSvg, csvText, download } from './export.js';

const hues = [212, 12, 140, 280, 40, 180, 330, 90];

// The field a sweep key stands for (train.all_vehicles.x is train.vehicles[].x;
// table rows, environment.adhesion[1].mu0, are their column).
function fieldOf(fields, key) {
  const generic = key.replace(/^train\.(all_vehicles|overrides\[\d+\])\./, 'train.vehicles[].').replace(/\[\d+\]/g, '[]');
  return fields.find((f) => f.key === generic);
}

// model: {fields, edited(), changed()}
export function createSweep(container, model) {
  const sweepable = (f) => ['quantity', 'integer', 'list'].includes(f.kind);
  const keys = model.fields.filter((f) => sweepable(f) && !f.key.includes('[]'))
    .map((f) => f.key)
    .concat(model.fields.filter((f) => f.key.startsWith('train.vehicles[].') && sweepable(f))
      .map((f) => f.key.replace('train.vehicles[].', 'train.all_vehicles.')));
  const list = el('datalist', { id: 'sweep-keys' }, keys.map((k) => el('option', { value: k })));
  const key = el('input', { class: 'sweep-key', list: 'sweep-keys', value: 'environment.initial_speed', size: 36 });
  const values = el('input', { class: 'sweep-values', value: '50 mph, 60 mph, 70 mph, 80 mph, 90 mph', size: 36 });
  const key2 = el('input', { class: 'sweep-key2', list: 'sweep-keys', size: 30, placeholder: '(optional) a second key' });
  const values2 = el('input', { class: 'sweep-values2', size: 24, placeholder: 'its values' });
  const measure = el('select', { class: 'sweep-measure' }, measures.map((m, i) => el('option', { value: String(i) }, m.name)));
  const status = el('span', { class: 'sweep-status' });
  const chart = el('div', { class: 'sweep-chart' });
  const legend = el('ul', { class: 'sweep-list' });
  const table = el('table', { class: 'sweep-table' });
  const note = el('p', { class: 'note' });
  let sweeps = [];  // {label, key, hue, result}, overlaid in this order
  let plot = null;
  let count = 0;

  // A sweep's points: [x, y, en14531, value, run]; x the value in the display
  // unit of the key's quantity, or its place in `categories` where values are
  // not numbers (lists, choices).
  function points(sweep, m, categories) {
    const unit = fieldOf(model.fields, sweep.key)?.unit ?? '';
    return sweep.result.runs.filter((r) => r.summary).map((r) => {
      const number = siValue(r.value, unit);
      const x = categories ? categories.indexOf(fieldText(r.value)) : toDisplay(number, unit, false, sweep.key);
      return [x, m.get(r.summary), r.en14531_m, r.value, r.run];
    }).filter(([x, y]) => Number.isFinite(x) && typeof y === 'number').sort((a, b) => a[0] - b[0]);
  }

  function figure() {
    const m = measures[Number(measure.value)];
    const d = displayOf(m.unit, m.unit === 'm', m.name);
    const numeric = sweeps.every((s) => s.result.runs.every((r) => Number.isFinite(siValue(r.value, fieldOf(model.fields, s.key)?.unit ?? ''))));
    const categories = numeric ? null : [...new Set(sweeps.flatMap((s) => s.result.runs.map((r) => fieldText(r.value))))];
    const keyUnit = displayOf(fieldOf(model.fields, sweeps[0]?.key ?? '')?.unit ?? '').unit;
    const xLabel = `${[...new Set(sweeps.map((s) => s.key))].join(', ')}${numeric && keyUnit && keyUnit !== '1' ? ` [${keyUnit}]` : ''}`;
    const yLabel = `${m.name}${d.unit ? ` [${d.unit}]` : ''}`;
    return { m, d, categories, xLabel, yLabel, each: sweeps.map((s) => ({ sweep: s, points: points(s, m, categories) })) };
  }

  function show() {
    plot?.destroy();
    plot = null;
    const f = figure();
    const y = (v) => (typeof v === 'number' ? v * f.d.factor + f.d.offset : null);
    legend.replaceChildren(...sweeps.map((s) => el('li', { 'data-sweep': s.label },
      el('span', { class: 'swatch', style: `background:hsl(${s.hue} 70% 42%)` }), `${s.label} — ${s.result.status}`,
      el('button', { class: 'remove-sweep', title: 'Remove this sweep', onclick: () => { sweeps = sweeps.filter((x) => x !== s); show(); model.changed(); } }, '✕'))));
    table.replaceChildren(el('tr', {}, el('th', {}, 'value'), el('th', {}, f.yLabel), el('th', {}, 'run'), el('th', {}, 'sweep')),
      ...sweeps.flatMap((s) => s.result.runs.map((r) => el('tr', {}, el('td', {}, fieldText(r.value)),
        el('td', {}, r.summary ? formatNumber(y(f.m.get(r.summary)), 5) : r.status), el('td', {}, r.run), el('td', {}, s.label)))));
    container.dataset.points = String(f.each.reduce((n, e) => n + e.points.length, 0));
    container.dataset.sweeps = String(sweeps.length);
    // Fig. 9 sets the EN 14531-1 mean-value estimate (the server's en14531_m)
    // beside the simulated stopping distance.
    const estimate = f.m.name === 'Stopping distance' && f.each.some((e) => e.points.some((p) => typeof p[2] === 'number'));
    container.dataset.estimate = estimate ? 'shown' : '';
    note.textContent = estimate
      ? 'Dashed: the EN 14531-1 mean-value estimate, v0·t_e + v0²/2a from the leading vehicle’s brake response and the demand at the start (dry rail, no drag), as in the paper’s Fig. 9.' : '';
    const xs = [...new Set(f.each.flatMap((e) => e.points.map((p) => p[0])))].sort((a, b) => a - b);
    if (!xs.length) return;
    const series = [{ label: f.xLabel }];
    const data = [xs];
    for (const { sweep, points: p } of f.each) {
      const at = new Map(p.map((q) => [q[0], q]));
      series.push({ label: sweep.label, stroke: `hsl(${sweep.hue} 70% 42%)`, width: 2, points: { show: true, size: 6 }, spanGaps: true });
      data.push(xs.map((x) => (at.has(x) ? y(at.get(x)[1]) : null)));
      if (estimate) {
        series.push({ label: `${sweep.label}: EN 14531-1 mean value`, stroke: `hsl(${sweep.hue} 30% 60%)`, width: 2, dash: [6, 4], points: { show: true, size: 5 }, spanGaps: true });
        data.push(xs.map((x) => (typeof at.get(x)?.[2] === 'number' ? y(at.get(x)[2]) : null)));
      }
    }
    const categoryAxis = f.categories ? { splits: () => f.categories.map((_, i) => i), values: (u, ticks) => ticks.map((t) => f.categories[t] ?? '') } : {};
    plot = new uPlot({ width: Math.max(320, chart.clientWidth || 480), height: 240,
      scales: { x: { time: false, ...(f.categories ? { range: [-0.5, f.categories.length - 0.5] } : {}) } }, series,
      axes: [{ label: f.xLabel, ...categoryAxis }, { label: f.yLabel }] },
    data, chart);
  }

  async function runOne(label, scenario, k, parsed, hue) {
    const sweep = { label, key: k, hue, result: { status: 'starting', runs: [] } };
    sweeps.push(sweep);
    const { id } = await post('/api/sweeps', { scenario, key: k, values: parsed });
    for (;;) {
      sweep.result = await get(`/api/sweeps/${id}?wait=2000`);
      show();
      if (!['queued', 'running'].includes(sweep.result.status)) return sweep;
    }
  }

  async function run() {
    let parsed;
    let second;
    try {
      parsed = parseSweepValues(values.value);
      second = key2.value.trim() ? parseSweepValues(values2.value) : [undefined];
    } catch (e) {
      status.textContent = e.message;
      return;
    }
    status.textContent = 'starting…';
    const k = key.value.trim();
    const label = `${++count}: ${k}`;
    try {
      const started = second.map((v2, i) => {
        const scenario = structuredClone(model.edited());
        if (v2 !== undefined) setPath(scenario, key2.value.trim(), v2);
        const hue = hues.find((h) => !sweeps.some((s) => s.hue === h)) ?? hues[(sweeps.length + i) % hues.length];
        return runOne(v2 === undefined ? label : `${label}, ${key2.value.trim()} = ${fieldText(v2)}`, scenario, k, parsed, hue);
      });
      const done = await Promise.all(started);
      const finished = done.flatMap((s) => s.result.runs).filter((r) => !['queued', 'running'].includes(r.status)).length;
      status.textContent = `${done.every((s) => s.result.status === 'done') ? 'done' : done[0].result.status}: ${finished} of ${done.reduce((n, s) => n + s.result.runs.length, 0)} runs`;
    } catch (e) {
      sweeps = sweeps.filter((s) => s.result.status !== 'starting');
      status.textContent = e.problems?.length ? e.problems.map((p) => `${p.path}: ${p.message}`).join('; ') : e.message;
    }
    show();
    model.changed();
  }

  function exportCsv() {
    const f = figure();
    download('sweeps.csv', csvText([['sweep', 'key', 'value', `${f.m.name}${f.d.unit ? ` [${f.d.unit}]` : ''}`, 'EN 14531-1 mean value', 'run'],
      ...sweeps.flatMap((s) => s.result.runs.map((r) => [s.label, s.key, fieldText(r.value),
        r.summary ? f.m.get(r.summary) * f.d.factor + f.d.offset : r.status,
        typeof r.en14531_m === 'number' && f.m.name === 'Stopping distance' ? r.en14531_m * f.d.factor : '', r.run]))]), 'text/csv');
  }

  function exportSvg() {
    const f = figure();
    const y = (v) => (typeof v === 'number' ? v * f.d.factor + f.d.offset : null);
    download('sweeps.svg', chartSvg({ title: `${f.m.name} against ${f.xLabel}`, xLabel: f.categories ? `${f.xLabel} (${f.categories.map((c, i) => `${i}: ${c}`).join('; ')})` : f.xLabel,
      yLabel: f.yLabel, series: f.each.map(({ sweep, points: p }) => ({ label: sweep.label, colour: `hsl(${sweep.hue} 70% 42%)`,
        x: p.map((q) => q[0]), y: p.map((q) => y(q[1])) })) }), 'image/svg+xml');
  }

  async function exportPng() {
    if (plot) download('sweeps.png', await canvasPng(plot.ctx.canvas, sweeps.map((s) => ({ label: s.label, colour: `hsl(${s.hue} 70% 42%)` }))));
  }

  measure.addEventListener('change', show);
  container.append(list,
    el('div', { class: 'sweep-bar' }, el('label', {}, 'Key ', key), el('label', {}, 'Values ', values),
      el('label', {}, 'Measure ', measure), el('button', { class: 'run-sweep', onclick: run }, 'Run sweep'), status),
    el('div', { class: 'sweep-bar' }, el('label', {}, 'and for each of ', key2), el('label', {}, '= ', values2)),
    el('p', { class: 'hint' }, 'Values: a list (0.02, 0.05, 0.1 or 60 mph, 80 mph; lists in brackets: [1], [1, 5]) or a range from:to:step of numbers in SI units. '
      + 'A second key runs one sweep for each of its values. Each sweep is overlaid until removed (✕).'),
    el('div', { class: 'sweep-tools' }, 'Export: ', el('button', { class: 'export sweep-png', onclick: exportPng }, 'PNG'),
      el('button', { class: 'export sweep-svg', onclick: exportSvg }, 'SVG'), el('button', { class: 'export sweep-csv', onclick: exportCsv }, 'CSV')),
    legend, chart, note, table);

  return {
    show,
    saved: () => sweeps.filter((s) => s.result.status !== 'starting').map(({ label, key: k, hue, result }) => ({ label, key: k, hue, result })),
    restore: (saved) => { sweeps = saved; count = saved.length; show(); },
  };
}
