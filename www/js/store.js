// The work on screen kept in the browser (IndexedDB: files can be tens of MB), so that a
// reload or a crashed tab comes back to it. One record per tab (`tab:<id>`, the id in the
// tab's sessionStorage, so a reload finds its own), and `last`, which tab saved last (a new
// tab starts from that work, and saves it under its own id: no tab ever writes another tab's
// record). A record is marked `opening` before it is restored and saved again only once it has
// opened, so a state that breaks the page is never restored twice. The tabs tell each other
// what they keep (BroadcastChannel), so a tab says when another one takes over what the next
// visit opens. The records of the eight tabs that saved last are kept. Nothing leaves the
// browser.

import { WORKER_THRESHOLD } from './analyst.js';

const DB = 'gaitwave';
const STORE = 'work';
const LAST = 'last';
const TABS = 'tabs'; // tab id -> when it saved last: the records beyond MAX_TABS are dropped
const MAX_TABS = 8;
const TAB_KEY = 'gaitwave-tab';

/** The largest file kept (characters of text, or bytes of a large file's Blob). */
export const MAX_KEPT_CHARS = 64 * 1024 * 1024;

function openDb() {
  return new Promise((ok, fail) => {
    if (typeof indexedDB === 'undefined') return fail(new Error('this browser has no IndexedDB'));
    const req = indexedDB.open(DB, 1);
    req.onupgradeneeded = () => req.result.createObjectStore(STORE);
    req.onsuccess = () => ok(req.result);
    req.onerror = () => fail(req.error || new Error('IndexedDB did not open'));
  });
}

/**
 * False when this origin surely has no database of kept work (`indexedDB.databases()` does not
 * list it): a browser that has never kept anything has nothing to restore, and no database is
 * created just to find that out (creating one takes a while; the first save does it).
 */
export async function mayHoldWork() {
  try {
    if (typeof indexedDB === 'undefined' || typeof indexedDB.databases !== 'function') return true;
    return (await indexedDB.databases()).some((d) => d.name === DB);
  } catch {
    return true; // the record itself says
  }
}

/** A fresh tab id. */
const newId = () => (crypto.randomUUID ? crypto.randomUUID() : `${Date.now()}-${Math.random()}`);

/**
 * This tab's id: the one in its sessionStorage (a reload keeps it), unless another open tab
 * holds it (a duplicated tab copies sessionStorage): then a new one. Held by a Web Lock for the
 * tab's life. Returns `{ id, inherited }` (`inherited`: the id whose record this tab starts from).
 */
async function claimId() {
  let inherited = null;
  try {
    inherited = sessionStorage.getItem(TAB_KEY);
  } catch {
    // no sessionStorage (a sandboxed frame): one id for this page's life
  }
  const hold = (id) =>
    new Promise((ok) => {
      if (!navigator.locks) return ok(true);
      navigator.locks
        .request(`${TAB_KEY}:${id}`, { ifAvailable: true }, (lock) => {
          ok(Boolean(lock));
          return lock ? new Promise(() => {}) : null; // held until the tab goes
        })
        .catch(() => ok(true));
    });
  let id = inherited;
  if (!id || !(await hold(id))) {
    id = newId();
    await hold(id);
  }
  try {
    sessionStorage.setItem(TAB_KEY, id);
  } catch {
    // as above
  }
  return { id, inherited };
}

/**
 * The store of this tab. `onOther(name)` hears that another tab kept its work `name` (what a
 * new visit will open now). Resolves to `{ id, keep, restore, opened, forget, othersOpen }`.
 */
