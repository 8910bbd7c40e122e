// Exports of what the page shows: tables as CSV, plots as SVG (drawn here
// from the data, so that they are sharp and editable) and PNG (the chart's
// own canvas with its legend under it), and the download of a file.
import { formatNumber } from './units.js';

const escapeXml = (s) => String(s).replace(/[<>&"']/g, (c) => ({ '<': '&lt;', '>': '&gt;', '&': '&amp;', '"': '&quot;', "'": '&#39;' })[c]);

// rows: [[cell, …], …] → CSV text (RFC 4180 quoting).
export function csvText(rows) {
  const field = (v) => {
    const s = v === undefined || v === null ? '' : String(v);
    return /[",\n\r]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
  };
  return `${rows.map((r) => r.map(field).join(',')).join('\r\n')}\r\n`;
}

export function download(name, content, type = 'text/plain') {
  const blob = content instanceof Blob ? content : new Blob([content], { type });
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

export const fileName = (text) => String(text).replace(/[^A-Za-z0-9._-]+/g, '-').replace(/^-+|-+$/g, '').slice(0, 60) || 'labrador';

// Round tick values covering [min, max], about `count` of them.
export function niceTicks(min, max, count = 6) {
  if (!(max > min)) return [min];
  const raw = (max - min) / count;
  const power = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((f) => f * power).find((s) => s >= raw);
  const ticks = [];
  for (let v = Math.ceil(min / step) * step; v <= max + step * 1e-9; v += step) ticks.push(Number(v.toPrecision(12)));
  return ticks;
}

// figure: {title, xLabel, yLabel, series: [{label, colour, dash, x, y}]}, the
// values already in the units of the labels. At most `maxPoints` per series
// (every kth sample) keeps a long run's file small.
let clips = 0;  // a clip path id per figure: several may share one page (a report)

export function chartSvg(figure, width = 760, height = 360, maxPoints = 4000) {
  const clip = `plot-area-${++clips}`;
  const left = 70;
  const right = 16;
  const top = 28;
  const legendHeight = 16 * figure.series.length;
  const bottom = 44 + legendHeight;
  const finite = (values) => values.filter((v) => typeof v === 'number' && Number.isFinite(v));
  const xs = finite(figure.series.flatMap((s) => Array.from(s.x)));
  const ys = finite(figure.series.flatMap((s) => Array.from(s.y)));
  const [x0, x1] = figure.xRange ?? [Math.min(...xs), Math.max(...xs)];
  let [y0, y1] = [Math.min(...ys), Math.max(...ys)];
  if (!(y1 > y0)) [y0, y1] = [y0 - 1, y0 + 1];
  const pad = (y1 - y0) * 0.05;
  [y0, y1] = [y0 - pad, y1 + pad];
  const px = (x) => left + ((x - x0) / (x1 - x0 || 1)) * (width - left - right);
  const py = (y) => height - bottom - ((y - y0) / (y1 - y0)) * (height - top - bottom);
  const out = [`<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}" font-family="sans-serif" font-size="11">`,
    `<rect width="${width}" height="${height}" fill="#fff"/>`,
    `<text x="${left}" y="16" font-size="13" font-weight="bold">${escapeXml(figure.title ?? '')}</text>`,
    `<clipPath id="${clip}"><rect x="${left}" y="${top}" width="${width - left - right}" height="${height - top - bottom}"/></clipPath>`];
  for (const t of niceTicks(y0, y1)) {
    out.push(`<line x1="${left}" x2="${width - right}" y1="${py(t).toFixed(1)}" y2="${py(t).toFixed(1)}" stroke="#e5e5e5"/>`,
      `<text x="${left - 6}" y="${(py(t) + 4).toFixed(1)}" text-anchor="end">${escapeXml(formatNumber(t, 4))}</text>`);
  }
  for (const t of niceTicks(x0, x1)) {
    out.push(`<line x1="${px(t).toFixed(1)}" x2="${px(t).toFixed(1)}" y1="${height - bottom}" y2="${height - bottom + 4}" stroke="#333"/>`,
      `<text x="${px(t).toFixed(1)}" y="${height - bottom + 16}" text-anchor="middle">${escapeXml(formatNumber(t, 4))}</text>`);
  }
  out.push(`<rect x="${left}" y="${top}" width="${width - left - right}" height="${height - top - bottom}" fill="none" stroke="#333"/>`,
    `<text x="${(left + width - right) / 2}" y="${height - bottom + 32}" text-anchor="middle">${escapeXml(figure.xLabel)}</text>`,
    `<text transform="translate(16 ${(top + height - bottom) / 2}) rotate(-90)" text-anchor="middle">${escapeXml(figure.yLabel)}</text>`);
  figure.series.forEach((s, k) => {
    const stride = Math.max(1, Math.ceil(s.x.length / maxPoints));
    const segments = [];
    let current = [];
    for (let i = 0; i < s.x.length; i += stride) {
      const [x, y] = [s.x[i], s.y[i]];
      if (typeof y !== 'number' || !Number.isFinite(y) || !Number.isFinite(x)) {
        if (current.length) segments.push(current);
        current = [];
        continue;
      }
      current.push(`${px(x).toFixed(1)},${py(y).toFixed(1)}`);
    }
    if (current.length) segments.push(current);
    for (const points of segments) {
      out.push(`<polyline clip-path="url(#${clip})" fill="none" stroke="${escapeXml(s.colour)}" stroke-width="1.5"${s.dash ? ` stroke-dasharray="${s.dash}"` : ''} points="${points.join(' ')}"/>`);
    }
    const ly = height - legendHeight + 16 * k + 4;
    out.push(`<line x1="${left}" x2="${left + 18}" y1="${ly}" y2="${ly}" stroke="${escapeXml(s.colour)}" stroke-width="3"/>`,
      `<text x="${left + 24}" y="${ly + 4}">${escapeXml(s.label)}</text>`);
  });
  out.push('</svg>');
  return out.join('\n');
}

// A chart's canvas (axes, lines and event ticks as drawn) on white with the
// legend lines under it, as a PNG blob.
export function canvasPng(canvas, legend) {
  const scale = canvas.width / (canvas.clientWidth || canvas.width);
  const line = 16 * scale;
  const out = document.createElement('canvas');
  out.width = canvas.width;
  out.height = canvas.height + Math.ceil(line * (legend.length + 0.5));
  const ctx = out.getContext('2d');
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, out.width, out.height);
  ctx.drawImage(canvas, 0, 0);
  ctx.font = `${11 * scale}px sans-serif`;
  legend.forEach((entry, k) => {
    const y = canvas.height + line * (k + 0.8);
    ctx.fillStyle = entry.colour;
    ctx.fillRect(8 * scale, y - 8 * scale, 18 * scale, 4 * scale);
    ctx.fillStyle = '#222';
    ctx.fillText(entry.label, 32 * scale, y - 2 * scale);
  });
  return new Promise((resolve) => { out.toBlob(resolve, 'image/png'); });
}
