// A walk that looks like an animal (issue 18, items 1 and 4): the horse's neck and head, and a
// small animal tracked from one side (the synthetic mouse of crate/core/tests/animals.rs, whose
// copy is tests/fixtures/synthetic-mouse-side.csv). Each is paused at four phases of its
// stride and both views are photographed (tests/screenshots/animals--*); the pictures must
// differ from phase to phase, and the head's signals are in the page's list.
import { join } from 'node:path';
import { test, expect, ready, canvasData as pixels, walkFrames as frames, analyses, nextAnalysis, dataFile } from './fixtures.mjs';

const mouseFile = join(dataFile('..'), 'synthetic-mouse-side.csv');

/** Sets the walk's time to `t` seconds (paused) and waits for the frame it draws. */
async function showAt(page, t) {
  const from = await frames(page);
  await page.locator('#walk-time').fill(String(t));
  await page.waitForFunction((f) => Number(document.documentElement.dataset.walkFrames || 0) > f, from, {
    timeout: 20000,
  });
}

/** Four phases of the stride, both views photographed and compared. */
async function fourPhases(page, shots, name, strideS) {
  await page.click('#walk-play');
  expect(await page.getAttribute('#walk-play', 'aria-pressed')).toBe('false');
  await page.locator('#walk').scrollIntoViewIfNeeded();
  const seen = { side: new Set(), persp: new Set() };
  for (const q of [0, 1, 2, 3]) {
    const t = Number(((q * strideS) / 4 + 0.01).toFixed(2));
    await showAt(page, t);
    seen.side.add(await pixels(page, 'walk-side'));
    seen.persp.add(await pixels(page, 'walk-3d'));
    await shots.of('#walk-side', `${name}-2d-phase${q}`);
    await shots.of('#walk-3d', `${name}-3d-phase${q}`);
  }
  expect(seen.side.size, `${name}: the side view changes over the stride`).toBe(4);
  expect(seen.persp.size, `${name}: the 3-D view changes over the stride`).toBe(4);
}

test('the horse walks with its neck and head', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  // The demo (JONES) tracks Poll and Nostril: the head's two angles are in the list.
  const head = page.locator('#signal optgroup[label="Head and neck"] option');
  await expect(head).toHaveCount(2);
  expect(await head.allTextContents()).toEqual(['Withers angle (deg)', 'Poll angle (deg)']);
  await fourPhases(page, shots, 'horse', 24 / 15);
});

test('a mouse tracked from one side walks on four legs', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  await page.fill('#fps', '100');
  const n = await analyses(page);
  await page.setInputFiles('#file-input', mouseFile);
  await nextAnalysis(page, n);
  expect(await page.isVisible('#error')).toBe(false);
  expect(await page.textContent('#sum-layout')).toMatch(/joints by the rodent preset/);
  expect(Number(await page.inputValue('#stride-frames'))).toBe(25);
  // One side tracked, and the head: front left, rear left, head and neck.
  const groups = await page.locator('#signal optgroup').evaluateAll((gs) => gs.map((g) => g.label));
  expect(groups).toEqual(['Front left', 'Rear left', 'Head and neck']);
  await fourPhases(page, shots, 'mouse', 25 / 100);
});
