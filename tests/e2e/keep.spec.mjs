// Nothing lost (issue 15, item 6): each tab keeps its own work, and a tab says when another
// one takes over what the next visit opens; a reload keeps the stride start, K, the harmonic
// edits and the undo history; a stored state that broke the page is not restored twice; an
// upload closed at once comes back.
import { test, expect, ready, analyses, nextAnalysis, kept, dataFile, withTestSwitch } from './fixtures.mjs';
import { denseLink } from '../fixtures/hostile/links.mjs';

const COJAC = '20210201_cojac_walk_44_1612197647308.csv';
const cojac = dataFile(`niknejad-dlc-horse/${COJAC}`);

/** Opens `/` in a new tab of the same browser profile (its storage shared, its sessionStorage its own). */
async function newTab(context, baseURL) {
  const page = await context.newPage();
  await page.goto(withTestSwitch(`${baseURL}/`), { waitUntil: 'load' });
  await ready(page);
  return page;
}

test('two tabs keep their own work, and say so', async ({ page, goto, context, baseURL }) => {
  await goto('/');
  await ready(page);
  await kept(page);
  // A second tab starts from the work saved last (the demo), then takes another file.
  const other = await newTab(context, baseURL);
  expect(await other.textContent('#status')).toMatch(/JONES.*Restored from your last visit/);
  const n = await analyses(other);
  await other.setInputFiles('#file-input', cojac);
  await nextAnalysis(other, n);
  await kept(other);
  expect(await other.textContent('#status')).toMatch(/Another tab shows 20210201_JONES.*a new visit opens 20210201_cojac/);
  // The first tab hears it; a new visit opens the work saved last, the second tab's.
  await page.waitForFunction(() => /Another tab has just saved 20210201_cojac/.test(document.getElementById('status').textContent));
  const third = await newTab(context, baseURL);
  expect(await third.textContent('#status')).toMatch(/Analysed 20210201_cojac.*Restored from your last visit/);
  // Each tab's own work is still its own after a reload.
  await page.reload({ waitUntil: 'load' });
  await ready(page);
  expect(await page.textContent('#status')).toMatch(/Analysed 20210201_JONES.*Restored from your last visit/);
  await other.reload({ waitUntil: 'load' });
  await ready(other);
  expect(await other.textContent('#status')).toMatch(/Analysed 20210201_cojac.*Restored from your last visit/);
});

test('a reload keeps the stride start, K, the harmonic edits and the undo history', async ({ page, goto, baseURL }) => {
  await goto('/');
  await ready(page);
  const start = Number(await page.inputValue('#stride-start'));
  let n = await analyses(page);
  await page.fill('#stride-start', String(start - 5));
  await page.press('#stride-start', 'Enter');
  await nextAnalysis(page, n);
  await page.locator('#k-slider').fill('30');
  await page.dispatchEvent('#k-slider', 'change');
  // Harmonic 1 of the signal shown turned off in the studio.
  await page.locator('#studio-spectrum').focus();
  await page.keyboard.press('Home');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => /^Harmonic 1 .*turned off\.$/.test(document.getElementById('studio-readout').textContent));
  await kept(page);
  expect(await page.textContent('#status')).toMatch(/Saved in this browser\.$/);
  // The same tab, the address without its view (#k=...): everything from the stored record.
  await page.goto(withTestSwitch(`${baseURL}/`), { waitUntil: 'load' });
  await ready(page);
  expect(await page.textContent('#status')).toMatch(/Restored from your last visit/);
  expect(await page.inputValue('#stride-start')).toBe(String(start - 5));
  expect(await page.inputValue('#k-slider')).toBe('30');
  await page.locator('#studio-spectrum').focus();
  await page.keyboard.press('Home');
  await page.waitForFunction(() => /^Harmonic 1 .*turned off\.$/.test(document.getElementById('studio-readout').textContent));
  // Undo steps back through the edit, then the stride start.
  expect(await page.isDisabled('#undo')).toBe(false);
  await page.click('#undo');
  await page.locator('#studio-spectrum').focus();
  await page.keyboard.press('Home');
  await page.waitForFunction(() => /^Harmonic 1 .*kept\.$/.test(document.getElementById('studio-readout').textContent));
  n = await analyses(page);
  await page.click('#undo');
  await nextAnalysis(page, n);
  expect(await page.inputValue('#stride-start')).toBe(String(start));
  expect(await page.isDisabled('#undo')).toBe(true);
});

test('a stored state that broke the page is not restored twice', async ({ page, goto, context, baseURL }) => {
  test.setTimeout(120000);
  await goto('/');
  await ready(page);
  await kept(page);
  // This tab's record replaced by a model whose opening takes seconds, and the tab goes
  // while it opens (as one closes a tab that a state hangs, or a state crashes).
  const link = denseLink(60, 8192);
  await page.evaluate(
    (link) =>
      new Promise((ok, fail) => {
        const req = indexedDB.open('gaitwave', 1);
        req.onsuccess = () => {
          const tx = req.result.transaction('work', 'readwrite');
          const store = tx.objectStore('work');
          const id = sessionStorage.getItem('gaitwave-tab');
          store.put({ kind: 'model', name: 'poisoned.json', link, settings: null, k: 250, tab: id }, `tab:${id}`);
          store.put({ tab: id }, 'last');
          tx.oncomplete = ok;
          tx.onerror = () => fail(tx.error);
        };
      }),
    link,
  );
  await page.reload({ waitUntil: 'load' });
  await page.waitForSelector('html[data-restoring="true"]', { timeout: 30000 });
  await page.close();
  // The next visit does not open it again: the demo, and the page says why.
  const next = await newTab(context, baseURL);
  expect(await next.textContent('#error-text')).toMatch(/The work kept from your last visit \(poisoned\.json\) stopped the page when it was opened then, so it is not opened again/);
  expect(await next.textContent('#status')).toMatch(/Analysed 20210201_JONES/);
  expect(await next.getAttribute('html', 'data-mode')).toBe('file');
});

test('an upload closed at once comes back', async ({ page, goto, context, baseURL }) => {
  await goto('/');
  await ready(page);
  await kept(page);
  await page.setInputFiles('#file-input', cojac);
  await page.close();
  const next = await newTab(context, baseURL);
  expect(await next.textContent('#status')).toMatch(/Analysed 20210201_cojac.*Restored from your last visit/);
});
