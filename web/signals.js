// The signal catalogue of a scenario (from /api/check's "signals") grouped the
// way a plot picks them: a quantity ("creepage") and which wheelsets or
// vehicles ("1, 3-4" or "all"); the names a selection stands for are expanded
// here so the page asks the server only for the series a plot shows.

const scoped = /^(ws|veh)(\d+)\.(.+)$/;

// [{name, unit, meaning}] → [{base, scope: train|vehicle|wheelset, unit, meaning, count}]
export function catalogue(signals) {
  const bases = new Map();
  for (const s of signals) {
    const m = scoped.exec(s.name);
    const scope = m ? (m[1] === 'ws' ? 'wheelset' : 'vehicle') : 'train';
    const base = m ? m[3] : s.name;
    const id = `${scope}:${base}`;
    if (!bases.has(id)) bases.set(id, { id, base, scope, unit: s.unit, meaning: s.meaning, count: 0 });
    bases.get(id).count += 1;
  }
  return [...bases.values()];
}

// "1, 3-4" → [1, 3, 4]; "all" or "" → every number up to count.
export function parseNumbers(text, count) {
  const t = text.trim().toLowerCase();
  if (t === '' || t === 'all' || t === '*') return Array.from({ length: count }, (_, i) => i + 1);
  const numbers = new Set();
  for (const part of t.split(/[\s,]+/).filter(Boolean)) {
    const m = /^(\d+)(?:-(\d+))?$/.exec(part);
    if (!m) throw new Error(`"${part}" is not a number or a range like 3-6`);
    const from = Number(m[1]);
    const to = m[2] ? Number(m[2]) : from;
    for (let n = from; n <= to; ++n) if (n >= 1 && n <= count) numbers.add(n);
  }
  return [...numbers].sort((a, b) => a - b);
}

// One plot series selection {base, scope, which} → signal names.
export function signalNames(entry, count) {
  if (entry.scope === 'train') return [entry.base];
  const prefix = entry.scope === 'wheelset' ? 'ws' : 'veh';
  return parseNumbers(entry.which ?? 'all', count).map((n) => `${prefix}${n}.${entry.base}`);
}
