// The build-up (docs/studio.md, "The build-up"): at the page's first start (the demo, no link,
// no kept work) the studio opens at H = START_H, the grey signal and the gap to the blue sum in
// view, and steps H up on its own, one stride harmonic a second, to REST_H, where it rests; the
// walk follows each step. Any touch of a control (a pointer pressed, a key, a slider or field
// changed, a file dropped, a link pasted) stops it where it is; the "Play the build-up" button
// plays it again from START_H. With `prefers-reduced-motion: reduce` the page shows the first
// step and waits for the button.
//
// It moves the studio's own slider as a person would (its value and an `input` event, a
// `change` event when it rests), so the controller's one path for H (controls.js, handlers.js)
// does the work; it holds no state of the controller's.

import { hooks } from './testhooks.js';

/** The H the studio opens at, the H it rests at, and the time between two steps. */
export const START_H = 1;
export const REST_H = 8;
export const STEP_MS = 1000;

/** The events that say a person touched the page's controls. */
const TOUCHES = ['pointerdown', 'keydown', 'input', 'change', 'drop', 'wheel'];

/**
 * The build-up over the studio's slider (`slider`), its button (`button`) and the line beside
 * it (`line`). Returns `{ play(), stop(), showFirst(), state }`: `play` steps up from START_H,
 * `showFirst` only puts START_H on screen (reduced motion, or a start the page should not
 * animate), `stop` stops it.
 */
export function buildUp({ slider, button, line }) {
  let timer = 0;
  let h = START_H;
  let own = false; // the build-up's own events are not a touch
  let state = 'idle';
  const reduced = () => matchMedia('(prefers-reduced-motion: reduce)').matches;

  function show(next) {
    state = next;
    hooks.set('buildup', next);
    button.setAttribute('aria-pressed', String(next === 'playing'));
    line.textContent =
      next === 'playing'
        ? `A harmonic a second: H = ${h} of ${REST_H}; any touch stops it.`
        : next === 'resting'
          ? `H = ${REST_H}: eight harmonics already follow the signal closely.`
          : next === 'still'
            ? 'H = 1: one cosine around the grey signal. Play to add more.'
            : '';
  }

  /** Moves the slider to `value` and tells the page (`type`: 'input', or 'change' at the end). */
  function move(value, type = 'input') {
    own = true;
    try {
      slider.value = String(value);
      slider.dispatchEvent(new Event(type, { bubbles: true }));
    } finally {
      own = false;
    }
  }

  function step() {
    timer = 0;
    const top = Math.min(REST_H, Number(slider.max) || REST_H);
    if (h >= top) {
      move(h, 'change');
      show('resting');
      return;
    }
    h += 1;
    move(h);
    show('playing');
    timer = setTimeout(step, STEP_MS);
  }

  /**
   * Stops where it is; the address and the kept work take that H (a `change`), unless `quiet`:
   * a new input (a file, a drop, a link) is coming, whose own keeping must not wait behind it.
   */
  function stop(quiet = false) {
    if (state !== 'playing') return;
    clearTimeout(timer);
    timer = 0;
    if (!quiet) move(slider.value, 'change');
    show('stopped');
  }

  // The button's own press stops a build-up under way; its click plays it again.
  const touched = (e) => {
    if (own || state !== 'playing') return;
    stop(e.type === 'drop' || e.type === 'hashchange' || (e.target && e.target.type === 'file'));
  };
  for (const type of TOUCHES) document.addEventListener(type, touched, { capture: true, passive: true });
  addEventListener('hashchange', touched);

  button.addEventListener('click', () => {
    clearTimeout(timer);
    h = START_H;
    move(h);
    show('playing');
    timer = setTimeout(step, STEP_MS);
  });

  return {
    /** Starts the build-up from START_H, or (reduced motion) only shows START_H. */
    play() {
      if (reduced()) {
        this.showFirst();
        return;
      }
      h = START_H;
      if (Number(slider.value) !== h) move(h);
      show('playing');
      clearTimeout(timer);
      timer = setTimeout(step, STEP_MS);
    },
    /** START_H on screen, nothing moving. */
    showFirst() {
      h = START_H;
      if (Number(slider.value) !== h) move(h);
      show('still');
    },
    stop,
    get state() {
      return state;
    },
  };
}
