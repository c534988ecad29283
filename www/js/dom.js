// The page's elements: every one the scripts touch, looked up once by id (a missing one is a
// clear error at start, not a null later), and the chart canvases named from the registry
// (registry.js) once it is read.

import { labelOf, OWN_VIEWS } from './registry.js';

/** The element of id `id` (modules with elements of their own look them up with it too). */
export const $ = (id) => {
  const e = document.getElementById(id);
  if (!e) throw new Error(`page: no element #${id}`);
  return e;
};

/** Every element the page script touches (the chart canvases: `placeCharts`). */
export function lookup() {
  return {
    drop: $('drop'),
    fileInput: $('file-input'),
    demoButton: $('demo-button'),
    error: $('error'),
    errorText: $('error-text'),
    errorDismiss: $('error-dismiss'),
    status: $('status'),
    settings: $('settings'),
    fps: $('fps'),
    cutoff: $('cutoff'),
    individualField: $('individual-field'),
    individual: $('individual'),
    repeats: $('repeats'),
    despike: $('despike'),
    closeSeam: $('close-seam'),
    thesisExact: $('thesis-exact'),
    summary: $('summary'),
    sumFile: $('sum-file'),
    sumLayout: $('sum-layout'),
    sumFrames: $('sum-frames'),
    sumStride: $('sum-stride'),
    sumRepeat: $('sum-repeat'),
    sumLag: $('sum-lag'),
    warningsBox: $('warnings-box'),
    warnings: $('warnings'),
    jointmap: $('jointmap'),
    jointmapHint: $('jointmap-hint'),
    jmPoints: $('jm-points'),
    jmLegs: $('jm-legs'),
    jmApply: $('jm-apply'),
    jmReset: $('jm-reset'),
    signal: $('signal'),
    multiples: $('multiples'),
    multiplesCaption: $('multiples-caption'),
    strideFrames: $('stride-frames'),
    strideStart: $('stride-start'),
    strideReset: $('stride-reset'),
    strideHint: $('stride-hint'),
    seamFact: $('seam-fact'),
    biasFact: $('bias-fact'),
    kSlider: $('k-slider'),
    kValue: $('k-value'),
    kError: $('k-error'),
    kThesis: $('k-thesis'),
    buildInfo: $('build-info'),
    progress: $('progress'),
    progressText: $('progress-text'),
    undo: $('undo'),
    redo: $('redo'),
    shareButton: $('share-button'),
    shareLink: $('share-link'),
    shareStatus: $('share-status'),
    exportJson: $('export-json'),
    modelInput: $('model-input'),
    exportCsv: $('export-csv'),
    exportBvh: $('export-bvh'),
    exportChart: $('export-chart'),
    exportSvg: $('export-svg'),
    exportPng: $('export-png'),
    exportNote: $('export-note'),
    exportReason: $('export-reason'),
    modelNotice: $('model-notice'),
    walkNotice: $('walk-notice'),
    walk: {
      section: $('walk'),
      play: $('walk-play'),
      speed: $('walk-speed'),
      speedValue: $('walk-speed-value'),
      time: $('walk-time'),
      timeValue: $('walk-time-value'),
      phase: $('walk-phase'),
      moving: $('walk-moving'),
      trails: $('walk-trails'),
      measured: $('walk-measured'),
      twins: $('walk-twins'),
      side: $('walk-side'),
      persp: $('walk-3d'),
      reset: $('walk-reset'),
      info: $('walk-info'),
      notice: $('walk-notice'),
    },
    studio: {
      data: $('studio-data'),
      hSlider: $('h-slider'),
      hValue: $('h-value'),
      hBin: $('h-bin'),
      hError: $('h-error'),
      thesis: $('studio-thesis'),
      spectrum: $('studio-spectrum'),
      readout: $('studio-readout'),
      series: $('studio-series'),
      seriesCaption: $('studio-series-caption'),
      error: $('studio-error'),
      errorCaption: $('studio-error-caption'),
      phasors: $('studio-phasors'),
      phasorsCaption: $('studio-phasors-caption'),
    },
  };
}

/**
 * Names the chart canvases from `table` (registry.js's chartTable): each stage's article
 * (`#stages [data-stage]`) shows the pipeline's charts of its stage in its figures, in order
 * (a figure cloned for a chart more, one dropped for a chart less); each such canvas gets the
 * id `chart-<name>`, its read-out `readout-<name>`, and every chart canvas the accessible
 * name `title: about` (its `data-about`, the page's words for the picture). Returns `{
 * charts, fileStages }`: the canvas of each chart with one (by name), and the stages'
 * articles whose charts all need the file.
 */
export function placeCharts(table) {
  const charts = {};
  const fileStages = [];
  const label = (canvas, chart) => canvas.setAttribute('aria-label', labelOf(chart, canvas.dataset.about));
  for (const stage of table.stages) {
    const article = document.querySelector(`#stages [data-stage="${stage}"]`);
    if (!article) throw new Error(`page: no article for stage ${stage}`);
    const shown = table.pipeline.filter((c) => c.stage === stage);
    const figures = [...article.querySelectorAll('figure.chart')];
    if (figures.length === 0) throw new Error(`page: no chart figure in stage ${stage}`);
    while (figures.length < shown.length) {
      const copy = figures[figures.length - 1].cloneNode(true);
      delete copy.querySelector('canvas').dataset.about;
      figures[figures.length - 1].after(copy);
      figures.push(copy);
    }
    for (const extra of figures.splice(shown.length)) extra.remove();
    shown.forEach((chart, i) => {
      const canvas = figures[i].querySelector('canvas');
      const readout = figures[i].querySelector('output');
      canvas.id = `chart-${chart.name}`;
      canvas.dataset.chart = chart.name;
      readout.id = `readout-${chart.name}`;
      canvas.setAttribute('aria-describedby', readout.id);
      label(canvas, chart);
      charts[chart.name] = canvas;
    });
    if (shown.every((c) => c.needsFile)) fileStages.push(article);
  }
  // The footfall diagram's label says what it shows (footfall.js); the others' are fixed.
  charts[OWN_VIEWS.footfall] = $('footfall-chart');
  for (const chart of table.charts.filter((c) => c.drawnBy !== 'session')) {
    charts[chart.name] = $(chart.name);
    label(charts[chart.name], chart);
  }
  return { charts, fileStages };
}
