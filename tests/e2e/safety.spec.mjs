// Nothing lost, nothing run (issue 6, the page): the work survives a reload; undo and redo of
// settings (buttons and keys); point and file names that are markup stay text; the page runs
// under its Content-Security-Policy with no violation.
import { readFile } from 'node:fs/promises';
import { test, expect, ready, analyses, nextAnalysis, kept, withTestSwitch } from './fixtures.mjs';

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

test('work survives a reload', async ({ page, goto, baseURL }) => {
  await goto('/');
  await ready(page);
  await setFps(page, 14);
  await kept(page);
  // A reload (or a crashed tab reopened): the same file and settings, no demo fetch needed.
  await page.reload({ waitUntil: 'load' });
  await ready(page);
  expect(await page.textContent('#status')).toMatch(/Analysed 20210201_JONES.*at 14 fps.*Restored from your last visit/);
  expect(await page.inputValue('#fps')).toBe('14');
  // A model alone (from a JSON or a link) is kept too.
  await page.click('#share-button');
  await page.waitForFunction(() => location.hash.startsWith('#m='));
  await page.reload({ waitUntil: 'load' });
  await ready(page);
  expect(await page.getAttribute('html', 'data-mode')).toBe('model');
  await kept(page);
  await page.goto(withTestSwitch(`${baseURL}/`), { waitUntil: 'load' });
  await ready(page);
  expect(await page.getAttribute('html', 'data-mode'), 'the model alone came back').toBe('model');
  expect(await page.textContent('#status')).toMatch(/Restored from your last visit/);
});

test('undo and redo settings', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  expect(await page.isDisabled('#undo')).toBe(true);
  await setFps(page, 14);
  await setFps(page, 12);
  expect(await page.isDisabled('#undo')).toBe(false);
  let n = await analyses(page);
  await page.click('#undo');
  await nextAnalysis(page, n);
  expect(await page.inputValue('#fps')).toBe('14');
  n = await analyses(page);
  await page.click('#undo');
  await nextAnalysis(page, n);
  expect(await page.inputValue('#fps')).toBe('15');
  expect(await page.isDisabled('#undo')).toBe(true);
  // Keys outside a text field: Ctrl+Shift+Z redoes, Ctrl+Z undoes.
  await page.locator('#signal-heading').click();
  n = await analyses(page);
  await page.keyboard.press('Control+Shift+Z');
  await nextAnalysis(page, n);
  expect(await page.inputValue('#fps')).toBe('14');
  n = await analyses(page);
  await page.keyboard.press('Control+z');
  await nextAnalysis(page, n);
  expect(await page.inputValue('#fps')).toBe('15');
  // Inside a text field Ctrl+Z is the field's own.
  await page.focus('#cutoff');
  n = await analyses(page);
  await page.keyboard.press('Control+Shift+Z');
  await page.waitForTimeout(300);
  expect(await analyses(page), 'no redo from inside a number field').toBe(n);
  // A checkbox change is one step too.
  n = await analyses(page);
  await page.locator('details.advanced summary').click();
  await page.check('#close-seam');
  await nextAnalysis(page, n);
  n = await analyses(page);
  await page.click('#undo');
  await nextAnalysis(page, n);
  expect(await page.isChecked('#close-seam')).toBe(false);
  await shots.of('.panel.data', 'after-undo');
});

const IMG = '<img src=x onerror=window.__pwned=1>';
const SCRIPT = '<script>window.__pwned=2</script>';
const FILE = '<img src=x onerror=window.__pwned=3>.csv';

