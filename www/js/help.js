// Help in the page: every "how is this made" the page points to opens a section of one help
// dialog (`#help`, a modal <dialog> in index.html: the walk, the blend, the link, the
// method), never a file of the repository. A pointer is a button with `data-help="<section>"`;
// Escape, the close button or a click outside the dialog's box close it, and the focus goes back
// to the pointer.

/** Wires the help dialog `dialog` (its sections `#help-<name>`) to every `[data-help]` button. */
export function help(dialog) {
  let from = null;
  const sections = [...dialog.querySelectorAll('[data-help-section]')];
  const title = dialog.querySelector('.help-title');

  function open(name, opener) {
    const wanted = sections.find((s) => s.dataset.helpSection === name) || sections[0];
    for (const s of sections) s.hidden = s !== wanted;
    title.textContent = wanted.dataset.title || 'Help';
    from = opener;
    if (!dialog.open) dialog.showModal();
    dialog.scrollTop = 0;
    wanted.querySelector('h3, p')?.focus?.();
  }

  document.addEventListener('click', (e) => {
    const opener = e.target.closest && e.target.closest('[data-help]');
    if (!opener) return;
    e.preventDefault();
    open(opener.dataset.help, opener);
  });
  dialog.addEventListener('click', (e) => {
    // A click on the backdrop (outside the box) closes it.
    if (e.target === dialog) dialog.close();
  });
  dialog.querySelector('.help-close').addEventListener('click', () => dialog.close());
  dialog.addEventListener('close', () => {
    if (from && from.isConnected) from.focus();
    from = null;
  });
  return { open };
}
