// Bringing one's own file: every horse clip at 15 fps shows its stride; a bad file shows the
// error and leaves the previous analysis on screen; a file whose names fit no preset opens the
// joint map; a multi-animal file offers its individuals. The last choice wins: of two files,
// and of a load and a signal picked or a setting changed while it is still drawn in steps.
import { readFileSync } from 'node:fs';
import { test, expect, ready, analyses, nextAnalysis, canvasData, dataFile } from './fixtures.mjs';
import { bigDlc } from '../../bench/bigfile-data.mjs';

const clips = [
  ['20210201_JONES_WALK_12_1612185743461.csv', 24],
  ['20210201_cojac_walk_44_1612197647308.csv', 23],
  ['20210315_bob_walk_71_1615833744276.csv', 21],
  ['20210201_rico_walk_0_1612214095930.csv', 20],
  ['20210315_tula_walk_40_1615829530225.csv', 22],
];
/** A small clip that is not the demo (the page analyses it itself). */
const cojac = clips[1][0];

test('each horse clip shows its stride', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  await page.fill('#fps', '15');
  for (const [name, stride] of clips) {
    const n = await analyses(page);
    await page.setInputFiles('#file-input', dataFile(`niknejad-dlc-horse/${name}`));
    await nextAnalysis(page, n);
    expect(await page.textContent('#status')).toMatch(new RegExp(`Analysed ${name.replace('.', '\\.')}`));
    const shown = Number(await page.inputValue('#stride-frames'));
    expect(Math.abs(shown - stride) <= 1, `${name}: stride ${shown}, expected ${stride} +- 1`).toBeTruthy();
    expect(await page.getAttribute('#sum-stride', 'data-stride')).toBe(String(shown));
    expect(await page.textContent('#sum-frames')).toMatch(/at 15 fps/);
    expect(await page.isVisible('#error')).toBe(false);
    console.log(`      ${name}: stride ${shown} frames`);
  }
  await shots.page('after-tula');
});

test('invalid file keeps previous analysis', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  const rawBefore = await canvasData(page, 'chart-raw');
  const seriesBefore = await canvasData(page, 'chart-series');
  const statusBefore = await page.textContent('#status');
  await page.setInputFiles('#file-input', { name: 'hello.txt', mimeType: 'text/plain', buffer: Buffer.from('hello') });
  await page.waitForSelector('#error:not([hidden])');
  const message = await page.textContent('#error-text');
  expect(message).toMatch(/^hello\.txt: /);
  expect(message.length > 'hello.txt: '.length + 10, message).toBeTruthy();
  expect(await page.getAttribute('#error', 'role')).toBe('alert');
  // The demo's analysis is still there: stride, status, charts.
  expect(await page.inputValue('#stride-frames')).toBe('24');
  expect(await page.textContent('#status')).toMatch(/still showing 20210201_JONES_WALK_12_1612185743461\.csv/);
  expect(statusBefore.includes('JONES')).toBeTruthy();
  expect(await canvasData(page, 'chart-raw')).toBe(rawBefore);
  expect(await canvasData(page, 'chart-series')).toBe(seriesBefore);
  await shots.of('.panel.data', 'error-shown');
  // Bad settings too: a frame rate of 0 is refused, the analysis stays.
  await page.fill('#fps', '0');
  await page.press('#fps', 'Tab');
  await page.waitForFunction(() => /fps/.test(document.getElementById('error-text').textContent));
  expect(await page.getAttribute('#fps', 'aria-invalid')).toBe('true');
  expect(await page.inputValue('#stride-frames')).toBe('24');
  expect(await canvasData(page, 'chart-raw')).toBe(rawBefore);
});

