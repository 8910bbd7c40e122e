// The parameter panels (paper §5): one per group of /api/schema, each field
// showing what the user wrote or, greyed, the resolved value (defaults filled
// in), and marked with the server's message when /api/check reports a problem
// at its path. Vehicle, wheelset, WSP and sander fields apply to the vehicle
// chosen in the panel's selector, or to every vehicle ("apply to all").
import { el } from './dom.js';
import { choices } from './schema.js';
import { getPath, setPath, findVehicleKeyPath, vehicleKeyPath, pruneOverrides, parseFieldText, fieldText } from './scenario.js';
import { formatQuantity } from './units.js';
import { drawProfile } from './profile.js';

const vehicleGroups = new Set(['vehicle', 'wheelset', 'wsp', 'sander']);

// model: {edited, resolved, problems, vehicleTarget, runs, changed()}
export function createPanels(container, panelList, model) {
  const rows = [];    // {field, node, input, hint, error}
  const tables = [];  // {table, node, body, canvas}

  const resolvedValue = (field) => {
    if (!field.vehicleKey) return getPath(model.resolved, field.key);
    const index = model.vehicleTarget === 'all' ? 0 : model.vehicleTarget - 1;
    return getPath(model.resolved, `train.vehicles[${index}].${field.vehicleKey}`);
  };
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
      input = el('input', { type: 'text', spellcheck: 'false', onchange: () => edit(field, parseFieldText(kind, input.value)) });
    }
    input.dataset.key = field.key;
    const reset = el('button', { class: 'reset', title: 'Back to the default', onclick: () => edit(field, undefined) }, '↺');
    const hint = el('div', { class: 'hint' });
    const error = el('div', { class: 'error' });
    const label = field.vehicleKey ?? field.key;
    const title = `${field.key}\n${field.meaning}\nunit: ${field.unit || '—'}  default: ${field.default}` +
      `${field.range ? `  range: ${field.range.text}` : ''}\nsource: ${field.source}`;
    const node = el('div', { class: 'field', title, 'data-field': field.key },
      el('label', {}, label.split('.').slice(-1)[0]), input, el('span', { class: 'unit' }, field.unit), reset, hint, error);
    rows.push({ field, node, input, hint, error, reset });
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
      model.vehicleTarget = select.value === 'all' ? 'all' : Number(select.value);
      refresh();
    } });
    return select;
  }
  const selectors = [];

  for (const panel of panelList) {
    if (!panel.fields.length && !panel.tables.length) continue;
    const body = el('div', { class: 'panel-body' });
    if (vehicleGroups.has(panel.group)) {
      const select = vehicleSelector();
      selectors.push(select);
      body.append(el('div', { class: 'target' }, 'Applies to ', select));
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
    const vehicles = getPath(model.resolved, 'train.vehicles') ?? [];
    for (const select of selectors) {
      const value = String(model.vehicleTarget);
      select.replaceChildren(el('option', { value: 'all' }, 'all vehicles'),
        vehicles.map((v, i) => el('option', { value: String(i + 1) }, `vehicle ${i + 1} (${v.name})`)));
      select.value = value;
    }
    for (const row of rows) {
      const path = currentPath(row.field);
      const own = path === undefined ? undefined : getPath(model.edited, path);
      const resolved = resolvedValue(row.field);
      row.node.classList.toggle('edited', own !== undefined);
      if (document.activeElement !== row.input) {
        // Resolved SI values to 10 digits (1/30 kg/s reads 0.03333333333).
        const shown = own ?? (typeof resolved === 'number' ? Number(resolved.toPrecision(10)) : resolved);
        if (row.field.kind === 'flag') row.input.checked = Boolean(shown);
        else row.input.value = fieldText(row.field.key === 'train.preset' ? own : shown);
        if (row.field.kind !== 'flag') row.input.placeholder = row.field.default ?? '';
      }
      row.hint.textContent = typeof resolved === 'number' && (own !== undefined || /m\/s|K$/.test(row.field.unit))
        ? `= ${formatQuantity(resolved, row.field.unit)}` : '';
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

  function markProblems() {
    const problems = model.problems ?? [];
    for (const row of rows) {
      const path = currentPath(row.field);
      const mine = problems.filter((p) => path !== undefined && (p.path === path || p.path.startsWith(`${path}.`) || p.path.startsWith(`${path}[`)));
      row.node.classList.toggle('invalid', mine.length > 0);
      row.error.textContent = mine.map((p) => p.message).join('\n');
    }
    for (const input of container.querySelectorAll('[data-path]')) {
      const mine = problems.filter((p) => p.path === input.dataset.path);
      input.classList.toggle('invalid', mine.length > 0);
      input.title = mine.map((p) => p.message).join('\n');
    }
  }

  return { refresh, drawProfiles };
}
