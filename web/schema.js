// The panels of the workbench, generated from /api/schema so that a parameter
// added to labrador's field list appears without editing the page. Panels and
// their order follow the paper's grouping (§5: train, vehicle, wheelset with
// its modules, environment, simulation).

export const panelOrder = [
  ['train', 'Train'],
  ['vehicle', 'Vehicle'],
  ['wheelset', 'Wheelset'],
  ['wsp', 'WSP'],
  ['sander', 'Sander'],
  ['environment', 'Environment'],
  ['simulation', 'Simulation'],
];

const vehiclePrefix = 'train.vehicles[].';

// Group of a field when the server gives none: by its key, as the server does.
export function inferGroup(key) {
  if (key.startsWith(vehiclePrefix)) {
    const rest = key.slice(vehiclePrefix.length);
    if (rest.startsWith('wsp.')) return 'wsp';
    if (rest.startsWith('sander.')) return 'sander';
    if (rest.startsWith('wheelset.') || rest.startsWith('dynamic_brake.')) return 'wheelset';
    return 'vehicle';
  }
  if (key.startsWith('environment.') || key.startsWith('adhesion_conditions')) return 'environment';
  if (key.startsWith('simulation.')) return 'simulation';
  return 'train';
}

// Keys the page edits by other means: the vehicle selector writes
// train.all_vehicles and train.overrides for the vehicle panels.
const managed = (key) => key.startsWith('train.overrides[]') || key === 'train.all_vehicles';

// fields: /api/schema's "fields" → [{group, title, fields, tables}], where a
// table is an array of tables of the scenario (adhesion and gradient segments,
// the brake schedule, the blending curve, adhesion conditions) edited as rows.
export function panels(fields) {
  const byGroup = new Map(panelOrder.map(([group, title]) => [group, { group, title, fields: [], tables: [] }]));
  for (const field of fields) {
    if (managed(field.key)) continue;
    const panel = byGroup.get(field.group ?? inferGroup(field.key)) ?? byGroup.get('train');
    const isVehicle = field.key.startsWith(vehiclePrefix);
    const array = isVehicle ? -1 : field.key.indexOf('[].');
    if (array < 0) {
      panel.fields.push({ ...field, vehicleKey: isVehicle ? field.key.slice(vehiclePrefix.length) : undefined });
      continue;
    }
    const path = field.key.slice(0, array);
    let table = panel.tables.find((t) => t.path === path);
    if (!table) panel.tables.push((table = { path, columns: [] }));
    table.columns.push({ ...field, column: field.key.slice(array + 3) });
  }
  return [...byGroup.values()];
}

// Enum values: the server's "choices", else those listed in the meaning
// ("… (wsp | continuous)"), as `labrador params` writes them.
export function choices(field) {
  if (Array.isArray(field.choices)) return field.choices;
  const m = /\(([^()]*\|[^()]*)\)\s*$/.exec(field.meaning ?? '');
  return m ? m[1].split('|').map((c) => c.trim()) : [];
}