test('file with unknown names opens the joint map', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  // A wide positions file of a made-up animal: points a (root), b, c, d (tip), walking +x.
  const rows = ['frame,a_x,a_y,b_x,b_y,c_x,c_y,d_x,d_y'];
  for (let f = 0; f < 90; f++) {
    const w = (2 * Math.PI * f) / 18;
    const ax = 100 + 3 * f;
    const bx = ax + 20 * Math.sin(w);
    const cx = bx + 15 * Math.sin(w + 1);
    const dx = cx + 10 * Math.sin(w + 2);
    rows.push([f, ax, 100, bx, 150, cx, 200, dx, 240].map((v) => (typeof v === 'number' ? v.toFixed(3) : v)).join(','));
  }
  const n = await analyses(page);
  await page.setInputFiles('#file-input', { name: 'critter.csv', mimeType: 'text/csv', buffer: Buffer.from(rows.join('\n')) });
  await page.waitForSelector('#jointmap[open] #jointmap-hint:not([hidden])');
  expect(await page.textContent('#jointmap-hint')).toMatch(/fit no preset/);
  expect(await page.locator('#jm-points li').allTextContents()).toStrictEqual(['a', 'b', 'c', 'd']);
  // The demo is still analysed.
  expect(await page.inputValue('#stride-frames')).toBe('24');
  // Map the front-left leg: a, b, c, d.
  const leg = page.locator('.jm-leg[data-leg="front-left"]');
  for (const [i, p] of ['a', 'b', 'c', 'd'].entries()) {
    if ((await leg.locator('select').count()) <= i) await leg.getByRole('button', { name: 'Add point' }).click();
    await leg.locator('select').nth(i).selectOption(p);
  }
  await shots.of('#jointmap', 'joint-map');
  await page.click('#jm-apply');
  await nextAnalysis(page, n);
  expect(await page.textContent('#status')).toMatch(/Analysed critter\.csv/);
  expect(await page.isVisible('#jointmap-hint')).toBe(false);
  const stride = Number(await page.inputValue('#stride-frames'));
  expect(Math.abs(stride - 18) <= 1, `stride ${stride}`).toBeTruthy();
  const names = await page.locator('#signal option').allTextContents();
  expect(names.some((t) => t.startsWith('b angle')), names.join(' | ')).toBeTruthy();
});

test('multi-animal file offers individuals', async ({ page, goto }) => {
  await goto('/');
  await ready(page);
  const file = dataFile('deeplabcut-format-examples/video_multianimal_m3v1mp4shortDLC_effnet_b0_multi_mouseApr12shuffle1_5_el_filtered.csv');
  readFileSync(file); // present
  await page.setInputFiles('#file-input', file);
  // A mouse fits no horse preset: the joint map opens, and the individual select is filled.
  await page.waitForSelector('#jointmap[open] #jointmap-hint:not([hidden])');
  const hint = await page.textContent('#jointmap-hint');
  expect(hint).toMatch(/fit no preset/);
  await page.waitForSelector('#individual-field:not([hidden])');
  expect((await page.locator('#individual option').count()) >= 2).toBeTruthy();
  expect((await page.locator('#jm-points li').count()) > 0).toBeTruthy();
});

test('the file chosen last is the one shown, even when an earlier one is still read', async ({ page, goto }) => {
  await goto('/');
  await ready(page);
  const small = cojac;
  const demo = await page.evaluate(() => fetch('samples/20210201_JONES_WALK_12_1612185743461.csv').then((r) => r.text()));
  // Over the page's 2 MiB threshold: read and analysed in the worker, so it ends after the
  // small file that follows it, which the page analyses itself.
  const large = bigDlc(demo, 6000);
  expect(large.length > 2 * 1024 * 1024).toBeTruthy();
  const n = await analyses(page);
  // Both in one task: the second choice comes while the first is being read.
  await page.evaluate(([largeText, smallName, smallText]) => {
    const input = document.getElementById('file-input');
    for (const [name, text] of [['large.csv', largeText], [smallName, smallText]]) {
      const files = new DataTransfer();
      files.items.add(new File([text], name, { type: 'text/csv' }));
      input.files = files.files;
      input.dispatchEvent(new Event('change', { bubbles: true }));
    }
  }, [large, small, readFileSync(dataFile(`niknejad-dlc-horse/${small}`), 'utf8')]);
  await nextAnalysis(page, n);
  // The worker's answer for the large file comes later; it must change nothing.
  await page.waitForFunction(() => !document.documentElement.dataset.busy, null, { timeout: 30000 });
  await page.waitForTimeout(300);
  expect(await page.textContent('#status')).toMatch(new RegExp(`^Analysed ${small.replace('.', '\\.')}`));
  expect(await page.getAttribute('html', 'data-mode')).toBe('file');
  expect(await analyses(page)).toBe(n + 1);
  expect(await page.isVisible('#error')).toBe(false);
});

