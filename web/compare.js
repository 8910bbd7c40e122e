// The comparison table: the summary measures the issue names (stopping
// distance and time, mean deceleration, WSP cycles, adhesion utilisation, sand
// used, sanding time, sand per metre per rail, largest slide, highest contact
// temperature) for each kept run, with the difference to a chosen baseline run. Fields as in summary.json
// (src/simulation/summary.hpp lists them with units).

const max = (items, field) => (items?.length ? Math.max(...items.map((w) => w[field])) : undefined);

export const measures = [
  { name: 'Stopping distance', unit: 'm', get: (s) => s.stopping_distance_m },
  { name: 'Stopping time', unit: 's', get: (s) => s.stopping_time_s },
  { name: 'Mean deceleration', unit: 'm/s²', get: (s) => s.mean_deceleration_m_s2 },
  { name: 'WSP cycles', unit: '', get: (s) => s.wsp?.cycles },
  { name: 'Adhesion utilisation', unit: '', get: (s) => s.adhesion_utilisation },
  { name: 'Sand used', unit: 'kg', get: (s) => s.sanding?.sand_used_kg ?? 0 },
  { name: 'Sanding time', unit: 's', get: (s) => s.sanding?.sanding_time_s ?? 0 },
  // The most of any sander, in the unit of GM/RT2461's 7.5 g/m limit.
  { name: 'Sand per metre per rail', unit: 'g/m', get: (s) => 1000 * (max(s.sanding?.sanders, 'sand_per_metre_per_rail_kg_m') ?? 0) },
  { name: 'Max creepage', unit: '', get: (s) => max(s.wheelsets, 'max_creepage') },
  { name: 'Max slide distance', unit: 'm', get: (s) => max(s.wheelsets, 'slide_distance_m') },
  { name: 'Max contact temperature', unit: 'K', get: (s) => s.max_contact_temperature_K },
  { name: 'Initial speed', unit: 'm/s', get: (s) => s.initial_speed_m_s },
];

// runs: [{id, label, summary}]; one row per measure, one value per run, and
// per run its difference to the baseline (absolute and relative).
export function comparisonRows(runs, baselineId) {
  const baseline = runs.find((r) => r.id === baselineId) ?? runs[0];
  return measures.map((m) => {
    const base = baseline?.summary ? m.get(baseline.summary) : undefined;
    return {
      name: m.name,
      unit: m.unit,
      cells: runs.map((r) => {
        const value = r.summary ? m.get(r.summary) : undefined;
        const comparable = r !== baseline && typeof value === 'number' && typeof base === 'number';
        return {
          value,
          difference: comparable ? value - base : undefined,
          relative: comparable && base !== 0 ? (value - base) / Math.abs(base) : undefined,
        };
      }),
    };
  });
}
