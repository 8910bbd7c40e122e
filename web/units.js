// Display of SI values: short numbers with their unit, and the display unit
// the user chose per quantity (speed, deceleration, temperature, sand rate,
// distance travelled) for fields, plots, tables and reports. Values stay SI
// underneath; only what is shown, and a bare number typed into a field, are
// in the display unit.

const g = 9.80665;  // standard gravity: the %g unit of labrador's unit parser

const alternatives = {
  'm/s': [[1 / 0.44704, 'mph'], [3.6, 'km/h']],
  'm/s²': [[100 / g, '%g']],
  'm/s^2': [[100 / g, '%g']],
};

// Each quantity: the SI units that are it, and its display units as
// [name, factor, offset]: shown = SI · factor + offset. Names are those
// labrador's unit parser reads (src/core/units.cpp), so a shown value can be
// typed back.
export const quantities = {
  speed: { title: 'Speed', si: ['m/s'], units: [['m/s', 1, 0], ['km/h', 3.6, 0], ['mph', 1 / 0.44704, 0]] },
  deceleration: { title: 'Deceleration', si: ['m/s²', 'm/s^2'], units: [['m/s²', 1, 0], ['%g', 100 / g, 0]] },
  temperature: { title: 'Temperature', si: ['K'], units: [['K', 1, 0], ['°C', 1, -273.15]] },
  sandRate: { title: 'Sand rate', si: ['kg/s'], units: [['kg/s', 1, 0], ['kg/min', 60, 0], ['g/s', 1000, 0]] },
  distance: { title: 'Distance', si: ['m'], units: [['m', 1, 0], ['km', 1e-3, 0], ['yd', 1 / 0.9144, 0]] },
};

// The chosen display unit of each quantity (SI until the user picks another).
export const display = Object.fromEntries(Object.keys(quantities).map((q) => [q, quantities[q].units[0][0]]));

export function setDisplay(choice) {
  for (const [q, unit] of Object.entries(choice ?? {})) {
    if (quantities[q]?.units.some(([name]) => name === unit)) display[q] = unit;
  }
}

// Temperatures that are absolute (the rail's, the contact patch's); the
// others in K are rises and caps, differences: in °C without the offset.
const absoluteTemperature = /rail_temperature|contact_temperature|contact temperature/i;

// The display conversion of an SI unit: {unit, factor, offset}. Lengths are
// shown in the distance unit only where they are distances travelled
// (`travelled`: positions, stopping distances), not wheel radii; `name` (a
// key, signal or measure) tells an absolute temperature from a difference.
export function displayOf(siUnit, travelled = false, name = '') {
  for (const [q, spec] of Object.entries(quantities)) {
    if (!spec.si.includes(siUnit) || (q === 'distance' && !travelled)) continue;
    const [unit, factor, offset] = spec.units.find(([n]) => n === display[q]);
    return { unit, factor, offset: q === 'temperature' && !absoluteTemperature.test(name) ? 0 : offset };
  }
  return { unit: siUnit, factor: 1, offset: 0 };
}

export const toDisplay = (value, siUnit, travelled, name) => {
  const d = displayOf(siUnit, travelled, name);
  return typeof value === 'number' ? value * d.factor + d.offset : value;
};
export const fromDisplay = (value, siUnit, travelled, name) => {
  const d = displayOf(siUnit, travelled, name);
  return (value - d.offset) / d.factor;
};

// An SI value in its display unit: "96.56 km/h"; none where the value is
// infinite and stands for no limit ("unlimited").
export function formatDisplay(value, siUnit, digits = 4, travelled = false, name = '') {
  if (value === Infinity || value === 'inf') return 'unlimited';
  const d = displayOf(siUnit, travelled, name);
  const text = formatNumber(typeof value === 'number' ? value * d.factor + d.offset : value, digits);
  return d.unit && d.unit !== '1' && typeof value === 'number' ? `${text} ${d.unit}` : text;
}

// The SI value of a text in one of a quantity's display units ("60 mph"), or
// of a plain number (SI); NaN where it is neither.
export function siValue(text, siUnit) {
  if (typeof text === 'number') return text;
  const m = /^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$/.exec(String(text));
  if (!m) return NaN;
  if (m[2] === '' || m[2] === siUnit) return Number(m[1]);
  const spec = Object.values(quantities).find((q) => q.si.includes(siUnit));
  const unit = spec?.units.find(([name]) => name === m[2]);
  return unit ? (Number(m[1]) - unit[2]) / unit[1] : NaN;
}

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

// Tick positions (in SI) at round numbers of the display unit: uPlot's
// `splits` for an axis of SI values shown in another unit.
export function displayTicks(min, max, count, siUnit, travelled, name) {
  const [a, b] = [toDisplay(min, siUnit, travelled, name), toDisplay(max, siUnit, travelled, name)].sort((x, y) => x - y);
  if (!(b > a) || !(count > 0)) return [min];
  const raw = (b - a) / count;
  const power = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((f) => f * power).find((s) => s >= raw);
  const ticks = [];
  for (let v = Math.ceil(a / step) * step; v <= b + step * 1e-9; v += step) {
    ticks.push(fromDisplay(Number(v.toPrecision(12)), siUnit, travelled, name));
  }
  return ticks;
}
