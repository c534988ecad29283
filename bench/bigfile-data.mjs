// The large file of issue 6 and 16, made from the demo clip: shared by bench/bigfile.mjs (the
// API in Node), bench/page.mjs (the page's worker) and tests/e2e/bigfile.spec.mjs.

/**
 * The demo's fully tracked frames over and over to `frames` rows, the x of each repeat moved
 * on by the clip's travel (the horse keeps walking), plus 4 extra points: 20 points, 60 data
 * columns and the index column.
 */
export function bigDlc(demoText, frames) {
  const lines = demoText.split(/\r?\n/).filter((l) => l.length);
  const head = lines.slice(0, 3).map((l) => l.split(','));
  const rows = lines.slice(3).map((l) => l.split(',').map(Number));
  const good = rows.filter((r) => r.slice(1).every((v, i) => i % 3 !== 2 || v > 0.6));
  const extra = 4;
  const out = head.map((h, i) => {
    const add = [];
    for (let e = 0; e < extra; e++) {
      const cell = i === 0 ? h[1] : i === 1 ? `Extra${e}` : null;
      add.push(...(cell ? [cell, cell, cell] : ['x', 'y', 'likelihood']));
    }
    return [...h, ...add].join(',');
  });
  const shift = good[good.length - 1][7] - good[0][7]; // Withers x travel
  for (let f = 0; f < frames; f++) {
    const cycle = Math.floor(f / good.length);
    const r = good[f % good.length];
    const cells = [String(f)];
    for (let i = 1; i < r.length; i++) cells.push(((i - 1) % 3 === 0 ? r[i] + cycle * shift : r[i]).toFixed(3));
    for (let e = 0; e < extra; e++) cells.push((r[1] + 10 * e + cycle * shift).toFixed(3), (r[2] + 5).toFixed(3), '0.990');
    out.push(cells.join(','));
  }
  return out.join('\n') + '\n';
}

/** The demo clip's file under www/ and the options the page analyses a new file with
 * (www/js/state.js: `analysisOptions(settingsForNewFile(initialSettings()))`). */
export const DEMO_PATH = 'samples/20210201_JONES_WALK_12_1612185743461.csv';
export const PAGE_OPTIONS = {
  fps: 15,
  likelihoodCutoff: 0.6,
  repeats: 5,
  closeSeam: false,
  thesisExact: false,
  despikeDeg: 10,
  strideModel: 'one',
};
