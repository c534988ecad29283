// The guided lesson (issue "The lesson from the first second", point 4): the "Lesson" button
// opens eight steps along the method (tracks, angles, one stride, the periodic extension, the
// spectrum, the harmonics adding up, the walk, the share), each outlining the part it speaks
// of and scrolling it into view, with a task the page checks; Next, Back and Escape, from the
// keyboard and on a phone; the step in the address (#lesson=4) opens there.
import { test, expect, ready, withTestSwitch } from './fixtures.mjs';

const step = (page) => page.evaluate(() => document.getElementById('lesson-counter').textContent);
const outlined = (page) => page.evaluate(() => [...document.querySelectorAll('.lesson-target')].map((e) => e.id));
/** True once the element of `id` is within the viewport (the lesson scrolls smoothly). */
const inView = (page, id) =>
  page.waitForFunction((id) => {
    const r = document.getElementById(id).getBoundingClientRect();
    return r.bottom > 0 && r.top < innerHeight && r.top > -r.height / 2;
  }, id);

test('eight steps along the method, each outlined and in view, with checked tasks', async ({ page, goto, shots }) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await goto('/');
  await ready(page);
  await page.getByRole('button', { name: 'Lesson' }).click();
  const card = page.getByRole('dialog', { name: 'The tracks' });
  await expect(card).toBeVisible();
  expect(await step(page)).toBe('Step 1 of 8');
  expect(await outlined(page)).toEqual(['chart-raw']);
  await inView(page, 'chart-raw');
  expect(await page.evaluate(() => location.hash)).toContain('lesson=1');
  await page.screenshot({ path: shots.path('step-1') });
  const titles = [];
  const targets = [];
  for (let i = 1; i <= 8; i++) {
    titles.push(await page.textContent('#lesson-title'));
    targets.push((await outlined(page))[0]);
    await inView(page, targets.at(-1));
    expect((await page.textContent('#lesson-body')).length > 60, `step ${i} says something`).toBeTruthy();
    expect(await page.textContent('#lesson-task')).toMatch(/^Try it: /);
    if (i < 8) await page.click('#lesson-next');
  }
  expect(titles).toEqual(['The tracks', 'Angles, not positions', 'One stride', 'The periodic extension', 'The spectrum', 'The harmonics add up', 'The walk', 'Share what you see']);
  expect(targets).toEqual(['chart-raw', 'studio-bar', 'chart-raw', 'chart-extension', 'studio-spectrum', 'studio-series', 'walk', 'share-panel']);
  expect(await page.textContent('#lesson-next')).toBe('Finish');
  // Back, and the tasks: H = 3 is checked, and harmonic 1 turned off.
  await page.click('#lesson-back');
  await page.click('#lesson-back');
  expect(await page.textContent('#lesson-title')).toBe('The harmonics add up');
  expect(await page.evaluate(() => location.hash)).toContain('lesson=6');
  await page.getByRole('slider', { name: /harmonics/i }).fill('3');
  await page.waitForFunction(() => /^Done/.test(document.getElementById('lesson-check').textContent));
  await page.screenshot({ path: shots.path('step-6-done') });
  await page.click('#lesson-next');
  expect(await page.textContent('#lesson-check')).toBe('');
  await page.locator('#studio-spectrum').focus();
  await page.keyboard.press('Home');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => /^Done/.test(document.getElementById('lesson-check').textContent));
  await page.screenshot({ path: shots.path('step-7-done') });
  // The keyboard: Next by Enter, Escape closes and gives the focus back to the button.
  await page.locator('#lesson-back').focus();
  await page.keyboard.press('Enter');
  expect(await step(page)).toBe('Step 6 of 8');
  await page.keyboard.press('Escape');
  await expect(page.locator('#lesson')).toBeHidden();
  expect(await outlined(page)).toEqual([]);
  expect(await page.evaluate(() => location.hash)).not.toContain('lesson=');
  expect(await page.evaluate(() => document.activeElement.id)).toBe('lesson-button');
});

test('a teacher links step 4: the page opens there, still at H = 1', async ({ page, goto, shots }) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await goto('/#lesson=4');
  await ready(page);
  await expect(page.getByRole('dialog', { name: 'The periodic extension' })).toBeVisible();
  expect(await outlined(page)).toEqual(['chart-extension']);
  await inView(page, 'chart-extension');
  expect(await page.textContent('#h-value')).toBe('1');
  expect(await page.evaluate(() => document.documentElement.dataset.buildup)).toBe('still');
  // Its task: a longer stride in stage 1 changes the seam jump.
  await page.fill('#stride-frames', String(Number(await page.inputValue('#stride-frames')) + 3));
  await page.press('#stride-frames', 'Enter');
  await page.waitForFunction(() => /^Done/.test(document.getElementById('lesson-check').textContent), null, { timeout: 30000 });
  await page.screenshot({ path: shots.path('step-4') });
});

test('on a phone the lesson is a sheet at the bottom, by taps', async ({ browser, baseURL, shots }) => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  await page.goto(withTestSwitch(`${baseURL}/`));
  await ready(page);
  await page.getByRole('button', { name: 'Lesson' }).tap();
  await expect(page.locator('#lesson')).toBeVisible();
  await page.locator('#lesson-next').tap();
  await page.locator('#lesson-next').tap();
  expect(await step(page)).toBe('Step 3 of 8');
  const sheet = await page.locator('#lesson').boundingBox();
  expect(sheet.y + sheet.height <= 844 + 1 && sheet.width >= 380, JSON.stringify(sheet)).toBeTruthy();
  // The step's chart is above the sheet.
  await page.waitForFunction((top) => {
    const r = document.getElementById('chart-raw').getBoundingClientRect();
    return r.top >= 0 && r.bottom <= top + 1;
  }, sheet.y);
  await page.screenshot({ path: shots.path('phone-step-3') });
  await page.locator('#lesson-close').tap();
  await expect(page.locator('#lesson')).toBeHidden();
  await context.close();
});
