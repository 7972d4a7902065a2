// The built site in headless Chromium, for the page benchmarks (frames.mjs, soak.mjs): builds dist/,
// serves it with `vite preview` on SIMLAB_BENCH_PORT and launches Chromium with the tests' flags.
import { spawn, spawnSync } from 'node:child_process';
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from '../scripts/chromium.mjs';

const PORT = Number(process.env.SIMLAB_BENCH_PORT ?? 4177);
export const BASE = `http://127.0.0.1:${PORT}/`;

async function waitForServer(server) {
  for (let attempt = 0; attempt < 100; attempt++) {
    if (server.exitCode !== null)
      throw new Error(`vite preview exited (${server.exitCode}) on port ${PORT}:\n${server.errors.join('').trim()}`);
    try {
      if ((await fetch(BASE)).ok) return;
    } catch {
      // not listening yet
    }
    await new Promise((resolve) => setTimeout(resolve, 200));
  }
  throw new Error(`vite preview did not answer on ${BASE}`);
}

/**
 * Runs `work(browser)` against the freshly built site, then stops the browser and the server.
 * Without a Chromium it says so under `title` and returns: a benchmark is not a test.
 */
export async function withBuiltSite(title, work) {
  const executablePath = findChromium();
  if (!executablePath) {
    console.log(`\n${title}: skipped (no Chromium found; see the README)`);
    return;
  }
  console.log(`\n${title}:`);
  if (spawnSync('npx', ['vite', 'build', '--logLevel', 'error'], { stdio: 'inherit' }).status !== 0)
    throw new Error('vite build failed');
  const server = spawn('npx', ['vite', 'preview', '--host', '127.0.0.1', '--port', String(PORT), '--strictPort'], {
    stdio: ['ignore', 'ignore', 'pipe'],
    detached: true,
  });
  server.errors = [];
  server.stderr.on('data', (chunk) => server.errors.push(String(chunk)));
  let browser;
  try {
    await waitForServer(server);
    browser = await chromium.launch({ executablePath, args: CHROMIUM_ARGS });
    await work(browser);
  } finally {
    await browser?.close();
    if (server.exitCode === null) process.kill(-server.pid);
  }
}
