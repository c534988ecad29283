// Share and export what is on screen: the link (the model in the address, copied), the model
// JSON, the CSV of every stage, the BVH of the walk, and a chart's SVG or PNG. The model's
// exports follow the studio: H harmonics (K = R·H bins) and its edits, said in the file (JSON,
// CSV) and in the share line; the link carries the whole model with H and the edits beside it. Reading a model JSON back in is a load (main.js).

import { copyText, saveCanvasPng, saveText } from './downloads.js';
import { editsOf } from './studio.js';
import { analysisOptions } from './state.js';
import { hooks } from './testhooks.js';
import * as ui from './ui.js';
import { currentLink } from './url.js';
import { shareText } from './words.js';

/**
 * The export handlers. `app` is the controller's state (read only); `csvOf(options)` is the
 * open input's CSV (sources.js); `shared(m)` puts a new link's value into the state and the
 * address; `fail(err, prefix)` shows a message.
 */
export function exporters(dom, api, { app, csvOf, shared, fail }) {
  /** Runs `work`; a failure is shown as `what: message`. */
  const guarded = (what, work) => async () => {
    try {
      await work();
    } catch (err) {
      fail(err, `${what}: `);
    }
  };
  const edits = () => editsOf(app);
  const modelOnScreen = () => {
    if (!api.model()) throw new Error('nothing to export yet');
    return api.studioModel(edits(), app.k);
  };
  /** Says what the last export held (the studio's H and edits). */
  const said = (what) => {
    dom.exportNote.textContent = `${what}: ${api.studioNote(edits(), app.k)}.`;
  };
  const canvasOf = (chart) => dom.charts[chart];
  /** True when the chosen chart is drawn frame by frame on canvas (the walk views): PNG only. */
  const pngOnly = () => dom.exportChart.selectedOptions[0]?.dataset.pngOnly === 'true';

  return {
    // The link is the sender's view (url.js): the whole model, untouched, and beside it in
    // the address K and the edits, so that the receiver's studio reads the sender's figures.
    share: guarded('Share', async () => {
      const m = api.studioLink([], app.result.model.components);
      shared(m);
      const link = currentLink();
      hooks.set('linkLength', m.length);
      const copied = await copyText(link);
      ui.showShare(dom, shareText(copied, link, m), link, !copied);
      said('The link');
    }),
    /** After an edit: a link in the address (shared or opened) carries the new edits. */
    relink() {
      if (app.link) shared(app.link);
    },
    json: guarded('Model JSON', () => {
      modelOnScreen();
      saveText('gaitwave-model.json', 'application/json', api.studioJson(edits(), app.k));
      said('Model JSON');
    }),
    csv: guarded('CSV', async () => {
      if (!app.input || app.input.kind === 'model') return;
      const names = app.result.signals.map((s) => s.name);
      // A file analysed here: the session's own analysis with the studio's model; a large
      // file's CSV comes from the worker, with the whole model.
      const text = app.input.kind === 'file' ? api.studioCsv(edits(), app.k) : await csvOf(analysisOptions(app.settings, names));
      saveText('gaitwave-signals.csv', 'text/csv', text);
      if (app.input.kind === 'file') said('CSV');
    }),
    bvh: guarded('BVH', () => {
      const model = modelOnScreen();
      const walker = api.walker();
      const rig = walker.rig();
      walker.free();
      // Two strides at 30 frames per second: a loop an animator can cycle.
      const frames = Math.max(2, Math.round((2 * model.strideFrames * 30) / model.fps));
      saveText('gaitwave-walk.bvh', 'text/plain', api.exportBvh(model, rig, { fps: 30, frames }));
      said('BVH (a format without comments, so the walk alone says it)');
    }),
    svg: guarded('SVG', () => {
      const chart = dom.exportChart.value;
      if (pngOnly()) return; // the button is disabled for them (chartChosen)
      const canvas = canvasOf(chart);
      const width = Math.max(600, Math.round(canvas.clientWidth || 600));
      const height = Math.max(300, Math.round(width * ((canvas.clientHeight || 300) / (canvas.clientWidth || 600))));
      // K is the series' own; the other charts take no K.
      const svg = api.svg(chart, app.signal, app.k, width, height);
      saveText(`gaitwave-${chart}.svg`, 'image/svg+xml', svg);
    }),
    /** A chart chosen: the SVG button serves the session's charts only, and says why not. */
    chartChosen() {
      const walk = pngOnly();
      dom.exportSvg.disabled = walk;
      dom.exportSvg.title = walk ? 'The walk views are drawn frame by frame on canvas: PNG only.' : '';
      dom.exportReason.textContent = walk ? 'SVG: the walk views are drawn frame by frame on canvas, so they export as PNG only.' : '';
    },
    png: guarded('PNG', () => {
      const chart = dom.exportChart.value;
      return saveCanvasPng(`gaitwave-${chart}.png`, canvasOf(chart));
    }),
  };
}
