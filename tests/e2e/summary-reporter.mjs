// The closing line a CI reader parses: `N passed, N failed` alone on a line (`, N skipped`
// follows when a test was skipped). Runs beside the `list` reporter, which prints the details.
//
// A test counts once, by its final outcome; an error outside any test (the web server did not
// start, a spec failed to load) counts as one failure each, so a run that could not test
// anything never reads `0 passed, 0 failed`.

export default class SummaryReporter {
  constructor() {
    this.outcomes = new Map();
    this.errors = 0;
  }

  printsToStdio() {
    // The list reporter owns the terminal; this one adds a single line at the end.
    return false;
  }

  onTestEnd(test) {
    this.outcomes.set(test.id, test.outcome());
  }

  onError() {
    this.errors += 1;
  }

  onEnd(result) {
    const count = (outcome) => [...this.outcomes.values()].filter((o) => o === outcome).length;
    const passed = count('expected');
    const skipped = count('skipped');
    // `flaky` cannot happen with retries 0; should retries come back, a flaky test is no pass.
    let failed = count('unexpected') + count('flaky') + this.errors;
    if (failed === 0 && result.status !== 'passed') failed = 1; // interrupted, timed out
    const line = `${passed} passed, ${failed} failed${skipped ? `, ${skipped} skipped` : ''}`;
    process.stdout.write(`${line}\n`);
  }
}
