// User Timing for the page's own work: a span of synchronous work becomes one
// `performance.measure` under a fixed `gaitwave:...` name, which DevTools' performance panel
// shows and a test collects with a PerformanceObserver. It times the work itself, not the
// wait for the next frame around it; nothing is logged.

/**
 * Measures kept per name before that name's entries are cleared: the timeline buffer of
 * User Timing has no limit, and the walk adds one entry a frame (an hour of play would hold
 * 216,000). A PerformanceObserver still sees every entry.
 */
const KEEP_PER_NAME = 1000;

const counts = new Map();

/** Runs `work()` and records its duration as a measure named `name`; returns what it returns. */
export function timed(name, work) {
  const start = performance.now();
  try {
    return work();
  } finally {
    performance.measure(name, { start, end: performance.now() });
    const n = (counts.get(name) || 0) + 1;
    if (n >= KEEP_PER_NAME) {
      performance.clearMeasures(name);
      counts.set(name, 0);
    } else {
      counts.set(name, n);
    }
  }
}

/**
 * Resolves in a later task, so that the browser can paint and handle input in between: a page
 * load draws in steps of one task each, none of them long (docs/build.md, "Page load").
 * `scheduler.yield()` where there is one (it keeps this page's place ahead of other pages'
 * tasks), else a zero timeout.
 */
export function nextTask() {
  if (globalThis.scheduler && typeof globalThis.scheduler.yield === 'function') return globalThis.scheduler.yield();
  return new Promise((ok) => setTimeout(ok, 0));
}

/**
 * Lays the page out in a task of its own, then resolves in the next one: work that reads the
 * layout (a chart sizing its canvas) then finds it done instead of paying for it. The first
 * layout of new words is slow (each new font size asks the browser for its font settings), so
 * it is worth a task apart; waiting for a frame instead could wait long on a busy machine.
 */
export async function laidOut() {
  await nextTask();
  void document.documentElement.getBoundingClientRect();
  await nextTask();
}
