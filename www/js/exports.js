// Share and export what is on screen: the link (the model in the address, copied), the model
// JSON, the CSV of every stage, the BVH of the walk, and a chart's SVG or PNG. Reading a model
// JSON back in is a load (main.js), not an export.

import { copyText, saveCanvasPng, saveText } from './downloads.js';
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
  const modelOnScreen = () => {
    const model = api.model();
    if (!model) throw new Error('nothing to export yet');
    return model;
  };
  const canvasOf = (chart) =>
    chart === 'walk-side' ? dom.walk.side : chart === 'walk-3d' ? dom.walk.persp : dom.charts[chart];

  return {
    share: guarded('Share', async () => {
      const m = api.shareLink();
      shared(m);
      const link = currentLink();
      hooks.set('linkLength', m.length);
      const copied = await copyText(link);
      ui.showShare(dom, shareText(copied, link, m), link, !copied);
    }),
    json: guarded('Model JSON', () => {
      saveText('gaitwave-model.json', 'application/json', api.exportJson(modelOnScreen()));
    }),
    csv: guarded('CSV', async () => {
      if (!app.input || app.input.kind === 'model') return;
      const names = app.result.signals.map((s) => s.name);
      saveText('gaitwave-signals.csv', 'text/csv', await csvOf(analysisOptions(app.settings, names)));
    }),
    bvh: guarded('BVH', () => {
      const model = modelOnScreen();
      const walker = api.walker();
      const rig = walker.rig();
      walker.free();
      // Two strides at 30 frames per second: a loop an animator can cycle.
      const frames = Math.max(2, Math.round((2 * model.strideFrames * 30) / model.fps));
      saveText('gaitwave-walk.bvh', 'text/plain', api.exportBvh(model, rig, { fps: 30, frames }));
    }),
    svg: guarded('SVG', () => {
      const chart = dom.exportChart.value;
      if (chart.startsWith('walk')) throw new Error('the walk views are exported as PNG only (their SVG is not in the module yet)');
      const canvas = canvasOf(chart);
      const width = Math.max(600, Math.round(canvas.clientWidth || 600));
      const height = Math.max(300, Math.round(width * ((canvas.clientHeight || 300) / (canvas.clientWidth || 600))));
      const svg = api.svg(chart, app.signal, chart === 'series' ? app.k : undefined, width, height);
      saveText(`gaitwave-${chart}.svg`, 'image/svg+xml', svg);
    }),
    png: guarded('PNG', () => {
      const chart = dom.exportChart.value;
      return saveCanvasPng(`gaitwave-${chart}.png`, canvasOf(chart));
    }),
  };
}
