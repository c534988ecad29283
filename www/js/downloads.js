// Files out: a text or a blob saved as a download (an object URL on a temporary link), and a
// canvas as PNG. No server is involved.

/** Saves `blob` as a download named `name`. */
export function saveBlob(name, blob) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 60000);
}

/** Saves text of MIME `type` as a download. */
export function saveText(name, type, text) {
  saveBlob(name, new Blob([text], { type }));
}

/** Saves a canvas's pixels as a PNG download; resolves when it is saved. */
export function saveCanvasPng(name, canvas) {
  return new Promise((ok, fail) => {
    canvas.toBlob((blob) => {
      if (!blob) return fail(new Error('the chart could not be turned into a PNG'));
      saveBlob(name, blob);
      ok();
    }, 'image/png');
  });
}

/** Copies text to the clipboard; resolves true when it did, false when the browser refused. */
export async function copyText(text) {
  try {
    if (!navigator.clipboard || !window.isSecureContext) return false;
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    return false;
  }
}
