// `npm test`: type-check, unit and numerics tests, build, browser tests; then one closing line
// `N passed, N failed` counting every test (a failed type-check or build counts as one failure).
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync } from 'node:fs';

rmSync('test-results', { recursive: true, force: true });
mkdirSync('test-results', { recursive: true });

let passed = 0;
let failed = 0;

function step(title, command, args) {
  console.log(`\n=== ${title}: ${command} ${args.join(' ')}`);
  const result = spawnSync(command, args, { stdio: 'inherit', env: process.env });
  return result.status === 0;
}

function count(file, read) {
  if (!existsSync(file)) return false;
  const counts = read(JSON.parse(readFileSync(file, 'utf8')));
  passed += counts.passed;
  failed += counts.failed;
  return true;
}

if (step('type-check', 'npx', ['tsc', '--noEmit'])) passed++;
else failed++;

const unitOk = step('unit and numerics tests', 'npx', ['vitest', 'run', '--reporter=default', '--reporter=json', '--outputFile.json=test-results/unit.json']);
if (!count('test-results/unit.json', (r) => ({ passed: r.numPassedTests, failed: r.numFailedTests + (unitOk || r.numFailedTests > 0 ? 0 : 1) }))) failed++;

if (step('build', 'npx', ['vite', 'build'])) {
  passed++;
  const e2eOk = step('browser tests (Chromium)', 'npx', ['playwright', 'test']);
  // A frame-rate test may pass on a retry (flaky): it passed, and is named in the summary.
  const counted = count('test-results/e2e.json', (r) => {
    if (r.stats.flaky > 0) console.log(`(${r.stats.flaky} browser test(s) passed on a retry)`);
    return { passed: r.stats.expected + r.stats.flaky, failed: r.stats.unexpected + (e2eOk || r.stats.unexpected > 0 ? 0 : 1) };
  });
  if (!counted) failed++;
} else {
  failed++;
}

console.log(`\n${passed} passed, ${failed} failed`);
process.exitCode = failed === 0 ? 0 : 1;
