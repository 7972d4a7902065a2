import { test as base, expect, type Page } from '@playwright/test';

/** Every page test fails on a console error, an uncaught exception or a failed request. */
export const test = base.extend<{ problems: string[] }>({
  problems: [
    async ({ page }, use) => {
      const problems: string[] = [];
      page.on('console', (message) => {
        if (message.type() === 'error' || message.type() === 'warning')
          problems.push(`console.${message.type()}: ${message.text()}`);
      });
      page.on('pageerror', (error) => problems.push(`pageerror: ${error.message}`));
      // A navigation (reload) cancels requests still in flight: that is not a failure.
      page.on('requestfailed', (request) => {
        if (request.failure()?.errorText !== 'net::ERR_ABORTED')
          problems.push(`request failed: ${request.url()} ${request.failure()?.errorText}`);
      });
      page.on('response', (response) => {
        if (response.status() >= 400) problems.push(`HTTP ${response.status()}: ${response.url()}`);
      });
      await use(problems);
      expect(problems).toEqual([]);
    },
    { auto: true },
  ],
});

export { expect };

export async function simTime(page: Page): Promise<number> {
  return Number(await page.getByTestId('sim-time').textContent());
}

/** Waits until the simulated time passes `t`. */
export async function waitForTime(page: Page, t: number): Promise<void> {
  await expect.poll(() => simTime(page), { timeout: 20_000 }).toBeGreaterThan(t);
}

/**
 * Ends the page's simulation worker from inside, as a crash or the browser's memory limit would;
 * the evaluation itself never returns.
 */
export async function killSimulationWorker(page: Page): Promise<void> {
  const worker = page.workers()[0];
  if (!worker) throw new Error('the page has no worker');
  await Promise.race([worker.evaluate(() => self.close()).catch(() => undefined), page.waitForTimeout(500)]);
}
