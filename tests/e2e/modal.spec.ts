import { dragOnStage, expect, test } from './fixtures';

/**
 * The linear-analysis plots (frequency response and mode shapes) on the two-carts and building
 * pages, and dragging their bodies to set the initial state.
 */

test('two carts: dragging cart 1 sets x1 in the controls and the link', async ({ page }) => {
  await page.goto('./?model=two-carts&play=0');
  await expect(page.getByTestId('stage')).toHaveAttribute('data-world', /scale/);
  await expect.poll(() => page.getByTestId('sim-time').textContent()).not.toBe('');
  // Cart 1 rests at 4 m and starts at x1 = 0.5: its middle is at (4.5, 0.6).
  await dragOnStage(page, [4.5, 0.6], [5.5, 0.6]);
  await expect(page).toHaveURL(/x1=1\.5(&|$)/);
  await expect(page.getByTestId('param-x1')).toHaveValue('1.5');
  // Cart 2 rests at 8 m; dragged 0.8 m to the left.
  await dragOnStage(page, [8, 0.6], [7.2, 0.6]);
  await expect(page).toHaveURL(/x2=-0\.8(&|$)/);
});

test('two carts: the frequency response marks both natural frequencies, the mode shapes both modes', async ({
  page,
}) => {
  await page.goto('./?model=two-carts');
  const response = page.getByTestId('plot-response');
  // Plotly makes the plots one task each before the run: on a loaded machine that takes a while.
  await expect(response.locator('.legendtext')).toHaveText(['|X₁/F|', '|X₂/F|'], { timeout: 30_000 });
  await expect(response.locator('.annotation-text')).toHaveText(['ω₁', 'ω₂']);
  await expect(response.locator('.ytick text').first()).toHaveText(/^(0\.0*1|1|10+|1e[−-]?\d+)$/);
  const modes = page.getByTestId('plot-modes');
  await expect(modes.locator('.annotation-text')).toHaveText([/mode 1: ω₁ = 1$/, /mode 2: ω₂ = 2\.236/]);
});

test('building: the frequency response has the four frequencies and the drive’s dot, which follows Ω_g', async ({
  page,
}) => {
  await page.goto('./?model=building&ground=sine&zeta=0.02&Omega_g=24.22');
  const response = page.getByTestId('plot-response');
  await expect(response.locator('.annotation-text')).toHaveText(['ω₁', 'ω₂', 'ω₃', 'ω₄'], { timeout: 30_000 });
  await expect(response.locator('.legendtext')).toHaveText(['roof', 'Ω = 24.2 rad/s', 'floor 4']);
  await page.getByTestId('param-Omega_g').fill('33');
  await page.getByTestId('param-Omega_g').press('Enter');
  await expect(response.locator('.legendtext')).toHaveText(['roof', 'Ω = 33 rad/s', 'floor 4']);
  await expect(page.getByTestId('plot-modes').locator('.annotation-text')).toHaveText([
    /ω₁ =\s*10\.85/,
    /ω₂ =\s*24\.22/,
    /ω₃ =\s*33\.54/,
    /ω₄ =\s*45\.63/,
  ]);
});

test('building: dragging the roof sets x1_0, undoing the drawing’s magnification', async ({ page }) => {
  await page.goto('./?model=building&ground=none&play=0');
  await expect(page.getByTestId('stage')).toHaveAttribute('data-world', /scale/);
  await expect.poll(() => page.getByTestId('sim-time').textContent()).not.toBe('');
  // At rest and unshaken, displacements are drawn ×20: the roof slab at height 12 m moved 1 m is 5 cm.
  await dragOnStage(page, [0, 12], [1, 12]);
  await expect(page).toHaveURL(/x1_0=0\.05(&|$)/);
  await expect(page.getByTestId('param-x1_0')).toHaveValue('0.05');
});

test('building: the sweep panel opens on max x1 against Ω_g and draws the steady amplitude beside the runs', async ({
  page,
}) => {
  await page.goto('./?model=building&ground=sine&zeta=0.05&play=0');
  await page.getByTestId('sweep').locator('summary').click();
  await expect(page.getByTestId('sweep').locator('summary')).toHaveText('Sweep: max x1 against Omega_g, in parallel');
  await expect(page.getByTestId('sweep-stat')).toHaveValue('max');
  await expect(page.getByTestId('sweep-observable')).toHaveValue('x1');
  for (const [name, value] of [
    ['count', '6'],
    ['t_end', '10'],
  ] as const) {
    await page.getByTestId(`sweep-${name}`).fill(value);
    await page.getByTestId(`sweep-${name}`).press('Enter');
  }
  await page.getByTestId('sweep-run').click();
  await expect(page.getByTestId('sweep-status')).toContainText('6 runs of t = 10 s', { timeout: 60_000 });
  const plot = page.getByTestId('plot-sweep');
  await expect(plot.locator('.legendtext')).toContainText([/steady roof amplitude/]);
});
