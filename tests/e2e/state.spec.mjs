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
