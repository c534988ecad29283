// The walk (issue 4): both views animate the demo and an uploaded clip, pause stops them,
// dragging the 3-D view changes it, the K slider changes the walk, the sticks setting (issue 18)
// swaps the solids for today's sticks from the keyboard; the frame rate, one frame's own work
// (User Timing, `gaitwave:walk-frame`, solids and sticks) and the animation frames' cadence with
// the walk playing and paused are measured and printed, never asserted.
import { loadavg } from 'node:os';
import { test, expect, ready, canvasData as pixels, walkFrames as frames, dataFile } from './fixtures.mjs';

/** Waits until the walk has drawn `n` more frames (counted from now). */
async function waitFrames(page, n) {
  const from = await frames(page);
  await page.waitForFunction((f) => Number(document.documentElement.dataset.walkFrames || 0) >= f, from + n, {
    timeout: 20000,
  });
}
/** Does `action` and waits for the frame it causes (counted from before it, so none is missed). */
async function drawnAfter(page, action) {
  const from = await frames(page);
  await action();
  await page.waitForFunction((f) => Number(document.documentElement.dataset.walkFrames || 0) > f, from, {
    timeout: 20000,
  });
}

test('views animate while playing and stop when paused', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  await page.locator('#walk').scrollIntoViewIfNeeded();
  await waitFrames(page, 3);
  const side1 = await pixels(page, 'walk-side');
  const persp1 = await pixels(page, 'walk-3d');
  await waitFrames(page, 5);
  expect(await pixels(page, 'walk-side'), 'the side view moves while playing').not.toBe(side1);
  expect(await pixels(page, 'walk-3d'), 'the 3-D view moves while playing').not.toBe(persp1);
  expect(await page.textContent('#walk-phase')).toMatch(/of the stride/);
  await shots.of('#walk', 'walk-playing');
  await page.click('#walk-play');
  expect(await page.getAttribute('#walk-play', 'aria-pressed')).toBe('false');
  await page.waitForTimeout(100);
  const pausedSide = await pixels(page, 'walk-side');
  const pausedCount = await frames(page);
  await page.waitForTimeout(400);
  expect(await frames(page), 'no frame drawn while paused').toBe(pausedCount);
  expect(await pixels(page, 'walk-side'), 'the side view holds still while paused').toBe(pausedSide);
  // Scrubbing while paused shows another instant.
  await drawnAfter(page, () => page.locator('#walk-time').fill('1.3'));
  expect(await pixels(page, 'walk-side')).not.toBe(pausedSide);
  expect(await page.textContent('#walk-time-value')).toMatch(/^1\.30 s$/);
});

test('dragging and keys orbit the 3-D view', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  await page.click('#walk-play'); // pause, so only the camera changes the picture
  // All 50 harmonics, the model the walker was made with: Reset view fits the camera to the
  // model played now, and the first camera was fitted to the whole model (at the build-up's
  // H = 1 the two differ: a walker matter, reported, not this test's).
  await drawnAfter(page, () => page.locator('#k-slider').fill('250'));
  const canvas = page.locator('#walk-3d');
  await canvas.scrollIntoViewIfNeeded();
  await page.waitForTimeout(150);
  const before = await pixels(page, 'walk-3d');
  const box = await canvas.boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await drawnAfter(page, () => page.mouse.move(box.x + box.width / 2 + 120, box.y + box.height / 2 + 30, { steps: 6 }));
  await page.mouse.up();
  await page.waitForTimeout(100);
  const dragged = await pixels(page, 'walk-3d');
  expect(dragged, 'dragging orbits the camera').not.toBe(before);
  await shots.of('#walk-3d', 'walk-3d-orbited');
  await canvas.focus();
  await drawnAfter(page, () => page.keyboard.press('ArrowLeft'));
  expect(await pixels(page, 'walk-3d'), 'arrow keys orbit').not.toBe(dragged);
  await drawnAfter(page, () => page.click('#walk-reset'));
  expect(await pixels(page, 'walk-3d'), 'reset puts the camera back').toBe(before);
});

