// www/js/state.js is pure: its helpers checked in Node, without the page.
import assert from 'node:assert/strict';
import * as state from '../../www/js/state.js';

export function options_send_only_known_start_frames() {
  const s = { ...state.initialSettings(), strideFrames: 22, startFrames: { a: 3, gone: 5 } };
  const o = state.analysisOptions(s, ['a', 'b']);
  assert.deepEqual(o.startFrame, { a: 3 });
  assert.equal(o.strideFrames, 22);
  assert.equal(o.fps, 15);
  assert.equal('chains' in o, false);
  assert.equal('startFrame' in state.analysisOptions(s, null), false);
}

export function pixels_map_to_frames_and_back() {
  const info = { xRange: [0, 100], plot: { left: 100, right: 1100, top: 10, bottom: 500 } };
  // A 2x canvas: CSS px 300 is backing px 600, half-way along the axis.
  assert.equal(state.cssToData(info, 300, 2), 50);
  assert.equal(state.cssToData(info, 10, 2), null);
  assert.equal(state.dataToCss(info, 50, 2), 300);
  assert.equal(state.cssToDataClamped(info, 10, 2), 0);
}

export function drags_stay_inside_the_clip() {
  const g = { start: 10, length: 24 };
  assert.deepEqual(state.dragStride('body', g, -30, 128), { start: 0, length: 24 });
  assert.deepEqual(state.dragStride('body', g, 500, 128), { start: 103, length: 24 });
  assert.deepEqual(state.dragStride('edge', g, 2.4, 128), { start: 10, length: 26 });
  assert.deepEqual(state.dragStride('edge', g, -100, 128), { start: 10, length: state.MIN_STRIDE });
  const info = { xRange: [0, 100], plot: { left: 0, right: 1000, top: 0, bottom: 1 } };
  assert.equal(state.strideHit(info, 1, 340, g), 'edge');
  assert.equal(state.strideHit(info, 1, 200, g), 'body');
  assert.equal(state.strideHit(info, 1, 50, g), 'outside');
}

export function joint_map_rows_become_chains() {
  const { chains, problems } = state.chainsFromEditor([
    { leg: 'front-left', points: ['a', '', 'b', 'c'] },
    { leg: 'front-right', points: [] },
    { leg: 'rear-left', points: ['x'] },
  ]);
  assert.deepEqual(chains[0], { leg: 'front-left', points: ['a', 'b', 'c'] });
  assert.equal(chains.length, 2);
  assert.equal(problems.length, 1);
  assert.match(problems[0], /Rear left/);
  assert.equal(state.chainsFromEditor([]).problems.length, 1);
}

export function small_helpers() {
  assert.equal(state.median([3, 1, 2]), 2);
  assert.equal(state.median([4, 1, 2, 3]), 2.5);
  assert.equal(state.fmt(15), '15');
  assert.equal(state.fmt(0.41234), '0.412');
  assert.equal(state.clampInt('7.6', 0, 5), 5);
  assert.equal(state.clampInt('x', 0, 5), null);
  const groups = state.groupByLeg([{ leg: 'rear-left' }, { leg: 'front-left' }, { leg: 'rear-left' }]);
  assert.deepEqual(groups.map((g) => [g.leg, g.items.map((i) => i.index)]), [['front-left', [1]], ['rear-left', [0, 2]]]);
}
