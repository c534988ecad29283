// Nothing lost, nothing run (issue 6, the page): the work survives a reload; undo and redo of
// settings (buttons and keys); point and file names that are markup stay text; the page runs
// under its Content-Security-Policy with no violation.
import assert from 'node:assert/strict';

const ready = (page) => page.waitForSelector('html[data-ready="true"]', { timeout: 30000 });
const analyses = (page) => page.evaluate(() => Number(document.documentElement.dataset.analyses || 0));
const nextAnalysis = (page, n) =>
  page.waitForFunction((n) => Number(document.documentElement.dataset.analyses || 0) > n, n, { timeout: 30000 });
const kept = (page) => page.waitForFunction(() => document.documentElement.dataset.kept === 'true');

/** Counts CSP violations from the first script on (an init script is not subject to the page's CSP). */
async function watchCsp(page) {
  await page.addInitScript(() => {
    window.__csp = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__csp.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
}

async function setFps(page, value) {
  const n = await analyses(page);
  await page.fill('#fps', String(value));
  await page.dispatchEvent('#fps', 'change');
  await nextAnalysis(page, n);
}

export async function t1_work_survives_a_reload(ctx) {
  const { page } = ctx;
  await ctx.goto('/');
  await ready(page);
  await setFps(page, 14);
  await kept(page);
  // A reload (or a crashed tab reopened): the same file and settings, no demo fetch needed.
  await page.reload({ waitUntil: 'load' });
  await ready(page);
  assert.match(await page.textContent('#status'), /Analysed 20210201_JONES.*at 14 fps.*Restored from your last visit/);
  assert.equal(await page.inputValue('#fps'), '14');
  // A model alone (from a JSON or a link) is kept too.
  await page.click('#share-button');
  await page.waitForFunction(() => location.hash.startsWith('#m='));
  await page.reload({ waitUntil: 'load' });
  await ready(page);
  assert.equal(await page.getAttribute('html', 'data-mode'), 'model');
  await kept(page);
  await page.goto(`${ctx.baseURL}/?test`, { waitUntil: 'load' });
  await ready(page);
  assert.equal(await page.getAttribute('html', 'data-mode'), 'model', 'the model alone came back');
  assert.match(await page.textContent('#status'), /Restored from your last visit/);
}

export async function t2_undo_and_redo_settings(ctx) {
  const { page } = ctx;
  await ctx.goto('/');
  await ready(page);
  assert.equal(await page.isDisabled('#undo'), true);
  await setFps(page, 14);
  await setFps(page, 12);
  assert.equal(await page.isDisabled('#undo'), false);
  let n = await analyses(page);
  await page.click('#undo');
  await nextAnalysis(page, n);
  assert.equal(await page.inputValue('#fps'), '14');
  n = await analyses(page);
  await page.click('#undo');
  await nextAnalysis(page, n);
  assert.equal(await page.inputValue('#fps'), '15');
  assert.equal(await page.isDisabled('#undo'), true);
  // Keys outside a text field: Ctrl+Shift+Z redoes, Ctrl+Z undoes.
  await page.locator('#signal-heading').click();
  n = await analyses(page);
  await page.keyboard.press('Control+Shift+Z');
  await nextAnalysis(page, n);
  assert.equal(await page.inputValue('#fps'), '14');
  n = await analyses(page);
  await page.keyboard.press('Control+z');
  await nextAnalysis(page, n);
  assert.equal(await page.inputValue('#fps'), '15');
  // Inside a text field Ctrl+Z is the field's own.
  await page.focus('#cutoff');
  n = await analyses(page);
  await page.keyboard.press('Control+Shift+Z');
  await page.waitForTimeout(300);
  assert.equal(await analyses(page), n, 'no redo from inside a number field');
  // A checkbox change is one step too.
  n = await analyses(page);
  await page.locator('details.advanced summary').click();
  await page.check('#close-seam');
  await nextAnalysis(page, n);
  n = await analyses(page);
  await page.click('#undo');
  await nextAnalysis(page, n);
  assert.equal(await page.isChecked('#close-seam'), false);
  await ctx.screenshotOf('.panel.data', 'after-undo');
}

const IMG = '<img src=x onerror=window.__pwned=1>';
const SCRIPT = '<script>window.__pwned=2</script>';
const FILE = '<img src=x onerror=window.__pwned=3>.csv';

export async function t3_markup_in_names_stays_text(ctx) {
  const { page } = ctx;
  let dialogs = 0;
  page.on('dialog', (d) => {
    dialogs += 1;
    d.dismiss();
  });
  await watchCsp(page);
  await ctx.goto('/');
  await ready(page);
  // The demo with two points renamed to markup (made here, at test time).
  const demo = await page.evaluate(() => fetch('samples/20210201_JONES_WALK_12_1612185743461.csv').then((r) => r.text()));
  const lines = demo.split('\n');
  lines[1] = lines[1].replaceAll('Nostril', IMG).replaceAll('Poll', SCRIPT);
  let n = await analyses(page);
  await page.setInputFiles('#file-input', { name: FILE, mimeType: 'text/csv', buffer: Buffer.from(lines.join('\n')) });
  await nextAnalysis(page, n);
  assert.equal(await page.textContent('#sum-file'), FILE, 'the file name is shown as text');
  const points = await page.locator('#jm-points li').allTextContents();
  assert.ok(points.includes(IMG) && points.includes(SCRIPT), 'the point names are listed as text');
  // Put the markup point at the root of the front-left chain: it names signals now.
  await page.locator('#jointmap summary').click();
  await page.selectOption('#jm-legs select[aria-label="Front left, point 1"]', IMG);
  n = await analyses(page);
  await page.click('#jm-apply');
  await nextAnalysis(page, n);
  const options = await page.locator('#signal option').allTextContents();
  assert.ok(options.some((o) => o.includes(IMG)), 'a signal named after the markup point, as text');
  await page.selectOption('#signal', { label: options.find((o) => o.includes(IMG)) });
  // Its SVG export escapes the name.
  await page.selectOption('#export-chart', 'raw');
  const [d] = await Promise.all([page.waitForEvent('download'), page.click('#export-svg')]);
  const svg = await (await import('node:fs/promises')).readFile(await d.path(), 'utf8');
  assert.ok(!svg.includes('<img') && svg.includes('&lt;img'), 'the SVG holds the name as escaped text');
  // A bad file with a markup name: the error message is text too.
  await page.setInputFiles('#file-input', { name: SCRIPT + '.csv', mimeType: 'text/csv', buffer: Buffer.from('x\n' + IMG + '\n') });
  await page.waitForSelector('#error:not([hidden])');
  assert.ok((await page.textContent('#error-text')).startsWith(SCRIPT + '.csv: '));
  await page.waitForTimeout(300);
  const state = await page.evaluate(() => ({
    pwned: window.__pwned,
    imgs: document.querySelectorAll('img').length,
    scripts: [...document.scripts].map((s) => s.src.replace(location.origin, '')),
    csp: window.__csp,
  }));
  assert.equal(state.pwned, undefined, 'no payload ran');
  assert.equal(dialogs, 0, 'no dialog');
  assert.equal(state.imgs, 0, 'no <img> element was made');
  assert.deepEqual(state.scripts, ['/js/main.js'], 'the only script is the page module');
  assert.deepEqual(state.csp, [], 'no CSP violation');
  await ctx.screenshot('markup-names');
}

export async function t4_page_runs_under_its_csp(ctx) {
  const { page } = ctx;
  await watchCsp(page);
  await ctx.goto('/');
  await ready(page);
  const csp = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', 'content');
  for (const part of ["default-src 'self'", "script-src 'self' 'wasm-unsafe-eval'", "style-src 'self'", "object-src 'none'", "base-uri 'none'", "form-action 'none'", "connect-src 'self'"]) {
    assert.ok(csp.includes(part), `CSP has ${part}`);
  }
  assert.ok(!/script-src[^;]*unsafe-inline/.test(csp), 'no inline script');
  // Exercise what draws and what runs a worker: the stages, the walk, a share, an export.
  await page.locator('#k-slider').fill('30');
  await page.click('#share-button');
  await page.waitForFunction(() => location.hash.startsWith('#m='));
  await page.selectOption('#export-chart', 'amplitude');
  await Promise.all([page.waitForEvent('download'), page.click('#export-svg')]);
  // The worker starts under the same policy (a small request: CSV of a tiny signals file).
  const inline = await page.evaluate(() => {
    // An inline script added now must not run.
    const s = document.createElement('script');
    s.textContent = 'window.__inline = 1';
    document.body.append(s);
    return window.__inline;
  });
  assert.equal(inline, undefined, 'an inline script is refused');
  const violations = await page.evaluate(() => window.__csp);
  assert.deepEqual(violations.filter((v) => !v.startsWith('script-src')), [], 'nothing but the inline test was refused');
  assert.equal(violations.filter((v) => v.startsWith('script-src')).length, 1);
}
export const allowConsoleErrors = [/Executing inline script violates the following Content Security Policy/];
