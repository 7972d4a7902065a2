import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium, missingChromiumMessage } from './scripts/chromium.mjs';

/** SIMLAB_PORT lets several checkouts run their browser tests side by side. */
const port = Number(process.env.SIMLAB_PORT ?? 4173);

// Debian's Chromium (browsers cannot be downloaded here), or CHROMIUM_PATH; the flags keep it off the closed network.
const chromium = findChromium();
if (!chromium) throw new Error(missingChromiumMessage());

export default defineConfig({
  testDir: 'tests/e2e',
  timeout: 60_000,
  fullyParallel: false,
  workers: 1,
  reporter: [['list'], ['json', { outputFile: 'test-results/e2e.json' }]],
  use: {
    baseURL: `http://127.0.0.1:${port}/`,
    viewport: { width: 1400, height: 1000 },
    // The lab's service worker would download the whole precache in every test; offline.spec.ts allows it.
    serviceWorkers: 'block',
    launchOptions: {
      executablePath: chromium,
      args: CHROMIUM_ARGS,
    },
  },
  webServer: {
    command: `npx vite preview --host 127.0.0.1 --port ${port} --strictPort`,
    url: `http://127.0.0.1:${port}/`,
    reuseExistingServer: !process.env.CI,
    timeout: 30_000,
  },
});