test('markup in names stays text', async ({ page, goto, shots }) => {
  let dialogs = 0;
  page.on('dialog', (d) => {
    dialogs += 1;
    d.dismiss();
  });
  await watchCsp(page);
  await goto('/');
  await ready(page);
  // The demo with two points renamed to markup (made here, at test time).
  const demo = await page.evaluate(() => fetch('samples/20210201_JONES_WALK_12_1612185743461.csv').then((r) => r.text()));
  const lines = demo.split('\n');
  lines[1] = lines[1].replaceAll('Nostril', IMG).replaceAll('Poll', SCRIPT);
  let n = await analyses(page);
  await page.setInputFiles('#file-input', { name: FILE, mimeType: 'text/csv', buffer: Buffer.from(lines.join('\n')) });
  await nextAnalysis(page, n);
  expect(await page.textContent('#sum-file'), 'the file name is shown as text').toBe(FILE);
  const points = await page.locator('#jm-points li').allTextContents();
  expect(points.includes(IMG) && points.includes(SCRIPT), 'the point names are listed as text').toBeTruthy();
  // Put the markup point at the root of the front-left chain: it names signals now.
  await page.locator('#jointmap summary').click();
  await page.selectOption('#jm-legs select[aria-label="Front left, point 1"]', IMG);
  n = await analyses(page);
  await page.click('#jm-apply');
  await nextAnalysis(page, n);
  const options = await page.locator('#signal option').allTextContents();
  expect(options.some((o) => o.includes(IMG)), 'a signal named after the markup point, as text').toBeTruthy();
  await page.selectOption('#signal', { label: options.find((o) => o.includes(IMG)) });
  // Its SVG export escapes the name.
  await page.selectOption('#export-chart', 'raw');
  const [d] = await Promise.all([page.waitForEvent('download'), page.click('#export-svg')]);
  const svg = await readFile(await d.path(), 'utf8');
  expect(!svg.includes('<img') && svg.includes('&lt;img'), 'the SVG holds the name as escaped text').toBeTruthy();
  // A bad file with a markup name: the error message is text too.
  await page.setInputFiles('#file-input', { name: SCRIPT + '.csv', mimeType: 'text/csv', buffer: Buffer.from('x\n' + IMG + '\n') });
  await page.waitForSelector('#error:not([hidden])');
  expect((await page.textContent('#error-text')).startsWith(SCRIPT + '.csv: ')).toBeTruthy();
  await page.waitForTimeout(300);
  const state = await page.evaluate(() => ({
    pwned: window.__pwned,
    imgs: document.querySelectorAll('img').length,
    scripts: [...document.scripts].map((s) => s.src.replace(location.origin, '')),
    csp: window.__csp,
  }));
  expect(state.pwned, 'no payload ran').toBe(undefined);
  expect(dialogs, 'no dialog').toBe(0);
  expect(state.imgs, 'no <img> element was made').toBe(0);
  expect(state.scripts, 'the only script is the page module').toStrictEqual(['/js/main.js']);
  expect(state.csp, 'no CSP violation').toStrictEqual([]);
  await shots.page('markup-names');
});

test.describe(() => {
  // The one error this test provokes on purpose (the inline script it adds).
  test.use({ allowConsoleErrors: [/Executing inline script violates the following Content Security Policy/] });

  test('page runs under its CSP', async ({ page, goto }) => {
    await watchCsp(page);
    await goto('/');
    await ready(page);
    const csp = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', 'content');
    for (const part of ["default-src 'self'", "script-src 'self' 'wasm-unsafe-eval'", "style-src 'self'", "object-src 'none'", "base-uri 'none'", "form-action 'none'", "connect-src 'self'"]) {
      expect(csp.includes(part), `CSP has ${part}`).toBeTruthy();
    }
    expect(!/script-src[^;]*unsafe-inline/.test(csp), 'no inline script').toBeTruthy();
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
    expect(inline, 'an inline script is refused').toBe(undefined);
    const violations = await page.evaluate(() => window.__csp);
    expect(violations.filter((v) => !v.startsWith('script-src')), 'nothing but the inline test was refused').toStrictEqual([]);
    expect(violations.filter((v) => v.startsWith('script-src')).length).toBe(1);
  });
});
