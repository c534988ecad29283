// The gait controls beside the settings: the stride model (one stride or the mean of the
// cycles), the frame-rate prompt for a file without a time column (its rate assumed until the
// user confirms it), and a stride control inside the error message where no stride could be
// proposed (also for a file waiting for its joint map). A message is brought into view where
// the user is looking. Its elements are index.html's `#stride-model`, `#fps-prompt*` and
// `#error-stride*`.

import { $ } from './dom.js';

/** Messages of the core that a stride set by hand answers. */
const NO_STRIDE = /^(?:.*: )?(no clear stride|no stride found)/;

/** True when `text` (an error message) says that no stride could be proposed. */
export function wantsStride(text) {
  return NO_STRIDE.test(text);
}

function elements() {
  return {
    strideModel: $('stride-model'),
    fpsPrompt: $('fps-prompt'),
    fpsPromptText: $('fps-prompt-text'),
    fpsConfirm: $('fps-confirm'),
    errorStride: $('error-stride'),
    errorStrideFrames: $('error-stride-frames'),
    errorStrideApply: $('error-stride-apply'),
  };
}

/**
 * The prompts over `dom` (dom.js), calling `on.setting(key, value, label)` for the stride
 * model and `on.fps(value)` when the frame rate is confirmed. `failed(text, retry)` offers the
 * stride control when `text` asks for one (`retry(strideFrames)` analyses again with it);
 * `installed(result, { fresh, upload })` shows the stride model and, for a new upload without
 * a time column, the frame-rate prompt; `assumed()` is true while that rate is unconfirmed.
 */
export function gaitPrompts(dom, on) {
  const el = elements();
  let retry = null;
  let assumed = false;

  el.strideModel.addEventListener('change', async () => {
    const value = el.strideModel.value;
    if (!(await on.setting('strideModel', value, 'Stride model'))) el.strideModel.value = value === 'mean' ? 'one' : 'mean';
  });
  const confirmFps = async () => {
    const v = Number(dom.fps.value);
    if (!(Number.isFinite(v) && v > 0)) return;
    assumed = false;
    el.fpsPrompt.hidden = true;
    dom.fps.removeAttribute('data-assumed');
    await on.fps(v);
  };
  el.fpsConfirm.addEventListener('click', confirmFps);
  // Typing a rate into the field confirms it too.
  dom.fps.addEventListener('change', () => {
    if (assumed) {
      assumed = false;
      el.fpsPrompt.hidden = true;
      dom.fps.removeAttribute('data-assumed');
    }
  });
  const applyStride = () => {
    const v = Number(el.errorStrideFrames.value);
    if (!(Number.isInteger(v) && v >= 2) || !retry) {
      el.errorStrideFrames.setAttribute('aria-invalid', 'true');
      return;
    }
    el.errorStrideFrames.removeAttribute('aria-invalid');
    retry(v);
  };
  el.errorStrideApply.addEventListener('click', applyStride);
  el.errorStrideFrames.addEventListener('keydown', (e) => {
    if (e.key === 'Enter') {
      e.preventDefault();
      applyStride();
    }
  });

  /** Brings the error region into view when it is off-screen (the user acted elsewhere). */
  function reveal() {
    const r = dom.error.getBoundingClientRect();
    if (r.top < 0 || r.bottom > window.innerHeight) dom.error.scrollIntoView({ block: 'center' });
  }

  return {
    failed(text, again) {
      const offer = wantsStride(text) && Boolean(again);
      retry = offer ? again : null;
      el.errorStride.hidden = !offer;
      if (offer) {
        const lag = /at (\d+) frames/.exec(text);
        if (lag && !el.errorStrideFrames.value) el.errorStrideFrames.value = lag[1];
      }
      reveal();
      if (offer) el.errorStrideFrames.focus({ preventScroll: true });
    },
    cleared() {
      retry = null;
      el.errorStride.hidden = true;
      el.errorStrideFrames.value = '';
    },
    installed(result, { fresh, upload, settings }) {
      el.strideModel.value = settings.strideModel || 'one';
      if (fresh) {
        assumed = Boolean(upload) && result.hasTimeColumn === false;
        el.fpsPrompt.hidden = !assumed;
        if (assumed) {
          dom.fps.setAttribute('data-assumed', 'true');
          el.fpsPromptText.textContent = `This file has no time column: ${result.fps} fps is assumed, and every time in seconds and every speed depends on it. Give the camera's frame rate, or confirm this one.`;
        } else {
          dom.fps.removeAttribute('data-assumed');
        }
      }
      if (assumed) dom.sumFrames.textContent += ' (frame rate assumed: confirm it above)';
    },
    assumed: () => assumed,
  };
}
