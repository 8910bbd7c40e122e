// The adhesion and gradient profiles drawn along the track (paper §2.1, the
// environment layer): μ0 of each adhesion segment (its own μ0, else that of
// its condition) or the gradient in ‰, as steps against position, with the
// braking start and each run's stopping point marked in the run's colour.
import { getPath } from './scenario.js';

function segmentValue(path, segment, conditions) {
  if (path === 'environment.gradient') return (segment.gradient ?? 0) * 1000;
  return segment.mu0 ?? conditions.find((c) => c.name === (segment.condition ?? 'dry'))?.mu0 ?? NaN;
}

export function drawProfile(canvas, path, resolved, runs = []) {
  const ctx = canvas.getContext('2d');
  const { width, height } = canvas;
  ctx.clearRect(0, 0, width, height);
  const segments = getPath(resolved, path) ?? [];
  const conditions = getPath(resolved, 'adhesion_conditions') ?? [];
  const start = getPath(resolved, 'environment.initial_position') ?? 0;
  const stops = runs.filter((r) => r.summary?.stopping_distance_m !== undefined)
    .map((r) => ({ x: start + r.summary.stopping_distance_m, colour: r.colour }));
  const finite = [start, ...stops.map((s) => s.x), ...segments.flatMap((s) => [s.from, s.to])]
    .filter((x) => typeof x === 'number' && Number.isFinite(x));
  let x0 = Math.min(...finite);
  let x1 = Math.max(...finite);
  const margin = Math.max((x1 - x0) * 0.1, 50);
  x0 -= margin;
  x1 += margin;
  const values = segments.map((s) => segmentValue(path, s, conditions));
  const known = values.filter(Number.isFinite);
  let y0 = Math.min(0, ...known);
  let y1 = Math.max(...known, path === 'environment.gradient' ? 1 : 0.1);
  if (y1 - y0 < 1e-9) y1 = y0 + 1;
  const pad = { left: 44, right: 8, top: 8, bottom: 18 };
  const px = (x) => pad.left + ((x - x0) / (x1 - x0)) * (width - pad.left - pad.right);
  const py = (y) => height - pad.bottom - ((y - y0) / (y1 - y0)) * (height - pad.top - pad.bottom);

  ctx.font = '10px sans-serif';
  ctx.fillStyle = '#555';
  ctx.strokeStyle = '#bbb';
  ctx.strokeRect(pad.left, pad.top, width - pad.left - pad.right, height - pad.top - pad.bottom);
  ctx.fillText(path === 'environment.gradient' ? 'gradient ‰' : 'μ0', 2, pad.top + 8);
  ctx.fillText(y1.toPrecision(2), 2, pad.top + 20);
  ctx.fillText(y0.toPrecision(2), 2, height - pad.bottom);
  ctx.fillText(`${Math.round(x0)} m`, pad.left, height - 4);
  ctx.fillText(`${Math.round(x1)} m`, width - pad.right - 40, height - 4);

  // One step per segment; an infinite end runs to the edge of the drawing.
  ctx.strokeStyle = '#1f5fa8';
  ctx.lineWidth = 2;
  segments.forEach((s, i) => {
    if (!Number.isFinite(values[i])) return;
    const a = px(Math.max(x0, s.from ?? -Infinity));
    const b = px(Math.min(x1, s.to ?? Infinity));
    ctx.fillStyle = s.condition && s.condition !== 'dry' ? 'rgba(31,95,168,0.15)' : 'rgba(0,0,0,0.04)';
    ctx.fillRect(a, py(values[i]), b - a, py(y0) - py(values[i]));
    ctx.beginPath();
    ctx.moveTo(a, py(values[i]));
    ctx.lineTo(b, py(values[i]));
    ctx.stroke();
    if (s.condition && b - a > 24) {
      ctx.fillStyle = '#333';
      ctx.fillText(s.condition, a + 3, Math.max(pad.top + 10, py(values[i]) - 3));
    }
  });
  ctx.lineWidth = 1;
  for (const { x, colour } of [{ x: start, colour: '#000' }, ...stops]) {
    ctx.strokeStyle = colour;
    ctx.setLineDash(x === start ? [3, 3] : []);
    ctx.beginPath();
    ctx.moveTo(px(x), pad.top);
    ctx.lineTo(px(x), height - pad.bottom);
    ctx.stroke();
  }
  ctx.setLineDash([]);
}
