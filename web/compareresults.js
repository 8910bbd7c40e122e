// What a finished compare study shows in the Compare panel (GET
// /api/compares/<id>, docs/workbench.md): per model variant the
// configurations' cumulative distributions of the stopping distance overlaid
// (uPlot, the overrun limit dashed); the paired mean differences from the
// baseline and P(overrun), each with its 95 % interval; the ranking table;
// and the verdict and files of `labrador study`.
import uPlot from './node_modules/uplot/dist/uPlot.esm.js';
import { canvasPng, download } from './export.js';
import { el } from './dom.js';
import { formatNumber } from './units.js';

const hues = [212, 12, 140, 280, 40, 180, 330, 90];
const colour = (i) => `hsl(${hues[i % hues.length]} 70% 42%)`;
const svgNs = 'http://www.w3.org/2000/svg';

// The empirical CDFs of several samples on the union of their values, for
// uPlot's one x array: at each x, the fraction of each sample at or below it.
export function cdfTable(samples) {
  const sorted = samples.map((s) => s.filter(Number.isFinite).sort((a, b) => a - b));
  const xs = [...new Set(sorted.flat())].sort((a, b) => a - b);
  const ys = sorted.map((s) => {
    let k = 0;
    return xs.map((x) => {
      while (k < s.length && s[k] <= x) ++k;
      return s.length ? k / s.length : null;
    });
  });
  return [xs, ...ys];
}

function cdfPlot(result, variant, width) {
  const rows = result.comparison.filter((r) => r.model_variant === variant);
  const node = el('div', { class: 'compare-cdf', 'data-variant': variant, 'data-series': String(rows.length) });
  const limit = result.overrun_limit_m;
  const chart = new uPlot({
    width, height: 230,
    title: result.model_variants.length > 1 ? `Stopping distance — ${variant}` : 'Stopping distance',
    scales: { x: { time: false }, y: { range: [0, 1] } },
    series: [{ label: 'stopping distance [m]' },
      ...rows.map((r, i) => ({ label: r.configuration, stroke: colour(i), width: 2, paths: uPlot.paths.stepped({ align: 1 }) }))],
    axes: [{ label: 'stopping distance [m]' }, { label: 'fraction of draws', values: (u, t) => t.map((v) => formatNumber(v, 2)) }],
    legend: { live: false },
    hooks: {
      draw: [(u) => {
        if (typeof limit !== 'number' || limit < u.scales.x.min || limit > u.scales.x.max) return;
        const x = u.valToPos(limit, 'x', true);
        u.ctx.save();
        u.ctx.setLineDash([6 * devicePixelRatio, 4 * devicePixelRatio]);
        u.ctx.strokeStyle = '#b00020';
        u.ctx.beginPath();
        u.ctx.moveTo(x, u.bbox.top);
        u.ctx.lineTo(x, u.bbox.top + u.bbox.height);
        u.ctx.stroke();
        u.ctx.restore();
      }],
    },
  }, cdfTable(rows.map((r) => r.stopping_distance_m)), node);
  node.append(el('button', { class: 'export export-png', title: 'Download this plot as PNG', onclick: async () => download(`cdf-${variant}.png`,
    await canvasPng(chart.ctx.canvas, rows.map((r, i) => ({ label: r.configuration, colour: colour(i) })))) }, 'PNG'));
  return { node, chart };
}

const svg = (tag, attributes, ...children) => {
  const node = document.createElementNS(svgNs, tag);
  for (const [k, v] of Object.entries(attributes)) node.setAttribute(k, v);
  node.append(...children);
  return node;
};

// A row per item: a dot at its value and a bar over its interval, a line at `reference`.
function intervalChart(title, items, { reference = 0, unit = '', digits = 3 } = {}) {
  const values = items.flatMap((i) => [i.value, i.lower, i.upper, reference]).filter(Number.isFinite);
  const lo = Math.min(...values);
  const hi = Math.max(...values);
  const span = hi - lo || 1;
  const [left, width, rowHeight] = [235, 180, 20];
  const x = (v) => left + ((v - lo) / span) * width;
  const height = items.length * rowHeight + 34;
  const rows = items.map((item, k) => {
    const y = 22 + k * rowHeight + rowHeight / 2;
    const shown = Number.isFinite(item.value);
    return svg('g', { class: 'interval', 'data-label': item.label },
      svg('text', { x: left - 8, y: y + 4, 'text-anchor': 'end' }, item.label),
      ...(shown ? [svg('line', { x1: x(item.lower ?? item.value), x2: x(item.upper ?? item.value), y1: y, y2: y, stroke: item.colour, 'stroke-width': 3 }),
        svg('circle', { cx: x(item.value), cy: y, r: 4, fill: item.colour }),
        svg('text', { x: left + width + 8, y: y + 4 }, `${formatNumber(item.value, digits)}${unit}`)] : []));
  });
  const axis = height - 8;
  const chart = svg('svg', { width: left + width + 70, height, viewBox: `0 0 ${left + width + 70} ${height}`, 'font-family': 'sans-serif', 'font-size': 11 },
    svg('line', { x1: x(reference), x2: x(reference), y1: 14, y2: axis - 10, stroke: '#889', 'stroke-dasharray': '4 3' }),
    svg('text', { x: left, y: axis, class: 'tick' }, formatNumber(lo, 3)),
    svg('text', { x: left + width, y: axis, class: 'tick', 'text-anchor': 'end' }, formatNumber(hi, 3)),
    ...rows);
  return el('figure', { class: 'compare-intervals' }, el('figcaption', {}, title), chart,
    el('button', { class: 'export export-svg', title: 'Download this chart as SVG',
      onclick: () => download(`${title.replace(/[^A-Za-z0-9]+/g, '-').slice(0, 40)}.svg`, new XMLSerializer().serializeToString(chart), 'image/svg+xml') }, 'SVG'));
}

