// Several runs on one plot: uPlot draws series over one x array, so each run's
// series are placed on the union of the runs' x values, interpolated linearly
// between the run's own samples (which are all in the union, so each run's
// curve keeps its own points) and null outside the run's range.

// Keeps the samples where x rises: position stays constant at standstill.
export function rising(x, ys) {
  const keep = [];
  let last = -Infinity;
  for (let i = 0; i < x.length; ++i) {
    if (x[i] > last) {
      keep.push(i);
      last = x[i];
    }
  }
  if (keep.length === x.length) return { x, ys };
  return { x: keep.map((i) => x[i]), ys: ys.map((y) => keep.map((i) => y[i])) };
}

// tables: [{x, ys: [[…], …]}] with each x rising → [union x, every y of every table…]
export function overlay(tables) {
  if (tables.length === 1) return [tables[0].x, ...tables[0].ys];
  // x may be a Float64Array (as the server sends it), which flatMap would not flatten.
  const all = new Float64Array(tables.reduce((n, t) => n + t.x.length, 0));
  tables.reduce((at, t) => { all.set(t.x, at); return at + t.x.length; }, 0);
  all.sort();
  const union = all.filter((u, k) => k === 0 || u !== all[k - 1]);
  const out = [union];
  for (const { x, ys } of tables) {
    const columns = ys.map(() => new Array(union.length).fill(null));
    let j = 0;
    for (let k = 0; k < union.length; ++k) {
      const u = union[k];
      if (u < x[0] || u > x[x.length - 1]) continue;
      while (j < x.length - 1 && x[j + 1] <= u) ++j;
      const exact = x[j] === u;
      const f = exact ? 0 : (u - x[j]) / (x[j + 1] - x[j]);
      ys.forEach((y, c) => {
        const a = y[j];
        const b = exact ? a : y[j + 1];
        columns[c][k] = a === null || b === null ? null : a + f * (b - a);
      });
    }
    out.push(...columns);
  }
  return out;
}
