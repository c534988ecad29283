// The client of the analysis worker (worker.js): one request at a time per call, answered by
// a promise; `onStage(text)` hears how far it got. Large files go this way.

/** Files larger than this (characters) are read and analysed in the worker. */
export const WORKER_THRESHOLD = 2 * 1024 * 1024;

/** Starts the worker lazily; returns `{ request(op, payload, onStage) }`. */
export function analyst() {
  let worker = null;
  let next = 1;
  const waiting = new Map();
  const start = () => {
    worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    worker.addEventListener('message', (e) => {
      const m = e.data;
      const w = waiting.get(m.id);
      if (!w) return;
      if (m.stage) w.onStage(m.stage);
      if (m.error) {
        waiting.delete(m.id);
        w.fail(new Error(m.error));
      } else if (m.done) {
        waiting.delete(m.id);
        w.ok(m);
      }
    });
    worker.addEventListener('error', (e) => {
      for (const w of waiting.values()) w.fail(new Error(`the analysis worker failed: ${e.message || 'unknown error'}`));
      waiting.clear();
      worker = null;
    });
  };
  return {
    request(op, payload, onStage = () => {}) {
      if (!worker) start();
      const id = next++;
      return new Promise((ok, fail) => {
        waiting.set(id, { ok, fail, onStage });
        worker.postMessage({ id, op, ...payload });
      });
    },
  };
}
