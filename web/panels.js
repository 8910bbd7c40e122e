// The parameter panels (paper §5): one per group of /api/schema, each field
// showing what the user wrote or, greyed, the resolved value (defaults filled
// in), and marked with the server's message when /api/check reports a problem
// at its path, or with its warning. Vehicle, wheelset, WSP and sander fields
// apply to what the panel's selector picks: every vehicle ("all vehicles"),
// one vehicle of the train, the Nth vehicle of every unit or every vehicle of
// a name — the selectors of [[train.overrides]]. Quantities show in the
// display unit chosen for them (units.js).
import { el } from './dom.js';
import { choices } from './schema.js';
import { getPath, setPath, findVehicleKeyPath, vehicleKeyPath, pruneOverrides, parseFieldText, fieldText,
  targetVehicle, overridesText } from './scenario.js';
import { displayOf, formatDisplay, formatQuantity } from './units.js';
import { drawProfile } from './profile.js';

const vehicleGroups = new Set(['vehicle', 'wheelset', 'wsp', 'sander']);

// A field's text as the scenario holds it; a bare number typed where the
// field shows another unit than SI is in that unit ("2" under kg/min), and
// "unlimited" or "none" where the default is no limit removes the key.
export function typedValue(field, text) {
  if (field.default === 'inf' && /^\s*(unlimited|none|inf)\s*$/i.test(text)) return undefined;
  const value = parseFieldText(field.kind, text);
  const shown = displayOf(field.unit).unit;
  return typeof value === 'number' && field.kind === 'quantity' && shown !== field.unit ? `${value} ${shown}` : value;
}

// A resolved value in the field: its display unit, 6 significant figures.
function resolvedText(field, value) {
  // No limit: the resolved scenario leaves the key out (JSON has no ∞).
  const unlimited = field.default === 'inf' && [undefined, null, 'inf', Infinity].includes(value);
  if (unlimited) return 'unlimited';
  if (typeof value !== 'number') return fieldText(value);
  const d = displayOf(field.unit, false, field.key);
  const number = String(Number((value * d.factor + d.offset).toPrecision(6)));
  return d.unit === field.unit ? number : `${number} ${d.unit}`;
}

