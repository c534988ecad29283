// Why a stage is hidden: a stage that needs the tracked file (stages 1 to 3: the raw signal,
// its extension, its upsampling) is hidden for a model alone (a link, a model JSON) and for a
// large file analysed in the background; in its place a line says so, so that a student who
// follows a link (or the lesson) sees what is missing and why. It watches the stages' `hidden`
// attribute (ui.js sets it) and shows each line when its stage is hidden.

/** Puts the line before every `article.stage` and keeps it shown while the stage is hidden. */
export function explainHiddenStages(root = document) {
  for (const article of root.querySelectorAll('article.stage[data-stage]')) {
    const heading = article.querySelector('h3');
    const title = heading ? heading.textContent.replace(/^\s*\d+\s*/, '').trim() : `stage ${article.dataset.stage}`;
    const line = document.createElement('p');
    line.className = 'notice stage-why';
    line.id = `${article.id}-why`;
    line.hidden = true;
    line.textContent =
      `Stage ${article.dataset.stage}, ${title[0].toLowerCase()}${title.slice(1)}, is not shown: it is drawn from every ` +
      'frame of the tracked file, and what is on screen has none (a shared link or a model JSON carries the model, ' +
      'not the tracks; a large file\'s frames stay in the background). Open the file itself to see it.';
    article.before(line);
    const follow = () => (line.hidden = !article.hidden);
    new MutationObserver(follow).observe(article, { attributes: true, attributeFilter: ['hidden'] });
    follow();
  }
}
