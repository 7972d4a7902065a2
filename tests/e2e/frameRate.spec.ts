import type { Page } from '@playwright/test';
import { expect, simTime, test } from './fixtures';

// These tests measure frame rate and main-thread tasks on a shared, noisy machine: a run may be
// retried (up to three times), and a real regression fails every try.
test.describe.configure({ retries: 3 });

type Watched = { longTasks: number[]; frames: number };

/** Counts animation frames and records long tasks from the page's first script on. */
async function watchFrames(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const w = window as unknown as Watched;
    w.longTasks = [];
    w.frames = 0;
    new PerformanceObserver((list) => list.getEntries().forEach((entry) => w.longTasks.push(entry.duration))).observe({ entryTypes: ['longtask'] });
    const count = () => {
      w.frames++;
      requestAnimationFrame(count);
    };
    requestAnimationFrame(count);
  });
}

/** Opens a page, waits until its plots exist and the run has warmed up for two seconds. */
async function openWarm(page: Page, query: string, plotId: string): Promise<void> {
  await watchFrames(page);
  await page.goto(query);
  await expect(page.getByTestId(`plot-${plotId}`).locator('.main-svg').first()).toBeVisible({ timeout: 20_000 });
  await page.waitForTimeout(2000);
}

/** Frames per second and the long tasks seen over the next `ms` milliseconds. */
async function measure(page: Page, ms: number): Promise<{ fps: number; longTasks: number[] }> {
  const start = await page.evaluate(() => {
    const w = window as unknown as Watched;
    w.longTasks = [];
    return { frames: w.frames, time: performance.now() };
  });
  await page.waitForTimeout(ms);
  const end = await page.evaluate(() => {
    const w = window as unknown as Watched;
    return { frames: w.frames, time: performance.now(), longTasks: w.longTasks };
  });
  return { fps: ((end.frames - start.frames) * 1000) / (end.time - start.time), longTasks: end.longTasks };
}

test('with the pulley running the page holds 60 fps and no task takes over 50 ms', async ({ page }) => {
  await openWarm(page, './?model=pulley-chaos', 'drift');
  const { fps, longTasks } = await measure(page, 4000);
  expect(fps).toBeGreaterThan(55);
  expect(longTasks).toEqual([]);
  await expect(page.getByTestId('clock-status')).toHaveText('');
});

test('the heat plate at full speed holds 60 fps with no long task', async ({ page }) => {
  await openWarm(page, './?model=heat-plate&speed=max', 'residual');
  const before = await simTime(page);
  const { fps, longTasks } = await measure(page, 3000);
  expect(fps).toBeGreaterThan(55);
  expect(longTasks).toEqual([]);
  // The physics ran far faster than real time: many steps a frame.
  expect((await simTime(page)) - before).toBeGreaterThan(300);
});

test('a 257 × 257 plate keeps the page at 60 fps', async ({ page }) => {
  await openWarm(page, './?model=heat-plate&nx=257&ny=257', 'residual');
  const { fps, longTasks } = await measure(page, 3000);
  expect(fps).toBeGreaterThan(55);
  expect(longTasks).toEqual([]);
});

test('the Kuramoto ring with 10,000 oscillators drawn holds 60 fps with no long task', async ({ page }) => {
  await openWarm(page, './?model=kuramoto&N=10000&K=2', 'sweep');
  const { fps, longTasks } = await measure(page, 3000);
  expect(fps).toBeGreaterThan(55);
  expect(longTasks).toEqual([]);
  await expect(page.getByTestId('clock-status')).toHaveText('');
});

test('the sweep of 20 K values takes less time on two workers than on one', async ({ page }) => {
  test.skip((await page.evaluate(() => navigator.hardwareConcurrency)) < 2, 'one core: nothing to scale over');
  await page.goto('./?model=kuramoto&N=2000&play=0');
  await page.getByTestId('sweep').locator('summary').click();
  await page.getByTestId('sweep-t_end').fill('100');
  await page.getByTestId('sweep-t_end').press('Enter');
  const sweep = async (workers: number) => {
    await page.getByTestId('sweep-workers').fill(String(workers));
    await page.getByTestId('sweep-workers').press('Enter');
    await page.getByTestId('sweep-run').click();
    await expect(page.getByTestId('sweep-status')).toContainText(`20 runs of t = 100 s on ${workers} worker`, { timeout: 120_000 });
    return Number(await page.getByTestId('sweep-status').getAttribute('data-seconds'));
  };
  const one = await sweep(1);
  const two = await sweep(2);
  console.log(`sweep of 20 K values: ${one.toFixed(2)} s on one worker, ${two.toFixed(2)} s on two (${(one / two).toFixed(2)}×)`);
  expect(two).toBeLessThan(0.75 * one);
});
