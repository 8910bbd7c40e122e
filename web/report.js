// One run's report: a self-contained HTML page (no scripts, no links out) of
// its plots as inline SVG, its summary measures in the display units, the
// whole summary and the scenario it ran.
import { measures } from './compare.js';
import { displayOf, formatNumber } from './units.js';

const escapeHtml = (s) => String(s).replace(/[<>&"]/g, (c) => ({ '<': '&lt;', '>': '&gt;', '&': '&amp;', '"': '&quot;' })[c]);

// summary.json as rows of [dotted key, value], arrays numbered from 1.
export function flatSummary(value, prefix = '') {
  if (value === null || typeof value !== 'object') return [[prefix, value]];
  const entries = Array.isArray(value) ? value.map((v, i) => [`${i + 1}`, v]) : Object.entries(value);
  return entries.flatMap(([k, v]) => flatSummary(v, prefix ? `${prefix}.${k}` : k));
}

export function runReport(run, svgs, scenarioToml) {
  const s = run.summary ?? {};
  const rows = measures.map((m) => {
    const d = displayOf(m.unit, m.unit === 'm', m.name);
    const v = m.get(s);
    return `<tr><th>${escapeHtml(m.name)}</th><td>${escapeHtml(formatNumber(typeof v === 'number' ? v * d.factor + d.offset : v, 5))}</td><td>${escapeHtml(d.unit)}</td></tr>`;
  });
  const all = flatSummary(s).map(([k, v]) => `<tr><th>${escapeHtml(k)}</th><td>${escapeHtml(typeof v === 'number' ? formatNumber(v, 6) : v)}</td></tr>`);
  return `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>${escapeHtml(run.label)} — labrador run report</title>
<style>body{font:14px/1.4 system-ui,sans-serif;max-width:900px;margin:20px auto;color:#222}
table{border-collapse:collapse}th,td{border:1px solid #ccc;padding:2px 8px;text-align:left}td{text-align:right}
pre{background:#f6f7f9;padding:8px;overflow-x:auto}figure{margin:10px 0}</style></head>
<body>
<h1>${escapeHtml(run.label)}</h1>
<p>Run ${escapeHtml(run.id)} of the labrador workbench, ${escapeHtml(new Date().toISOString().slice(0, 10))}.</p>
<h2>Summary</h2>
<table class="measures">${rows.join('\n')}</table>
<h2>Plots</h2>
${svgs.map((svg) => `<figure>${svg}</figure>`).join('\n') || '<p>No plot shows this run.</p>'}
<h2>Scenario</h2>
<pre class="scenario">${escapeHtml(scenarioToml)}</pre>
<h2>Every summary value (SI)</h2>
<table class="summary">${all.join('\n')}</table>
</body></html>
`;
}
