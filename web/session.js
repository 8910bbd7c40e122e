// The session kept across reloads (IndexedDB: the edited scenario, the runs
// with their labels, colours and summaries, the sweeps, the display units) and
// the shareable link of a set-up: the page's address with
// #setup=<base64url of {scenario, layout, units}>.

const store = 'session';

function database() {
  return new Promise((resolve, reject) => {
    const request = indexedDB.open('labrador-workbench', 1);
    request.onupgradeneeded = () => request.result.createObjectStore(store);
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error);
  });
}

async function transact(mode, action) {
  const db = await database();
  try {
    return await new Promise((resolve, reject) => {
      const request = action(db.transaction(store, mode).objectStore(store));
      request.onsuccess = () => resolve(request.result);
      request.onerror = () => reject(request.error);
    });
  } finally {
    db.close();
  }
}

export const loadSession = () => transact('readonly', (s) => s.get('current')).catch(() => undefined);
export const saveSession = (session) => transact('readwrite', (s) => s.put(session, 'current'));

// What of a run is kept: enough to show it again, or to run it again where
// the server no longer has it (runs are deterministic: the same result).
export const savedRun = (r) => ({ id: r.id, label: r.label, hue: r.hue, kept: r.kept, status: r.status,
  summary: r.summary, scenario: r.scenario, error: r.error, available: [...r.available] });

const toBase64Url = (text) => btoa(String.fromCharCode(...new TextEncoder().encode(text)))
  .replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
const fromBase64Url = (text) => new TextDecoder().decode(
  Uint8Array.from(atob(text.replace(/-/g, '+').replace(/_/g, '/')), (c) => c.charCodeAt(0)));

export function shareLink(location, setup) {
  return `${location.origin}${location.pathname}#setup=${toBase64Url(JSON.stringify(setup))}`;
}

// The set-up of a #setup= fragment; undefined where there is none, an Error
// where it cannot be read.
export function linkedSetup(hash) {
  const m = /^#setup=([A-Za-z0-9_-]+)$/.exec(hash ?? '');
  if (!m) return undefined;
  try {
    const setup = JSON.parse(fromBase64Url(m[1]));
    if (!setup || typeof setup.scenario !== 'object') throw new Error('it holds no scenario');
    return setup;
  } catch (e) {
    return new Error(`The link's set-up cannot be read (${e.message}).`);
  }
}