export async function tabStore(onOther = () => {}) {
  const { id, inherited } = await claimId();
  const own = `tab:${id}`;
  let dbPromise = null;
  const db = () => (dbPromise ??= openDb().catch((err) => ((dbPromise = null), Promise.reject(err))));
  // The tabs open now and what each shows: asked at start, told on every save.
  const others = new Map();
  const channel = typeof BroadcastChannel === 'undefined' ? null : new BroadcastChannel(DB);
  let mine = null; // the name of the work this tab keeps
  if (channel) {
    channel.onmessage = ({ data }) => {
      if (!data || data.tab === id) return;
      if (data.type === 'hello') channel.postMessage({ type: 'here', tab: id, name: mine });
      if (data.type === 'here' || data.type === 'saved') others.set(data.tab, data.name);
      if (data.type === 'bye') others.delete(data.tab);
      if (data.type === 'saved') onOther(data.name);
    };
    channel.postMessage({ type: 'hello', tab: id });
    addEventListener('pagehide', () => channel.postMessage({ type: 'bye', tab: id }));
  }

  /** Runs `action(store)` in one transaction; resolves with its last request's result once the transaction completed (durably). */
  async function run(mode, action) {
    const d = await db();
    return new Promise((ok, fail) => {
      const tx = d.transaction(STORE, mode, { durability: 'strict' });
      const req = action(tx.objectStore(STORE));
      let result;
      req.onsuccess = () => {
        result = req.result;
      };
      tx.oncomplete = () => ok(result);
      tx.onerror = () => fail(tx.error || new Error('IndexedDB transaction failed'));
      tx.onabort = () => fail(tx.error || new Error('IndexedDB transaction aborted'));
    });
  }
  const get = (key) => run('readonly', (s) => s.get(key)).catch(() => null);
  /** Notes this tab's save; the records of the oldest tabs beyond MAX_TABS go (never this one's: it saved just now). */
  const prune = () =>
    run('readwrite', (s) => {
      const seen = s.get(TABS);
      seen.onsuccess = () => {
        const tabs = { ...(seen.result || {}), [id]: Date.now() };
        for (const [tab] of Object.entries(tabs).sort((a, b) => b[1] - a[1]).slice(MAX_TABS)) {
          delete tabs[tab];
          s.delete(`tab:${tab}`);
        }
        s.put(tabs, TABS);
      };
      return seen;
    });
  let restoredFrom = null; // the key of a record restored from another tab, marked `opening`

  return {
    id,
    /** The names of the work other open tabs show (those that said so). */
    othersOpen: () => [...others.values()].filter(Boolean),
    /**
     * Keeps `work` (workOf) under this tab's id and makes it what a new visit opens.
     * Resolves to `{ kept: true }` once the transaction completed, or `{ kept: false, reason }`.
     */
    async keep(work) {
      const size = work.kind === 'file' ? (work.blob ? work.blob.size : work.text.length) : 0;
      if (size > MAX_KEPT_CHARS) {
        return { kept: false, reason: `the file is larger than ${MAX_KEPT_CHARS / 1024 / 1024} MB, the most this page keeps` };
      }
      try {
        await run('readwrite', (s) => {
          s.put({ ...work, tab: id, savedAt: Date.now() }, own);
          return s.put({ tab: id }, LAST);
        });
      } catch (err) {
        return { kept: false, reason: err && err.message ? err.message : String(err) };
      }
      prune().catch(() => {});
      mine = work.name;
      if (channel) channel.postMessage({ type: 'saved', tab: id, name: work.name });
      return { kept: true };
    },
    /**
     * The work to restore (this tab's after a reload, else the work saved last), marked
     * `opening` first; `{ work }`, `{ broken: name }` for a record that broke the page when it
     * was restored last (not restored again), or `{}`.
     */
    async restore() {
      const last = await get(LAST);
      // `current`: the one record of the page before records per tab.
      const keys = [inherited && `tab:${inherited}`, last && last.tab && `tab:${last.tab}`, 'current'].filter(Boolean);
      for (const key of keys) {
        const work = await get(key);
        if (!work || (work.kind !== 'file' && work.kind !== 'model')) continue;
        if (work.opening) return { broken: work.name };
        try {
          await run('readwrite', (s) => s.put({ ...work, opening: true }, key));
        } catch {
          return {}; // a record that cannot be marked is not restored
        }
        if (key !== own) restoredFrom = key;
        return { work };
      }
      return {};
    },
    /** The restored work opened: the record it came from (another tab's) loses its mark. */
    async opened() {
      if (!restoredFrom) return;
      const key = restoredFrom;
      restoredFrom = null;
      const work = await get(key);
      if (work && work.opening) await run('readwrite', (s) => s.put({ ...work, opening: false }, key)).catch(() => {});
    },
    /** Forgets this tab's work. */
    async forget() {
      await run('readwrite', (s) => s.delete(own)).catch(() => {});
    },
  };
}

/**
 * The record for what is on screen (main.js's state): its file and settings (with the names of
 * its signals, so that a restore sends the stride starts again), or its model; with K and the
 * undo history (`history`, undo.js's `save()`).
 */
export function workOf({ input, settings, result, link, k }, history = null) {
  const common = { name: input.name, settings, k, history, names: result ? result.signals.map((s) => s.name) : null };
  if (input.kind === 'model') return { kind: 'model', model: result.model, link, ...common };
  // A large file is kept as its Blob: no copy of its text on the main thread.
  return input.kind === 'big' ? { kind: 'file', blob: input.blob, ...common } : { kind: 'file', text: input.text, ...common };
}

/** The record of a file given that has not been analysed yet (kept before the analysis). */
export function uploadOf(name, blob, settings) {
  return { kind: 'file', name, blob, settings, k: null, history: null, names: null };
}

/** The input (sources.js) that shows a kept record again; null for none. */
export function inputOf(work) {
  if (!work) return null;
  const common = { name: work.name, settings: work.settings, names: work.names || null };
  if (work.kind === 'model') return { kind: 'model', model: work.model, link: work.link || null, ...common };
  const big = work.blob && work.blob.size > WORKER_THRESHOLD;
  return { kind: big ? 'big' : 'file', blob: work.blob || null, text: work.text ?? null, ...common };
}
