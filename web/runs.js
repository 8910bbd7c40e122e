// Runs on the server (POST /api/runs, long-polled GET /api/runs/<id>?wait=…,
// cancel), kept on the page for comparison: each with its label, colour,
// summary, events and the signals fetched so far (only those a plot shows).
import { get, post, request } from './api.js';

const hues = [212, 12, 140, 280, 40, 180, 330, 90];
let nextHue = 0;

export function newRun(id, label, signals) {
  const hue = hues[nextHue++ % hues.length];
  return { id, label, hue, colour: `hsl(${hue} 70% 42%)`, status: 'queued', kept: false, summary: null, events: [],
    available: new Set(signals.map((s) => s.name)), signals: new Map(), time: null, position: null };
}

// Starts a run and follows it until it ends; onProgress(run, progress) on each answer.
export async function startRun(scenario, label, signals, onProgress) {
  const { id } = await post('/api/runs', { scenario, label });
  const run = newRun(id, label, signals);
  run.finished = (async () => {
    for (;;) {
      const answer = await get(`/api/runs/${id}?wait=2000`);
      Object.assign(run, { status: answer.status, summary: answer.summary ?? null, events: answer.events ?? [], error: answer.error });
      onProgress(run, answer.progress ?? {});
      if (!['queued', 'running'].includes(answer.status)) return run;
    }
  })();
  return run;
}

export const cancelRun = (run) => post(`/api/runs/${run.id}/cancel`, {});
export const forgetRun = (run) => request('DELETE', `/api/runs/${run.id}`).catch(() => {});

// Adds to run.signals the named series it lacks (with time and position).
export async function ensureSignals(run, names) {
  const missing = names.filter((n) => !run.signals.has(n));
  if (run.status !== 'done' || (run.time && !missing.length)) return;
  const query = encodeURIComponent((missing.length ? missing : ['speed']).join(','));
  const data = await get(`/api/runs/${run.id}/signals?names=${query}`);
  run.time = data.time;
  run.position = data.position;
  for (const s of data.signals) run.signals.set(s.name, s);
}
