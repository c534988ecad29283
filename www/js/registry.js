// The page's charts, one table: the session's as `charts()` lists them (read once at start
// through wasm.js: `{ name, title, stage, needsFile }`, the core's plot/charts.rs), and beside
// them, in the same shape, the pictures drawn outside `Session.draw`: the studio's and the
// compare panel's, which the page draws in JS (docs/architecture.md, "Charts drawn in JS"),
// and the walker's two views; `drawnBy` says which stack draws each. Pure: no DOM, no wasm.
// No other module writes a chart's name or title: dom.js names and labels the canvases from
// this table, ui.js builds the export menu from it, the views take their charts from it.

/**
 * The pictures `Session.draw` does not draw, each named by its canvas's id: `drawnBy` 'page'
 * (studio-draw.js, phasors.js, compare-draw.js) or 'walker' (`Walker.drawSide`, `draw3d`, the
 * Rust stack; exported as PNG).
 */
export const PAGE_CHARTS = [
  { name: 'studio-spectrum', title: 'Spectrum of the stride harmonics', drawnBy: 'page' },
  { name: 'studio-series', title: 'Partial sum', drawnBy: 'page' },
  { name: 'studio-error', title: 'Error and energy against H', drawnBy: 'page' },
  { name: 'studio-phasors', title: 'Phasors', drawnBy: 'page' },
  { name: 'compare-chart', title: 'Compared strides', drawnBy: 'page' },
  { name: 'compare-spectrum', title: 'Compared stride harmonics', drawnBy: 'page' },
  { name: 'walk-side', title: 'The walk, side view', drawnBy: 'walker' },
  { name: 'walk-3d', title: 'The walk, perspective', drawnBy: 'walker' },
].map((c) => ({ stage: null, needsFile: false, ...c }));

/**
 * The session's charts shown outside the pipeline's stages, each by a view of its own: the
 * small multiples (view.js, one canvas per signal of a leg) and the footfall diagram
 * (footfall.js, its own section). Every other chart of `charts()` is a stage's.
 */
export const OWN_VIEWS = { multiples: 'rawCompact', footfall: 'footfall' };

/** A canvas's accessible name: the chart's title, then what the page says it shows. */
export const labelOf = (chart, about) => (about ? `${chart.title}: ${about}` : chart.title);

/**
 * The table of `listing` (what `charts()` returned): `{ charts, byName, pipeline, stages,
 * kStage, menu }`. `pipeline` is the stages' charts in the listing's order, `stages` their
 * stage numbers; the charts of the last stage (`kStage`: the K-term series) are drawn for K;
 * `menu` is the export menu's `{ chart, label, pngOnly, chosen }`: every chart with one
 * canvas (not the small multiples), the walker's views as PNG only, the K stage's first
 * chosen at first. Throws on a listing that is no list of charts or lacks an own view's.
 */
export function chartTable(listing) {
  if (!Array.isArray(listing) || !listing.every((c) => c && typeof c.name === 'string' && typeof c.title === 'string' && Number.isInteger(c.stage))) {
    throw new Error('charts(): not a list of { name, title, stage, needsFile }');
  }
  const session = listing.map((c) => ({ name: c.name, title: c.title, stage: c.stage, needsFile: Boolean(c.needsFile), drawnBy: 'session' }));
  const charts = [...session, ...PAGE_CHARTS];
  const byName = new Map(charts.map((c) => [c.name, c]));
  for (const [view, name] of Object.entries(OWN_VIEWS)) {
    if (!byName.has(name)) throw new Error(`charts(): no chart "${name}" for the ${view}`);
  }
  const own = new Set(Object.values(OWN_VIEWS));
  const pipeline = session.filter((c) => !own.has(c.name));
  const stages = [...new Set(pipeline.map((c) => c.stage))].sort((a, b) => a - b);
  const kStage = stages[stages.length - 1];
  const kChart = pipeline.find((c) => c.stage === kStage);
  const menu = [
    ...pipeline.map((c) => ({ chart: c, label: `${c.stage} ${c.title}` })),
    { chart: byName.get(OWN_VIEWS.footfall), label: byName.get(OWN_VIEWS.footfall).title },
    ...charts.filter((c) => c.drawnBy === 'walker').map((c) => ({ chart: c, label: `${c.title} (PNG)`, pngOnly: true })),
  ].map((o) => ({ pngOnly: false, ...o, chosen: o.chart === kChart }));
  return { charts, byName, pipeline, stages, kStage, menu };
}