test('K slider changes the walk', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  await page.click('#walk-play');
  await page.waitForTimeout(100);
  await drawnAfter(page, () => page.locator('#walk-time').fill('0.7'));
  // All 50 harmonics (the page opens building up from one).
  await drawnAfter(page, () => page.locator('#k-slider').fill('250'));
  const full = await pixels(page, 'walk-side');
  await drawnAfter(page, () => page.locator('#k-slider').fill('5'));
  expect(await pixels(page, 'walk-side'), '1 harmonic walks differently from 50').not.toBe(full);
  await shots.of('#walk-side', 'walk-side-k5');
  // The thesis's half-stride twins change the right legs.
  await drawnAfter(page, () => page.locator('#k-slider').fill('250'));
  const measured = await pixels(page, 'walk-side');
  await drawnAfter(page, () => page.check('#walk-twins'));
  expect(await pixels(page, 'walk-side'), 'twins differ from the measured right legs').not.toBe(measured);
});

test('the sticks setting swaps the solids for sticks, from the keyboard too', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  await page.click('#walk-play'); // pause: only the setting changes the picture
  await drawnAfter(page, () => page.locator('#walk-time').fill('0.9'));
  const solid = { side: await pixels(page, 'walk-side'), persp: await pixels(page, 'walk-3d') };
  await shots.of('#walk', 'walk-solids');
  const box = page.locator('#walk-sticks');
  expect(await box.isChecked(), 'solids by default').toBe(false);
  await box.focus();
  await drawnAfter(page, () => page.keyboard.press('Space'));
  expect(await box.isChecked(), 'Space turns the sticks on').toBe(true);
  expect(await pixels(page, 'walk-side'), 'sticks differ from solids (side)').not.toBe(solid.side);
  expect(await pixels(page, 'walk-3d'), 'sticks differ from solids (3-D)').not.toBe(solid.persp);
  await shots.of('#walk', 'walk-sticks');
  await drawnAfter(page, () => page.keyboard.press('Space'));
  expect(await pixels(page, 'walk-side'), 'solids again, as before').toBe(solid.side);
  expect(await pixels(page, 'walk-3d')).toBe(solid.persp);
});

test('four phases of the stride, both views', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  await page.click('#walk-play');
  await page.locator('#walk').scrollIntoViewIfNeeded();
  const stride = Number((await page.textContent('#walk-phase')).match(/\(([\d.]+) s\)/)[1]);
  const seen = new Set();
  for (const [i, phase] of [0, 0.25, 0.5, 0.75].entries()) {
    // A few strides in, so the trails have a stride behind them.
    await drawnAfter(page, () => page.locator('#walk-time').fill(String((2 + phase) * stride)));
    seen.add(await pixels(page, 'walk-side'));
    seen.add(await pixels(page, 'walk-3d'));
    await shots.of('#walk-side', `walk-side-phase-${i}`);
    await shots.of('#walk-3d', `walk-3d-phase-${i}`);
  }
  expect(seen.size, 'every phase and view draws its own picture').toBe(8);
});

test('uploaded clip walks', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  const analyses = await page.evaluate(() => document.documentElement.dataset.analyses);
  await page.fill('#fps', '15');
  await page.setInputFiles('#file-input', dataFile('niknejad-dlc-horse/20210201_rico_walk_0_1612214095930.csv'));
  await page.waitForFunction((n) => document.documentElement.dataset.analyses !== n, analyses);
  expect(await page.textContent('#walk-info')).toMatch(/Rig: front-left/);
  await waitFrames(page, 3);
  const a = await pixels(page, 'walk-side');
  await waitFrames(page, 5);
  expect(await pixels(page, 'walk-side')).not.toBe(a);
  await shots.of('#walk', 'walk-rico');
});

