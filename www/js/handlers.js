// What each control asks of the controller: the handlers controls.js calls, made from the
// controller's state and its load and re-analysis paths (main.js passes them in). Each one
// reads the state, asks for a load, a re-analysis or a redraw, and keeps nothing itself.
import { chainsFromEditor, settingsForNewFile } from './state.js';
import * as jointmap from './jointmap.js';
import * as ui from './ui.js';
import { readView } from './url.js';

/**
 * The handlers for `wire` (controls.js). `c` is the controller: `{ app, dom, view, drawing,
 * writeAddress, current, open, openNew, openLink, restoreAddress, loadDemo, reanalyse,
 * setting, steps, keeping }` (`keeping`: keeper.js's).
 */
export function handlers(c) {
  const { app, dom, view, drawing, writeAddress, current, open, openNew, openLink, restoreAddress, loadDemo, reanalyse, setting, steps, keeping } = c;
  return {
    // A file given is kept before it is analysed: a close right after the upload loses nothing.
    async file(file) {
      app.upload = file.name;
      const kept = keeping.upload(file.name, file, settingsForNewFile(app.settings, null));
      const shown = await openNew(file.name, { blob: file });
      await kept;
      if (!shown && !app.pending) await keeping.uploadFailed();
      return shown;
    },
    demo: loadDemo,
    modelFile: (file) => open({ kind: 'model', name: file.name, file }),
    setting,
    async individual(individual) {
      const p = app.pending;
      if (p) return open({ ...p, description: null, settings: { ...p.settings, individual } }, { again: true });
      if (!(await reanalyse({ ...app.settings, individual, startFrames: {} }, 'Individual'))) {
        dom.individual.value = app.result?.individual ?? '';
      }
    },
    applyJointmap(rows) {
      const { chains, problems } = chainsFromEditor(rows);
      if (problems.length > 0) return ui.showError(dom, `Joint map: ${problems.join('; ')}.`);
      if (app.pending) open({ ...app.pending, settings: { ...app.pending.settings, chains } });
      else reanalyse({ ...app.settings, chains, startFrames: {} }, 'Joint map');
    },
    resetJointmap() {
      const description = (app.pending || app.input)?.description;
      if (description) jointmap.show(dom, description, null);
    },
    signal(index) {
      if (!app.result || index === app.signal) return;
      app.signal = index;
      drawing(() => {
        view.showSignal(app);
        writeAddress();
      });
    },
    stride: () => current() && { start: current().startFrame, length: app.result.strideFrames, frames: app.result.frames },
    setStride({ start, length }) {
      const s = current();
      if (!s || (start === s.startFrame && length === app.result.strideFrames)) return;
      reanalyse({ ...app.settings, strideFrames: length, startFrames: { ...app.settings.startFrames, [s.name]: start } }, 'Stride');
    },
    resetStride: () => reanalyse({ ...app.settings, strideFrames: null, startFrames: {} }, 'Stride'),
    k(k) {
      app.k = k;
      ui.showKValue(dom, k);
    },
    kOfH: (h) => Math.max(1, h * (app.result?.model.repeats || 1)),
    kFrame: () => app.result && drawing(() => view.kChanged(app)),
    kDone: () => current() && (writeAddress(), keeping.keep()),
    undo: () => steps.step(true),
    redo: () => steps.step(false),
    // A link pasted into the address bar of the open page.
    async hashchange() {
      const { m, edits, signal, k, figures } = readView();
      if (!m || m === app.link) return;
      // The sender's view comes with the link's model (its edits and figures); the page keeps
      // its own if the link does not open.
      const before = { settings: app.settings, sent: app.sent, k: app.k };
      app.settings = { ...app.settings, edits: edits || [] };
      app.sent = { signal, k, edits: edits || [], figures };
      if (k) app.k = k;
      if (!(await openLink(m))) {
        Object.assign(app, before);
        restoreAddress();
      }
    },
  };
}
