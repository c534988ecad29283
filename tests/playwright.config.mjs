// The browser end-to-end tests of the Gaitwave page (step 7 of `cargo xtask test`):
//
//   cd tests && npx playwright test [file filter] [-g title]
//
// The wasm package must be built first (`cargo xtask build`). `webServer` starts the xtask's
// own static server on a free port (`cargo xtask serve-only --port 0`) and reads the port from
// the line it prints; Playwright exports that named group as GAITWAVE_E2E_PORT to the workers,
// which load this file again and so get the right baseURL. The tests drive Debian's Chromium:
// Playwright's own browser download reaches outside the registries.
import { defineConfig } from '@playwright/test';

// Debian's Chromium (`cargo xtask test` installs it when missing).
const executablePath = process.env.CHROMIUM_PATH || '/usr/bin/chromium';
// --no-sandbox because CI runs as root; the networking flags stop Chromium from trying
// hosts this machine cannot reach.
const chromiumArgs = [
  '--headless',
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
];

export default defineConfig({
  testDir: './e2e',
  testMatch: '*.spec.mjs',
  // The page's own modules (state.spec.mjs imports www/js/state.js) load as Node loads them,
  // untouched by Playwright's test-file transform, which would take them for CommonJS.
  build: { external: ['**/www/**'] },
  // Traces and failure screenshots (git-ignored); the labelled screenshots the tests take
  // themselves go to tests/screenshots/ (see e2e/fixtures.mjs).
  outputDir: './e2e-output',
  // The machine has 2 cores, and some tests measure the page's timing: one test at a time,
  // files in name order, tests in file order.
  workers: 1,
  fullyParallel: false,
  // Every failure is a failure: nothing is retried, so nothing is hidden.
  retries: 0,
  forbidOnly: !!process.env.CI,
  timeout: 60000,
  reporter: [['list'], ['./e2e/summary-reporter.mjs']],
  webServer: {
    command: 'cargo xtask serve-only --port 0',
    wait: { stdout: /at http:\/\/127\.0\.0\.1:(?<gaitwave_e2e_port>\d+)\// },
    reuseExistingServer: false,
    // cargo may have to compile the xtask first.
    timeout: 180000,
    stdout: 'ignore',
    stderr: 'pipe',
  },
  use: {
    baseURL: `http://127.0.0.1:${process.env.GAITWAVE_E2E_PORT}`,
    browserName: 'chromium',
    headless: true,
    launchOptions: { executablePath, args: chromiumArgs },
    viewport: { width: 1280, height: 900 },
    // playwright-core's library defaults, which the tests were written against.
    actionTimeout: 30000,
    navigationTimeout: 30000,
    // A failed test keeps its trace (actions, DOM snapshots, console, network), without the
    // trace's screencast: on this 2-core machine that alone took the big file's worker from
    // 2.8-4.3 s to 7.2-7.4 s, gave the page 56-104 ms main-thread tasks (0 without) and the
    // walk 48 instead of 60 fps, figures the specs print. The failure screenshot is still taken.
    trace: { mode: 'retain-on-failure', screenshots: false },
    screenshot: { mode: 'only-on-failure', fullPage: true },
    video: 'off',
  },
});