/**
 * For `ms` milliseconds: the intervals between the page's animation frames (a rAF loop of the
 * test's own, beside the page's), the `gaitwave:walk-frame` measures and the walk's frames.
 */
function sample(page, ms) {
  return page.evaluate(async (ms) => {
    const work = [];
    const observer = new PerformanceObserver((list) => {
      for (const e of list.getEntries()) if (e.name === 'gaitwave:walk-frame') work.push(e.duration);
    });
    observer.observe({ type: 'measure' });
    const root = document.documentElement;
    const frames0 = Number(root.dataset.walkFrames || 0);
    const intervals = [];
    const t0 = performance.now();
    await new Promise((done) => {
      let last = 0;
      const tick = (now) => {
        if (last) intervals.push(now - last);
        last = now;
        if (now - t0 < ms) requestAnimationFrame(tick);
        else done();
      };
      requestAnimationFrame(tick);
    });
    const seconds = (performance.now() - t0) / 1000;
    for (const e of observer.takeRecords()) if (e.name === 'gaitwave:walk-frame') work.push(e.duration);
    observer.disconnect();
    const walkFrames = Number(root.dataset.walkFrames || 0) - frames0;
    return { intervals, work, walkFps: walkFrames / seconds, rafFps: intervals.length / seconds };
  }, ms);
}

/** `p5 / median / p95` of a list, ms. */
function spread(xs) {
  const s = [...xs].sort((a, b) => a - b);
  const at = (q) => s[Math.min(s.length - 1, Math.max(0, Math.round(q * (s.length - 1))))];
  return `${at(0.05).toFixed(2)} / ${at(0.5).toFixed(2)} / ${at(0.95).toFixed(2)} ms`;
}

test('frame rate', async ({ page, goto }) => {
  await goto('/');
  await ready(page);
  await page.locator('#walk').scrollIntoViewIfNeeded();
  await waitFrames(page, 10);
  const load = () => loadavg()[0].toFixed(2);
  // The page's first seconds still hold its start-up work (the studio, the charts, the JIT):
  // a second and a half of play first, not measured.
  await sample(page, 1500);
  const playing = await sample(page, 3000);
  const loadPlaying = load();
  await page.check('#walk-sticks');
  const sticks = await sample(page, 3000);
  await page.uncheck('#walk-sticks');
  await page.click('#walk-play');
  expect(await page.getAttribute('#walk-play', 'aria-pressed')).toBe('false');
  await page.waitForTimeout(100);
  const paused = await sample(page, 3000);
  const loadPaused = load();
  expect(playing.work.length > 10, `walk frames measured (${playing.work.length})`).toBeTruthy();
  expect(paused.work.length, 'no walk frame while paused').toBe(0);
  console.log(
    `walk (load ${loadPlaying}): one frame's work (gaitwave:walk-frame: poses + both views) p5 / median / p95 ` +
      `${spread(playing.work)} over ${playing.work.length} frames`,
  );
  console.log(
    `walk as sticks (load ${load()}): one frame's work p5 / median / p95 ${spread(sticks.work)} over ` +
      `${sticks.work.length} frames, ${sticks.walkFps.toFixed(1)} frames per second drawn`,
  );
  console.log(
    `walk (load ${loadPlaying}): ${playing.walkFps.toFixed(1)} frames per second drawn; ` +
      `rAF interval p5 / median / p95 ${spread(playing.intervals)} (${playing.rafFps.toFixed(1)} callbacks/s)`,
  );
  console.log(
    `walk paused (load ${loadPaused}): rAF interval p5 / median / p95 ${spread(paused.intervals)} ` +
      `(${paused.rafFps.toFixed(1)} callbacks/s; headless Chromium's own cadence)`,
  );
  expect(playing.walkFps > 5, `the walk animates (${playing.walkFps.toFixed(1)} fps)`).toBeTruthy();
});
