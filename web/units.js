// Display of SI values from the resolved scenario and the summary: a short
// number with its unit, and for speeds, decelerations and temperatures the
// units brake engineers read them in (mph, km/h, %g, °C).

const g = 9.80665;  // standard gravity: the %g unit of labrador's unit parser

const alternatives = {
  'm/s': [[1 / 0.44704, 'mph'], [3.6, 'km/h']],
  'm/s²': [[100 / g, '%g']],
  'm/s^2': [[100 / g, '%g']],
};

export function formatNumber(value, digits = 4) {
  if (value === null || value === undefined) return '—';
  if (typeof value !== 'number') return String(value);
  if (!Number.isFinite(value)) return Number.isNaN(value) ? 'NaN' : value > 0 ? '∞' : '−∞';
  if (value === 0) return '0';
  const magnitude = Math.abs(value);
  if (magnitude >= 1e6 || magnitude < 1e-3) return value.toExponential(digits - 1).replace('e+', 'e');
  return String(Number(value.toPrecision(digits)));
}

export function formatQuantity(value, unit, digits = 4) {
  const text = formatNumber(value, digits);
  if (typeof value !== 'number' || !unit || unit === '1') return text;
  const extra = (alternatives[unit] ?? []).map(([factor, name]) => `${formatNumber(value * factor, 3)} ${name}`);
  if (unit === 'K') extra.push(`${formatNumber(value - 273.15, 3)} °C`);
  return extra.length ? `${text} ${unit} (${extra.join(', ')})` : `${text} ${unit}`;
}
