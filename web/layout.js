// The figure layout: an ordered list of plots, each with its x axis (time or
// position) and its series selections. Pure state, kept in localStorage, so
// the page's plots survive a reload; plots.js draws it.

let nextId = 1;

export function makePlot(x, series) {
  return { id: `p${nextId++}`, x, series };
}

export function defaultLayout() {
  return [
    makePlot('position', [{ base: 'speed', scope: 'train' }]),
    makePlot('time', [{ base: 'creepage', scope: 'wheelset', which: '1' }]),
  ];
}

export function movePlot(layout, id, step) {
  const i = layout.findIndex((p) => p.id === id);
  const j = i + step;
  if (i < 0 || j < 0 || j >= layout.length) return layout;
  const copy = [...layout];
  [copy[i], copy[j]] = [copy[j], copy[i]];
  return copy;
}

export function removePlot(layout, id) {
  return layout.filter((p) => p.id !== id);
}

export function serialise(layout) {
  return JSON.stringify(layout.map(({ x, series }) => ({ x, series })));
}

export function deserialise(text) {
  const plots = JSON.parse(text);
  if (!Array.isArray(plots)) throw new Error('layout is not a list');
  return plots.map((p) => makePlot(p.x === 'position' ? 'position' : 'time', Array.isArray(p.series) ? p.series : []));
}
