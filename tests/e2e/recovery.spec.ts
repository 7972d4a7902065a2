import type { Page } from '@playwright/test';
import { expect, killSimulationWorker, simTime, test, waitForTime } from './fixtures';

/** Issue 9: the page never shows "Pause" over a dead, stuck or failed run, and a lost worker is replaced. */

/** The simulated times a plot has drawn, for every trace (Plotly keeps its data on the element). */
async function plottedTimes(page: Page, testId: string): Promise<number[][]> {
  return page
    .getByTestId(testId)
    .evaluate((element) =>
      ((element as unknown as { data?: { x?: ArrayLike<number> }[] }).data ?? []).map((trace) =>
        Array.from(trace.x ?? []),
      ),
    );
}

const observableText = (page: Page, name: string) => page.getByTestId(`observable-${name}`).textContent();

test('a worker that dies is replaced, the run is replayed to where it was and goes on, no sample twice', async ({
  page,
}) => {
  await page.goto('./?model=pendulum');
  await waitForTime(page, 2);
  const killed = Date.now();
  const before = await simTime(page);
  await killSimulationWorker(page);
  const alert = page.getByTestId('error');
  await expect(alert).toContainText('The simulation worker stopped', { timeout: 20_000 });
  await expect(alert).toContainText('goes on from there', { timeout: 30_000 });
  await waitForTime(page, before + 1);
  console.log(`recovery: the time moved past the lost worker's ${before} s ${Date.now() - killed} ms after the kill`);
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'true');
  await expect(page.getByTestId('status')).toHaveText('');
  // The history is the page's: the replay added nothing to it, and the new frames follow on.
  const plots = page.locator('[data-testid^="plot-"]');
  const plotId = (await plots.first().getAttribute('data-testid'))!;
  await expect
    .poll(async () => Math.max(...(await plottedTimes(page, plotId)).flat()), { timeout: 20_000 })
    .toBeGreaterThan(before + 0.5);
  for (const times of await plottedTimes(page, plotId))
    for (let i = 1; i < times.length; i++) expect(times[i]!).toBeGreaterThan(times[i - 1]!);
});

test('a worker that dies while paused is restored to the same state, paint strokes included', async ({ page }) => {
  await page.goto('./?model=heat-plate&T_bottom=0&play=0&speed=50');
  await expect(page.getByTestId('observable-T_max')).toHaveText('0', { timeout: 20_000 });
  await page.getByTestId('paint-mode').selectOption('paint-temperature');
  await page.getByTestId('paint-value').fill('800');
  await page.getByTestId('paint-value').press('Enter');
  const stroke = async (x: number, y: number) => {
    // Measured each time: the alert above the stage moves it down the page.
    const box = (await page.getByTestId('stage').boundingBox())!;
    await page.mouse.move(box.x + box.width * x, box.y + box.height * y);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * (x + 0.03), box.y + box.height * (y + 0.02), { steps: 4 });
    await page.mouse.up();
  };
  const steps = async (count: number) => {
    for (let i = 0; i < count; i++) {
      const t = await simTime(page);
      await page.getByTestId('step').click();
      await waitForTime(page, t);
    }
  };
  const readings = async () => ({
    t: await simTime(page),
    T_max: await observableText(page, 'T_max'),
    T_mean: await observableText(page, 'T_mean'),
    T_center: await observableText(page, 'T_center'),
    stats: await page.getByTestId('stats').textContent(),
  });
  // The same strokes and steps twice: once with the worker killed in the middle, once without.
  const session = async (kill: boolean) => {
    await stroke(0.3, 0.45);
    await expect.poll(async () => Number(await observableText(page, 'T_max'))).toBeGreaterThan(100);
    await steps(3);
    await stroke(0.4, 0.55);
    await steps(2);
    if (kill) {
      const shown = await readings();
      await killSimulationWorker(page);
      await expect(page.getByTestId('error')).toContainText('goes on from there', { timeout: 30_000 });
      expect(await readings()).toEqual(shown);
    }
    await steps(2);
    return readings();
  };
  const recovered = await session(true);
  await page.getByTestId('reset').click();
  await expect(page.getByTestId('sim-time')).toHaveText('0.000');
  await expect(page.getByTestId('observable-T_max')).toHaveText('0');
  const uninterrupted = await session(false);
  expect(recovered).toEqual(uninterrupted);
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
});

test('a load that fails leaves no run: the error shows, the transport is stopped, the next good load runs', async ({
  page,
}) => {
  await page.goto('./?model=heat-plate&speed=max');
  await waitForTime(page, 10);
  // The worker runs out of memory for a 33 × 65 grid (its state: 2145 values).
  await page.workers()[0]!.evaluate(() => {
    const Real = self.Float64Array;
    self.Float64Array = new Proxy(Real, {
      construct(target, args: unknown[]) {
        if (args[0] === 33 * 65) throw new RangeError('Array buffer allocation failed');
        return Reflect.construct(target, args) as object;
      },
    });
  });
  const nx = page.getByTestId('param-nx');
  await nx.fill('33');
  await nx.press('Enter');
  const status = page.getByTestId('status');
  await expect(status).toContainText('Stopped: the run could not start: Array buffer allocation failed');
  await expect(page.getByTestId('error')).toContainText('Array buffer allocation failed');
  const play = page.getByTestId('play');
  await expect(play).toHaveAttribute('aria-pressed', 'false');
  await expect(play).toHaveText('▶ Play');
  await expect(play).toBeDisabled();
  await expect(page.getByTestId('sim-time')).toHaveText('0.000');
  // Play does not pretend: the keyboard cannot start it either.
  await page.locator('body').press(' ');
  await expect(play).toHaveAttribute('aria-pressed', 'false');
  await page.waitForTimeout(300);
  await expect(page.getByTestId('sim-time')).toHaveText('0.000');
  // The old run is gone, not running on under the new settings; a good value starts a run.
  await nx.fill('65');
  await nx.press('Enter');
  await expect(status).toHaveText('');
  await expect(play).toBeEnabled();
  // The failure paused the page; the new run waits for Play.
  await expect(play).toHaveAttribute('aria-pressed', 'false');
  await play.click();
  await waitForTime(page, 5);
});

