// The work on screen kept in the browser (IndexedDB: files can be tens of MB), so that a
// reload or a crashed tab comes back to it. One record: the file's text and settings, or a
// model shown alone. Nothing leaves the browser.

const DB = 'gaitwave';
const STORE = 'work';
const KEY = 'current';

/** The largest file kept (characters of text, or bytes of a large file's Blob). */
export const MAX_KEPT_CHARS = 64 * 1024 * 1024;

function open() {
  return new Promise((ok, fail) => {
    if (typeof indexedDB === 'undefined') return fail(new Error('this browser has no IndexedDB'));
    const req = indexedDB.open(DB, 1);
    req.onupgradeneeded = () => req.result.createObjectStore(STORE);
    req.onsuccess = () => ok(req.result);
    req.onerror = () => fail(req.error || new Error('IndexedDB did not open'));
  });
}

async function run(mode, action) {
  const db = await open();
  try {
    return await new Promise((ok, fail) => {
      const tx = db.transaction(STORE, mode);
      const req = action(tx.objectStore(STORE));
      tx.oncomplete = () => ok(req.result);
      tx.onerror = () => fail(tx.error || new Error('IndexedDB transaction failed'));
      tx.onabort = () => fail(tx.error || new Error('IndexedDB transaction aborted'));
    });
  } finally {
    db.close();
  }
}

/**
 * Keeps `work`: `{ kind: 'file', name, text | blob, settings }` or `{ kind: 'model', name,
 * model, link? }`.
 * Resolves to `{ kept: true }`, or `{ kept: false, reason }` (too large, storage refused).
 */
export async function keep(work) {
  const size = work.kind === 'file' ? (work.blob ? work.blob.size : work.text.length) : 0;
  if (size > MAX_KEPT_CHARS) {
    return { kept: false, reason: `the file is larger than ${MAX_KEPT_CHARS / 1024 / 1024} MB, the most this page keeps` };
  }
  try {
    await run('readwrite', (s) => s.put({ ...work, savedAt: Date.now() }, KEY));
    return { kept: true };
  } catch (err) {
    return { kept: false, reason: err && err.message ? err.message : String(err) };
  }
}

/** The kept work, or null. */
export async function restore() {
  try {
    const work = await run('readonly', (s) => s.get(KEY));
    if (!work || (work.kind !== 'file' && work.kind !== 'model')) return null;
    return work;
  } catch {
    return null;
  }
}

/** The record for what is on screen (main.js's state): its file and settings, or its model. */
export function workOf({ input, settings, result, link, k }) {
  if (input.kind === 'model') return { kind: 'model', name: input.name, model: result.model, link, k };
  // A large file is kept as its Blob: no copy of its text on the main thread.
  return input.kind === 'big'
    ? { kind: 'file', name: input.name, blob: input.blob, settings }
    : { kind: 'file', name: input.name, text: input.text, settings };
}

/** The input (sources.js) that shows a kept record again, with its `k`; null for none. */
export function inputOf(work) {
  if (!work) return null;
  if (work.kind === 'model') return { kind: 'model', name: work.name, model: work.model, link: work.link || null, k: work.k };
  return { kind: work.blob ? 'big' : 'file', name: work.name, blob: work.blob || null, text: work.text ?? null, settings: work.settings };
}

/** Forgets the kept work. */
export async function forget() {
  try {
    await run('readwrite', (s) => s.delete(KEY));
  } catch {
    // nothing kept, nothing to forget
  }
}
