// Browser end-to-end runner for the Gaitwave page (step 6 of `cargo xtask test`).
//
//   node tests/e2e/run.mjs [filter]
//
// It serves www/ on an ephemeral loopback port (its own tiny node:http server, so the tests
// need nothing but Node and playwright-core), starts Debian's Chromium through playwright-core,
// runs every tests/e2e/*.spec.mjs, and ends with the line `N passed, N failed`; the exit code
// is 1 when anything failed. The wasm package must be built first (`cargo xtask build`).
//
// Spec convention
// ---------------
// Every exported *function* of a `*.spec.mjs` file is one test, named `<file>: <export>`
// (a default export is named `default`). Tests run one at a time, files in name order and
// within a file in name order of the exports (a module namespace lists its exports sorted;
// prefix names, e.g. `t1_load`, `t2_upload`, when order matters), each in a fresh browser
// context and page. A test receives one argument `ctx`:
//
//   ctx.page              the Playwright Page (https://playwright.dev/docs/api/class-page)
//   ctx.context           its BrowserContext
//   ctx.baseURL           e.g. "http://127.0.0.1:40123" (no trailing slash)
//   ctx.goto(path)        page.goto(baseURL + path), waiting for the load event; the path gets
//                         the `test` query parameter (`/?test`, `/?test#m=...`), which turns on
//                         the page's test hooks (www/js/testhooks.js)
//   ctx.screenshot(label) saves tests/screenshots/<file>--<export>--<label>.png
//   ctx.screenshotOf(selector, label)  the same for one element (e.g. a stage); returns the path
//   ctx.screenshotPath(label)  the path ctx.screenshot would use (for a second page's shots)
//   ctx.data(path)        the absolute path of tests/fixtures/data/<path>
//   ctx.fixture(name)     the absolute path of tests/fixtures/<name> (for setInputFiles)
//   ctx.errors            console errors and page errors seen so far (strings)
//
// A test fails when it throws (use node:assert/strict) or when the page logs a console error
// or throws an uncaught exception while it runs. Optional non-function exports of a spec:
//
//   export const allowConsoleErrors = [/expected message/];  // errors a test provokes on purpose
//   export const timeout = 60000;                            // ms per test (default 60000)
//
// Whatever its result, every test ends with a full-page screenshot in tests/screenshots/
// (git-ignored), named <file>--<export>.png, to look at when a test fails in CI.

import { createServer } from 'node:http';
import { readdir, readFile, stat, mkdir } from 'node:fs/promises';
import { dirname, extname, join, resolve, sep, basename } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const here = dirname(fileURLToPath(import.meta.url));
const repo = resolve(here, '..', '..');
const wwwRoot = join(repo, 'www');
const screenshotDir = join(repo, 'tests', 'screenshots');
const fixtureDir = join(repo, 'tests', 'fixtures');
// The third-party inputs (the horse clips), unchanged copies in the repository.
const dataDir = resolve(repo, 'tests', 'fixtures', 'data');

// Debian's Chromium; playwright's own browser download reaches outside the registries.
const executablePath = process.env.CHROMIUM_PATH || '/usr/bin/chromium';
// --no-sandbox because CI runs as root; the networking flags stop Chromium from trying
// hosts this machine cannot reach (docs/build.md, trap 7).
const chromiumArgs = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

const contentTypes = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
  '.csv': 'text/csv; charset=utf-8',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.txt': 'text/plain; charset=utf-8',
  '.md': 'text/markdown; charset=utf-8',
};

/** Serves www/ read-only on 127.0.0.1 at a free port; resolves to the listening server. */
function startServer() {
  const server = createServer(async (req, res) => {
    const send = (status, body, type = 'text/plain; charset=utf-8') => {
      res.writeHead(status, { 'Content-Type': type, 'Cache-Control': 'no-store' });
      res.end(req.method === 'HEAD' ? undefined : body);
    };
    if (req.method !== 'GET' && req.method !== 'HEAD') return send(405, 'method not allowed\n');
    let path;
    try {
      path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
    } catch {
      return send(400, 'bad request\n');
    }
    if (path.split('/').includes('..') || path.includes('\\') || path.includes('\0')) {
      return send(403, 'forbidden\n');
    }
    let file = join(wwwRoot, path);
    if (file !== wwwRoot && !file.startsWith(wwwRoot + sep)) return send(403, 'forbidden\n');
    try {
      if ((await stat(file)).isDirectory()) file = join(file, 'index.html');
      const body = await readFile(file);
      send(200, body, contentTypes[extname(file).toLowerCase()] || 'application/octet-stream');
    } catch {
      send(404, 'not found\n');
    }
  });
  return new Promise((ok, fail) => {
    server.once('error', fail);
    server.listen(0, '127.0.0.1', () => ok(server));
  });
}

/** The spec files, sorted so that runs are repeatable. */
async function specFiles() {
  const names = (await readdir(here)).filter((n) => n.endsWith('.spec.mjs')).sort();
  return names.map((n) => join(here, n));
}

