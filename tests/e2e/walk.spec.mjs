// The walk (issue 4): both views animate the demo and an uploaded clip, pause stops them,
// dragging the 3-D view changes it, the K slider changes the walk; the frame rate, one frame's
// own work (User Timing, `gaitwave:walk-frame`) and the animation frames' cadence with the walk
// playing and paused are measured and printed, never asserted.
import assert from 'node:assert/strict';
import { loadavg } from 'node:os';

const ready = (page) => page.waitForSelector('html[data-ready="true"]', { timeout: 30000 });
const pixels = (page, id) => page.evaluate((i) => document.getElementById(i).toDataURL(), id);
const frames = (page) => page.evaluate(() => Number(document.documentElement.dataset.walkFrames || 0));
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

export async function t1_views_animate_while_playing_and_stop_when_paused(ctx) {
  const { page } = ctx;
  await ctx.goto('/');
  await ready(page);
  await page.locator('#walk').scrollIntoViewIfNeeded();
  await waitFrames(page, 3);
  const side1 = await pixels(page, 'walk-side');
  const persp1 = await pixels(page, 'walk-3d');
  await waitFrames(page, 5);
  assert.notEqual(await pixels(page, 'walk-side'), side1, 'the side view moves while playing');
  assert.notEqual(await pixels(page, 'walk-3d'), persp1, 'the 3-D view moves while playing');
  assert.match(await page.textContent('#walk-phase'), /of the stride/);
  await ctx.screenshotOf('#walk', 'walk-playing');
  await page.click('#walk-play');
  assert.equal(await page.getAttribute('#walk-play', 'aria-pressed'), 'false');
  await page.waitForTimeout(100);
  const pausedSide = await pixels(page, 'walk-side');
  const pausedCount = await frames(page);
  await page.waitForTimeout(400);
  assert.equal(await frames(page), pausedCount, 'no frame drawn while paused');
  assert.equal(await pixels(page, 'walk-side'), pausedSide, 'the side view holds still while paused');
  // Scrubbing while paused shows another instant.
  await drawnAfter(page, () => page.locator('#walk-time').fill('1.3'));
  assert.notEqual(await pixels(page, 'walk-side'), pausedSide);
  assert.match(await page.textContent('#walk-time-value'), /^1\.30 s$/);
}

export async function t2_dragging_and_keys_orbit_the_3d_view(ctx) {
  const { page } = ctx;
  await ctx.goto('/');
  await ready(page);
  await page.click('#walk-play'); // pause, so only the camera changes the picture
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
  assert.notEqual(dragged, before, 'dragging orbits the camera');
  await ctx.screenshotOf('#walk-3d', 'walk-3d-orbited');
  await canvas.focus();
  await drawnAfter(page, () => page.keyboard.press('ArrowLeft'));
  assert.notEqual(await pixels(page, 'walk-3d'), dragged, 'arrow keys orbit');
  await drawnAfter(page, () => page.click('#walk-reset'));
  assert.equal(await pixels(page, 'walk-3d'), before, 'reset puts the camera back');
}

export async function t3_k_slider_changes_the_walk(ctx) {
  const { page } = ctx;
  await ctx.goto('/');
  await ready(page);
  await page.click('#walk-play');
  await page.waitForTimeout(100);
  await drawnAfter(page, () => page.locator('#walk-time').fill('0.7'));
  const full = await pixels(page, 'walk-side');
  await drawnAfter(page, () => page.locator('#k-slider').fill('5'));
  assert.notEqual(await pixels(page, 'walk-side'), full, '1 harmonic walks differently from 50');
  await ctx.screenshotOf('#walk-side', 'walk-side-k5');
  // The thesis's half-stride twins change the right legs.
  await drawnAfter(page, () => page.locator('#k-slider').fill('250'));
  const measured = await pixels(page, 'walk-side');
  await drawnAfter(page, () => page.check('#walk-twins'));
  assert.notEqual(await pixels(page, 'walk-side'), measured, 'twins differ from the measured right legs');
}

export async function t4_uploaded_clip_walks(ctx) {
  const { page } = ctx;
  await ctx.goto('/');
  await ready(page);
  const analyses = await page.evaluate(() => document.documentElement.dataset.analyses);
  await page.fill('#fps', '15');
  await page.setInputFiles('#file-input', ctx.data('niknejad-dlc-horse/20210201_rico_walk_0_1612214095930.csv'));
  await page.waitForFunction((n) => document.documentElement.dataset.analyses !== n, analyses);
  assert.match(await page.textContent('#walk-info'), /Rig: front-left/);
  await waitFrames(page, 3);
  const a = await pixels(page, 'walk-side');
  await waitFrames(page, 5);
  assert.notEqual(await pixels(page, 'walk-side'), a);
  await ctx.screenshotOf('#walk', 'walk-rico');
}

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

export async function t5_frame_rate(ctx) {
  const { page } = ctx;
  await ctx.goto('/');
  await ready(page);
  await page.locator('#walk').scrollIntoViewIfNeeded();
  await waitFrames(page, 10);
  const load = () => loadavg()[0].toFixed(2);
  const playing = await sample(page, 3000);
  const loadPlaying = load();
  await page.click('#walk-play');
  assert.equal(await page.getAttribute('#walk-play', 'aria-pressed'), 'false');
  await page.waitForTimeout(100);
  const paused = await sample(page, 3000);
  const loadPaused = load();
  assert.ok(playing.work.length > 10, `walk frames measured (${playing.work.length})`);
  assert.equal(paused.work.length, 0, 'no walk frame while paused');
  console.log(
    `walk (load ${loadPlaying}): one frame's work (gaitwave:walk-frame: poses + both views) p5 / median / p95 ` +
      `${spread(playing.work)} over ${playing.work.length} frames`,
  );
  console.log(
    `walk (load ${loadPlaying}): ${playing.walkFps.toFixed(1)} frames per second drawn; ` +
      `rAF interval p5 / median / p95 ${spread(playing.intervals)} (${playing.rafFps.toFixed(1)} callbacks/s)`,
  );
  console.log(
    `walk paused (load ${loadPaused}): rAF interval p5 / median / p95 ${spread(paused.intervals)} ` +
      `(${paused.rafFps.toFixed(1)} callbacks/s; headless Chromium's own cadence)`,
  );
  assert.ok(playing.walkFps > 5, `the walk animates (${playing.walkFps.toFixed(1)} fps)`);
}
