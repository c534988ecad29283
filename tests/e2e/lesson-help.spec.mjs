// Help in the page (issue "The lesson from the first second", point 5): every pointer a
// student sees opens in-page help (one dialog, a section each: the walk, the blend, the link,
// the method) or a page the static site serves, never a repository path; the page's scripts
// show no such path either.
import { readFileSync, readdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { test, expect, ready } from './fixtures.mjs';

const www = join(dirname(fileURLToPath(import.meta.url)), '..', '..', 'www');

test('no repository path on the page; the pointers open the help dialog', async ({ page, goto, request, shots }) => {
  await page.setViewportSize({ width: 1440, height: 900 });
  await goto('/');
  await ready(page);
  // The words a student reads, with every <details> open and the dialog's sections included.
  const text = await page.evaluate(() => {
    for (const d of document.querySelectorAll('details')) d.open = true;
    return document.body.innerText + '\n' + document.getElementById('help').textContent;
  });
  for (const path of ['docs/', 'README.md', 'crate/', '.rs']) {
    const lines = text.split('\n').filter((l) => l.includes(path) && !/samples\/README\.md/.test(l));
    expect(lines, `"${path}" on the page`).toEqual([]);
  }
  // Every link the page has is served.
  const hrefs = await page.evaluate(() => [...document.querySelectorAll('a[href]')].map((a) => a.getAttribute('href')).filter((h) => !/^(https?:|#|data:)/.test(h)));
  for (const href of hrefs) expect((await request.get(href)).status(), href).toBe(200);
  // Each pointer opens its section, Escape closes it and gives the focus back.
  for (const [name, title] of [['how the walk is made', 'How the walk is made'], ['how a blend is made', 'How two walks are blended'], ['What a link carries', 'What a link carries'], ['The method, in short', 'The method, in short']]) {
    const opener = page.getByRole('button', { name });
    await opener.scrollIntoViewIfNeeded();
    await opener.click();
    const dialog = page.getByRole('dialog', { name: title });
    await expect(dialog).toBeVisible();
    expect((await dialog.innerText()).length > 200, `${title} says something`).toBeTruthy();
    if (name === 'how the walk is made') await page.screenshot({ path: shots.path('help-walk') });
    await page.keyboard.press('Escape');
    await expect(dialog).toBeHidden();
    expect(await opener.evaluate((b) => b === document.activeElement)).toBe(true);
  }
  // The close button too.
  await page.getByRole('button', { name: 'What a link carries' }).click();
  await page.locator('#help .help-close').click();
  await expect(page.locator('#help')).toBeHidden();
});

test('the page\'s scripts and markup name no repository file to the student', () => {
  const said = [];
  const files = ['index.html', ...readdirSync(join(www, 'js')).filter((f) => f.endsWith('.js')).map((f) => `js/${f}`)];
  for (const f of files) {
    readFileSync(join(www, f), 'utf8')
      .split('\n')
      .forEach((line, i) => {
        const code = line.trim();
        // Comments are for developers; strings and markup text are the student's.
        if (/^(\/\/|\*|\/\*\*|<!--)/.test(code) || /^\s*[^'"`]*\/\//.test(code.replace(/https?:\/\//g, ''))) return;
        if (/(["'`>][^"'`<]*)(docs\/[\w-]+\.md|README(\.md)?\b)/.test(code) && !/samples\/README\.md/.test(code)) said.push(`${f}:${i + 1}: ${code}`);
      });
  }
  expect(said).toEqual([]);
});
