import { expect, simTime, test, waitForTime } from './fixtures';

test('the run and the canvas start before Plotly has loaded; the plots join once it has', async ({ page }) => {
  let release: () => void = () => undefined;
  const held = new Promise<void>((resolve) => (release = resolve));
  // Plotly's chunk is held back until the run has moved: a page that waited for its plots would not move.
  await page.route(/plotly[^/]*\.js$/, async (route) => {
    await held;
    await route.continue();
  });
  await page.goto('./?model=pendulum');
  await waitForTime(page, 0.5);
  await expect(page.locator('.js-plotly-plot')).toHaveCount(0);
  release();
  // Plotly's parse is the page's one long task: slow on a loaded machine.
  await expect(page.getByTestId('plot-angle').locator('.main-svg').first()).toBeVisible({ timeout: 30_000 });
  expect(await simTime(page)).toBeGreaterThan(0.5);
});

test('a link may start from a preset, with its own values over it', async ({ page }) => {
  await page.goto('./?model=pendulum&preset=resonance&A=0.3');
  await expect(page.getByTestId('param-Omega')).toHaveValue('3.1');
  await expect(page.getByTestId('param-A')).toHaveValue('0.3');
  await expect(page.getByTestId('error')).toBeHidden();
  // The address bar then holds every value, so the link stands without the preset.
  await expect(page).toHaveURL(/Omega=3.1/);
  await expect(page).not.toHaveURL(/preset=/);
});

test('an unknown preset in the link is refused, naming the ones there are', async ({ page }) => {
  await page.goto('./?model=pendulum&preset=wild');
  await expect(page.getByTestId('error')).toContainText("unknown preset 'wild' for pendulum (ignored): presets are");
  await waitForTime(page, 0.2);
});

test('Reset all puts every parameter, the solver and the speed back to the defaults', async ({ page }) => {
  await page.goto('./?model=pendulum&theta0=2&alpha=0.7&ode.method=rk4&ode.dt=0.002&speed=5');
  await waitForTime(page, 0.5);
  await page.getByTestId('reset-all').click();
  await expect(page.getByTestId('param-theta0')).toHaveValue('1');
  await expect(page.getByTestId('param-alpha')).toHaveValue('0');
  await expect(page.getByTestId('solver-method')).toHaveValue('dop853');
  await expect(page.getByTestId('speed')).toHaveValue('1');
  await expect(page).toHaveURL(/theta0=1&/);
  await expect(page).toHaveURL(/ode.method=dop853/);
  await expect(page).toHaveURL(/speed=1&/);
  await waitForTime(page, 0.1);
});

test('a model whose code loads apart has its worker load that code while the page builds itself: before the stage exists', async ({
  page,
}) => {
  // When the stage is added to the page, on the clock both threads share (timeOrigin + now).
  await page.addInitScript(() => {
    new MutationObserver((_, observer) => {
      if (!document.querySelector('[data-testid="stage"]')) return;
      (window as Window & { stageAt?: number }).stageAt = performance.timeOrigin + performance.now();
      observer.disconnect();
    }).observe(document, { childList: true, subtree: true });
  });
  const workerStarted = page.waitForEvent('worker');
  await page.goto('./?model=reaction-kinetics');
  await waitForTime(page, 1e-3);
  const worker = await workerStarted;
  // The worker's own fetch of the model's code, which a worker that waited for the page's `load` would start only after the stage.
  const modelCodeAt = await worker.evaluate(() => {
    const entry = performance
      .getEntriesByType('resource')
      .find((candidate) => /\/kinetics[^/]*\.js$/.test(candidate.name));
    return entry ? performance.timeOrigin + entry.startTime : Number.NaN;
  });
  const stageAt = await page.evaluate(() => (window as Window & { stageAt?: number }).stageAt ?? Number.NaN);
  expect(modelCodeAt).toBeLessThan(stageAt);
});

test('a model link starts its simulation worker from a small first script, before the main one has arrived', async ({
  page,
}) => {
  let release: () => void = () => undefined;
  const held = new Promise<void>((resolve) => (release = resolve));
  // The main chunk is held back: a worker started from it (main.ts) could not be on its way meanwhile.
  let mainHeld = false;
  await page.route(/\/assets\/main-[^/]*\.js$/, async (route) => {
    mainHeld = true;
    await held;
    await route.continue();
  });
  const workerStarted = page.waitForEvent('worker', { timeout: 15_000 });
  const navigation = page.goto('./?model=pulley-chaos');
  const worker = await workerStarted;
  expect(worker.url()).toMatch(/sim\.worker-[^/]*\.js$/);
  // Held indeed: a main chunk named otherwise would pass by the route, and prove nothing.
  expect(mainHeld).toBe(true);
  release();
  await navigation;
  // The page takes that worker for its run: one simulation worker, and the run moves.
  await waitForTime(page, 0.1);
  expect(page.workers().filter((running) => /sim\.worker/.test(running.url()))).toHaveLength(1);
});

test("a fresh worker's first frame past t = 0 gets a longer budget, once: its code is still being compiled", async ({
  page,
}) => {
  await page.addInitScript(() => {
    const budgets: number[] = [];
    (window as Window & { advanceBudgets?: number[] }).advanceBudgets = budgets;
    const post = Object.getOwnPropertyDescriptor(Worker.prototype, 'postMessage')!.value as (
      this: Worker,
      ...args: unknown[]
    ) => void;
    Worker.prototype.postMessage = function (this: Worker, ...args: unknown[]) {
      const advance = args[0] as { kind?: string; target?: number; budgetMs?: number };
      if (advance.kind === 'advance' && (advance.target ?? 0) > 0) budgets.push(advance.budgetMs ?? Number.NaN);
      post.apply(this, args);
    };
  });
  await page.goto('./?model=reaction-kinetics');
  const advanceBudgets = () =>
    page.evaluate(() => (window as Window & { advanceBudgets?: number[] }).advanceBudgets ?? []);
  await expect.poll(async () => (await advanceBudgets()).length, { timeout: 30_000 }).toBeGreaterThan(3);
  const budgets = await advanceBudgets();
  // The first asks for more than the rest, which all ask for the same.
  expect(budgets[0]).toBeGreaterThan(budgets[1]!);
  expect(new Set(budgets.slice(1)).size).toBe(1);
});
