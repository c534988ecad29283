// The charts on the page: each canvas knows what it shows (chart, signal, K) and its last
// ChartInfo, so that hovering reads out the value under the pointer, a resize redraws it, and
// on the raw chart a drag moves or stretches the shaded stride. Drawing and reading out are
// functions view.js passes in (they call the wasm session); nothing here imports wasm.

import { fit, ratioOf } from './canvas.js';
import { cssToData, cssToDataClamped, dataToCss, dragStride, strideHit } from './state.js';
import { hooks } from './testhooks.js';
import { showCrosshair, showReadout } from './ui.js';

const HOVER_HINT = 'Hover the chart to read values.';

/**
 * A chart bound to a canvas. `draw(chart, canvas, signal, k)` returns ChartInfo;
 * `readout(chart, signal, x, k)` returns text. `render(signal, k)` draws and remembers.
 */
export function chartView(canvas, chart, { draw, readout, onError }) {
  const view = {
    canvas,
    chart,
    signal: null,
    k: undefined,
    info: null,
    /**
     * Draws the chart of `signal` (and `k` for the series); returns its ChartInfo. With
     * `keepSize` a canvas drawn before keeps its backing size: checking it reads the layout,
     * which after any DOM change in the frame costs a layout of the whole page, and a redraw
     * of new data in the same place (a K change) cannot have resized it (the watcher in
     * view.js refits and redraws a canvas whose size changes).
     */
    render(signal, k, { keepSize = false } = {}) {
      view.signal = signal;
      view.k = k;
      if (!keepSize || !view.info) fit(canvas);
      view.info = draw(chart, canvas, signal, k);
      hooks.chartDrawn(canvas, view.info, { chart, signal, k });
      return view.info;
    },
    /** Draws again what it showed last (after a resize). */
    redraw() {
      if (view.signal != null) view.render(view.signal, view.k);
    },
  };
  if (readout) {
    const hover = (e) => {
      if (!view.info || view.signal == null) return;
      const ratio = ratioOf(canvas);
      const x = cssToData(view.info, e.offsetX, ratio);
      if (x == null) {
        showCrosshair(canvas, null);
        showReadout(canvas, HOVER_HINT);
        return;
      }
      try {
        showReadout(canvas, readout(chart, view.signal, x, view.k));
        showCrosshair(canvas, e.offsetX);
      } catch (err) {
        onError(err);
      }
    };
    canvas.addEventListener('pointermove', hover);
    // A tap reads out too: nothing is reachable by hover alone.
    canvas.addEventListener('pointerdown', hover);
    canvas.addEventListener('pointerleave', (e) => {
      // A finger leaves at every lift: its read-out stays until the next tap.
      if (e.pointerType === 'touch') return;
      showCrosshair(canvas, null);
      showReadout(canvas, HOVER_HINT);
    });
  }
  return view;
}

/**
 * Stride editing on the raw chart. `getStride()` gives `{ start, length, frames }` of the
 * selected signal now; `onStride({ start, length })` is called as the drag or key moves it.
 */
export function strideEditing(view, { getStride, onStride }) {
  const canvas = view.canvas;
  let drag = null;
  const frameAt = (e) => cssToDataClamped(view.info, e.offsetX, ratioOf(canvas));
  canvas.addEventListener('pointerdown', (e) => {
    if (!view.info || e.button !== 0) return;
    const s = getStride();
    if (!s) return;
    const ratio = ratioOf(canvas);
    let mode = strideHit(view.info, ratio, e.offsetX, s);
    let grabbed = { start: s.start, length: s.length };
    // A finger moves the stride by its handles only: a tap or a scroll beside it is the page's.
    if (mode === 'outside' && e.pointerType !== 'mouse' && e.pointerType !== 'pen') return;
    if (mode === 'outside') {
      // A press beside the stride moves it there, then drags on.
      grabbed = dragStride('body', { start: Math.round(frameAt(e)), length: s.length }, 0, s.frames);
      onStride(grabbed);
      mode = 'body';
    }
    drag = { mode, grabbed, x0: frameAt(e), frames: s.frames, id: e.pointerId };
    canvas.setPointerCapture(e.pointerId);
    canvas.classList.add('dragging');
    e.preventDefault();
  });
  canvas.addEventListener('pointermove', (e) => {
    if (drag && e.pointerId === drag.id) {
      onStride(dragStride(drag.mode, drag.grabbed, frameAt(e) - drag.x0, drag.frames));
      return;
    }
    if (!view.info) return;
    const s = getStride();
    if (!s) return;
    const hit = strideHit(view.info, ratioOf(canvas), e.offsetX, s);
    canvas.style.cursor = hit === 'edge' ? 'ew-resize' : hit === 'body' ? 'grab' : 'pointer';
  });
  const end = (e) => {
    if (drag && e.pointerId === drag.id) {
      drag = null;
      canvas.classList.remove('dragging');
    }
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  canvas.addEventListener('keydown', (e) => {
    if (e.key !== 'ArrowLeft' && e.key !== 'ArrowRight') return;
    const s = getStride();
    if (!s) return;
    e.preventDefault();
    const d = e.key === 'ArrowRight' ? 1 : -1;
    onStride(dragStride(e.shiftKey ? 'edge' : 'body', s, d, s.frames));
  });
  return {
    /** The CSS px of the stride's start on the chart (tests and the page's hints use it). */
    startCss: () => {
      const s = getStride();
      return s && view.info ? dataToCss(view.info, s.start, ratioOf(canvas)) : null;
    },
  };
}
