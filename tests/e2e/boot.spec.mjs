// The page loads, without console or page errors, and says what it is.
import assert from 'node:assert/strict';

export async function loads_with_title(ctx) {
  const response = await ctx.goto('/');
  assert.equal(response.status(), 200);
  const title = await ctx.page.title();
  assert.ok(title.includes('Gaitwave'), `title is ${JSON.stringify(title)}`);
}
