import { dragOnStage, expect, simTime, stagePoint, test, waitForTime } from './fixtures';

/** The pendulum is the seam's example: its bob at (L sin θ, −L cos θ) with L = 1. */
const bob = (theta: number): [number, number] => [Math.sin(theta), -Math.cos(theta)];

test('dragging the bob sets θ0 in the controls and the link, and the run starts there', async ({ page }) => {
  await page.goto('./?model=pendulum&play=0');
  await expect(page.getByTestId('stage')).toHaveAttribute('data-world', /scale/);
  // The first frame is drawn: before it there is no bob to take (the clock reads 0.000 from the start).
  await expect(page.getByTestId('stage-description')).toHaveText(/^t = 0 s/, { timeout: 30_000 });
  await dragOnStage(page, bob(1), bob(-0.5));
  await expect(page).toHaveURL(/theta0=-0\.5(&|$)/);
  await expect(page.getByTestId('param-theta0')).toHaveValue('-0.5');
  // Paused before, paused after: the new run waits at t = 0.
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
  expect(await simTime(page)).toBe(0);
});

test('a drag while playing pauses the run and resumes it from the new start on release', async ({ page }) => {
  // Slowly enough that the bob is still within a few pixels of θ0 = 1 when the pointer goes down.
  await page.goto('./?model=pendulum&speed=0.05');
  await waitForTime(page, 0.01);
  await dragOnStage(page, bob(1), bob(2));
  await expect(page).toHaveURL(/theta0=2(&|$)/);
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'true');
  await waitForTime(page, 0.02);
});

test('the closed form is drawn dashed beside θ, with its difference on a log axis', async ({ page }) => {
  await page.goto('./?model=pendulum&theta0=0.2');
  await waitForTime(page, 2);
  const angle = page.getByTestId('plot-angle');
  await expect(angle.locator('.legendtext')).toHaveText(['θ', 'θ exact']);
  await expect(angle.locator('.scatterlayer .trace').nth(1).locator('path.js-line')).toHaveAttribute(
    'style',
    /stroke-dasharray/,
  );
  const difference = page.getByTestId('plot-closed-form');
  await expect(difference).toBeVisible();
  await expect(difference.locator('.ytick text').first()).toHaveText(/^10|^1e/);
});

test('a finger drags the bob as the mouse does, and the page does not scroll under it', async ({ page }) => {
  await page.goto('./?model=pendulum&play=0');
  await expect(page.getByTestId('stage')).toHaveAttribute('data-world', /scale/);
  await expect(page.getByTestId('stage')).toHaveCSS('touch-action', 'none');
  // A body can be picked up once the run's first frame is on screen.
  await expect.poll(() => page.getByTestId('sim-time').textContent()).not.toBe('');
  const from = await stagePoint(page, bob(1));
  const to = await stagePoint(page, bob(0.3));
  // Real touch input, as a phone's browser delivers it (Chromium turns it into pointer events of type touch).
  const session = await page.context().newCDPSession(page);
  const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', point: { x: number; y: number } | null) =>
    session.send('Input.dispatchTouchEvent', { type, touchPoints: point ? [point] : [] });
  await touch('touchStart', from);
  for (let i = 1; i <= 6; i++)
    await touch('touchMove', { x: from.x + ((to.x - from.x) * i) / 6, y: from.y + ((to.y - from.y) * i) / 6 });
  await touch('touchEnd', null);
  await expect(page).toHaveURL(/theta0=0\.3(&|$)/);
});
