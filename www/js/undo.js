// Undo and redo of settings: a plain history of snapshots (no DOM), testable with node --test.

/** A snapshot as text with its keys in order (a stored copy may list them in another). */
function canonical(value) {
  if (Array.isArray(value)) return `[${value.map(canonical).join(',')}]`;
  if (value && typeof value === 'object') {
    return `{${Object.keys(value).sort().map((k) => `${JSON.stringify(k)}:${canonical(value[k])}`).join(',')}}`;
  }
  return JSON.stringify(value ?? null);
}

/** A history holding `initial`; `limit` snapshots at most. */
export function history(initial, limit = 100) {
  let past = [];
  let present = initial;
  let future = [];
  let last = { what: null, at: 0 }; // the change recorded last: its control, when (ms)
  const h = {
    /** The snapshot now. */
    get present() {
      return present;
    },
    get canUndo() {
      return past.length > 0;
    },
    get canRedo() {
      return future.length > 0;
    },
    /** Records a new snapshot (a change the user made); clears what could be redone. */
    push(next) {
      past.push(present);
      if (past.length > limit) past.shift();
      present = next;
      future = [];
    },
    /** Starts over at `snapshot` (a new file). */
    reset(snapshot) {
      past = [];
      present = snapshot;
      future = [];
      last = { what: null, at: 0 };
    },
    /**
     * Records `next`, a change the user made with the control `what`, unless it changes
     * nothing. The steps of one stride drag (changes under 0.7 s apart) make one undo.
     */
    record(next, what) {
      if (JSON.stringify(next) === JSON.stringify(present)) return;
      const at = performance.now();
      if (what === 'Stride' && last.what === 'Stride' && at - last.at < 700) h.amend(next);
      else h.push(next);
      last = { what, at };
    },
    /** The snapshot before, made present; null when there is none. */
    undo() {
      if (past.length === 0) return null;
      future.push(present);
      present = past.pop();
      return present;
    },
    /** The snapshot undone last, made present again; null when there is none. */
    redo() {
      if (future.length === 0) return null;
      past.push(present);
      present = future.pop();
      return present;
    },
    /** The history as plain data (kept with the work: a reload keeps it). */
    save() {
      return { past: [...past], present, future: [...future] };
    },
    /**
     * Takes back a history `save()` gave, when its present snapshot is the one shown now;
     * false (nothing changed) otherwise.
     */
    load(saved) {
      const list = (v) => Array.isArray(v) && v.every((s) => s && typeof s === 'object');
      if (!saved || !list(saved.past) || !list(saved.future)) return false;
      if (canonical(saved.present) !== canonical(present)) return false;
      past = saved.past.slice(-limit);
      future = saved.future.slice(-limit);
      last = { what: null, at: 0 };
      return true;
    },
    /** Replaces the present snapshot (a drag's later steps: one undo for the whole drag). */
    amend(next) {
      present = next;
      future = [];
    },
  };
  return h;
}
