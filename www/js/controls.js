// The controls' events turned into calls of the controller's handlers: files in (picker, drop,
// demo, model JSON), the settings, the individual, the joint map, the signal (picker and small
// multiples), the stride (its fields, and a drag or arrow keys on stage 1's chart), K, undo and
// redo (buttons and keys), share and exports, and a link pasted into the address. A drag's or
// a slider's changes come faster than frames: only the latest of each frame is passed on.
// (The walk's own controls are walk.js's, the joint map editor's rows jointmap.js's.)

import { strideEditing } from './charts.js';
import { wireDrop, wirePicker } from './files.js';
import * as jointmap from './jointmap.js';
import { clampInt } from './state.js';
import * as ui from './ui.js';

/** `fn` called at most once per animation frame, with the arguments of the latest call. */
function perFrame(fn) {
  let frame = 0;
  let latest = [];
  return (...args) => {
    latest = args;
    if (!frame) {
      frame = requestAnimationFrame(() => {
        frame = 0;
        fn(...latest);
      });
    }
  };
}

/**
 * Wires the controls of `dom` (dom.js) to `on`, the handlers: each named after its control,
 * the settings' returning a promise of true when the new value was analysed. `stride` is the
 * first stage's chart view (view.js); `on.stride()` gives the stride on screen `{ start,
 * length, frames }`.
 */
export function wire(dom, stride, on) {
  wirePicker(dom.fileInput, on.file);
  wireDrop(dom.drop, on.file);
  dom.demoButton.addEventListener('click', on.demo);
  dom.modelInput.addEventListener('change', () => {
    const file = dom.modelInput.files && dom.modelInput.files[0];
    dom.modelInput.value = '';
    if (file) on.modelFile(file);
  });
  dom.errorDismiss.addEventListener('click', () => ui.clearError(dom));
  dom.settings.addEventListener('submit', (e) => e.preventDefault());

  for (const [input, key, label] of [
    [dom.fps, 'fps', 'Frame rate (fps)'],
    [dom.cutoff, 'likelihoodCutoff', 'Likelihood cut-off'],
    [dom.repeats, 'repeats', 'Repeats'],
    [dom.despike, 'despikeDeg', 'Glitch threshold'],
  ]) {
    input.addEventListener('change', async () => {
      const v = ui.numberOf(input);
      if (v == null) {
        ui.markInvalid(input, true);
        ui.showError(dom, `${label}: enter a number`);
        return;
      }
      ui.markInvalid(input, !(await on.setting(key, v, label)));
    });
  }
  for (const [input, key] of [
    [dom.closeSeam, 'closeSeam'],
    [dom.thesisExact, 'thesisExact'],
  ]) {
    input.addEventListener('change', async () => {
      if (!(await on.setting(key, input.checked))) input.checked = !input.checked;
    });
  }
  dom.individual.addEventListener('change', () => on.individual(dom.individual.value));
  dom.jmApply.addEventListener('click', () => on.applyJointmap(jointmap.read(dom.jmLegs)));
  dom.jmReset.addEventListener('click', on.resetJointmap);

  dom.signal.addEventListener('change', () => on.signal(Number(dom.signal.value)));
  dom.multiples.addEventListener('click', (e) => {
    const button = e.target.closest('.multiple');
    if (button) on.signal(Number(button.dataset.signal));
  });

  // Stage 1: the stride, from the number fields and from the raw chart (charts.js).
  const setStride = perFrame(on.setStride);
  strideEditing(stride, { getStride: on.stride, onStride: setStride });
  for (const [input, field, min] of [
    [dom.strideStart, 'start', 0],
    [dom.strideFrames, 'length', 1],
  ]) {
    input.addEventListener('change', () => {
      const s = on.stride();
      const v = clampInt(ui.numberOf(input), min, Number.MAX_SAFE_INTEGER);
      if (!s || v == null) return ui.markInvalid(input, true);
      setStride({ start: s.start, length: s.length, [field]: v });
    });
  }
  dom.strideReset.addEventListener('click', on.resetStride);

  // Stage 5: K at once; the redraw once per frame at most; the address once the slider stops.
  const kFrame = perFrame(on.kFrame);
  // Its steps are R bins, one stride harmonic each (studio.js sets the step); its 0 is K = 1,
  // the mean alone, as the studio's H = 0.
  dom.kSlider.addEventListener('input', () => {
    on.k(Math.max(1, Number(dom.kSlider.value)));
    kFrame();
  });
  dom.kSlider.addEventListener('change', on.kDone);
  // The studio's slider counts stride harmonics H: it sets K = R·H (on.kOfH). Each step is
  // drawn at once (a slider's steps come at most once a frame, and every one should show).
  dom.studio.hSlider.addEventListener('input', () => {
    on.k(on.kOfH(Number(dom.studio.hSlider.value)));
    on.kFrame();
  });
  dom.studio.hSlider.addEventListener('change', on.kDone);

  dom.undo.addEventListener('click', on.undo);
  dom.redo.addEventListener('click', on.redo);
  document.addEventListener('keydown', (e) => {
    if (!(e.ctrlKey || e.metaKey) || e.altKey || ui.inTextField(e.target)) return;
    const key = e.key.toLowerCase();
    if (key === 'z' && !e.shiftKey) on.undo();
    else if ((key === 'z' && e.shiftKey) || key === 'y') on.redo();
    else return;
    e.preventDefault();
  });

  dom.shareButton.addEventListener('click', on.share);
  dom.exportJson.addEventListener('click', on.json);
  dom.exportCsv.addEventListener('click', on.csv);
  dom.exportBvh.addEventListener('click', on.bvh);
  dom.exportSvg.addEventListener('click', on.svg);
  dom.exportChart.addEventListener('change', on.chartChosen);
  on.chartChosen();
  dom.exportPng.addEventListener('click', on.png);
  window.addEventListener('hashchange', on.hashchange);
}
