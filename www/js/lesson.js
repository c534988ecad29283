// The guided lesson (docs/studio.md, "The lesson"): the "Lesson" button opens a card that walks
// through the method one step at a time (the tracks, the angles, one stride, the periodic
// extension, the spectrum, the harmonics adding up, the walk, the share), each step a sentence
// or two, the part of the page it speaks of outlined and scrolled into view, and a small task
// the page checks where it can. Back, Next, Escape (closes); the step is in the address
// (`#lesson=4`, url.js), so a teacher can link one step. It reads the page (the elements'
// values and texts) and never changes the analysis: the tasks are the student's to do.

import { hooks } from './testhooks.js';
import { readView, writeLesson } from './url.js';

const $ = (id) => document.getElementById(id);
const text = (id) => ($(id) ? $(id).textContent : '');
const selectedText = (id) => {
  const s = $(id);
  return s && s.selectedOptions[0] ? s.selectedOptions[0].textContent : '';
};
/** True when the element of `id` is shown (it and its ancestors not hidden). */
const shown = (id) => {
  const e = $(id);
  return Boolean(e) && e.getClientRects().length > 0;
};

/**
 * The steps. `target` is the id of what is outlined; `fallback` the one used when it is not
 * shown (a model alone has no tracks). A task's `start()` reads the page when the step opens
 * and `done(start)` says whether the student did it since.
 */
