// HiDPI canvases: the backing store follows the CSS size times devicePixelRatio, and a
// ResizeObserver reports the canvases whose backing store changed, once per animation frame.

/** Backing pixels per CSS pixel of a canvas, as it is now. */
export function ratioOf(canvas) {
  const w = canvas.clientWidth;
  return w > 0 ? canvas.width / w : 1;
}

/**
 * Sizes a canvas's backing store to its CSS content box times devicePixelRatio. Returns true
 * when it changed (the canvas is then blank and must be drawn again).
 */
export function fit(canvas, size = null) {
  const dpr = window.devicePixelRatio || 1;
  const cssW = size ? size.width : canvas.clientWidth;
  const cssH = size ? size.height : canvas.clientHeight;
  const w = Math.max(1, Math.round(cssW * dpr));
  const h = Math.max(1, Math.round(cssH * dpr));
  if (canvas.width === w && canvas.height === h) return false;
  canvas.width = w;
  canvas.height = h;
  return true;
}

/**
 * Watches canvases; calls `onResized(canvases)` with those whose backing store changed, at
 * most once per frame. Returns `{ observe(canvas), unobserve(canvas) }`. A change of
 * devicePixelRatio (browser zoom, moving the window to another screen) refits every canvas.
 */
export function watch(onResized) {
  const pending = new Set();
  let scheduled = false;
  const flush = () => {
    scheduled = false;
    const changed = [...pending].filter((c) => c.isConnected && fit(c));
    pending.clear();
    if (changed.length > 0) onResized(changed);
  };
  const schedule = () => {
    if (!scheduled) {
      scheduled = true;
      requestAnimationFrame(flush);
    }
  };
  const watched = new Set();
  const observer = new ResizeObserver((entries) => {
    for (const e of entries) pending.add(e.target);
    schedule();
  });
  const onDprChange = () => {
    for (const c of watched) pending.add(c);
    schedule();
    listenDpr();
  };
  const listenDpr = () => {
    const mq = matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
    mq.addEventListener('change', onDprChange, { once: true });
  };
  listenDpr();
  return {
    observe(canvas) {
      watched.add(canvas);
      observer.observe(canvas);
    },
    unobserve(canvas) {
      watched.delete(canvas);
      observer.unobserve(canvas);
    },
  };
}