test('a first frame that fails is an error of that run, and the transport says it never started', async ({ page }) => {
  await page.goto('./?model=pulley-chaos');
  await waitForTime(page, 0.5);
  await page.workers()[0]!.evaluate(() => {
    self.performance.now = () => {
      throw new Error('the clock failed');
    };
  });
  await page.getByTestId('reset').click();
  await expect(page.getByTestId('status')).toContainText('Stopped: the run could not start: the clock failed');
  await expect(page.getByTestId('play')).toBeDisabled();
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
  await expect(page.getByTestId('sim-time')).toHaveText('0.000');
});

const STUCK = './?model=heat-plate&nx=1025&ny=1025&solver=jacobi&tol=1e-12&dt=1000000&scheme=implicit&speed=max';

test('a step that takes minutes: a new grid replaces the stuck worker and runs', async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto(STUCK);
  await expect(page.getByTestId('worker-status')).toContainText('waiting for the worker', { timeout: 30_000 });
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'true');
  const alert = page.getByTestId('error');
  const nx = page.getByTestId('param-nx');
  await nx.fill('65');
  const changed = Date.now();
  await nx.press('Enter');
  await expect(alert).toContainText('replaced by a fresh one, which started the run afresh');
  console.log(`deadline: nx = 65 replaced the stuck worker ${Date.now() - changed} ms after the change`);
  // 65 × 1025 is stuck as well, if less: the next change is answered the same way.
  const ny = page.getByTestId('param-ny');
  await ny.fill('65');
  await ny.press('Enter');
  const shown = Date.now();
  await waitForTime(page, 0);
  console.log(`deadline: the 65 × 65 run showed its first step ${Date.now() - shown} ms after the ny change`);
  await expect(page.getByTestId('worker-status')).toHaveText('');
});

test('a step that takes minutes: Pause replaces the stuck worker and the page stops at the last frame', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await page.goto(STUCK);
  await expect(page.getByTestId('worker-status')).toContainText('waiting for the worker', { timeout: 30_000 });
  const paused = Date.now();
  await page.getByTestId('play').click();
  const alert = page.getByTestId('error');
  await expect(alert).toContainText('replaced by a fresh one');
  console.log(`deadline: pause replaced the stuck worker ${Date.now() - paused} ms after the click`);
  await expect(alert).toContainText('restored at t = 0 s', { timeout: 30_000 });
  console.log(`deadline: pause restored the run at t = 0 ${Date.now() - paused} ms after the click`);
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
  await expect(page.getByTestId('worker-status')).toHaveText('');
  await expect(page.getByTestId('sim-time')).toHaveText('0.000');
  // Reset is answered too, with the stuck settings as they are.
  await page.getByTestId('reset').click();
  await expect(page.getByTestId('sim-time')).toHaveText('0.000');
  await expect(page.getByTestId('status')).toHaveText('');
});

test('a run that fails stops: the transport says so and why, and Play does not pretend to run', async ({ page }) => {
  const robin = ['left', 'right', 'bottom', 'top'].map((edge) => `bc_${edge}=robin&h_${edge}=50`).join('&');
  await page.goto(`./?model=heat-plate&T0=100&${robin}&scheme=explicit&dt=0.7324&speed=max`);
  const status = page.getByTestId('status');
  await expect(status).toContainText('Stopped:', { timeout: 30_000 });
  expect((await status.textContent())!.length).toBeGreaterThan('Stopped: '.length + 10);
  const play = page.getByTestId('play');
  await expect(play).toHaveAttribute('aria-pressed', 'false');
  await expect(play).toBeDisabled();
  const stoppedAt = await simTime(page);
  await page.locator('body').press(' ');
  await page.waitForTimeout(300);
  await expect(play).toHaveAttribute('aria-pressed', 'false');
  expect(await simTime(page)).toBe(stoppedAt);
  for (const name of ['T_max', 'T_mean', 'T_center'])
    expect(Number.isFinite(Number(await observableText(page, name)))).toBe(true);
});

test('an ODE run that blows up stops the same way', async ({ page }) => {
  await page.goto('./?model=kuramoto&M=0.01');
  await expect(page.getByTestId('status')).toContainText('Stopped:', { timeout: 20_000 });
  await expect(page.getByTestId('status')).toContainText('non-finite');
  await expect(page.getByTestId('play')).toBeDisabled();
  await expect(page.getByTestId('play')).toHaveText('▶ Play');
});
