// Nothing lost (docs/page.md): keeps what is on screen in this tab's record (store.js) with its
// settings (stride start, K, harmonic edits) and undo history, a new upload before it is
// analysed (a close right after it loses nothing), and restores it at the next start, once.
// The page says "saved" only once the browser's storage has committed the record.

import * as store from './store.js';
import { hooks } from './testhooks.js';
import * as ui from './ui.js';

/** What the status line says once the work is committed to storage. */
export const SAVED = 'Saved in this browser.';

/**
 * The keeper of the controller's state `app` (main.js) with its history `undo` (undo.js).
 * Resolves to `{ keep, upload, uploadFailed, restore }`.
 */
export async function keeper(dom, app, undo) {
  // The tab's store (its id is claimed under a lock): awaited where it is needed, so that a
  // first visit, which has nothing to restore, does not wait for it (docs/build.md, "Page load").
  const tabsReady = store.tabStore((name) => {
    ui.addStatus(dom, `Another tab has just saved ${name}: a new visit opens that one; this tab keeps its own work (a reload shows it again).`);
  });
  // Asked now, while the wasm module starts: whether there may be work to restore at all.
  const mayHoldWork = store.mayHoldWork();
  let kept = null; // the record kept last (an upload rides on it until it opens)
  let chain = Promise.resolve(); // saves one after another, in the order asked
  let warning = null; // said once the next work is saved (the status is rewritten before)

  function save(work) {
    const done = chain.then(async () => (await tabsReady).keep(work));
    chain = done.catch(() => {});
    return done;
  }

  /** Keeps what is on screen; the status says "saved" once it is committed. */
  async function keep() {
    if (!app.input || !app.result) return;
    kept = store.workOf(app, undo.save());
    hooks.set('kept', null);
    const r = await save(kept);
    hooks.set('kept', r.kept);
    // Storage the page goes without (store.js) is said once; later saves are skipped quietly.
    if (r.unavailable) {
      if (!r.quiet) ui.addStatus(dom, `Your work is not kept this time: ${r.reason}.`);
    } else if (!r.kept) ui.addStatus(dom, `Not kept for the next visit: ${r.reason}.`);
    else if (!dom.status.textContent.endsWith(SAVED)) ui.addStatus(dom, SAVED);
    if (warning && r.kept) ui.addStatus(dom, warning);
    warning = null;
  }

  addEventListener('visibilitychange', () => {
    if (document.visibilityState === 'hidden') keep();
  });

  return {
    keep,
    /** A file given (not yet analysed) is kept at once beside the work on screen; says when another tab shows other work. */
    async upload(name, blob, settings) {
      const others = (await tabsReady).othersOpen().filter((n) => n !== name);
      warning = others.length > 0 ? `Another tab shows ${others[0]}: it stays kept there; from now on a new visit opens ${name}, from this tab.` : null;
      const upload = store.uploadOf(name, blob, settings);
      hooks.set('uploadKept', null);
      const r = await save(kept ? { ...kept, upload } : upload);
      hooks.set('uploadKept', r.kept);
    },
    /** The upload did not open: the record holds the work on screen again. */
    uploadFailed() {
      warning = null;
      return kept ? save(kept) : tabsReady.then((tabs) => tabs.forget());
    },
    /**
     * At start: the kept work (this tab's, else the one saved last) opened with `open`
     * (main.js's load path): `{ shown }`, true when it is on screen, and `notice` when a
     * record broke the page last time (it is not opened again; main.js says so).
     */
    async restore(open) {
      if (!(await mayHoldWork)) {
        hooks.set('restoring', null);
        return { shown: false };
      }
      const tabs = await tabsReady;
      const { work, broken } = await tabs.restore();
      hooks.set('restoring', null);
      if (broken) {
        return { shown: false, notice: `The work kept from your last visit (${broken}) stopped the page when it was opened then, so it is not opened again.` };
      }
      if (!work) return { shown: false };
      hooks.set('restoring', 'true');
      if (work.k) app.k = work.k;
      if (work.settings) app.settings = { ...app.settings, ...work.settings };
      ui.showSettings(dom, app.settings);
      let shown = null; // the record that opened: the upload riding on the work, else the work
      for (const record of [work.upload, work].filter(Boolean)) {
        const input = store.inputOf(record);
        if ((await open(input)) || (Boolean(input.link) && (await open({ ...input, link: null })))) {
          shown = record;
          break;
        }
      }
      hooks.set('restoring', null);
      if (!shown) return { shown: false };
      if (shown === work && work.history && undo.load(work.history)) ui.showHistory(dom, undo.canUndo, undo.canRedo);
      ui.addStatus(dom, 'Restored from your last visit.');
      await tabs.opened();
      await keep();
      return { shown: true };
    },
  };
}
