// www/js/state.js is pure: its helpers checked in Node, without the page.
import { test, expect } from './fixtures.mjs';
import * as state from '../../www/js/state.js';

test('options send only known start frames', () => {
  const s = { ...state.initialSettings(), strideFrames: 22, startFrames: { a: 3, gone: 5 } };
  const o = state.analysisOptions(s, ['a', 'b']);
  expect(o.startFrame).toStrictEqual({ a: 3 });
  expect(o.strideFrames).toBe(22);
  expect(o.fps).toBe(15);
  expect('chains' in o).toBe(false);
  expect('startFrame' in state.analysisOptions(s, null)).toBe(false);
});

test('pixels map to frames and back', () => {
  const info = { xRange: [0, 100], plot: { left: 100, right: 1100, top: 10, bottom: 500 } };
  // A 2x canvas: CSS px 300 is backing px 600, half-way along the axis.
  expect(state.cssToData(info, 300, 2)).toBe(50);
  expect(state.cssToData(info, 10, 2)).toBe(null);
  expect(state.dataToCss(info, 50, 2)).toBe(300);
  expect(state.cssToDataClamped(info, 10, 2)).toBe(0);
});

test('drags stay inside the clip', () => {
  const g = { start: 10, length: 24 };
  expect(state.dragStride('body', g, -30, 128)).toStrictEqual({ start: 0, length: 24 });
  expect(state.dragStride('body', g, 500, 128)).toStrictEqual({ start: 103, length: 24 });
  expect(state.dragStride('edge', g, 2.4, 128)).toStrictEqual({ start: 10, length: 26 });
  expect(state.dragStride('edge', g, -100, 128)).toStrictEqual({ start: 10, length: state.MIN_STRIDE });
  const info = { xRange: [0, 100], plot: { left: 0, right: 1000, top: 0, bottom: 1 } };
  expect(state.strideHit(info, 1, 340, g)).toBe('edge');
  expect(state.strideHit(info, 1, 200, g)).toBe('body');
  expect(state.strideHit(info, 1, 50, g)).toBe('outside');
});

test('joint map rows become chains', () => {
  const { chains, problems } = state.chainsFromEditor([
    { leg: 'front-left', points: ['a', '', 'b', 'c'] },
    { leg: 'front-right', points: [] },
    { leg: 'rear-left', points: ['x'] },
  ]);
  expect(chains[0]).toStrictEqual({ leg: 'front-left', points: ['a', 'b', 'c'] });
  expect(chains.length).toBe(2);
  expect(problems.length).toBe(1);
  expect(problems[0]).toMatch(/Rear left/);
  expect(state.chainsFromEditor([]).problems.length).toBe(1);
});

test('small helpers', () => {
  expect(state.median([3, 1, 2])).toBe(2);
  expect(state.median([4, 1, 2, 3])).toBe(2.5);
  expect(state.fmt(15)).toBe('15');
  expect(state.fmt(0.41234)).toBe('0.412');
  expect(state.clampInt('7.6', 0, 5)).toBe(5);
  expect(state.clampInt('x', 0, 5)).toBe(null);
  const groups = state.groupByLeg([{ leg: 'rear-left' }, { leg: 'front-left' }, { leg: 'rear-left' }]);
  expect(groups.map((g) => [g.leg, g.items.map((i) => i.index)])).toStrictEqual([['front-left', [1]], ['rear-left', [0, 2]]]);
});

test('an undo history is saved and taken back only onto its own present', async () => {
  const { history } = await import('../../www/js/undo.js');
  const h = history({ a: 1 });
  h.push({ a: 2 });
  h.push({ a: 3, b: [1] });
  h.undo();
  const saved = JSON.parse(JSON.stringify(h.save()));
  expect(saved).toStrictEqual({ past: [{ a: 1 }], present: { a: 2 }, future: [{ a: 3, b: [1] }] });
  // A new page's history at the same present (its keys in another order) takes it back.
  const again = history({ a: 2 });
  expect(again.load(saved)).toBe(true);
  expect(again.canUndo && again.canRedo).toBe(true);
  expect(again.redo()).toStrictEqual({ a: 3, b: [1] });
  expect(again.undo()).toStrictEqual({ a: 2 });
  expect(again.undo()).toStrictEqual({ a: 1 });
  // Another present, or something that is not a history: nothing changes.
  const other = history({ a: 9 });
  expect(other.load(saved)).toBe(false);
  expect(other.load({ past: 'x', future: [] })).toBe(false);
  expect(other.load(null)).toBe(false);
  expect(other.canUndo).toBe(false);
  expect(history({ b: [1], a: 3 }).load({ past: [], present: { a: 3, b: [1] }, future: [] })).toBe(true);
});

test('the page\'s chart table is the session\'s listing with the pictures drawn outside Session.draw', async () => {
  const { chartTable, OWN_VIEWS, PAGE_CHARTS } = await import('../../www/js/registry.js');
  // A listing of the shape charts() gives; the names are the test's own.
  const row = (name, stage, needsFile = stage <= 3) => ({ name, title: `${name} title`, stage, needsFile });
  const listing = [row('a', 1), row(OWN_VIEWS.multiples, 1), row('b', 2), row('c', 4), row('d', 4), row('e', 5), row(OWN_VIEWS.footfall, 1, true)];
  const t = chartTable(listing);
  // The stages' charts: every chart but the own views', in the listing's order.
  expect(t.pipeline.map((c) => c.name)).toStrictEqual(['a', 'b', 'c', 'd', 'e']);
  expect(t.stages).toStrictEqual([1, 2, 4, 5]);
  expect(t.kStage).toBe(5);
  expect(t.charts.length).toBe(listing.length + PAGE_CHARTS.length);
  expect(new Set(t.charts.map((c) => c.name)).size, 'no name twice').toBe(t.charts.length);
  expect(t.byName.get('b')).toStrictEqual({ name: 'b', title: 'b title', stage: 2, needsFile: true, drawnBy: 'session' });
  expect(new Set(PAGE_CHARTS.map((c) => c.drawnBy))).toStrictEqual(new Set(['page', 'walker']));
  // The export menu: the stages' charts by stage and title, the footfall diagram, the walker's
  // views as PNG only; the K stage's chart chosen.
  const menu = t.menu.map((o) => [o.chart.name, o.label, o.pngOnly, o.chosen]);
  expect(menu.slice(0, 6)).toStrictEqual([
    ['a', '1 a title', false, false],
    ['b', '2 b title', false, false],
    ['c', '4 c title', false, false],
    ['d', '4 d title', false, false],
    ['e', '5 e title', false, true],
    [OWN_VIEWS.footfall, `${OWN_VIEWS.footfall} title`, false, false],
  ]);
  expect(menu.slice(6).every(([name, label, png]) => t.byName.get(name).drawnBy === 'walker' && label.endsWith('(PNG)') && png)).toBe(true);
  // Not a listing, or one without a chart a view of its own shows: a clear error.
  expect(() => chartTable({})).toThrow(/charts\(\): not a list/);
  expect(() => chartTable([{ name: 'a' }])).toThrow(/charts\(\): not a list/);
  expect(() => chartTable(listing.filter((c) => c.name !== OWN_VIEWS.footfall))).toThrow(/no chart ".*" for the footfall/);
});
