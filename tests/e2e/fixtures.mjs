// What every spec shares: a `test` extended with Gaitwave's fixtures, and the page helpers.
//
//   import { test, expect, ready } from './fixtures.mjs';
//   test('the demo loads', async ({ page, goto, shots }) => { await goto('/'); ... });
//
// Fixtures (beside Playwright's own `page`, `context`, `browser`, `baseURL`):
//
//   page                 Playwright's page, watched: a console error or an uncaught page
//                        error while the test runs fails the test (after it has run), unless
//                        it matches the `allowConsoleErrors` option:
//                          test.use({ allowConsoleErrors: [/expected message/] });
//   goto(path, options)  page.goto(path) with the `test` switch added to the address (see
//                        withTestSwitch), waiting for the load event
//   shots.page(label)    a full-page screenshot, tests/screenshots/<file>--<test>--<label>.png
//   shots.of(selector, label)  the same for one element (e.g. a stage); returns the path
//   shots.path(label)    the path shots.page would use (for a second page's screenshot)
//   tempDir              a fresh directory under the system's temporary folder, removed when
//                        the test ends, passed or failed
//
// dataFile(path) is the absolute path of tests/fixtures/data/<path> (the third-party clips).
// Traces and failure screenshots are Playwright's (tests/e2e-output/, playwright.config.mjs).
import { test as base, expect } from '@playwright/test';
import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { basename, dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

export { expect };

const here = dirname(fileURLToPath(import.meta.url));
const testsDir = resolve(here, '..');
const screenshotDir = join(testsDir, 'screenshots');
const dataDir = join(testsDir, 'fixtures', 'data');

/** The absolute path of tests/fixtures/data/<path> (for setInputFiles). */
export const dataFile = (path) => join(dataDir, path);

/**
 * `url` with the page's `test` switch (which turns on its test hooks) in the query: `?test`
 * before any `#` fragment, `&test` after an existing query, unchanged when it is there.
 * Works on paths (`/`, `/#m=...`) and on absolute addresses alike.
 */
export function withTestSwitch(url) {
  const at = url.indexOf('#');
  const [head, fragment] = at < 0 ? [url, ''] : [url.slice(0, at), url.slice(at)];
  const q = head.indexOf('?');
  if (q < 0) return `${head}?test${fragment}`;
  const query = head.slice(q + 1);
  if (new URLSearchParams(query).has('test')) return url;
  return `${head}${query === '' ? '' : '&'}test${fragment}`;
}

/** A file-name-safe version of a test or label name. */
const slug = (s) => s.replace(/[^A-Za-z0-9._-]+/g, '_');

export const test = base.extend({
  allowConsoleErrors: [[], { option: true }],

  page: async ({ page, allowConsoleErrors }, use) => {
    const unexpected = [];
    const note = (text) => {
      if (!allowConsoleErrors.some((re) => re.test(text))) unexpected.push(text);
    };
    page.on('console', (msg) => {
      if (msg.type() === 'error') note(`console error: ${msg.text()}`);
    });
    page.on('pageerror', (err) => note(`page error: ${err.message}`));
    await use(page);
    if (unexpected.length > 0) {
      throw new Error(`the page logged ${unexpected.length} unexpected error(s):\n${unexpected.join('\n')}`);
    }
  },

  goto: async ({ page }, use) => {
    await use((path, options = {}) => page.goto(withTestSwitch(path), { waitUntil: 'load', ...options }));
  },

  shots: async ({ page }, use, testInfo) => {
    const base = `${slug(basename(testInfo.file, '.spec.mjs'))}--${slug(testInfo.title)}`;
    const path = (label) => join(screenshotDir, `${base}--${slug(label)}.png`);
    await use({
      path,
      page: (label) => page.screenshot({ path: path(label), fullPage: true }),
      of: async (selector, label) => {
        await page.locator(selector).screenshot({ path: path(label) });
        return path(label);
      },
    });
  },

  // `{}`: Playwright reads a fixture's dependencies from its first parameter; this has none.
  tempDir: async ({}, use) => {
    const dir = await mkdtemp(join(tmpdir(), 'gaitwave-e2e-'));
    try {
      await use(dir);
    } finally {
      await rm(dir, { recursive: true, force: true });
    }
  },
});

// The page's test hooks, read from <html data-*> (README, "For tests").

/** Waits until the page says it is ready (its first analysis shown). */
export const ready = (page, timeout = 30000) => page.waitForSelector('html[data-ready="true"]', { timeout });

/** How many analyses the page has shown so far. */
export const analyses = (page) => page.evaluate(() => Number(document.documentElement.dataset.analyses || 0));

/** Waits until the page has shown more than `n` analyses. */
export const nextAnalysis = (page, n) =>
  page.waitForFunction((n) => Number(document.documentElement.dataset.analyses || 0) > n, n, { timeout: 30000 });

/** The walk's frame counter. */
export const walkFrames = (page) => page.evaluate(() => Number(document.documentElement.dataset.walkFrames || 0));

/** A canvas's pixels, as a data URL (to compare two moments). */
export const canvasData = (page, id) => page.evaluate((i) => document.getElementById(i).toDataURL(), id);

/** Resolves once the page's storage holds the current work. */
export const kept = (page, timeout = 30000) =>
  page.waitForFunction(() => document.documentElement.dataset.kept === 'true', null, { timeout });
