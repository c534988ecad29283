// The test hooks, behind one switch: on only when the page's address has a `test` query
// parameter (`/?test`, `/?test#m=...`); without it every call here does nothing. The browser
// tests (tests/e2e) read what they write:
//   <html data-ready>            "true" once the page has started (a link, the kept work or the demo)
//   <html data-analyses>         counts the analyses shown; data-mode: file, big or model
//   <html data-walk-frames>      counts the walk's frames
//   <html data-kept>             whether the work was kept for the next visit
//   <html data-busy>             set while the analysis worker works
//   <html data-link-length>      the characters of the model in the last shared link
//   <html data-longest-task>     the longest main-thread task so far (ms, 'longtask' entries)
//   <html data-big-ms>, data-big-worker-ms, data-big-longest-task: a large file's timings
//   <dd id="sum-stride" data-stride>  the stride's frames, as the summary says them
//   <canvas data-info>           a chart's ChartInfo (plot and x range), data-drawn-at, and a
//                                `chartdrawn` event when it is drawn.
//   <input id="h-slider" data-harmonics>  the H the studio shows; its canvases carry data-drawn-at
//   <canvas id="compare-chart" data-aligned>  the compare curves drawn (compare.js): the signal,
//                                its unit and tick labels, and per animal its reference leg,
//                                strikes (file frames), cycles and mean and SD over the stride
// The page's User Timing measures (timing.js) are not hooks: they are on for DevTools too.

const on = new URLSearchParams(location.search).has('test');
const root = document.documentElement;

// The longest main-thread task (PerformanceObserver 'longtask'), for the large-file path.
let longest = 0;
if (on) {
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) longest = Math.max(longest, e.duration);
      root.dataset.longestTask = longest.toFixed(0);
    }).observe({ type: 'longtask' });
  } catch {
    // no long-task timing in this browser
  }
}

/** The hooks the page calls; each is a no-op without `?test`. */
export const hooks = {
  /** Writes `<html data-<key>>` (or the attribute of element `el`); `null` removes it. */
  set(key, value, el = root) {
    if (!on) return;
    if (value == null) delete el.dataset[key];
    else el.dataset[key] = String(value);
  },
  /** Adds one to the counter `<html data-<key>>`. */
  count(key) {
    if (on) root.dataset[key] = String(Number(root.dataset[key] || 0) + 1);
  },
  /** A chart was drawn on `canvas` (its ChartInfo `info`; `detail` is `{ chart, signal, k }`). */
  chartDrawn(canvas, info, detail) {
    if (!on) return;
    canvas.dataset.info = JSON.stringify({ plot: info.plot, xRange: info.xRange });
    canvas.dataset.drawnAt = String(performance.now());
    canvas.dispatchEvent(new CustomEvent('chartdrawn', { detail }));
  },
  /** Forgets the longest task seen so far (a large file's work starts). */
  resetLongestTask() {
    longest = 0;
  },
  /** A large file is on screen: the time since `startedAt`, the worker's `workerMs`, the longest task. */
  analysedInWorker(startedAt, workerMs) {
    hooks.set('bigMs', (performance.now() - startedAt).toFixed(0));
    hooks.set('bigWorkerMs', workerMs.toFixed(0));
    hooks.set('bigLongestTask', longest.toFixed(0));
  },
};
