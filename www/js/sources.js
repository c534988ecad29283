// Every kind of input made into an analysis in the session, behind one interface. The kinds:
// 'file' (a file read and analysed here), 'big' (a large file, read and analysed in the worker;
// the session then shows its model with the measured rig) and 'model' (a model alone: a link,
// a model JSON, or one kept from the last visit). For each kind:
//   open(input, latest)           -> an outcome `{ input, settings, result, link?, worker? }`,
//                                    or `{ pending }`: a file whose points fit no preset waits
//                                    for the joint map (`pending` is the input to open then);
//   update(input, settings, names, latest) -> the outcome for new settings (not for a model
//                                    alone);
//   csv(input, options)           -> the CSV of every stage (not for a model alone).
// `latest()` says whether the request is still the newest (main.js's tickets): once it is not,
// the session is left alone (it holds the newer input) and `{ superseded: true }` returned.
// They throw (or reject) with the core's message; the session keeps what it showed then.

import { WORKER_THRESHOLD } from './analyst.js';
import { analysisOptions, PAGE_LIMITS } from './state.js';
import { hooks } from './testhooks.js';
import { nextTask } from './timing.js';
import { progressText } from './words.js';

/** What a request no longer the newest gives instead of an outcome. */
const SUPERSEDED = { superseded: true };

/** The input for a new file (a File or Blob, or text): 'big' when the worker should read it. */
export function newFile(name, { blob = null, text = null }, settings) {
  if ((blob ? blob.size : text.length) <= WORKER_THRESHOLD) return { kind: 'file', name, blob, text, settings };
  return { kind: 'big', name, blob: blob || new Blob([text]), settings };
}

/** True when a tracks file names no chain: the joint map has to, before any analysis. */
function needsJointmap(description, settings) {
  return description.layout !== 'signals' && description.chains.length === 0 && !settings.chains;
}

/**
 * The sources over the session `api` (wasm.js) and the analysis worker (`analyst()`);
 * `onProgress(text)` shows a worker request's progress line (`null` hides it).
 */
export function sources(api, worker, onProgress) {
  /** A worker request, with the progress line once it has taken 200 ms (stage and seconds). */
  async function inWorker(name, op, payload) {
    const started = performance.now();
    let stage = op === 'csv' ? 'writing the CSV of' : 'reading';
    const show = () => onProgress(progressText(stage, name, (performance.now() - started) / 1000));
    const timer = setInterval(show, 250);
    const first = setTimeout(show, 200);
    hooks.set('busy', 'true');
    try {
      return await worker.request(op, payload, (s) => {
        stage = s === 'writing the CSV' ? 'writing the CSV of' : s;
      });
    } finally {
      clearInterval(timer);
      clearTimeout(first);
      onProgress(null);
      hooks.set('busy', null);
    }
  }

  const file = {
    /** `input`: `{ name, text | blob, description?, settings, names? }` (no description: described here; `names`: a kept record's signals). */
    async open(input, latest) {
      const text = input.text ?? (await input.blob.text());
      const description = input.description || api.describe(text, input.settings.individual);
      const settings = { ...input.settings, individual: input.settings.individual ?? description.individual };
      if (needsJointmap(description, settings)) {
        return { pending: { kind: 'file', name: input.name, text, description, settings } };
      }
      await nextTask(); // reading and analysing: a task each, neither long
      if (!latest()) return SUPERSEDED;
      // A kept record names its signals: its stride starts are sent again.
      const result = api.load(text, analysisOptions(settings, input.names ?? null));
      return { input: { kind: 'file', name: input.name, text, description }, settings, result };
    },
    /** Another individual is described again first (its points name the joint map). */
    async update(input, settings, names) {
      const description = settings.individual === input.description.individual
        ? input.description
        : api.describe(input.text, settings.individual);
      const result = api.update(analysisOptions(settings, names));
      return { input: { ...input, description }, settings, result };
    },
    async csv(input, options) {
      return api.exportCsv(input.text, options);
    },
  };

  const big = {
    /** `input`: `{ name, blob, settings }`; the outcome's `worker` has its start and the worker's ms. */
    async open(input, latest) {
      hooks.resetLongestTask();
      const startedAt = performance.now();
      const res = await inWorker(input.name, 'analyse', {
        blob: input.blob,
        options: analysisOptions(input.settings, input.names ?? null),
        individual: input.settings.individual,
      });
      const { description, result, rig } = res;
      if (!latest()) return SUPERSEDED;
      if (!result) return { pending: { kind: 'big', name: input.name, blob: input.blob, description, settings: input.settings } };
      api.loadModel(result.model, rig);
      return {
        input: { kind: 'big', name: input.name, blob: input.blob, description },
        settings: input.settings,
        result,
        worker: { startedAt, ms: res.ms },
      };
    },
    /** The worker keeps its file: only the options cross. */
    async update(input, settings, names, latest) {
      const res = await inWorker(input.name, 'update', { options: analysisOptions(settings, names) });
      if (!latest()) return SUPERSEDED;
      api.loadModel(res.result.model, res.rig);
      return { input, settings, result: res.result };
    },
    async csv(input, options) {
      return (await inWorker(input.name, 'csv', { blob: input.blob, options })).csv;
    },
  };

  const model = {
    /**
     * `input`: `{ name, link }` (a link's value), `{ name, file }` (a model JSON) or `{ name,
     * model, rig? }`. Opened first in the worker (a hostile link costs the worker, not the
     * page; a failure leaves the session as it was), then shown here cut to what the page
     * shows; the outcome's `cut` is the model's own count of bins when it was cut.
     */
    async open(input, latest) {
      const opened = await model.cut(input);
      if (!latest()) return SUPERSEDED;
      const checked = api.loadModel(opened.model, opened.rig);
      const result = { model: checked, signals: checked.signals, fps: checked.fps, strideFrames: checked.strideFrames, warnings: [] };
      const cut = opened.components > checked.components ? opened.components : null;
      return { input: { kind: 'model', name: input.name }, result, link: input.link ?? null, cut };
    },
    /**
     * The same input opened in the worker and cut to what the page shows, not loaded: `{
     * model, rig, components }` (the compare panel's model files).
     */
    cut(input) {
      return inWorker(input.name, 'model', {
        link: input.link ?? null,
        blob: input.link ? null : input.file ?? null,
        model: input.link || input.file ? null : input.model,
        rig: input.rig ?? null,
        limits: PAGE_LIMITS,
      });
    },
  };

  return { file, big, model };
}
