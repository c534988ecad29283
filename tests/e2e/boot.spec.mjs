// The page loads with the bundled demo analysed, without console or page errors, shows the
// attribution, and looks right at a desktop and a phone width (screenshots of every stage).
import { test, expect, ready, nextAnalysis, withTestSwitch } from './fixtures.mjs';

test('loads with title', async ({ page, goto }) => {
  const response = await goto('/');
  expect(response.status()).toBe(200);
  const title = await page.title();
  expect(title.includes('Gaitwave'), `title is ${JSON.stringify(title)}`).toBeTruthy();
});

test('demo is analysed on load', async ({ page, goto, shots, baseURL }) => {
  const external = [];
  page.on('request', (r) => {
    if (!r.url().startsWith(baseURL) && !r.url().startsWith('data:')) external.push(r.url());
  });
  await goto('/');
  await ready(page);
  expect(await page.inputValue('#stride-frames')).toBe('24');
  expect(await page.getAttribute('#sum-stride', 'data-stride')).toBe('24');
  expect(await page.textContent('#status')).toMatch(/Analysed 20210201_JONES_WALK_12_1612185743461\.csv/);
  expect(await page.textContent('#sum-stride')).toMatch(/^24 frames/);
  // Every stage chart is drawn, the small multiples too, and the picker lists every signal.
  for (const id of ['raw', 'extension', 'upsampled', 'amplitude', 'phase', 'series']) {
    expect(await page.getAttribute(`#chart-${id}`, 'data-drawn-at'), `chart ${id} drawn`).toBeTruthy();
  }
  expect(await page.locator('#multiples .multiple').count()).toBe(5);
  // 4 legs x (3 angles + x + y), and the neck and head's 2 angles.
  expect(await page.locator('#signal option').count()).toBe(22);
  // The core's warnings are on the page, the error region is not.
  expect((await page.locator('#warnings li').count()) > 0).toBeTruthy();
  expect(await page.isVisible('#error')).toBe(false);
  expect(await page.textContent('#k-error')).toMatch(/RMS error .* max error/);
  // The attribution and licence of the demo.
  const credit = await page.textContent('#attribution');
  expect(credit).toMatch(/NarimanNiknejad\/DLC_Horse/);
  expect(credit).toMatch(/Niknejad, Caro, Bidese-Puhl, Bao, Staiger \(2023\)/);
  expect(credit).toMatch(/CC BY-NC-ND 4\.0/);
  expect(external, 'no request to another host').toStrictEqual([]);
  for (const stage of ['raw', 'extension', 'upsampled', 'spectrum', 'series']) {
    await shots.of(`#stage-${stage}`, `stage-${stage}`);
  }
  await shots.of('.panel.data', 'data-panel');
  await shots.of('.panel.signals', 'signal-picker');
});

test('hover reads out values', async ({ page, goto, shots }) => {
  await goto('/');
  await ready(page);
  const raw = page.locator('#chart-raw');
  const box = await raw.boundingBox();
  await raw.hover({ position: { x: box.width * 0.5, y: box.height * 0.5 } });
  await page.waitForFunction(() => /^frame \d+/.test(document.getElementById('readout-raw').textContent));
  expect(await page.textContent('#readout-raw')).toMatch(/^frame \d+ \([\d.]+ s\): [-\d.]+ deg/);
  const series = page.locator('#chart-series');
  const box5 = await series.boundingBox();
  await series.hover({ position: { x: box5.width * 0.5, y: box5.height * 0.5 } });
  await page.waitForFunction(() => !document.getElementById('readout-series').textContent.includes('Hover'));
  await shots.of('#stage-series', 'hover-series');
  expect(await page.textContent('#readout-series')).not.toMatch(/Hover/);
});

test('phone width', async ({ page, goto, shots }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await goto('/');
  await ready(page);
  const widths = await page.evaluate(() => ({
    client: document.documentElement.clientWidth,
    scroll: document.documentElement.scrollWidth,
  }));
  expect(widths.scroll, 'no sideways scrolling at 390 px').toBe(widths.client);
  // One column: the stage's words above its chart.
  const text = await page.locator('#stage-raw .stage-text').boundingBox();
  const chart = await page.locator('#chart-raw').boundingBox();
  expect(chart.y > text.y + text.height - 1, 'chart below its explanation').toBeTruthy();
  await shots.page('phone-390');
  await shots.of('#stage-raw', 'phone-stage-raw');
  await shots.of('#stage-series', 'phone-stage-series');
});

test('hidpi backing store', async ({ browser, baseURL }) => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 }, deviceScaleFactor: 2 });
  const p2 = await context.newPage();
  const errors = [];
  p2.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await p2.goto(withTestSwitch(`${baseURL}/`));
  await ready(p2);
  const sizes = await p2.evaluate(() => {
    const c = document.getElementById('chart-raw');
    return { w: c.width, css: c.clientWidth, h: c.height, cssH: c.clientHeight };
  });
  await context.close();
  expect(errors).toStrictEqual([]);
  expect(sizes.w).toBe(Math.round(sizes.css * 2));
  expect(sizes.h).toBe(Math.round(sizes.cssH * 2));
});

test('resize redraws', async ({ page, goto }) => {
  await goto('/');
  await ready(page);
  const before = await page.evaluate(() => document.getElementById('chart-raw').width);
  await page.setViewportSize({ width: 900, height: 900 });
  await page.waitForFunction((w) => document.getElementById('chart-raw').width !== w, before);
  await page.waitForFunction(() => {
    const c = document.getElementById('chart-raw');
    return JSON.parse(c.dataset.info).plot.right < c.width;
  });
});

