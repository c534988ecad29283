// Files in: the file picker, drag and drop anywhere on the page, and the bundled demo.

import { DEMO } from './state.js';

/** The bundled demo clip (samples/), as `{ name, text }`. */
export async function fetchDemo() {
  const response = await fetch(`samples/${DEMO.file}`);
  if (!response.ok) throw new Error(`the demo clip samples/${DEMO.file} did not load (HTTP ${response.status})`);
  return { name: DEMO.file, text: await response.text() };
}

/** Calls `onFile(File)` when the user picks a file; the input is reset so the same file can be picked again. */
export function wirePicker(input, onFile) {
  input.addEventListener('change', () => {
    const file = input.files && input.files[0];
    if (file) onFile(file);
    input.value = '';
  });
}

/**
 * Drag and drop: a file dropped anywhere on the page is read (the browser would otherwise
 * navigate to it); `zone` shows that a drop is welcome while a file is dragged over the page.
 */
export function wireDrop(zone, onFile) {
  let depth = 0;
  const hasFiles = (e) => e.dataTransfer && [...e.dataTransfer.types].includes('Files');
  document.addEventListener('dragenter', (e) => {
    if (!hasFiles(e)) return;
    depth += 1;
    zone.classList.add('dragging');
  });
  document.addEventListener('dragleave', (e) => {
    if (!hasFiles(e)) return;
    depth = Math.max(0, depth - 1);
    if (depth === 0) zone.classList.remove('dragging');
  });
  document.addEventListener('dragover', (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    e.dataTransfer.dropEffect = 'copy';
  });
  document.addEventListener('drop', (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    depth = 0;
    zone.classList.remove('dragging');
    const file = e.dataTransfer.files[0];
    if (file) onFile(file);
  });
}
