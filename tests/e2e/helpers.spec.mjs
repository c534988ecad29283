// The fixtures' own helper: every page the tests open carries the page's `test` switch.
import { test, expect, withTestSwitch } from './fixtures.mjs';

test('the test switch goes into the query, before any fragment', () => {
  expect(withTestSwitch('/')).toBe('/?test');
  expect(withTestSwitch('/#m=AbC&k=250')).toBe('/?test#m=AbC&k=250');
  expect(withTestSwitch('/?lang=en')).toBe('/?lang=en&test');
  expect(withTestSwitch('/?lang=en#m=x')).toBe('/?lang=en&test#m=x');
  expect(withTestSwitch('/?')).toBe('/?test');
  expect(withTestSwitch('http://127.0.0.1:8000/#m=x')).toBe('http://127.0.0.1:8000/?test#m=x');
  // Already there (a shared link copied from a page opened with it): unchanged.
  expect(withTestSwitch('http://127.0.0.1:8000/?test#m=x')).toBe('http://127.0.0.1:8000/?test#m=x');
  expect(withTestSwitch('/?a=1&test=&b=2')).toBe('/?a=1&test=&b=2');
  // A `?` or `test` inside the fragment is the fragment's own.
  expect(withTestSwitch('/#m=a?test')).toBe('/?test#m=a?test');
});