test('every text on the page is in the type scale laid out with the first layout', async ({ page, goto }) => {
  // style.css, header: each new size and weight waits on a font query the first time it is
  // laid out, so index.html's .type-scale lays one letter of each out first. A text in a size
  // or weight the scale lacks would bring that wait back; this keeps the two lists together.
  await goto('/');
  await ready(page);
  // Everything the load shows: its last step (the status and the walk, which counts the
  // analysis), then the footfall diagram drawn after it.
  await nextAnalysis(page, 0);
  await page.waitForSelector('#footfall:not([hidden])');
  const { scale, outside } = await page.evaluate(() => {
    const key = (el) => {
      const s = getComputedStyle(el);
      return `${s.fontSize} ${s.fontWeight} ${s.fontStyle}`;
    };
    const scale = [...document.querySelectorAll('.type-scale > *')].map(key);
    const title = document.querySelector('.masthead h1');
    const outside = new Map();
    for (const el of document.body.querySelectorAll('*')) {
      if (el.closest('.type-scale') || el === title || el.closest('script, style, noscript, svg, canvas')) continue;
      const own = [...el.childNodes].some((n) => n.nodeType === Node.TEXT_NODE && n.textContent.trim());
      const control = el.matches('input:not([type=range]):not([type=checkbox]):not([type=radio]):not([type=file]), select, textarea, button');
      if (!(own || control) || el.getClientRects().length === 0) continue;
      const k = key(el);
      if (!scale.includes(k) && !outside.has(k)) outside.set(k, el.outerHTML.slice(0, 120));
    }
    return { scale, outside: [...outside] };
  });
  expect(scale.length, 'the type scale is on the page').toBeGreaterThan(4);
  expect(outside, `sizes and weights outside the type scale (${scale.join(', ')})`).toStrictEqual([]);
});

test('every chart canvas, its name, read-out and menu entry come from the chart registry', async ({ page, goto }) => {
  // registry.js: the session's charts (charts()) and the pictures drawn outside Session.draw,
  // one table; dom.js names the canvases from it, ui.js builds the export menu from it.
  await goto('/');
  await ready(page);
  const r = await page.evaluate(async () => {
    const { charts } = await import('/pkg/gaitwave.js'); // the page's instance, started
    const { chartTable } = await import('/js/registry.js');
    const t = chartTable(charts());
    const label = (el) => el.getAttribute('aria-label') || '';
    const stages = t.pipeline.map((c) => {
      const canvas = document.getElementById(`chart-${c.name}`);
      return {
        name: c.name,
        inStage: canvas?.closest('[data-stage]')?.dataset.stage === String(c.stage),
        chart: canvas?.dataset.chart,
        titled: label(canvas).startsWith(`${c.title}: `),
        readout: canvas?.getAttribute('aria-describedby') === `readout-${c.name}` && Boolean(document.getElementById(`readout-${c.name}`)),
        drawn: Boolean(canvas?.dataset.drawnAt),
      };
    });
    const titles = t.charts.map((c) => c.title.toLowerCase());
    // Every canvas on the page but the small multiples' and the compared walks' (each named by
    // its button or its caption).
    const unnamed = [...document.querySelectorAll('canvas')]
      .filter((c) => !c.closest('#multiples, #compare-walks'))
      .filter((c) => !titles.some((title) => label(c).toLowerCase().includes(title)))
      .map((c) => c.id || c.outerHTML.slice(0, 80));
    const menu = [...document.querySelectorAll('#export-chart option')].map((o) => [o.value, o.textContent, o.selected]);
    return { stages, unnamed, menu, expected: t.menu.map((o) => [o.chart.name, o.label, o.chosen]), listed: charts().length };
  });
  expect(r.stages.length, 'the stages show every chart charts() lists but the own views').toBe(r.listed - 2);
  for (const s of r.stages) expect(s, s.name).toStrictEqual({ name: s.name, inStage: true, chart: s.name, titled: true, readout: true, drawn: true });
  expect(r.unnamed, 'every chart canvas is named by a title of the registry').toStrictEqual([]);
  expect(r.menu, 'the export menu is the registry\'s').toStrictEqual(r.expected);
});

test('the page\'s colours are the palette\'s: the stylesheet\'s first paint and the variables set at start', async ({ page, goto }) => {
  // palette.js sets a CSS variable per palette colour at start; style.css declares those it
  // uses with the same values for the paint before the module starts. A colour changed in the
  // core's plot/palette.rs and not in style.css fails here.
  await goto('/');
  await ready(page);
  const r = await page.evaluate(async () => {
    const { palette } = await import('/pkg/gaitwave.js'); // the page's instance, started
    const { cssVariable } = await import('/js/palette.js');
    const swatches = palette();
    const root = [...document.styleSheets].flatMap((s) => [...s.cssRules]).filter((rule) => rule.selectorText === ':root');
    const declared = swatches
      .map((s) => [s.name, s.hex, root.map((rule) => rule.style.getPropertyValue(cssVariable(s.name)).trim()).find(Boolean)])
      .filter(([, , css]) => css);
    const live = swatches.filter((s) => document.documentElement.style.getPropertyValue(cssVariable(s.name)) !== s.hex).map((s) => s.name);
    return { declared, live, count: swatches.length };
  });
  expect(r.count).toBeGreaterThan(5);
  expect(r.live, 'every palette colour set on the root at start').toStrictEqual([]);
  expect(r.declared.map(([name]) => name), 'style.css uses the palette').toEqual(expect.arrayContaining(['ink', 'signal', 'model', 'accent', 'background']));
  for (const [name, hex, css] of r.declared) expect(css, `style.css's ${name}`).toBe(hex);
});
