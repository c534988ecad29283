// The joint map editor: the file's point names on one side, each leg's chain (an ordered list
// of selects) on the other, and the request to fill it in for a file whose points fit no
// preset. DOM only; point names go in as text. Reading it gives the rows that
// state.chainsFromEditor turns into the `chains` option.

import { editorChains, LEGS, legLabel } from './state.js';
import * as ui from './ui.js';
import { noPresetHint } from './words.js';

/** Removes every child of an element. */
function clear(el) {
  while (el.firstChild) el.removeChild(el.firstChild);
}

function el(tag, props = {}, text = null) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('aria-') || k.startsWith('data-')) e.setAttribute(k, v);
    else e[k] = v;
  }
  if (text != null) e.textContent = text;
  return e;
}

/** A select of the file's points with `value` chosen (and "(none)" for an unset row). */
function pointSelect(points, value, label) {
  const select = el('select', { 'aria-label': label });
  select.append(el('option', { value: '' }, '(none)'));
  for (const p of points) select.append(el('option', { value: p }, p));
  if (value && !points.includes(value)) {
    select.append(el('option', { value }, `${value} (not in this file)`));
  }
  select.value = value || '';
  return select;
}

/**
 * Builds the editor in `legsBox` and the list of points in `pointsList` for `points` (the
 * file's names) and `rows` (`[{ leg, points }]`, one per leg). Edits stay in the DOM until
 * `read` is called.
 */
export function render(legsBox, pointsList, points, rows) {
  clear(pointsList);
  for (const p of points) pointsList.append(el('li', {}, p));
  clear(legsBox);
  for (const leg of LEGS) {
    const row = rows.find((r) => r.leg === leg) || { leg, points: [] };
    const box = el('fieldset', { class: 'jm-leg', 'data-leg': leg });
    box.append(el('legend', {}, legLabel(leg)));
    const list = el('ol', { class: 'jm-chain' });
    box.append(list);
    const addRow = (value, focus = false) => {
      const li = el('li');
      const select = pointSelect(points, value, `${legLabel(leg)}, point ${list.children.length + 1}`);
      const up = el('button', { type: 'button', class: 'button icon', 'aria-label': `Move up` }, '↑');
      const remove = el('button', { type: 'button', class: 'button icon', 'aria-label': `Remove this point` }, '×');
      up.addEventListener('click', () => {
        const prev = li.previousElementSibling;
        if (prev) list.insertBefore(li, prev);
        relabel(list, leg);
        up.focus();
      });
      remove.addEventListener('click', () => {
        const next = li.nextElementSibling || li.previousElementSibling;
        li.remove();
        relabel(list, leg);
        (next ? next.querySelector('select') : add).focus();
      });
      li.append(select, up, remove);
      list.append(li);
      relabel(list, leg);
      if (focus) select.focus();
    };
    const add = el('button', { type: 'button', class: 'button small' }, 'Add point');
    add.addEventListener('click', () => addRow('', true));
    for (const p of row.points) addRow(p);
    box.append(add);
    legsBox.append(box);
  }
}

/** Gives each row's controls a label that says which leg and place they are. */
function relabel(list, leg) {
  [...list.children].forEach((li, i) => {
    const name = `${legLabel(leg)}, point ${i + 1}`;
    li.querySelector('select').setAttribute('aria-label', name);
    const [up, remove] = li.querySelectorAll('button');
    up.setAttribute('aria-label', `Move ${name} up`);
    up.disabled = i === 0;
    remove.setAttribute('aria-label', `Remove ${name}`);
  });
}

/** The editor's rows: `[{ leg, points }]`, points in order (empty selections included as ''). */
export function read(legsBox) {
  return [...legsBox.querySelectorAll('.jm-leg')].map((box) => ({
    leg: box.dataset.leg,
    points: [...box.querySelectorAll('select')].map((s) => s.value),
  }));
}

/** The editor of `dom` (dom.js) for a file's `description`, with `chains` (null: its preset's). */
export function show(dom, description, chains) {
  render(dom.jmLegs, dom.jmPoints, description.points, editorChains(description, chains));
}

/**
 * A file (`pending`: name, description) waits for its joint map: the editor opens with the
 * hint, scrolled to, its first select focused. `again` (the same file, another individual)
 * only shows the new points, keeping the rows made so far.
 */
export function ask(dom, pending, again) {
  const { name, description } = pending;
  show(dom, description, again ? read(dom.jmLegs) : null);
  if (again) return;
  ui.showJointmapHint(dom, noPresetHint(name));
  dom.jointmap.open = true;
  ui.setStatus(dom, `${name}: waiting for the joint map.`);
  dom.jointmap.scrollIntoView({ block: 'start' });
  dom.jmLegs.querySelector('select')?.focus();
}
