// The flexible figures layout (paper §5): plots the user adds, removes and
// arranges, each showing any signals of any wheelsets or vehicles against time
// or distance, every kept run overlaid in its own colour, zoom (drag, wheel)
// and pan (shift-drag) linked across plots with the same x axis, the cursor
// linked across all plots at one instant, and the event log marked along x.
// Data stay SI; axes and readouts are in the display units (units.js), with
// ticks at round numbers of them. Each plot exports as PNG and SVG.
import uPlot from './node_modules/uplot/dist/uPlot.esm.js';
import { el } from './dom.js';
import { signalNames } from './signals.js';
import { makePlot, movePlot, removePlot } from './layout.js';
import { overlay, rising } from './align.js';
import { displayOf, displayTicks, formatNumber, toDisplay } from './units.js';
import { canvasPng, chartSvg, download, fileName } from './export.js';

export const eventColours = {
  wsp_release: '#d62728', wsp_reapply: '#2ca02c', lock_start: '#000000', lock_end: '#888888',
  sander_on: '#ff7f0e', sander_off: '#bcbd22', dynamic_brake_isolated: '#9467bd',
};
const xUnits = { time: 's', position: 'm' };
const xLabel = (x) => (x === 'time' ? 'time [s]' : `distance [${displayOf('m', true).unit}]`);
// A plot's y axis label: the display unit, or for ratios what they are.
const yLabel = (unit, names) => (unit && unit !== '1' ? displayOf(unit).unit : names);

// Linear interpolation of y(x) on a rising x (the instant of a cursor on the
// other kind of x axis: a time plot's cursor placed on distance plots).
function interpolate(x, y, value) {
  if (!x?.length || value <= x[0]) return y?.[0];
  let lo = 0;
  let hi = x.length - 1;
  if (value >= x[hi]) return y[hi];
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (x[mid] <= value) lo = mid; else hi = mid;
  }
  return y[lo] + ((value - x[lo]) / (x[hi] - x[lo])) * (y[hi] - y[lo]);
}

