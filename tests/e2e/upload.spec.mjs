// Bringing one's own file: every horse clip at 15 fps shows its stride; a bad file shows the
// error and leaves the previous analysis on screen; a file whose names fit no preset opens the
// joint map; a multi-animal file offers its individuals.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

const ready = (page) => page.waitForSelector('html[data-ready="true"]', { timeout: 30000 });
const analyses = (page) => page.evaluate(() => Number(document.documentElement.dataset.analyses || 0));
const nextAnalysis = (page, n) =>
  page.waitForFunction((n) => Number(document.documentElement.dataset.analyses || 0) > n, n, { timeout: 30000 });
const canvasData = (page, id) => page.evaluate((id) => document.getElementById(id).toDataURL(), id);

const clips = [
  ['20210201_JONES_WALK_12_1612185743461.csv', 24],
  ['20210201_cojac_walk_44_1612197647308.csv', 23],
  ['20210315_bob_walk_71_1615833744276.csv', 21],
  ['20210201_rico_walk_0_1612214095930.csv', 20],
  ['20210315_tula_walk_40_1615829530225.csv', 22],
];

export async function t1_each_horse_clip_shows_its_stride(ctx) {
  const { page } = ctx;
  await ctx.goto('/');
  await ready(page);
  await page.fill('#fps', '15');
  for (const [name, stride] of clips) {
    const n = await analyses(page);
    await page.setInputFiles('#file-input', ctx.data(`niknejad-dlc-horse/${name}`));
    await nextAnalysis(page, n);
    assert.match(await page.textContent('#status'), new RegExp(`Analysed ${name.replace('.', '\\.')}`));
    const shown = Number(await page.inputValue('#stride-frames'));
    assert.ok(Math.abs(shown - stride) <= 1, `${name}: stride ${shown}, expected ${stride} +- 1`);
    assert.equal(await page.getAttribute('#sum-stride', 'data-stride'), String(shown));
    assert.match(await page.textContent('#sum-frames'), /at 15 fps/);
    assert.equal(await page.isVisible('#error'), false);
    console.log(`      ${name}: stride ${shown} frames`);
  }
  await ctx.screenshot('after-tula');
}

export async function t2_invalid_file_keeps_previous_analysis(ctx) {
  const { page } = ctx;
  await ctx.goto('/');
  await ready(page);
  const rawBefore = await canvasData(page, 'chart-raw');
  const seriesBefore = await canvasData(page, 'chart-series');
  const statusBefore = await page.textContent('#status');
  await page.setInputFiles('#file-input', { name: 'hello.txt', mimeType: 'text/plain', buffer: Buffer.from('hello') });
  await page.waitForSelector('#error:not([hidden])');
  const message = await page.textContent('#error-text');
  assert.match(message, /^hello\.txt: /);
  assert.ok(message.length > 'hello.txt: '.length + 10, message);
  assert.equal(await page.getAttribute('#error', 'role'), 'alert');
  // The demo's analysis is still there: stride, status, charts.
  assert.equal(await page.inputValue('#stride-frames'), '24');
  assert.match(await page.textContent('#status'), /still showing 20210201_JONES_WALK_12_1612185743461\.csv/);
  assert.ok(statusBefore.includes('JONES'));
  assert.equal(await canvasData(page, 'chart-raw'), rawBefore);
  assert.equal(await canvasData(page, 'chart-series'), seriesBefore);
  await ctx.screenshotOf('.panel.data', 'error-shown');
  // Bad settings too: a frame rate of 0 is refused, the analysis stays.
  await page.fill('#fps', '0');
  await page.press('#fps', 'Tab');
  await page.waitForFunction(() => /fps/.test(document.getElementById('error-text').textContent));
  assert.equal(await page.getAttribute('#fps', 'aria-invalid'), 'true');
  assert.equal(await page.inputValue('#stride-frames'), '24');
  assert.equal(await canvasData(page, 'chart-raw'), rawBefore);
}

export async function t3_file_with_unknown_names_opens_the_joint_map(ctx) {
  const { page } = ctx;
  await ctx.goto('/');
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
  assert.match(await page.textContent('#jointmap-hint'), /fit no preset/);
  assert.deepEqual(await page.locator('#jm-points li').allTextContents(), ['a', 'b', 'c', 'd']);
  // The demo is still analysed.
  assert.equal(await page.inputValue('#stride-frames'), '24');
  // Map the front-left leg: a, b, c, d.
  const leg = page.locator('.jm-leg[data-leg="front-left"]');
  for (const [i, p] of ['a', 'b', 'c', 'd'].entries()) {
    if ((await leg.locator('select').count()) <= i) await leg.getByRole('button', { name: 'Add point' }).click();
    await leg.locator('select').nth(i).selectOption(p);
  }
  await ctx.screenshotOf('#jointmap', 'joint-map');
  await page.click('#jm-apply');
  await nextAnalysis(page, n);
  assert.match(await page.textContent('#status'), /Analysed critter\.csv/);
  assert.equal(await page.isVisible('#jointmap-hint'), false);
  const stride = Number(await page.inputValue('#stride-frames'));
  assert.ok(Math.abs(stride - 18) <= 1, `stride ${stride}`);
  const names = await page.locator('#signal option').allTextContents();
  assert.ok(names.some((t) => t.startsWith('b angle')), names.join(' | '));
}

export async function t4_multi_animal_file_offers_individuals(ctx) {
  const { page } = ctx;
  await ctx.goto('/');
  await ready(page);
  const file = ctx.data('deeplabcut-format-examples/video_multianimal_m3v1mp4shortDLC_effnet_b0_multi_mouseApr12shuffle1_5_el_filtered.csv');
  readFileSync(file); // present
  await page.setInputFiles('#file-input', file);
  // A mouse fits no horse preset: the joint map opens, and the individual select is filled.
  await page.waitForSelector('#jointmap[open] #jointmap-hint:not([hidden])');
  const hint = await page.textContent('#jointmap-hint');
  assert.match(hint, /fit no preset/);
  await page.waitForSelector('#individual-field:not([hidden])');
  assert.ok((await page.locator('#individual option').count()) >= 2);
  assert.ok((await page.locator('#jm-points li').count()) > 0);
}