/** `path` with the `test` query parameter, before any `#` (`&test` when it has a query). */
function withTest(path) {
  const cut = path.includes('#') ? path.indexOf('#') : path.length;
  const base = path.slice(0, cut);
  return `${base}${base.includes('?') ? '&' : '?'}test${path.slice(cut)}`;
}

/** A file-name-safe version of a test or label name. */
const slug = (s) => s.replace(/[^A-Za-z0-9._-]+/g, '_');

/** Rejects after `ms` so that a hung page cannot stall CI. */
function deadline(ms, what) {
  let timer;
  const promise = new Promise((_, fail) => {
    timer = setTimeout(() => fail(new Error(`${what} timed out after ${ms} ms`)), ms);
  });
  return { promise, cancel: () => clearTimeout(timer) };
}

/** Runs one test in a fresh context; resolves to a list of failure messages (empty = pass). */
async function runTest(browser, baseURL, spec, exportName, fn) {
  const file = basename(spec.path, '.spec.mjs');
  const shotBase = `${slug(file)}--${slug(exportName)}`;
  const allowed = Array.isArray(spec.module.allowConsoleErrors)
    ? spec.module.allowConsoleErrors
    : [];
  const failures = [];
  const errors = [];
  const noteError = (text) => {
    errors.push(text);
    if (!allowed.some((re) => re.test(text))) failures.push(text);
  };
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await context.newPage();
  page.on('console', (msg) => {
    if (msg.type() === 'error') noteError(`console error: ${msg.text()}`);
  });
  page.on('pageerror', (err) => noteError(`page error: ${err.message}`));
  const ctx = {
    page,
    context,
    baseURL,
    errors,
    goto: (path) => page.goto(baseURL + withTest(path), { waitUntil: 'load' }),
    screenshot: (label) =>
      page.screenshot({ path: join(screenshotDir, `${shotBase}--${slug(label)}.png`), fullPage: true }),
    screenshotPath: (label) => join(screenshotDir, `${shotBase}--${slug(label)}.png`),
    screenshotOf: async (selector, label) => {
      const path = join(screenshotDir, `${shotBase}--${slug(label)}.png`);
      await page.locator(selector).screenshot({ path });
      return path;
    },
    fixture: (name) => join(fixtureDir, name),
    data: (path) => join(dataDir, path),
  };
  const ms = Number.isFinite(spec.module.timeout) ? spec.module.timeout : 60000;
  const limit = deadline(ms, `${file}: ${exportName}`);
  try {
    await Promise.race([fn(ctx), limit.promise]);
  } catch (err) {
    failures.unshift(err && err.stack ? err.stack : String(err));
  } finally {
    limit.cancel();
  }
  try {
    await page.screenshot({ path: join(screenshotDir, `${shotBase}.png`), fullPage: true });
  } catch (err) {
    failures.push(`screenshot failed: ${err.message}`);
  }
  await context.close();
  return failures;
}

async function main() {
  const filter = process.argv[2] || '';
  await mkdir(screenshotDir, { recursive: true });
  try {
    await stat(join(wwwRoot, 'pkg'));
  } catch {
    console.warn('warning: www/pkg/ is missing; build it first with `cargo xtask build`');
  }
  let passed = 0;
  let failed = 0;
  const report = (name, failures, ms) => {
    if (failures.length === 0) {
      passed += 1;
      console.log(`ok    ${name} (${ms} ms)`);
    } else {
      failed += 1;
      console.log(`FAIL  ${name} (${ms} ms)`);
      for (const f of failures) console.log(`      ${f.replace(/\n/g, '\n      ')}`);
    }
  };

  const specs = [];
  for (const path of await specFiles()) {
    try {
      specs.push({ path, module: await import(pathToFileURL(path).href) });
    } catch (err) {
      report(`${basename(path)} (import)`, [err.stack || String(err)], 0);
    }
  }

  const server = await startServer();
  const baseURL = `http://127.0.0.1:${server.address().port}`;
  let browser;
  try {
    browser = await chromium.launch({ executablePath, headless: true, args: chromiumArgs });
  } catch (err) {
    report('launch Chromium', [err.message], 0);
  }
  if (browser) {
    for (const spec of specs) {
      const file = basename(spec.path, '.spec.mjs');
      for (const [exportName, fn] of Object.entries(spec.module)) {
        if (typeof fn !== 'function') continue;
        const name = `${file}: ${exportName}`;
        if (!name.includes(filter)) continue;
        const started = Date.now();
        const failures = await runTest(browser, baseURL, spec, exportName, fn);
        report(name, failures, Date.now() - started);
      }
    }
    await browser.close();
  }
  server.close();
  console.log(`${passed} passed, ${failed} failed`);
  process.exitCode = failed > 0 ? 1 : 0;
}

main().catch((err) => {
  console.error(err);
  console.log('0 passed, 1 failed');
  process.exitCode = 1;
});
