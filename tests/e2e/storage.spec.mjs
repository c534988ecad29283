// Never trapped by storage (issue "Never trap, never poison", item 4): whatever IndexedDB does
// (missing, `open` throwing, an open that never answers, an upgrade blocked by another tab),
// the studio is ready within 2 s and the status says that the work is not kept this time; an
// app tab lets go of its connection when another tab upgrades the database; a restore that
// gave up writes nothing over the work kept.
import { test, expect, ready, kept, withTestSwitch } from './fixtures.mjs';

/**
 * The most the start may take, from the navigation to the first analysis on screen (ms), on a
 * machine where the start without storage trouble takes well under a second. On a loaded
 * machine (the start alone took 2 to 6 s at a load of 10 on two cores) the bound is that start
 * (measured first, in a fresh browser context) plus 2 s: the storage's 1 s and the noise of
 * such a machine. The start's wait on storage itself (store.js's measure
 * `gaitwave:storage-restore`) must stay under STORAGE_WAIT_MS whatever the load.
 */
const READY_MS = 2000;
const STORAGE_WAIT_MS = 1500;
let baseline = 0;
const readyBound = () => Math.max(READY_MS, baseline + 2000);

test.beforeAll(async ({ browser }) => {
  const context = await browser.newContext();
  const page = await context.newPage();
  await page.addInitScript(noteReadyAt);
  await page.goto(withTestSwitch(`http://127.0.0.1:${process.env.GAITWAVE_E2E_PORT}/`), { waitUntil: 'load' });
  baseline = await readyIn(page);
  console.log(`storage: the start without storage trouble: ready in ${baseline} ms; bound ${readyBound()} ms`);
  await context.close();
});

/** How long the start waited on the storage (ms; 0 when it did not ask it: a first visit). */
const storageWait = (page) =>
  page.evaluate(() => performance.getEntriesByName('gaitwave:storage-restore').reduce((sum, e) => sum + e.duration, 0));

/** Checks the start's times, and prints them. */
async function checkStart(page, what, ms) {
  const wait = await storageWait(page);
  console.log(`storage: ${what}: ready in ${ms} ms (bound ${readyBound()} ms), waited on storage ${wait.toFixed(0)} ms`);
  expect(wait).toBeLessThan(STORAGE_WAIT_MS);
  expect(ms).toBeLessThan(readyBound());
}
const NOT_KEPT = /Your work is not kept this time: [^.]+\./;