// model: {edited, resolved, problems, warnings, vehicleTarget, runs, changed()}
export function createPanels(container, panelList, model) {
  const rows = [];    // {field, node, input, hint, error, warning, unit}
  const tables = [];  // {table, node, body, canvas}

  const vehicles = () => getPath(model.resolved, 'train.vehicles') ?? [];
  const resolvedPath = (field) => (field.vehicleKey
    ? `train.vehicles[${targetVehicle(vehicles(), model.vehicleTarget)}].${field.vehicleKey}` : field.key);
  const resolvedValue = (field) => getPath(model.resolved, resolvedPath(field));
  const currentPath = (field) => (field.vehicleKey
    ? findVehicleKeyPath(model.edited, model.vehicleTarget, field.vehicleKey) : field.key);

  function edit(field, value) {
    const path = field.vehicleKey ? vehicleKeyPath(model.edited, model.vehicleTarget, field.vehicleKey) : field.key;
    setPath(model.edited, path, value);
    pruneOverrides(model.edited);
    model.changed();
  }

  function fieldRow(field) {
    const kind = field.kind;
    let input;
    if (kind === 'flag') {
      input = el('input', { type: 'checkbox', onchange: () => edit(field, input.checked) });
    } else if (kind === 'choice') {
      const options = choices(field);
      input = el('select', { onchange: () => edit(field, input.value === '' ? undefined : input.value) },
        field.key === 'train.preset' ? el('option', { value: '' }, '(vehicles as given)') : null,
        options.map((c) => el('option', { value: c }, c)));
    } else {
      input = el('input', { type: 'text', spellcheck: 'false', onchange: () => edit(field, typedValue(field, input.value)) });
    }
    input.dataset.key = field.key;
    const reset = el('button', { class: 'reset', title: 'Back to the default', onclick: () => edit(field, undefined) }, '↺');
    const hint = el('div', { class: 'hint' });
    const error = el('div', { class: 'error' });
    const warning = el('div', { class: 'field-warning' });
    const unit = el('span', { class: 'unit' }, field.unit);
    const label = field.vehicleKey ?? field.key;
    const title = `${field.key}\n${field.meaning}\nunit: ${field.unit || '—'}  default: ${field.default}` +
      `${field.range ? `  range: ${field.range.text}` : ''}\nsource: ${field.source}`;
    const node = el('div', { class: 'field', title, 'data-field': field.key },
      el('label', {}, label.split('.').slice(-1)[0]), input, unit, reset, hint, error, warning);
    rows.push({ field, node, input, hint, error, warning, unit, reset });
    return node;
  }

  function tableEditor(panel, table) {
    const body = el('tbody');
    const head = el('tr', {}, el('th', {}, '#'),
      table.columns.map((c) => el('th', { title: c.meaning }, c.column, c.unit && c.unit !== '1' ? el('small', {}, ` ${c.unit}`) : '')),
      el('th'));
    const profile = ['environment.adhesion', 'environment.gradient'].includes(table.path);
    const canvas = profile ? el('canvas', { class: 'profile', width: 560, height: 120 }) : null;
    const node = el('div', { class: 'table-editor', 'data-table': table.path },
      el('h4', {}, table.path.replace(/^environment\./, '')),
      el('table', {}, el('thead', {}, head), body),
      el('button', { class: 'add-row', onclick: () => editRows(table, (r) => r.push({})) }, '+ row'),
      canvas);
    tables.push({ table, node, body, canvas });
    return node;
  }

  // User-defined adhesion conditions add to the built-in ones, so only the
  // edited rows are listed; other tables start from the resolved rows.
  const tableRows = (table) => getPath(model.edited, table.path)
    ?? (table.path === 'adhesion_conditions' ? [] : getPath(model.resolved, table.path) ?? []);

  function editRows(table, change) {
    if (!Array.isArray(getPath(model.edited, table.path))) {
      setPath(model.edited, table.path, structuredClone(tableRows(table)));
    }
    const rows = getPath(model.edited, table.path);
    const count = rows.length;
    change(rows);
    // A row added or removed shows at once; a cell edit keeps the focus where it is.
    if (rows.length !== count) fillTable(tables.find((t) => t.table === table));
    model.changed();
  }

  function fillTable(t) {
    const edited = Array.isArray(getPath(model.edited, t.table.path));
    t.body.replaceChildren(...tableRows(t.table).map((row, i) => el('tr', {}, el('td', {}, String(i + 1)),
      t.table.columns.map((c) => {
        const input = el('input', { type: 'text', spellcheck: 'false', value: fieldText(row[c.column]),
          class: edited ? 'edited' : '', 'data-path': `${t.table.path}[${i}].${c.column}`,
          onchange: () => editRows(t.table, (r) => {
            const value = parseFieldText(c.kind, input.value);
            if (value === undefined) delete r[i][c.column];
            else r[i][c.column] = value;
          }) });
        return el('td', {}, input);
      }),
      el('td', {}, el('button', { class: 'remove-row', title: 'Remove this row', onclick: () => editRows(t.table, (r) => r.splice(i, 1)) }, '✕')))));
  }

  function vehicleSelector() {
    const select = el('select', { class: 'vehicle-target', onchange: () => {
      model.vehicleTarget = /^\d+$/.test(select.value) ? Number(select.value) : select.value;
      refresh();
    } });
    return select;
  }
  const selectors = [];
  const overrideNotes = [];

  // The targets the train allows: all, each vehicle, the Nth of every unit
  // (where there are several units) and each vehicle name used twice or more.
  function targetOptions() {
    const list = vehicles();
    const units = getPath(model.resolved, 'train.units') ?? getPath(model.edited, 'train.units') ?? 1;
    const perUnit = units > 1 && list.length % units === 0 ? list.length / units : 0;
    const names = [...new Set(list.map((v) => v.name))].filter((n) => n && list.filter((v) => v.name === n).length > 1);
    return [el('option', { value: 'all' }, 'all vehicles'),
      ...list.map((v, i) => el('option', { value: String(i + 1) }, `vehicle ${i + 1}${v.name ? ` (${v.name})` : ''}`)),
      ...Array.from({ length: perUnit }, (_, i) => el('option', { value: `unit_vehicle:${i + 1}` },
        `vehicle ${i + 1} of every unit${list[i]?.name ? ` (${list[i].name})` : ''}`)),
      ...names.map((n) => el('option', { value: `vehicle_name:${n}` }, `every ${n}`))];
  }

  for (const panel of panelList) {
    if (!panel.fields.length && !panel.tables.length) continue;
    const body = el('div', { class: 'panel-body' });
    if (vehicleGroups.has(panel.group)) {
      const select = vehicleSelector();
      selectors.push(select);
      const note = el('div', { class: 'overrides-note' });
      overrideNotes.push(note);
      body.append(el('div', { class: 'target' }, 'Applies to ', select), note);
    }
    let heading = '';
    for (const field of panel.fields) {
      // Sub-headings by module (wheel, contact, friction_brake, …) within a panel.
      const key = field.vehicleKey ?? field.key.replace(/^(train|environment|simulation)\./, '');
      const module = key.split('.').slice(0, -1).join('.');
      if (module !== heading && module) body.append(el('h4', {}, module));
      heading = module;
      body.append(fieldRow(field));
    }
    for (const table of panel.tables) body.append(tableEditor(panel, table));
    container.append(el('details', { class: 'panel', open: ['train', 'environment'].includes(panel.group), 'data-panel': panel.group },
      el('summary', {}, panel.title), body));
  }

  function refresh() {
    for (const select of selectors) {
      const value = String(model.vehicleTarget);
      select.replaceChildren(...targetOptions());
      select.value = value;
    }
    // A vehicle the train no longer has (fewer units): back to all vehicles.
    if (selectors.length && selectors[0].value !== String(model.vehicleTarget)) {
      model.vehicleTarget = 'all';
      for (const select of selectors) select.value = 'all';
    }
    const notes = overridesText(model.edited);
    for (const note of overrideNotes) note.textContent = notes.length ? `Set for some vehicles only — ${notes.join('; ')}` : '';
    for (const row of rows) {
      const path = currentPath(row.field);
      const own = path === undefined ? undefined : getPath(model.edited, path);
      const resolved = resolvedValue(row.field);
      row.node.classList.toggle('edited', own !== undefined);
      if (document.activeElement !== row.input) {
        if (row.field.kind === 'flag') row.input.checked = Boolean(own ?? resolved);
        else if (row.field.key === 'train.preset') row.input.value = fieldText(own);
        else row.input.value = own !== undefined ? fieldText(own) : resolvedText(row.field, resolved);
        if (row.field.kind !== 'flag') row.input.placeholder = row.field.default === 'inf' ? 'unlimited' : row.field.default ?? '';
      }
      const shown = displayOf(row.field.unit).unit;
      row.unit.textContent = shown;
      row.hint.textContent = typeof resolved === 'number' && Number.isFinite(resolved)
        && (own !== undefined || /m\/s|K$/.test(row.field.unit) || shown !== row.field.unit)
        ? `= ${formatQuantity(resolved, row.field.unit)}${shown !== row.field.unit && !formatQuantity(resolved, row.field.unit).includes(` ${shown}`)
          ? ` = ${formatDisplay(resolved, row.field.unit, 4, false, row.field.key)}` : ''}` : '';
    }
    for (const t of tables) if (!t.body.contains(document.activeElement)) fillTable(t);
    drawProfiles();
    markProblems();
  }

  // The profiles alone, with each run's stopping point: all a new run changes
  // here (refreshing every field would re-lay out the whole page).
  function drawProfiles() {
    for (const t of tables) if (t.canvas) drawProfile(t.canvas, t.table.path, model.resolved, model.runs);
  }

  const atPath = (key, path) => path !== undefined && (key === path || key.startsWith(`${path}.`) || key.startsWith(`${path}[`));

  // A problem marks its field and replaces the field's hint, which would show
  // the last valid value; a warning is said under its field.
  function markProblems() {
    const problems = model.problems ?? [];
    const warnings = model.warnings ?? [];
    for (const row of rows) {
      const path = currentPath(row.field);
      const mine = problems.filter((p) => atPath(p.path, path));
      row.node.classList.toggle('invalid', mine.length > 0);
      row.error.textContent = mine.map((p) => p.message).join('\n');
      if (mine.length) row.hint.textContent = '';
      const warned = warnings.filter((w) => atPath(w.key, path) || atPath(w.key, resolvedPath(row.field)) || w.key === row.field.key);
      row.node.classList.toggle('warned', warned.length > 0);
      row.warning.textContent = warned.map((w) => `Warning: ${w.message}`).join('\n');
    }
    for (const input of container.querySelectorAll('[data-path]')) {
      const mine = problems.filter((p) => p.path === input.dataset.path);
      input.classList.toggle('invalid', mine.length > 0);
      input.title = mine.map((p) => p.message).join('\n');
    }
  }

  return { refresh, drawProfiles };
}
