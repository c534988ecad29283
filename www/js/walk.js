// The walking rig: the requestAnimationFrame loop, play / pause / speed / scrub, the 2-D side
// view and the orbiting 3-D view. The Walker (from the session) computes and draws each pose;
// this module only chooses the time and the camera.

import { fit, watch } from './canvas.js';
import { hooks } from './testhooks.js';
import { timed } from './timing.js';

/** Seconds shown on the scrub bar: the clip, or at least four strides. */
function spanOf(walker) {
  return Math.max(walker.clipS, 4 * walker.strideS);
}

/**
 * Wires the walk section. `dom` holds the section's elements (see ui.lookup); `onError` shows
 * a message; `onFrame(t)`, when given, hears each instant drawn (the studio's phasors and time
 * cursors). Returns `{ setWalker, setComponents, edit, seek }`.
 */
export function walkView(dom, { onError, onFrame = null }) {
  let walker = null;
  let playing = !matchMedia('(prefers-reduced-motion: reduce)').matches;
  let speed = 1;
  let t = 0;
  let last = 0;
  let frame = 0;

  // The look: solids with the feet planted, or the sticks that show the model's own angles.
  const sticks = dom.section.querySelector('#walk-sticks');
  const showLook = () => {
    if (walker && sticks) walker.setSticks(sticks.checked);
  };

  const options = () => ({
    moving: dom.moving.checked,
    trails: dom.trails.checked,
    measured: dom.measured.checked,
  });

  function draw() {
    if (!walker) return;
    const o = options();
    try {
      // One frame's own work (poses and both views), for DevTools and the browser tests.
      timed('gaitwave:walk-frame', () => {
        walker.drawSide(dom.side, t, o.moving, o.trails, o.measured);
        walker.draw3d(dom.persp, t);
      });
    } catch (err) {
      playing = false;
      showPlaying();
      onError(err);
      return;
    }
    hooks.count('walkFrames');
    if (onFrame) onFrame(t);
    const stride = walker.strideS;
    const phase = stride > 0 ? (((t / stride) % 1) + 1) % 1 : 0;
    dom.timeValue.textContent = `${t.toFixed(2)} s`;
    dom.phase.textContent = `t = ${t.toFixed(2)} s, ${phase.toFixed(2)} of the stride (${stride.toFixed(2)} s)`;
    dom.time.value = String(t);
  }

  function tick(now) {
    frame = 0;
    if (!walker) return;
    if (playing) {
      const dt = last ? Math.min(0.1, (now - last) / 1000) : 0;
      t = (t + dt * speed) % spanOf(walker);
    }
    last = now;
    draw();
    if (playing) frame = requestAnimationFrame(tick);
  }

  function schedule() {
    if (!frame) frame = requestAnimationFrame(tick);
  }

  function showPlaying() {
    dom.play.textContent = playing ? 'Pause' : 'Play';
    dom.play.setAttribute('aria-pressed', String(playing));
  }

  dom.play.addEventListener('click', () => {
    playing = !playing;
    last = 0;
    showPlaying();
    schedule();
  });
  dom.speed.addEventListener('input', () => {
    speed = Number(dom.speed.value) || 1;
    dom.speedValue.textContent = `${speed.toFixed(1)}×`;
  });
  dom.time.addEventListener('input', () => {
    t = Number(dom.time.value) || 0;
    schedule();
  });
  for (const box of [dom.moving, dom.trails, dom.measured]) box.addEventListener('change', schedule);
  if (sticks) {
    sticks.addEventListener('change', () => {
      showLook();
      schedule();
    });
  }
  dom.twins.addEventListener('change', () => {
    if (walker) walker.setUseTwins(dom.twins.checked);
    schedule();
  });

  // The 3-D view: drag or arrow keys orbit, the wheel or + / - zoom.
  let dragFrom = null;
  dom.persp.addEventListener('pointerdown', (e) => {
    dragFrom = { x: e.clientX, y: e.clientY };
    dom.persp.setPointerCapture(e.pointerId);
  });
  dom.persp.addEventListener('pointermove', (e) => {
    if (!dragFrom || !walker) return;
    walker.orbit(-(e.clientX - dragFrom.x) * 0.5, (e.clientY - dragFrom.y) * 0.4);
    dragFrom = { x: e.clientX, y: e.clientY };
    schedule();
  });
  const endDrag = () => {
    dragFrom = null;
  };
  dom.persp.addEventListener('pointerup', endDrag);
  dom.persp.addEventListener('pointercancel', endDrag);
  dom.persp.addEventListener(
    'wheel',
    (e) => {
      if (!walker) return;
      e.preventDefault();
      walker.zoom(e.deltaY > 0 ? 1.1 : 1 / 1.1);
      schedule();
    },
    { passive: false },
  );
  dom.persp.addEventListener('keydown', (e) => {
    if (!walker) return;
    const moves = {
      ArrowLeft: [5, 0],
      ArrowRight: [-5, 0],
      ArrowUp: [0, 5],
      ArrowDown: [0, -5],
    };
    if (moves[e.key]) walker.orbit(...moves[e.key]);
    else if (e.key === '+' || e.key === '=') walker.zoom(1 / 1.1);
    else if (e.key === '-') walker.zoom(1.1);
    else return;
    e.preventDefault();
    schedule();
  });
  dom.reset.addEventListener('click', () => {
    if (walker) walker.resetCamera();
    schedule();
  });

  const sizes = watch(() => schedule());
  for (const c of [dom.side, dom.persp]) {
    fit(c);
    sizes.observe(c);
  }
  showPlaying();

  return {
    /** Plays a new walker (the old one is freed); `null` hides the section's views. */
    setWalker(next, info) {
      if (walker) walker.free();
      walker = next;
      dom.section.hidden = !walker;
      if (!walker) return;
      dom.time.max = String(spanOf(walker));
      t = Math.min(t, spanOf(walker));
      dom.twins.disabled = !walker.canUseTwins;
      if (walker.canUseTwins) walker.setUseTwins(dom.twins.checked);
      else dom.twins.checked = true;
      showLook();
      dom.info.textContent = info || '';
      for (const c of [dom.side, dom.persp]) fit(c);
      last = 0;
      schedule();
    },
    /** Runs `change(walker)` (the studio's edits) and draws the result at once. */
    edit(change) {
      if (!walker) return;
      change(walker);
      draw();
    },
    /** The walk at `t` seconds (the studio's scrubbing); it plays on from there if playing. */
    seek(time) {
      if (!walker || !Number.isFinite(time)) return;
      const span = spanOf(walker);
      t = ((time % span) + span) % span;
      last = 0;
      draw();
    },
    /** Plays the model with its first K components. */
    setComponents(k) {
      if (!walker) return;
      walker.setComponents(k);
      // Drawn now, not at the next frame: a slider's step is already handled in a frame.
      draw();
    },
  };
}
