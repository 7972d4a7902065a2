// `npm test`: type-check, lint, unit and numerics tests, build, browser tests; then one closing line
// `N passed, N failed` counting every test (a failed type-check, lint or build counts as one failure),
// in the plain form CI reads. A browser test that passed only on a retry is flaky, not passed: it is
// named, and counted on the line just above the closing one.
// Chromium is looked for first: where it is missing, root gets Debian's package installed
// (SIMLAB_INSTALL_CHROMIUM=0 declines, as a user without root would), anyone else the command to run.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { INSTALL_COMMAND, findChromium, missingChromiumMessage } from './chromium.mjs';

const mayInstall = process.getuid?.() === 0 && process.env.SIMLAB_INSTALL_CHROMIUM !== '0';
let chromium;
try {
  chromium = findChromium();
  if (!chromium && mayInstall) {
    console.log(`Chromium was not found; installing Debian's package: ${INSTALL_COMMAND}`);
    spawnSync('sh', ['-c', INSTALL_COMMAND], {
      stdio: 'inherit',
      env: { ...process.env, DEBIAN_FRONTEND: 'noninteractive' },
    });
    chromium = findChromium();
  }
  if (!chromium) throw new Error(missingChromiumMessage());
} catch (error) {
  console.error(error.message);
  console.log('\n0 passed, 1 failed');
  process.exit(1);
}
console.log(`Chromium: ${chromium}`);
const env = { ...process.env, CHROMIUM_PATH: chromium };

rmSync('test-results', { recursive: true, force: true });
mkdirSync('test-results', { recursive: true });

let passed = 0;
let failed = 0;
let flaky = 0;

function step(title, command, args) {
  console.log(`\n=== ${title}: ${command} ${args.join(' ')}`);
  const result = spawnSync(command, args, { stdio: 'inherit', env });
  return result.status === 0;
}

function count(file, read) {
  if (!existsSync(file)) return false;
  const counts = read(JSON.parse(readFileSync(file, 'utf8')));
  passed += counts.passed;
  failed += counts.failed;
  flaky += counts.flaky ?? 0;
  return true;
}

/** Titles of the Playwright tests whose outcome is 'flaky' (failed, then passed on a retry). */
function flakyTitles(suites, path = []) {
  return suites.flatMap((suite) => {
    const here = suite.title ? [...path, suite.title] : path;
    const specs = (suite.specs ?? [])
      .filter((spec) => spec.tests.some((test) => test.status === 'flaky'))
      .map((spec) => [...here, spec.title].join(' › '));
    return [...specs, ...flakyTitles(suite.suites ?? [], here)];
  });
}

if (step('type-check', 'npx', ['tsc', '--noEmit'])) passed++;
else failed++;

// ESLint, then prettier --check: the one definition is package.json's `lint` script.
if (step('lint', 'npm', ['run', '--silent', 'lint'])) passed++;
else failed++;

const unitOk = step('unit and numerics tests', 'npx', [
  'vitest',
  'run',
  '--reporter=default',
  '--reporter=json',
  '--outputFile.json=test-results/unit.json',
]);
if (
  !count('test-results/unit.json', (r) => ({
    passed: r.numPassedTests,
    failed: r.numFailedTests + (unitOk || r.numFailedTests > 0 ? 0 : 1),
  }))
)
  failed++;

if (step('build', 'npx', ['vite', 'build'])) {
  passed++;
  const e2eOk = step('browser tests (Chromium)', 'npx', ['playwright', 'test']);
  const counted = count('test-results/e2e.json', (r) => {
    for (const title of flakyTitles(r.suites)) console.log(`flaky (passed only on a retry): ${title}`);
    return {
      passed: r.stats.expected,
      failed: r.stats.unexpected + (e2eOk || r.stats.unexpected > 0 ? 0 : 1),
      flaky: r.stats.flaky,
    };
  });
  if (!counted) failed++;
} else {
  failed++;
}

console.log(
  `\n${flaky > 0 ? `${flaky} flaky (passed only on a retry, not counted as passed)\n` : ''}${passed} passed, ${failed} failed`,
);
process.exitCode = failed === 0 ? 0 : 1;