/** Notes in the page when it said it was ready (ms since its navigation started), as `<html data-ready-at>`. */
function noteReadyAt() {
  // The document, not its root: an init script may run before the root element exists.
  new MutationObserver(() => {
    const root = document.documentElement;
    if (root.dataset.ready === 'true' && !root.dataset.readyAt) root.dataset.readyAt = performance.now().toFixed(0);
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
}

/** Waits for the page to be ready and returns how long its start took (ms). */
async function readyIn(page) {
  await ready(page, 10000);
  return Number(await page.getAttribute('html', 'data-ready-at'));
}

/** The page's status once it says the work is not kept (within 3 s of the start). */
async function notKept(page) {
  await page.waitForFunction((re) => new RegExp(re).test(document.getElementById('status').textContent), NOT_KEPT.source, { timeout: 3000 });
  return page.textContent('#status');
}

/** A page of this origin that is not the app (the server's 404 text): for a database opened by hand. */
async function bare(context, baseURL) {
  const page = await context.newPage();
  await page.goto(`${baseURL}/no-such-page`);
  return page;
}

/** A page's console errors and uncaught errors (the `page` fixture watches only its own). */
function watch(page) {
  const errors = [];
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  page.on('pageerror', (e) => errors.push(e.message));
  return errors;
}

/** Opens the app in a new page of `context` with `init` run before its scripts. */
async function app(context, baseURL, init = null) {
  const page = await context.newPage();
  await page.addInitScript(noteReadyAt);
  if (init) await page.addInitScript(init);
  await page.goto(withTestSwitch(`${baseURL}/`), { waitUntil: 'load' });
  return page;
}

test('without storage trouble: kept, no notice', async ({ page, goto }) => {
  await goto('/');
  await ready(page);
  await kept(page);
  expect(await page.textContent('#status')).not.toMatch(NOT_KEPT);
});

test('(a) no IndexedDB at all: the start does not wait, not kept this time', async ({ page, goto }) => {
  await page.addInitScript(noteReadyAt);
  await page.addInitScript(() => {
    delete window.indexedDB;
    if ('indexedDB' in window) Object.defineProperty(window, 'indexedDB', { value: undefined, configurable: true });
  });
  await goto('/');
  const ms = await readyIn(page);
  const status = await notKept(page);
  await checkStart(page, 'no IndexedDB', ms);
  expect(status).toMatch(/Analysed 20210201_JONES/);
  expect(await page.getAttribute('html', 'data-kept')).toBe('false');
  // Later saves are skipped quietly: said once.
  await page.locator('#k-slider').fill('30');
  await page.dispatchEvent('#k-slider', 'change');
  await page.waitForFunction(() => document.documentElement.dataset.kept === 'false');
  await page.waitForTimeout(200);
  expect((await page.textContent('#status')).match(new RegExp(NOT_KEPT.source, 'g')) || []).toHaveLength(1);
});

test('(a) `open` throwing (as in some private modes): the start does not wait, not kept this time', async ({ page, goto }) => {
  await page.addInitScript(noteReadyAt);
  await page.addInitScript(() => {
    IDBFactory.prototype.open = () => {
      throw new DOMException('The user denied permission to access the database.', 'InvalidStateError');
    };
  });
  await goto('/');
  const ms = await readyIn(page);
  const status = await notKept(page);
  await checkStart(page, 'open throws', ms);
  expect(status).toMatch(/did not open \(The user denied permission/);
});

test('(b) an open that never answers: the start does not wait, and the kept work stays for the next visit', async ({ context, baseURL }) => {
  // A visit that keeps its work (K 30).
  const first = await app(context, baseURL);
  const errors = watch(first);
  await ready(first);
  await first.locator('#k-slider').fill('30');
  await first.dispatchEvent('#k-slider', 'change');
  await kept(first);
  await first.close();
  // The next visit's `open` returns a request that never fires: the restore gives up.
  const hung = await app(context, baseURL, () => {
    IDBFactory.prototype.open = () => ({});
  });
  errors.push(...watch(hung));
  const ms = await readyIn(hung);
  const status = await notKept(hung);
  await checkStart(hung, 'open never answers, work kept before', ms);
  expect(status).toMatch(/Analysed 20210201_JONES/);
  expect(status).not.toMatch(/Restored/);
  expect(status).toMatch(/did not answer within 1 s/);
  expect(await hung.inputValue('#k-slider')).not.toBe('30');
  await hung.close();
  // Nothing was written over the kept work, nor was it marked as one that broke the page.
  const next = await app(context, baseURL);
  errors.push(...watch(next));
  await ready(next);
  expect(await next.textContent('#status')).toMatch(/Restored from your last visit/);
  expect(await next.inputValue('#k-slider')).toBe('30');
  expect(await next.isVisible('#error')).toBe(false);
  expect(errors).toStrictEqual([]);
});

test('(b) an open that never answers, on a first visit: the start does not wait, not kept this time', async ({ page, goto }) => {
  await page.addInitScript(noteReadyAt);
  await page.addInitScript(() => {
    IDBFactory.prototype.open = () => ({});
  });
  await goto('/');
  const ms = await readyIn(page);
  const status = await notKept(page);
  await checkStart(page, 'open never answers, first visit', ms);
  expect(status).toMatch(/did not answer within 1 s/);
});

test('(c) an upgrade blocked by another tab: the start does not wait, not kept this time', async ({ context, baseURL }) => {
  // Another tab (an older page) holds the database at version 1 and ignores `versionchange`.
  const old = await bare(context, baseURL);
  await old.evaluate(
    () =>
      new Promise((ok, fail) => {
        const req = indexedDB.open('gaitwave', 1);
        req.onupgradeneeded = () => req.result.createObjectStore('work');
        req.onsuccess = () => {
          const db = req.result;
          globalThis.held = db;
          db.onversionchange = () => (document.title = 'asked to close');
          ok();
        };
        req.onerror = () => fail(req.error);
      }),
  );
  // This page is the next version of the app: its database at version 2.
  const page = await app(context, baseURL, () => {
    const open = IDBFactory.prototype.open;
    IDBFactory.prototype.open = function (name, version) {
      return open.call(this, name, name === 'gaitwave' ? 2 : version);
    };
  });
  const errors = watch(page);
  const ms = await readyIn(page);
  const status = await notKept(page);
  await checkStart(page, 'upgrade blocked by another tab', ms);
  expect(status).toMatch(/another tab of this page holds its storage open at an older version/);
  // The upgrade was really asked for and really blocked.
  expect(await old.title()).toBe('asked to close');
  // Once the old tab lets go, the app's late connection is closed at once: a third version opens unblocked.
  await old.evaluate(() => globalThis.held.close());
  const third = await old.evaluate(
    () =>
      new Promise((ok) => {
        let blocked = false;
        const req = indexedDB.open('gaitwave', 3);
        req.onblocked = () => (blocked = true);
        req.onsuccess = () => (req.result.close(), ok(blocked ? 'blocked' : 'opened'));
        req.onerror = () => ok(`error: ${req.error}`);
        setTimeout(() => ok('no answer'), 5000);
      }),
  );
  expect(third).toBe('opened');
  expect(errors).toStrictEqual([]);
});

test('(d) an app tab lets go of its connection when another tab upgrades the database', async ({ page, goto, context, baseURL }) => {
  await goto('/');
  await ready(page);
  await kept(page); // the tab holds its connection open
  const other = await bare(context, baseURL);
  const t0 = Date.now();
  const outcome = await other.evaluate(
    () =>
      new Promise((ok) => {
        let blocked = false;
        const req = indexedDB.open('gaitwave', 2);
        req.onblocked = () => (blocked = true);
        req.onsuccess = () => ok(blocked ? 'blocked, then opened' : 'opened');
        req.onerror = () => ok(`error: ${req.error}`);
        setTimeout(() => ok(blocked ? 'blocked' : 'no answer'), 5000);
      }),
  );
  console.log(`storage: versionchange: the other tab's upgrade ${outcome} in ${Date.now() - t0} ms`);
  expect(outcome).toBe('opened');
  // The app tab stops using the database: its next save is skipped, said once, and nothing throws.
  await page.locator('#k-slider').fill('30');
  await page.dispatchEvent('#k-slider', 'change');
  const status = await notKept(page);
  expect(status).toMatch(/another tab opened a newer version of this page's storage/);
  expect(await page.getAttribute('html', 'data-kept')).toBe('false');
});