/**
 * Uploads `name` (a horse clip) and, the moment its first words are on the page and its
 * steps (view.js) are still to run, sets the control `#id` to `value` (its change event);
 * records the charts drawn from then on (`chartdrawn`: { chart, signal }) in `window.__draws`.
 */
async function uploadAndSetBetweenSteps(page, name, id, value) {
  await page.evaluate(([id, value]) => {
    window.__draws = null;
    const summary = document.getElementById('sum-stride');
    const observer = new MutationObserver(() => {
      observer.disconnect();
      window.__draws = [];
      document.addEventListener('chartdrawn', (e) => window.__draws.push(e.detail), { capture: true });
      // The studio's step has not run yet: it waits for the page to be laid out.
      window.__studioBefore = document.getElementById('studio-data').textContent;
      const control = document.getElementById(id);
      control.value = value;
      control.dispatchEvent(new Event('change', { bubbles: true }));
    });
    observer.observe(summary, { childList: true, characterData: true, subtree: true, attributes: true });
  }, [id, value]);
  await page.setInputFiles('#file-input', dataFile(`niknejad-dlc-horse/${name}`));
}

test('a signal picked between the steps of a load is the one the later steps draw', async ({ page, goto }) => {
  await goto('/');
  await ready(page);
  const n = await analyses(page);
  await uploadAndSetBetweenSteps(page, cojac, 'signal', '3');
  await nextAnalysis(page, n);
  await page.waitForFunction(() => document.querySelector('#multiples .multiple[aria-pressed="true"]'));
  await page.waitForTimeout(300);
  const { draws, studioBefore } = await page.evaluate(() => ({ draws: window.__draws, studioBefore: window.__studioBefore }));
  expect(draws, 'the pick came while the load was being shown').not.toBeNull();
  expect(studioBefore, 'before the studio step of the new file').not.toContain(cojac);
  // Every stage chart was drawn after the pick, and the last drawing of each is signal 3's.
  const last = {};
  for (const d of draws) last[d.chart] = d.signal;
  for (const chart of ['raw', 'extension', 'upsampled', 'amplitude', 'phase', 'series']) {
    expect(last[chart], `${chart} last drawn for the picked signal (draws: ${JSON.stringify(draws)})`).toBe(3);
  }
  expect(await page.inputValue('#signal')).toBe('3');
  const picked = await page.evaluate(() => document.querySelector('#signal option:checked').textContent);
  expect(await page.textContent('#seam-fact')).toContain(picked.split(' ')[0]);
  expect(await page.getAttribute('#multiples .multiple[aria-pressed="true"]', 'data-signal')).toBe('3');
  expect(await page.textContent('#studio-data')).toContain(cojac);
  expect(await analyses(page)).toBe(n + 1);
  expect(await page.isVisible('#error')).toBe(false);
});

test('new settings between the steps of a load supersede its remaining steps', async ({ page, goto }) => {
  await goto('/');
  await ready(page);
  const n = await analyses(page);
  await uploadAndSetBetweenSteps(page, cojac, 'fps', '20');
  await page.waitForFunction(() => /at 20 fps/.test(document.getElementById('status').textContent), null, { timeout: 30000 });
  await page.waitForTimeout(300);
  // The load's own last step (its status at 15 fps, and its count) never ran: the show of the
  // new settings replaced it, once.
  expect(await page.textContent('#status')).toMatch(new RegExp(`^Analysed ${cojac.replace('.', '\\.')}: .* at 20 fps`));
  expect(await analyses(page)).toBe(n + 1);
  expect(await page.textContent('#studio-data')).toMatch(/at 20 fps/);
  expect(await page.inputValue('#fps')).toBe('20');
  expect(await page.isVisible('#error')).toBe(false);
});
