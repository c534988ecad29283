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

/** How long the page waits on the browser's storage (to open it, to read what it kept) before it goes on without it. */
export const STORAGE_WAIT_MS = 1000;
const TIMED_OUT = Symbol('timed out');

/** `promise`, or TIMED_OUT once `ms` have passed first. */
function within(promise, ms) {
  let timer;
  const late = new Promise((ok) => (timer = setTimeout(() => ok(TIMED_OUT), ms)));
  return Promise.race([promise, late]).finally(() => clearTimeout(timer));
}

/** The browser's IndexedDB, or null: none at all, or none to this page (reading it can throw). */
function factory() {
  try {
    return globalThis.indexedDB || null;
  } catch {
    return null;
  }
}

/**
 * Opens the database within STORAGE_WAIT_MS: rejects at once when there is no IndexedDB, when
 * `open` throws or fails, or when the open is blocked (another tab holds the database at an
 * older version and does not let go), and once the wait is over (an upgrade waiting before this
 * one, a slow disk). A connection that comes after that is closed at once: the page went on
 * without it. `onLost(reason)` hears that an open connection closed (another tab upgrades the
 * database: this one lets go of it at once, so that tab is not blocked).
 */
function openDb(onLost) {
  return new Promise((ok, fail) => {
    let settled = false;
    const settle = (f, value) => {
      if (settled) return;
      settled = true;
      clearTimeout(timer);
      f(value);
    };
    const timer = setTimeout(() => settle(fail, new Error(`this browser's storage did not answer within ${STORAGE_WAIT_MS / 1000} s`)), STORAGE_WAIT_MS);
    const idb = factory();
    if (!idb) return settle(fail, new Error('this browser gives this page no storage (IndexedDB)'));
    let req;
    try {
      req = idb.open(DB, 1);
    } catch (err) {
      return settle(fail, new Error(`this browser's storage did not open (${err && err.message ? err.message : err})`));
    }
    req.onupgradeneeded = () => {
      if (!req.result.objectStoreNames.contains(STORE)) req.result.createObjectStore(STORE);
    };
    req.onblocked = () => settle(fail, new Error('another tab of this page holds its storage open at an older version'));
    req.onsuccess = () => {
      const d = req.result;
      if (settled) return d.close();
      d.onversionchange = () => (d.close(), onLost('another tab opened a newer version of this page\'s storage'));
      d.onclose = () => onLost('the browser closed this page\'s storage');
      settle(ok, d);
    };
    req.onerror = (event) => {
      event.preventDefault(); // said by the page, not logged as uncaught
      settle(fail, req.error || new Error('IndexedDB did not open'));
    };
  });
}

/**
 * False when this origin surely has no database of kept work (`indexedDB.databases()` does not
 * list it): a browser that has never kept anything has nothing to restore, and no database is
 * created just to find that out (creating one takes a while; the first save does it). True
 * when it cannot say within STORAGE_WAIT_MS (the restore then finds out, as fast).
 */
export async function mayHoldWork() {
  try {
    const idb = factory();
    if (!idb || typeof idb.databases !== 'function') return true;
    const listed = await within(idb.databases(), STORAGE_WAIT_MS);
    return listed === TIMED_OUT || listed.some((d) => d.name === DB);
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
      try {
        navigator.locks
          .request(`${TAB_KEY}:${id}`, { ifAvailable: true }, (lock) => {
            ok(Boolean(lock));
            return lock ? new Promise(() => {}) : null; // held until the tab goes
          })
          .catch(() => ok(true));
      } catch {
        ok(true); // no Web Locks (or none to this page)
      }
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
  // Once the storage failed this page (none, blocked, too slow, taken by a newer version), it
  // is not used again until a reload: saves are skipped, said once (`told`).
  let unavailable = null;
  let told = false;
  const lose = (reason) => {
    unavailable ??= reason;
  };
  /** A save skipped: `quiet` once it has been said. */
  const skipped = () => {
    const quiet = told;
    told = true;
    return { kept: false, unavailable: true, quiet, reason: unavailable };
  };
  let dbPromise = null;
  const db = () => {
    if (unavailable) return Promise.reject(new Error(unavailable));
    return (dbPromise ??= openDb(lose).catch((err) => {
      lose(err && err.message ? err.message : String(err));
      throw err;
    }));
  };
  // The tabs open now and what each shows: asked at start, told on every save.
  const others = new Map();
  let channel = null;
  try {
    channel = typeof BroadcastChannel === 'undefined' ? null : new BroadcastChannel(DB);
  } catch {
    // none to this page: the tabs do not hear of each other
  }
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

  /** Runs `action(store)` in one transaction on `d`; resolves with its last request's result once the transaction completed (durably). */
  function transact(d, mode, action) {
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
  const run = async (mode, action) => transact(await db(), mode, action);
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
      if (unavailable) return skipped();
      try {
        await run('readwrite', (s) => {
          s.put({ ...work, tab: id, savedAt: Date.now() }, own);
          return s.put({ tab: id }, LAST);
        });
      } catch (err) {
        if (unavailable) return skipped();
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
     * was restored last (not restored again), or `{}`. Resolves within STORAGE_WAIT_MS: a
     * storage that has not answered by then is not used by this page again (`{ unavailable }`:
     * what it kept stays for the next visit, nothing is written over it).
     */
    async restore() {
      let gaveUp = false;
      const lookup = async () => {
        const last = await get(LAST);
        // `current`: the one record of the page before records per tab.
        const keys = [inherited && `tab:${inherited}`, last && last.tab && `tab:${last.tab}`, 'current'].filter(Boolean);
        for (const key of keys) {
          const work = await get(key);
          if (gaveUp) return {};
          if (!work || (work.kind !== 'file' && work.kind !== 'model')) continue;
          if (work.opening) return { broken: work.name };
          try {
            const d = await db();
            await transact(d, 'readwrite', (s) => s.put({ ...work, opening: true }, key));
            // Marked after the page went on without it: the mark goes again, or the next visit
            // would take the record for one that broke the page.
            if (gaveUp) return transact(d, 'readwrite', (s) => s.put(work, key)).then(() => ({}), () => ({}));
          } catch {
            return {}; // a record that cannot be marked is not restored
          }
          if (key !== own) restoredFrom = key;
          return { work };
        }
        return {};
      };
      const start = performance.now();
      const found = await within(lookup(), STORAGE_WAIT_MS);
      // How long the start waited on the storage (a User Timing measure, as timing.js's).
      performance.measure('gaitwave:storage-restore', { start, end: performance.now() });
      if (found !== TIMED_OUT) return found;
      gaveUp = true;
      lose(`this browser's storage did not answer within ${STORAGE_WAIT_MS / 1000} s`);
      return { unavailable };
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
