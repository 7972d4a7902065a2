import { test as base, expect, type Page } from '@playwright/test';
import type { Model } from '../../src/core/model';

/** The prefix of the console error a page logs for each Content-Security-Policy violation. */
export const CSP_VIOLATION = 'CSP violation:';

/**
 * Every page test fails on a console error, an uncaught exception, a failed request, a
 * Content-Security-Policy violation or a dialog (an alert() is how an injected script shows itself).
 */
export const test = base.extend<{ problems: string[] }>({
  problems: [
    async ({ page }, use) => {
      const problems: string[] = [];
      // In every frame, before the page's own scripts: a violation becomes a console error.
      await page.addInitScript((prefix) => {
        document.addEventListener('securitypolicyviolation', (event) =>
          console.error(`${prefix} ${event.effectiveDirective} refused ${event.blockedURI || 'inline code'}`),
        );
      }, CSP_VIOLATION);
      page.on('dialog', (dialog) => {
        problems.push(`dialog: ${dialog.type()} ${dialog.message()}`);
        void dialog.dismiss();
      });
      page.on('console', (message) => {
        // Playwright's own word, logged where its `serviceWorkers: 'block'` (playwright.config.ts)
        // refuses the lab's service worker: the harness speaking, not the page.
        if (message.text() === 'Service Worker registration blocked by Playwright') return;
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
 * Waits until the page's run has something to show: its time past `t`, or, for a table (which
 * has no clock), its rows in the plots.
 */
export async function waitForData(page: Page, model: Pick<Model, 'kind'>, t = 0): Promise<void> {
  if (model.kind !== 'table') return waitForTime(page, t);
  await expect
    .poll(async () => Number((await page.locator('.plots').getAttribute('data-samples')) ?? 0), { timeout: 20_000 })
    .toBeGreaterThan(0);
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

/** The stage's world-to-screen mapping, as the canvas publishes it (see Stage.fit). */
interface StageMapping {
  readonly xMin: number;
  readonly yMax: number;
  readonly scale: number;
  readonly offsetX: number;
  readonly offsetY: number;
}

/** Where the world point (x, y) of the stage is on the page, in CSS pixels. */
export async function stagePoint(page: Page, [x, y]: readonly [number, number]): Promise<{ x: number; y: number }> {
  const canvas = page.getByTestId('stage');
  const box = (await canvas.boundingBox())!;
  const mapping = JSON.parse((await canvas.getAttribute('data-world'))!) as StageMapping;
  return {
    x: box.x + mapping.offsetX + (x - mapping.xMin) * mapping.scale,
    y: box.y + mapping.offsetY + (mapping.yMax - y) * mapping.scale,
  };
}

/** Drags with the mouse on the stage from one world point to another, in a few moves, as a reader would. */
export async function dragOnStage(
  page: Page,
  from: readonly [number, number],
  to: readonly [number, number],
): Promise<void> {
  const start = await stagePoint(page, from);
  const end = await stagePoint(page, to);
  await page.mouse.move(start.x, start.y);
  await page.mouse.down();
  await page.mouse.move(end.x, end.y, { steps: 8 });
  await page.mouse.up();
}
