// The page loads with the bundled demo analysed, without console or page errors, shows the
// attribution, and looks right at a desktop and a phone width (screenshots of every stage).
import assert from 'node:assert/strict';

const ready = (page) => page.waitForSelector('html[data-ready="true"]', { timeout: 30000 });

export async function t1_loads_with_title(ctx) {
  const response = await ctx.goto('/');
  assert.equal(response.status(), 200);
  const title = await ctx.page.title();
  assert.ok(title.includes('Gaitwave'), `title is ${JSON.stringify(title)}`);
}

export async function t2_demo_is_analysed_on_load(ctx) {
  const { page } = ctx;
  const external = [];
  page.on('request', (r) => {
    if (!r.url().startsWith(ctx.baseURL) && !r.url().startsWith('data:')) external.push(r.url());
  });
  await ctx.goto('/');
  await ready(page);
  assert.equal(await page.inputValue('#stride-frames'), '24');
  assert.equal(await page.getAttribute('#sum-stride', 'data-stride'), '24');
  assert.match(await page.textContent('#status'), /Analysed 20210201_JONES_WALK_12_1612185743461\.csv/);
  assert.match(await page.textContent('#sum-stride'), /^24 frames/);
  // Every stage chart is drawn, the small multiples too, and the picker lists every signal.
  for (const id of ['raw', 'extension', 'upsampled', 'amplitude', 'phase', 'series']) {
    assert.ok(await page.getAttribute(`#chart-${id}`, 'data-drawn-at'), `chart ${id} drawn`);
  }
  assert.equal(await page.locator('#multiples .multiple').count(), 5);
  assert.equal(await page.locator('#signal option').count(), 20);
  // The core's warnings are on the page, the error region is not.
  assert.ok((await page.locator('#warnings li').count()) > 0);
  assert.equal(await page.isVisible('#error'), false);
  assert.match(await page.textContent('#k-error'), /RMS error .* max error/);
  // The attribution and licence of the demo.
  const credit = await page.textContent('#attribution');
  assert.match(credit, /NarimanNiknejad\/DLC_Horse/);
  assert.match(credit, /Niknejad, Caro, Bidese-Puhl, Bao, Staiger \(2023\)/);
  assert.match(credit, /CC BY-NC-ND 4\.0/);
  assert.deepEqual(external, [], 'no request to another host');
  for (const stage of ['raw', 'extension', 'upsampled', 'spectrum', 'series']) {
    await ctx.screenshotOf(`#stage-${stage}`, `stage-${stage}`);
  }
  await ctx.screenshotOf('.panel.data', 'data-panel');
  await ctx.screenshotOf('.panel.signals', 'signal-picker');
}

export async function t3_hover_reads_out_values(ctx) {
  const { page } = ctx;
  await ctx.goto('/');
  await ready(page);
  const raw = page.locator('#chart-raw');
  const box = await raw.boundingBox();
  await raw.hover({ position: { x: box.width * 0.5, y: box.height * 0.5 } });
  await page.waitForFunction(() => /^frame \d+/.test(document.getElementById('readout-raw').textContent));
  assert.match(await page.textContent('#readout-raw'), /^frame \d+ \([\d.]+ s\): [-\d.]+ deg/);
  const series = page.locator('#chart-series');
  const box5 = await series.boundingBox();
  await series.hover({ position: { x: box5.width * 0.5, y: box5.height * 0.5 } });
  await page.waitForFunction(() => !document.getElementById('readout-series').textContent.includes('Hover'));
  await ctx.screenshotOf('#stage-series', 'hover-series');
  assert.doesNotMatch(await page.textContent('#readout-series'), /Hover/);
}

export async function t4_phone_width(ctx) {
  const { page } = ctx;
  await page.setViewportSize({ width: 390, height: 844 });
  await ctx.goto('/');
  await ready(page);
  const widths = await page.evaluate(() => ({
    client: document.documentElement.clientWidth,
    scroll: document.documentElement.scrollWidth,
  }));
  assert.equal(widths.scroll, widths.client, 'no sideways scrolling at 390 px');
  // One column: the stage's words above its chart.
  const text = await page.locator('#stage-raw .stage-text').boundingBox();
  const chart = await page.locator('#chart-raw').boundingBox();
  assert.ok(chart.y > text.y + text.height - 1, 'chart below its explanation');
  await ctx.screenshot('phone-390');
  await ctx.screenshotOf('#stage-raw', 'phone-stage-raw');
  await ctx.screenshotOf('#stage-series', 'phone-stage-series');
}

export async function t5_hidpi_backing_store(ctx) {
  const { page } = ctx;
  const context = await ctx.context.browser().newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 2 });
  const p2 = await context.newPage();
  const errors = [];
  p2.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await p2.goto(ctx.baseURL + '/?test');
  await ready(p2);
  const sizes = await p2.evaluate(() => {
    const c = document.getElementById('chart-raw');
    return { w: c.width, css: c.clientWidth, h: c.height, cssH: c.clientHeight };
  });
  await context.close();
  assert.deepEqual(errors, []);
  assert.equal(sizes.w, Math.round(sizes.css * 2));
  assert.equal(sizes.h, Math.round(sizes.cssH * 2));
}

export async function t6_resize_redraws(ctx) {
  const { page } = ctx;
  await ctx.goto('/');
  await ready(page);
  const before = await page.evaluate(() => document.getElementById('chart-raw').width);
  await page.setViewportSize({ width: 900, height: 900 });
  await page.waitForFunction((w) => document.getElementById('chart-raw').width !== w, before);
  await page.waitForFunction(() => {
    const c = document.getElementById('chart-raw');
    return JSON.parse(c.dataset.info).plot.right < c.width;
  });
}
