// The sweep panel: one key of the scenario, a list or range of values, run as
// a batch on the server (POST /api/sweeps), and a summary measure plotted
// against the value (e.g. stopping distance against μ0 or initial speed).
import uPlot from './node_modules/uplot/dist/uPlot.esm.js';
import { el } from './dom.js';
import { get, post } from './api.js';
import { measures } from './compare.js';
import { parseSweepValues } from './scenario.js';
import { formatNumber } from './units.js';

// model: {fields, edited(), setStatus(text)}
export function createSweep(container, model) {
  const keys = model.fields.filter((f) => ['quantity', 'integer'].includes(f.kind) && !f.key.includes('[]'))
    .map((f) => f.key)
    .concat(model.fields.filter((f) => f.key.startsWith('train.vehicles[].') && f.kind === 'quantity')
      .map((f) => f.key.replace('train.vehicles[].', 'train.all_vehicles.')));
  const list = el('datalist', { id: 'sweep-keys' }, keys.map((k) => el('option', { value: k })));
  const key = el('input', { class: 'sweep-key', list: 'sweep-keys', value: 'environment.initial_speed', size: 36 });
  const values = el('input', { class: 'sweep-values', value: '50 mph, 60 mph, 70 mph, 80 mph, 90 mph', size: 36 });
  const measure = el('select', { class: 'sweep-measure' }, measures.map((m, i) => el('option', { value: String(i) }, m.name)));
  const status = el('span', { class: 'sweep-status' });
  const chart = el('div', { class: 'sweep-chart' });
  const table = el('table', { class: 'sweep-table' });
  const note = el('p', { class: 'note' });
  let result = null;
  let plot = null;

  function show() {
    plot?.destroy();
    plot = null;
    if (!result) return;
    const m = measures[Number(measure.value)];
    const done = result.runs.filter((r) => r.summary);
    const points = done.map((r) => [typeof r.value === 'number' ? r.value : parseFloat(r.value), m.get(r.summary)])
      .filter(([x, y]) => Number.isFinite(x) && typeof y === 'number').sort((a, b) => a[0] - b[0]);
    table.replaceChildren(el('tr', {}, el('th', {}, key.value), el('th', {}, `${m.name}${m.unit ? ` [${m.unit}]` : ''}`), el('th', {}, 'run')),
      ...result.runs.map((r) => el('tr', {}, el('td', {}, String(r.value)),
        el('td', {}, r.summary ? formatNumber(m.get(r.summary), 5) : r.status), el('td', {}, r.run))));
    container.dataset.points = String(points.length);
    // Fig. 9 sets the EN 14531-1 mean-value estimate (the server's en14531_m)
    // beside the simulated stopping distance.
    const estimate = m.name === 'Stopping distance' && done.some((r) => typeof r.en14531_m === 'number');
    const byValue = new Map(done.map((r) => [typeof r.value === 'number' ? r.value : parseFloat(r.value), r.en14531_m]));
    if (points.length) {
      const series = [{ label: key.value }, { label: m.name, stroke: '#1f5fa8', width: 2, points: { show: true, size: 6 } }];
      const data = [points.map((p) => p[0]), points.map((p) => p[1])];
      if (estimate) {
        series.push({ label: 'EN 14531-1 mean value', stroke: '#888', width: 2, dash: [6, 4], points: { show: true, size: 5 } });
        data.push(points.map((p) => byValue.get(p[0]) ?? null));
      }
      plot = new uPlot({ width: Math.max(320, chart.clientWidth || 480), height: 220,
        scales: { x: { time: false } }, series,
        axes: [{ label: `${key.value} (as given)` }, { label: `${m.name}${m.unit ? ` [${m.unit}]` : ''}` }] },
      data, chart);
    }
    container.dataset.estimate = estimate ? 'shown' : '';
    note.textContent = estimate
      ? 'Dashed: the EN 14531-1 mean-value estimate, v0·t_e + v0²/2a from the leading vehicle’s brake response and the demand at the start (dry rail, no drag), as in the paper’s Fig. 9.' : '';
  }

  async function run() {
    let parsed;
    try {
      parsed = parseSweepValues(values.value);
    } catch (e) {
      status.textContent = e.message;
      return;
    }
    status.textContent = 'starting…';
    try {
      const { id } = await post('/api/sweeps', { scenario: model.edited(), key: key.value.trim(), values: parsed });
      for (;;) {
        result = await get(`/api/sweeps/${id}?wait=2000`);
        const finished = result.runs.filter((r) => !['queued', 'running'].includes(r.status)).length;
        status.textContent = `${result.status}: ${finished} of ${result.runs.length} runs`;
        show();
        if (!['queued', 'running'].includes(result.status)) break;
      }
    } catch (e) {
      status.textContent = e.problems?.length ? e.problems.map((p) => `${p.path}: ${p.message}`).join('; ') : e.message;
    }
  }

  measure.addEventListener('change', show);
  container.append(list,
    el('div', { class: 'sweep-bar' }, el('label', {}, 'Key ', key), el('label', {}, 'Values ', values),
      el('label', {}, 'Measure ', measure), el('button', { class: 'run-sweep', onclick: run }, 'Run sweep'), status),
    el('p', { class: 'hint' }, 'Values: a list (0.02, 0.05, 0.1 or 60 mph, 80 mph) or a range from:to:step of numbers in SI units.'),
    chart, note, table);
}
