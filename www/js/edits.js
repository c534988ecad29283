// The studio's harmonic edits in the controller's state, and undo / redo over them and the
// settings: an edit list is part of the settings snapshot (`settings.edits`, never sent to the
// analysis, see state.analysisOptions), so one history covers both. A step that changes only
// the edits is shown at once; any other is analysed again, and taken back when it cannot be.

import { onlyEditsDiffer } from './state.js';

/**
 * `app` is the controller's state, `undo` its history (undo.js). `reanalyse(settings, what,
 * record)` analyses the open input again (false when it could not); `canReanalyse()` says
 * whether it can; `show()` puts the edits on screen; `showHistory()` the undo buttons' state;
 * `keep()` keeps the work for the next visit. Returns `{ edited, step }`.
 */
export function historySteps(app, undo, { reanalyse, canReanalyse, show, showHistory, keep }) {
  /** A new edit list on screen; `record`ed as one undo step (a drag records its end only). */
  function edited(edits, record) {
    app.settings = { ...app.settings, edits };
    if (record) {
      undo.record(app.settings, 'Harmonics');
      showHistory();
      keep();
    }
    show();
  }

  /** Undo (`back`) or redo. */
  async function step(back) {
    const before = app.settings;
    const settings = back ? undo.undo() : undo.redo();
    if (settings && onlyEditsDiffer(before, settings)) {
      edited(settings.edits || [], false);
      keep();
    } else if (settings && !(canReanalyse() && (await reanalyse(settings, back ? 'Undo' : 'Redo', false)))) {
      if (back) undo.redo();
      else undo.undo();
    }
    showHistory();
  }

  return { edited, step };
}
