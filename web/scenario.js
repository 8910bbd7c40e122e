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

// A vehicle target of the panels: 'all' (train.all_vehicles), vehicle n of
// the whole train (the number n), or the selectors of [[train.overrides]]
// written 'unit_vehicle:N' (the Nth vehicle of every unit) and
// 'vehicle_name:NAME' (every vehicle of that name).
const selectors = ['vehicle', 'unit_vehicle', 'vehicle_name'];

export function targetSelector(target) {
  if (typeof target === 'number') return { vehicle: target };
  const m = /^(unit_vehicle|vehicle_name):(.+)$/.exec(target);
  if (!m) throw new Error(`bad vehicle target ${target}`);
  return m[1] === 'unit_vehicle' ? { unit_vehicle: Number(m[2]) } : { vehicle_name: m[2] };
}

const selects = (override, selector) => selectors.every((k) => override[k] === selector[k]);

// Where a vehicle key (e.g. "sander.wheelsets") is written for a target:
// train.all_vehicles, or the entry of train.overrides with just the target's
// selector. findVehicleKeyPath: undefined where no such entry exists yet;
// vehicleKeyPath creates it.
export function findVehicleKeyPath(scenario, target, key) {
  if (target === 'all') return `train.all_vehicles.${key}`;
  const selector = targetSelector(target);
  const overrides = getPath(scenario, 'train.overrides') ?? [];
  const index = overrides.findIndex((o) => selects(o, selector));
  return index < 0 ? undefined : `train.overrides[${index}].${key}`;
}

export function vehicleKeyPath(scenario, target, key) {
  const path = findVehicleKeyPath(scenario, target, key);
  if (path) return path;
  const index = (getPath(scenario, 'train.overrides') ?? []).length;
  setPath(scenario, `train.overrides[${index}]`, targetSelector(target));
  return `train.overrides[${index}].${key}`;
}

// The vehicle (0-based, of the resolved train) whose values a target shows:
// the first it selects.
export function targetVehicle(vehicles, target) {
  if (target === 'all') return 0;
  const selector = targetSelector(target);
  if (selector.vehicle) return selector.vehicle - 1;
  if (selector.unit_vehicle) return selector.unit_vehicle - 1;
  return Math.max(0, vehicles.findIndex((v) => v.name === selector.vehicle_name));
}

// What the overrides of a scenario set, in words: "vehicle 2: sander.wheelsets".
export function overridesText(scenario) {
  return (getPath(scenario, 'train.overrides') ?? []).map((o) => {
    const who = o.vehicle ? `vehicle ${o.vehicle}` : o.unit_vehicle ? `vehicle ${o.unit_vehicle} of every unit` : `every ${o.vehicle_name}`;
    const keys = (node, prefix) => Object.entries(node).flatMap(([k, v]) => (v && typeof v === 'object' && !Array.isArray(v)
      ? keys(v, `${prefix}${k}.`) : [`${prefix}${k}`]));
    return `${who}: ${keys(Object.fromEntries(Object.entries(o).filter(([k]) => !selectors.includes(k))), '').join(', ')}`;
  });
}

// Drops override entries that select a vehicle but no longer set anything.
export function pruneOverrides(scenario) {
  const overrides = getPath(scenario, 'train.overrides');
  if (!Array.isArray(overrides)) return;
  const kept = overrides.filter((o) => Object.keys(o).some(
    (k) => !selectors.includes(k)));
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

// "[1], [1, 5], 3" → ["[1]", "[1, 5]", "3"]: the items of a list split at the
// commas outside brackets; a bracket that is not closed is an error.
function topLevelItems(text) {
  const items = [];
  let depth = 0;
  let item = '';
  for (const c of text) {
    if (c === '[') ++depth;
    if (c === ']' && --depth < 0) throw new Error(`values ${text.trim()}: a ] without its [`);
    if (c === ',' && depth === 0) {
      items.push(item.trim());
      item = '';
    } else item += c;
  }
  if (depth > 0) throw new Error(`values ${text.trim()}: a [ without its ]`);
  items.push(item.trim());
  return items.filter((i) => i !== '');
}

// Sweep values: a list ("0.02, 0.05, 60 mph"; list values in brackets,
// "[1], [1, 5]") or a range "from:to:step" of
// plain numbers, ends included (a step that does not divide stops before `to`).
export function parseSweepValues(text) {
  const range = /^\s*([-+.\deE]+)\s*:\s*([-+.\deE]+)\s*:\s*([-+.\deE]+)\s*$/.exec(text);
  if (!range) {
    const values = topLevelItems(text).map((item) => (item.startsWith('[') ? parseFieldText('list', item) ?? [] : parseScalar(item.replace(/^"|"$/g, ''))));
    if (!values.length) throw new Error('give a list of values (0.02, 0.05; lists in brackets: [1], [1, 5]) or a range from:to:step');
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