export const STEPS = [
  {
    title: 'The tracks',
    target: 'chart-raw',
    fallback: 'model-notice',
    text:
      'A tracker (DeepLabCut, SLEAP) marks each joint in every video frame. Stage 1 draws the ' +
      'selected signal over the whole clip: one line, one joint, every frame.',
    task: {
      say: 'Hover or tap the chart: the read-out under it names the frame and the value there.',
      start: () => text('readout-raw'),
      done: (was) => text('readout-raw') !== was && /^frame \d+/.test(text('readout-raw')),
    },
  },
  {
    title: 'Angles, not positions',
    target: 'studio-bar',
    text:
      'Three neighbouring points of a leg make an angle, and angles do not care where the animal ' +
      'stands in the picture. Each leg gives a few angles and the root\'s offset from the centre of mass.',
    task: {
      say: 'Choose another signal in the Signal menu, a knee or a hock: every chart follows it.',
      start: () => selectedText('signal'),
      done: (was) => selectedText('signal') !== was,
    },
  },
  {
    title: 'One stride',
    target: 'chart-raw',
    fallback: 'model-notice',
    text:
      'The method needs one full cycle of the leg, one stride: the shaded band. The page proposes it ' +
      'from how the signals repeat; you can move it.',
    task: {
      say: 'Drag the shaded band, or type another "Stride start": the stages below follow.',
      start: () => ($('stride-start') ? $('stride-start').value : ''),
      done: (was) => $('stride-start').value !== was,
    },
  },
  {
    title: 'The periodic extension',
    target: 'chart-extension',
    fallback: 'model-notice',
    text:
      'The Fourier transform reads its input as repeating forever, so the stride is laid end to end ' +
      'R times. Where one copy meets the next, the seam, the values should agree: the red mark is the jump.',
    task: {
      say: 'Make the stride a few frames longer in stage 1: the seam jump grows, and so do the high harmonics.',
      start: () => text('seam-fact'),
      done: (was) => text('seam-fact') !== was,
    },
  },
  {
    title: 'The spectrum',
    target: 'studio-spectrum',
    text:
      'The transform splits the stride into cosines: harmonic 1 turns once a stride, harmonic 2 twice, ' +
      'and so on. Each stem is one harmonic\'s amplitude; a handful hold almost all of the motion.',
    task: {
      say: 'Hover, tap or focus the tallest stem: the read-out names it and its share of the energy.',
      start: () => null,
      done: () => /^Harmonic \d+ .*% of the energy/.test(text('studio-readout')),
    },
  },
  {
    title: 'The harmonics add up',
    target: 'studio-series',
    text:
      'The blue line is the sum of the mean and harmonics 1 to H; the grey line is the signal. Each ' +
      'step of H adds one cosine, and the gap between them shrinks.',
    task: {
      say: 'Set H to 3 with the slider: how much of the energy do three harmonics hold?',
      start: () => null,
      done: () => text('h-value') === '3',
    },
  },
  {
    title: 'The walk',
    target: 'walk',
    text:
      'The model drives a four-legged rig: every joint angle is its partial sum, so the walk is ' +
      'the harmonics you keep. The arms below turn with it, one arm per harmonic.',
    task: {
      say: 'Turn off harmonic 1 (click its stem, or focus the spectrum and press Enter): what does the walk lose?',
      start: () => null,
      done: () => /^Harmonic 1 \(.*turned off\.$/.test(text('studio-readout')),
    },
  },
  {
    title: 'Share what you see',
    target: 'share-panel',
    text:
      'A link carries the model (never your tracks), your H, the stems you changed, the signal and ' +
      'this lesson\'s step: whoever opens it sees your view and reads your numbers.',
    task: {
      say: 'Press "Share a link to this model" and open the link in another tab.',
      start: () => null,
      done: () => /^#m=/.test(location.hash),
    },
  },
];

/**
 * The lesson over its card's elements (`card`, `counter`, `title`, `body`, `task`, `check`,
 * `back`, `next`, `close`) and its `button` ("Lesson"). Returns `{ open(step), close(),
 * fromAddress() }`.
 */
export function lesson({ button, card, counter, title, body, task, check, back, next, close }) {
  let at = 0; // the step shown, from 1; 0: closed
  let outlined = null;
  let started = null;
  let done = false;
  let poll = 0;
  const reduced = () => matchMedia('(prefers-reduced-motion: reduce)').matches;

  function targetOf(step) {
    if (shown(step.target)) return $(step.target);
    if (step.fallback && shown(step.fallback)) return $(step.fallback);
    return $(step.target);
  }

  function checkTask() {
    const step = STEPS[at - 1];
    if (!step || done || !step.task) return;
    let ok = false;
    try {
      ok = step.task.done(started);
    } catch {
      ok = false;
    }
    if (ok) {
      done = true;
      check.textContent = 'Done. ' + (at < STEPS.length ? 'Next when you are ready.' : 'That is the whole method.');
      check.classList.add('done');
      hooks.set('lessonDone', String(at), card);
    }
  }

  function show(n) {
    at = Math.min(STEPS.length, Math.max(1, n));
    const step = STEPS[at - 1];
    if (outlined) outlined.classList.remove('lesson-target');
    outlined = targetOf(step);
    const missing = !shown(step.target) && step.fallback;
    outlined.classList.add('lesson-target');
    counter.textContent = `Step ${at} of ${STEPS.length}`;
    title.textContent = step.title;
    body.textContent =
      step.text + (missing ? ' This page shows a model alone (a link or a model JSON): it carries no tracks, so this stage is not drawn.' : '');
    task.textContent = missing ? 'Load the demo horse or your own file to try it.' : `Try it: ${step.task.say}`;
    check.textContent = '';
    check.classList.remove('done');
    done = false;
    try {
      started = missing ? null : step.task.start();
    } catch {
      started = null;
    }
    back.disabled = at === 1;
    next.textContent = at === STEPS.length ? 'Finish' : 'Next';
    card.hidden = false;
    button.setAttribute('aria-expanded', 'true');
    // To the top of the view (its scroll margin keeps a little room): the card sits below it.
    outlined.scrollIntoView({ block: 'start', behavior: reduced() ? 'auto' : 'smooth' });
    writeLesson(at);
    hooks.set('lessonStep', String(at), card);
    clearInterval(poll);
    if (!missing) poll = setInterval(checkTask, 250);
  }

  function hide() {
    if (!at) return;
    at = 0;
    clearInterval(poll);
    if (outlined) outlined.classList.remove('lesson-target');
    outlined = null;
    card.hidden = true;
    button.setAttribute('aria-expanded', 'false');
    writeLesson(null);
    hooks.set('lessonStep', null, card);
    button.focus();
  }

  button.addEventListener('click', () => {
    if (at) hide();
    else {
      show(1);
      next.focus();
    }
  });
  back.addEventListener('click', () => show(at - 1));
  next.addEventListener('click', () => (at === STEPS.length ? hide() : show(at + 1)));
  close.addEventListener('click', hide);
  document.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && at) {
      e.preventDefault();
      hide();
    }
  });
  // A step pasted into the address of the open page.
  addEventListener('hashchange', () => {
    const step = readView().lesson;
    if (step && step !== at) show(step);
  });

  return {
    open: show,
    close: hide,
    /** Opens the step the address names (`#lesson=4`); true when it did. */
    fromAddress() {
      const step = readView().lesson;
      if (!step) return false;
      show(step);
      return true;
    },
    get step() {
      return at;
    },
  };
}