// model: {layout, catalogue, counts, runs, ensureSignals(run, names), layoutChanged()}
export function createFigure(container, model) {
  const charts = new Map();  // plot id → {plot, chart, node, runs, shape}
  model.charts = charts;  // read by the browser tests (tests/e2e)
  let linking = false;

  const entryLabel = (e) => (e.scope === 'train' ? e.base : `${e.scope === 'wheelset' ? 'ws' : 'veh'}[${e.which || 'all'}].${e.base}`);
  const namesOf = (plot, run) => plot.series.flatMap((e) => {
    const c = model.catalogue.find((x) => x.base === e.base && x.scope === e.scope);
    return signalNames(e, c?.count ?? 0);
  }).filter((n) => run.available.has(n));

  function setLayout(layout) {
    model.layout = layout;
    model.layoutChanged();
    render();
  }

  function toolbar(plot) {
    const quantity = el('select', { class: 'quantity' },
      model.catalogue.map((c) => el('option', { value: c.id, title: c.meaning }, c.scope === 'train' ? c.base : `${c.base} (per ${c.scope})`)));
    const which = el('input', { class: 'which', type: 'text', placeholder: '1, 3-4 or all', size: 8 });
    const add = () => {
      const c = model.catalogue.find((x) => x.id === quantity.value);
      if (!c) return;
      plot.series.push(c.scope === 'train' ? { base: c.base, scope: c.scope } : { base: c.base, scope: c.scope, which: which.value.trim() || 'all' });
      setLayout(model.layout);
    };
    const x = el('select', { class: 'x-axis', onchange: () => { plot.x = x.value; setLayout(model.layout); } },
      el('option', { value: 'time' }, 'against time'), el('option', { value: 'position' }, 'against distance'));
    x.value = plot.x;
    return el('div', { class: 'plot-bar' }, x,
      plot.series.map((e, i) => el('span', { class: 'chip' }, entryLabel(e),
        el('button', { title: 'Remove', onclick: () => { plot.series.splice(i, 1); setLayout(model.layout); } }, '✕'))),
      quantity, which, el('button', { class: 'add-series', onclick: add }, '+ signal'),
      el('span', { class: 'spacer' }),
      el('button', { class: 'export export-png', title: 'Download this plot as PNG', onclick: () => exportPng(plot) }, 'PNG'),
      el('button', { class: 'export export-svg', title: 'Download this plot as SVG', onclick: () => exportSvg(plot) }, 'SVG'),
      el('button', { title: 'Half or full width', onclick: () => { plot.half = !plot.half; setLayout(model.layout); } }, plot.half ? '⇔' : '⇹'),
      el('button', { title: 'Move up', onclick: () => setLayout(movePlot(model.layout, plot.id, -1)) }, '↑'),
      el('button', { title: 'Move down', onclick: () => setLayout(movePlot(model.layout, plot.id, 1)) }, '↓'),
      el('button', { class: 'remove-plot', title: 'Remove plot', onclick: () => setLayout(removePlot(model.layout, plot.id)) }, '✕'));
  }

  // The instant under a cursor, as the other x axis reads it, from the first run.
  function linkCursor(source, plot) {
    if (linking) return;
    const idx = source.cursor.idx;
    const run = model.runs[0];
    if (idx === null || idx === undefined || !run?.time) return;
    const value = source.data[0][idx];
    linking = true;
    for (const { plot: other, chart } of charts.values()) {
      if (other.x === plot.x || !chart) continue;
      const mapped = plot.x === 'time' ? interpolate(run.time, run.position, value) : interpolate(run.position, run.time, value);
      chart.setCursor({ left: chart.valToPos(mapped, 'x'), top: chart.cursor.top > 0 ? chart.cursor.top : 10 });
    }
    linking = false;
  }

  function linkScale(source, plot) {
    if (linking) return;
    linking = true;
    const { min, max } = source.scales.x;
    for (const { plot: other, chart } of charts.values()) {
      if (chart && chart !== source && other.x === plot.x) chart.setScale('x', { min, max });
    }
    linking = false;
  }

  // One path per kind of event and run (a 12-car stop logs thousands), of
  // the events in view only.
  function drawEvents(u, plot, runs) {
    const { ctx, bbox } = u;
    const [x0, x1] = [u.scales.x.min, u.scales.x.max];
    const tick = 7 * devicePixelRatio;
    ctx.lineWidth = devicePixelRatio;
    runs.forEach((run, r) => {
      if (!run.events) return;
      const { kinds, kind } = run.events;
      const at = plot.x === 'time' ? run.events.time : run.events.position;
      const paths = kinds.map(() => new Path2D());
      for (let i = 0; i < at.length; ++i) {
        if (at[i] < x0 || at[i] > x1) continue;
        const px = u.valToPos(at[i], 'x', true);
        paths[kind[i]].moveTo(px, bbox.top + r * tick);
        paths[kind[i]].lineTo(px, bbox.top + (r + 1) * tick - devicePixelRatio);
      }
      kinds.forEach((name, k) => {
        if (!eventColours[name]) return;
        ctx.strokeStyle = eventColours[name];
        ctx.stroke(paths[k]);
      });
    });
  }

  // An axis of SI values shown in the display unit, ticked at its round numbers.
  // `name`: a signal on it, which tells an absolute temperature from a rise.
  const displayAxis = (unit, travelled, name) => ({
    splits: (u, i, min, max, increment) => displayTicks(min, max, Math.max(2, Math.round((max - min) / increment)), unit, travelled, name),
    values: (u, ticks) => ticks.map((v) => formatNumber(toDisplay(v, unit, travelled, name), 3)),
  });

  function chartOptions(entry, series, units, width) {
    const { plot } = entry;
    const axes = [{ label: xLabel(plot.x), ...displayAxis(xUnits[plot.x], true) }];
    // A ratio's axis is named by what it plots (creepage, adhesion), others by their unit.
    const ratioNames = [...new Set(plot.series.map((e) => e.base))].join(', ');
    units.slice(0, 2).forEach((unit, i) => axes.push({ scale: unit, label: yLabel(unit, ratioNames), side: i ? 1 : 3, grid: { show: i === 0 },
      ...displayAxis(unit, false, series.find((x) => x.unit === unit)?.name) }));
    let panning = null;
    return {
      width, height: 240, series, axes,
      scales: { x: { time: false } },
      cursor: { sync: { key: `x-${plot.x}`, setSeries: false }, drag: { x: true, y: false, setScale: true } },
      legend: { live: true },
      hooks: {
        setScale: [(u, key) => { if (key === 'x') linkScale(u, plot); }],
        setCursor: [(u) => linkCursor(u, plot)],
        draw: [(u) => drawEvents(u, plot, entry.runs)],
        ready: [(u) => {
          // Wheel zooms about the cursor; shift-drag pans; both linked via setScale.
          u.over.addEventListener('wheel', (e) => {
            e.preventDefault();
            const { min, max } = u.scales.x;
            const at = u.posToVal(e.offsetX, 'x');
            const f = e.deltaY < 0 ? 0.8 : 1.25;
            u.setScale('x', { min: at - (at - min) * f, max: at + (max - at) * f });
          }, { passive: false });
          u.over.addEventListener('mousedown', (e) => {
            if (!e.shiftKey) return;
            e.stopPropagation();
            panning = { x: e.clientX, min: u.scales.x.min, max: u.scales.x.max };
          }, true);
          window.addEventListener('mousemove', (e) => {
            if (!panning) return;
            const dx = ((e.clientX - panning.x) / u.over.clientWidth) * (panning.max - panning.min);
            u.setScale('x', { min: panning.min - dx, max: panning.max - dx });
          });
          window.addEventListener('mouseup', () => { panning = null; });
        }],
      },
    };
  }

  // Updates the chart in place (setData) when only the data and the runs'
  // labels changed, as when re-running a scenario; otherwise builds it anew.
  function draw(entry) {
    const { plot, node } = entry;
    const host = node.querySelector('.chart');
    const runs = model.runs.filter((r) => r.time);
    const tables = [];
    const series = [{ label: xLabel(plot.x) }];
    const units = [];
    let points = 0;
    for (const run of runs) {
      const names = namesOf(plot, run);
      if (!names.length) continue;
      const { x, ys } = rising(run[plot.x], names.map((n) => run.signals.get(n).values));
      tables.push({ x, ys });
      names.forEach((n, i) => {
        const unit = run.signals.get(n).unit;
        if (!units.includes(unit)) units.push(unit);
        const light = names.length > 1 ? 30 + (40 * i) / (names.length - 1) : 42;
        series.push({ label: `${run.label}: ${n}`, name: n, unit, stroke: `hsl(${run.hue} 70% ${light}%)`, width: 1.5,
          scale: units.indexOf(unit) < 2 ? unit : units[1], spanGaps: true,
          value: (u, v) => (v === null || v === undefined ? '–' : formatNumber(toDisplay(v, unit, false, n), 4)) });
        points += ys[i].length;
      });
    }
    node.dataset.series = String(series.length - 1);
    node.dataset.points = String(points);
    node.dataset.runs = String(tables.length);
    entry.runs = runs;
    if (!tables.length) {
      entry.chart?.destroy();
      entry.chart = null;
      host.replaceChildren(el('p', { class: 'empty' }, runs.length ? 'No such signal in these runs.' : 'Run a scenario to fill this plot.'));
      return;
    }
    const width = Math.max(300, host.clientWidth || container.clientWidth - 20);
    const shape = JSON.stringify([width, units, units.map((u) => displayOf(u).unit), displayOf('m', true).unit,
      series.slice(1).map((s) => [s.name, s.stroke, s.scale])]);
    entry.series = series;
    entry.units = units;
    if (entry.chart && entry.shape === shape) {
      const legend = entry.chart.root.querySelectorAll('.u-legend .u-series .u-label');
      series.forEach((s, i) => {
        entry.chart.series[i].label = s.label;
        if (legend[i]) legend[i].textContent = s.label;
      });
      entry.chart.setData(overlay(tables));
      return;
    }
    entry.chart?.destroy();
    host.replaceChildren();
    entry.shape = shape;
    entry.chart = new uPlot(chartOptions(entry, series, units, width), overlay(tables), host);
  }

  function render() {
    for (const { chart } of charts.values()) chart?.destroy();
    charts.clear();
    container.replaceChildren(...model.layout.map((plot) => {
      const node = el('div', { class: `plot${plot.half ? ' half' : ''}`, 'data-plot': plot.id, 'data-x': plot.x },
        toolbar(plot), el('div', { class: 'chart' }));
      charts.set(plot.id, { plot, node, chart: null });
      return node;
    }));
    container.append(el('button', { class: 'add-plot', onclick: () => setLayout([...model.layout, makePlot('time', [])]) }, '+ plot'));
    return update();
  }

  // Fetches, once per run, the signals that some plot shows and the run lacks.
  async function update() {
    await Promise.all(model.runs.map((run) => model.ensureSignals(run,
      [...new Set(model.layout.flatMap((p) => namesOf(p, run)))])));
    for (const entry of charts.values()) draw(entry);
  }

  // A plot's figure for SVG: each run's signals, in display units, over the
  // x range in view (the whole run where the plot has no chart yet).
  function plotFigure(plot, runs, range) {
    const ratioNames = [...new Set(plot.series.map((e) => e.base))].join(', ');
    const series = [];
    const units = [];
    for (const run of runs.filter((r) => r.time)) {
      const names = namesOf(plot, run);
      names.forEach((n, i) => {
        const signal = run.signals.get(n);
        if (!signal) return;
        if (!units.includes(signal.unit)) units.push(signal.unit);
        const light = names.length > 1 ? 30 + (40 * i) / (names.length - 1) : 42;
        series.push({ label: `${run.label}: ${n}`, colour: `hsl(${run.hue} 70% ${light}%)`, dash: units.indexOf(signal.unit) > 0 ? '6 3' : '',
          x: Array.from(run[plot.x], (v) => toDisplay(v, xUnits[plot.x], true)), y: Array.from(signal.values, (v) => toDisplay(v, signal.unit, false, n)) });
      });
    }
    return { title: plot.series.map(entryLabel).join(', '), xLabel: xLabel(plot.x),
      yLabel: units.map((u) => yLabel(u, ratioNames)).join(' · dashed: '), series,
      xRange: range && [toDisplay(range[0], xUnits[plot.x], true), toDisplay(range[1], xUnits[plot.x], true)] };
  }

  const plotName = (plot) => fileName(`${plot.series.map((e) => entryLabel(e)).join('_')}-${plot.x}`);

  function exportSvg(plot) {
    const entry = charts.get(plot.id);
    const range = entry?.chart ? [entry.chart.scales.x.min, entry.chart.scales.x.max] : undefined;
    download(`${plotName(plot)}.svg`, chartSvg(plotFigure(plot, entry?.runs ?? [], range)), 'image/svg+xml');
  }

  async function exportPng(plot) {
    const entry = charts.get(plot.id);
    if (!entry?.chart) return;
    const legend = entry.series.slice(1).map((s) => ({ label: s.label, colour: s.stroke }));
    download(`${plotName(plot)}.png`, await canvasPng(entry.chart.ctx.canvas, legend));
  }

  // Every plot of the layout with one run's signals, as SVG (the run's report).
  const exportSvgs = (run) => model.layout.map((plot) => plotFigure(plot, [run]))
    .filter((f) => f.series.length).map((f) => chartSvg(f));

  return { render, update, exportSvgs };
}