const interval = (value, lower, upper, digits = 4) => (Number.isFinite(lower)
  ? `${formatNumber(value, digits)} (${formatNumber(lower, digits)} to ${formatNumber(upper, digits)})` : formatNumber(value, digits));

// A row per configuration: under each variant its rank, mean stop, paired difference and P(overrun).
function rankingTable(result) {
  const overrun = typeof result.overrun_limit_m === 'number';
  const row = (c, v) => result.comparison.find((r) => r.configuration === c && r.model_variant === v);
  const head = el('tr', {}, el('th', {}, 'Configuration'), result.model_variants.map((v) => el('th', { colspan: overrun ? 4 : 3 }, v)));
  const sub = el('tr', {}, el('th'), result.model_variants.flatMap(() => [el('th', {}, 'rank'), el('th', {}, 'mean stop [m]'),
    el('th', {}, 'difference [m], 95 % t'), overrun ? el('th', {}, 'P(overrun), 95 % Wilson') : null]));
  const body = result.configurations.map((c) => el('tr', { 'data-configuration': c },
    el('th', {}, c, c === result.baseline ? el('small', {}, ' baseline') : ''),
    result.model_variants.flatMap((v, vi) => {
      const r = row(c, v);
      return [el('td', { class: 'rank' }, String(result.ranking.order[vi].indexOf(c) + 1)),
        el('td', {}, formatNumber(r.stopping_distance_mean_m, 4)),
        el('td', {}, r.baseline ? '—' : interval(r.difference_mean_m, r.difference_t95_lower_m, r.difference_t95_upper_m, 3)),
        overrun ? el('td', {}, interval(r.overrun_probability, r.overrun_wilson95_lower, r.overrun_wilson95_upper, 2)) : null];
    })));
  const flips = result.ranking.flips.map((f) => `${f.a} before ${f.b} under “${f.a_first}”, after it under “${f.b_first}”`);
  return [el('p', { class: 'compare-robust' }, result.ranking.robust
    ? (result.model_variants.length > 1 ? 'Robust: every model variant gives the same order.' : 'Ranked by mean stopping distance, shortest first.')
    : `Depends on the model: ${flips.join('; ')}.`),
  el('table', { class: 'compare-ranking' }, el('thead', {}, head, sub), el('tbody', {}, body))];
}

// Renders `result` (status done) into `container`; the uPlot charts, to destroy on the next render.
export function renderCompareResult(container, result, id) {
  const width = Math.max(340, Math.min(560, (container.clientWidth || 900) / 2 - 24));
  const plots = result.model_variants.map((v) => cdfPlot(result, v, width));
  const label = (r) => (result.model_variants.length > 1 ? `${r.configuration} — ${r.model_variant}` : r.configuration);
  const index = (r) => result.configurations.indexOf(r.configuration);
  const differences = result.comparison.filter((r) => !r.baseline).map((r) => ({ label: label(r), colour: colour(index(r)),
    value: r.difference_mean_m, lower: r.difference_t95_lower_m, upper: r.difference_t95_upper_m }));
  const overruns = typeof result.overrun_limit_m === 'number' ? result.comparison.map((r) => ({ label: label(r), colour: colour(index(r)),
    value: r.overrun_probability, lower: r.overrun_wilson95_lower, upper: r.overrun_wilson95_upper })) : [];
  const files = ['report.html', 'comparison.csv', 'verdict.txt', 'runs.csv'];
  container.replaceChildren(
    el('div', { class: 'compare-files' }, 'Download ', files.map((f) => el('a', { href: `/api/compares/${id}/files/${f}`, download: `${id}-${f}`, 'data-file': f }, f))),
    ...rankingTable(result),
    el('div', { class: 'compare-figures' }, plots.map((p) => p.node)),
    el('div', { class: 'compare-figures' },
      differences.length ? intervalChart('Mean difference from the baseline over the same draws [m]', differences, { unit: ' m' }) : null,
      overruns.length ? intervalChart(`P(stopping distance > ${formatNumber(result.overrun_limit_m, 4)} m)`, overruns, { digits: 2 }) : null),
    el('details', { class: 'compare-verdict' }, el('summary', {}, 'Verdict (verdict.txt)'), el('pre', {}, result.verdict)));
  return plots.map((p) => p.chart);
}
