// The one palette (the core's plot/palette.rs, `palette()` read once at start by wasm.js):
// the colours by name for the canvases the page draws itself (studio-draw.js, phasors.js,
// compare-draw.js), and the stylesheet's colour variables set from it. No module writes a
// palette colour's code: style.css declares the variables it uses with the same values only
// for the first paint, before the module starts (boot.spec.mjs checks they are the palette's).

/** `{ name: hex }` of `palette()`'s `[{ name, hex, role }]` rows. */
export function colours(swatches) {
  if (!Array.isArray(swatches) || !swatches.every((s) => s && typeof s.name === 'string' && /^#[0-9a-f]{6}$/.test(s.hex))) {
    throw new Error('palette(): not a list of { name, hex, role }');
  }
  return Object.freeze(Object.fromEntries(swatches.map((s) => [s.name, s.hex])));
}

/** The CSS variable of a palette colour: `--ink-soft` for `inkSoft`. */
export const cssVariable = (name) => `--${name.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`)}`;

/** Sets every palette colour as a CSS variable on the root element (style.css uses them). */
export function paintStyles(c) {
  for (const [name, hex] of Object.entries(c)) document.documentElement.style.setProperty(cssVariable(name), hex);
}

/** A colour at `alpha` (0 to 1), as `#rrggbbaa`. */
export const faded = (hex, alpha) => hex + Math.round(255 * alpha).toString(16).padStart(2, '0');
