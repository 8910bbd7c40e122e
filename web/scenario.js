// The edited scenario: the JSON form of a scenario file, holding only what the
// user wrote (unit strings kept as typed), and the paths that address its keys.
// Paths are written as labrador's messages write them: train.overrides[0].mass.

// "train.vehicles[1].mass" → ["train", "vehicles", 1, "mass"].
export function parsePath(path) {
  const segments = [];
  for (const part of path.split('.')) {
    const m = /^([^[\]]*)((?:\[\d+\])*)$/.exec(part);
    if (!m) throw new Error(`bad path ${path}`);
    if (m[1]) segments.push(m[1]);
    for (const index of m[2].matchAll(/\[(\d+)\]/g)) segments.push(Number(index[1]));
  }
  return segments;
}

export function formatPath(segments) {
  return segments.map((s, i) => (typeof s === 'number' ? `[${s}]` : i ? `.${s}` : s)).join('');
}

export function getPath(object, path) {
  let node = object;
  for (const s of typeof path === 'string' ? parsePath(path) : path) {
    if (node === null || typeof node !== 'object') return undefined;
    node = node[s];
  }
  return node;
}

// Sets a value, creating the tables and arrays on the way; `undefined` removes
// the key and any table it leaves empty, so the scenario falls back to defaults.
export function setPath(object, path, value) {
  const segments = typeof path === 'string' ? parsePath(path) : path;
  const chain = [object];
  let node = object;
  for (let i = 0; i < segments.length - 1; ++i) {
    const s = segments[i];
    if (node[s] === null || typeof node[s] !== 'object') {
      if (value === undefined) return object;
      node[s] = typeof segments[i + 1] === 'number' ? [] : {};
    }
    node = node[s];
    chain.push(node);
  }
  const last = segments[segments.length - 1];
  if (value !== undefined) {
    node[last] = value;
    return object;
  }
  if (Array.isArray(node)) node.splice(last, 1);
  else delete node[last];
  for (let i = chain.length - 1; i > 0; --i) {
    const empty = Array.isArray(chain[i]) ? chain[i].length === 0 : Object.keys(chain[i]).length === 0;
    if (!empty || Array.isArray(chain[i - 1])) break;
    delete chain[i - 1][segments[i - 1]];
  }
  return object;
}

// Where a vehicle key (e.g. "sander.wheelsets") is written for a target: every
// vehicle ("all": train.all_vehicles) or vehicle n of the whole train (an entry
// of train.overrides selecting only it). findVehicleKeyPath: undefined where no
// such entry exists yet; vehicleKeyPath creates it.
export function findVehicleKeyPath(scenario, target, key) {
  if (target === 'all') return `train.all_vehicles.${key}`;
  const overrides = getPath(scenario, 'train.overrides') ?? [];
  const index = overrides.findIndex((o) => o.vehicle === target && !('unit_vehicle' in o) && !('vehicle_name' in o));
  return index < 0 ? undefined : `train.overrides[${index}].${key}`;
}

export function vehicleKeyPath(scenario, target, key) {
  const path = findVehicleKeyPath(scenario, target, key);
  if (path) return path;
  const index = (getPath(scenario, 'train.overrides') ?? []).length;
  setPath(scenario, `train.overrides[${index}]`, { vehicle: target });
  return `train.overrides[${index}].${key}`;
}

// Drops override entries that select a vehicle but no longer set anything.
export function pruneOverrides(scenario) {
  const overrides = getPath(scenario, 'train.overrides');
  if (!Array.isArray(overrides)) return;
  const kept = overrides.filter((o) => Object.keys(o).some(
    (k) => !['vehicle', 'unit_vehicle', 'vehicle_name'].includes(k)));
  setPath(scenario, 'train.overrides', kept.length ? kept : undefined);
}

// The value a field's text stands for, as a scenario file would hold it: a
// number where the text is one, else the text itself (the server parses units,
// "90 mph", and reports what it cannot read); empty text removes the key.
export function parseFieldText(kind, text) {
  const t = text.trim();
  if (t === '') return undefined;
  if (kind === 'list') {
    const inner = t.replace(/^\[|\]$/g, '').trim();
    return inner === '' ? [] : inner.split(',').map((item) => parseScalar(item.trim().replace(/^"|"$/g, '')));
  }
  if (kind === 'text' || kind === 'choice') return t;
  return parseScalar(t);
}

function parseScalar(t) {
  return /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(t) ? Number(t) : t;
}

// The text shown for a value of the scenario (what parseFieldText reads back).
export function fieldText(value) {
  if (value === undefined || value === null) return '';
  if (Array.isArray(value)) return value.map(fieldText).join(', ');
  if (typeof value === 'object') return JSON.stringify(value);
  return String(value);
}

// Sweep values: a list ("0.02, 0.05, 60 mph") or a range "from:to:step" of
// plain numbers, ends included (a step that does not divide stops before `to`).
export function parseSweepValues(text) {
  const range = /^\s*([-+.\deE]+)\s*:\s*([-+.\deE]+)\s*:\s*([-+.\deE]+)\s*$/.exec(text);
  if (!range) {
    const values = parseFieldText('list', text) ?? [];
    if (!values.length) throw new Error('give a list of values (0.02, 0.05) or a range from:to:step');
    return values;
  }
  const [from, to, step] = range.slice(1).map(Number);
  if (![from, to, step].every(Number.isFinite) || step <= 0 || to < from) {
    throw new Error(`range ${text.trim()}: expected from:to:step with from ≤ to and step > 0`);
  }
  const count = Math.floor((to - from) / step + 1e-9) + 1;
  if (count > 200) throw new Error(`range ${text.trim()} has ${count} values; at most 200`);
  return Array.from({ length: count }, (_, i) => Number((from + i * step).toPrecision(12)));
}
