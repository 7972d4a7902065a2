import { strings } from '../../src/ui/strings';
import { expect, test, waitForTime } from './fixtures';

test.describe('the preset menu', () => {
  test('names the preset the parameters equal, and the placeholder once one differs', async ({ page }) => {
    // The link holds exactly the values of the stable-clearing preset, each given by name.
    await page.goto('./?model=power-grid&D1=0&D2=0&t_fault=1&t_clear=2.29&play=0');
    const menu = page.getByTestId('preset');
    await expect(menu).toHaveValue('stable-clearing');
    const damping = page.getByTestId('param-D1');
    await damping.fill('0.5');
    await damping.press('Enter');
    await expect(menu).toHaveValue('');
    await expect(menu.locator('option:checked')).toHaveText('Choose a preset…');
    await damping.fill('0');
    await damping.press('Enter');
    await expect(menu).toHaveValue('stable-clearing');
  });

  test('shows a preset picked from it, and the defaults’ preset after a reset to them', async ({ page }) => {
    await page.goto('./?model=parabola-ball&play=0');
    const menu = page.getByTestId('preset');
    await expect(menu).toHaveValue('default');
    await menu.selectOption('throw');
    await expect(menu).toHaveValue('throw');
    await expect(page.getByTestId('param-vx0')).toHaveValue('2');
    // Picking the placeholder changes nothing, so the menu goes back to the preset in force.
    await menu.selectOption('');
    await expect(menu).toHaveValue('throw');
    await menu.selectOption('default');
    await expect(menu).toHaveValue('default');
  });
});

test.describe('sliders over wide ranges', () => {
  test('the clearing time steps by hundredths of a second with the keys, either side of the critical time', async ({
    page,
  }) => {
    await page.goto('./?model=power-grid&D1=0&D2=0&t_fault=1&t_clear=2.29&play=0');
    const slider = page.getByTestId('slider-t_clear');
    await slider.focus();
    for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
    await expect(page.getByTestId('param-t_clear')).toHaveValue('2.34');
    await expect(page).toHaveURL(/t_clear=2\.34(&|$)/);
    await expect(page.getByTestId('preset')).toHaveValue('late-clearing');
    await page.keyboard.press('Home');
    await expect(page.getByTestId('error')).toContainText('t_clear = 0 s comes before t_fault = 1 s');
    await expect(page.getByTestId('param-t_clear')).toHaveValue('2.34');
  });

  test('the fault time has a position for 1.3 s and one for every hundredth beside it, and 10,000 s at the end', async ({
    page,
  }) => {
    await page.goto('./?model=power-grid&t_fault=10&t_clear=10000&play=0');
    const slider = page.getByTestId('slider-t_fault');
    const field = page.getByTestId('param-t_fault');
    await slider.focus();
    await page.keyboard.press('ArrowLeft');
    await expect(field).toHaveValue('9.99');
    // From 9.99 s down to 1.00 s is the 899 positions of one decade; 1.3 s is 30 hundredths above it.
    await slider.fill(String(Number(await slider.inputValue()) - 899 + 30));
    await expect(field).toHaveValue('1.3');
    await page.keyboard.press('ArrowRight');
    await expect(field).toHaveValue('1.31');
    await page.keyboard.press('End');
    await expect(field).toHaveValue('10000');
  });

  test('a random seed is a number field alone', async ({ page }) => {
    await page.goto('./?model=kuramoto&play=0');
    await expect(page.getByTestId('param-seed')).toBeVisible();
    await expect(page.getByTestId('slider-seed')).toHaveCount(0);
    await expect(page.getByTestId('slider-K')).toBeVisible();
  });
});

test.describe('a decimal comma', () => {
  test('in a field is refused with the number written with a point, and the last good value stays', async ({
    page,
  }) => {
    await page.goto('./?model=pendulum&play=0');
    const field = page.getByTestId('param-L');
    await field.fill('2,5');
    await field.press('Enter');
    await expect(page.getByTestId('error')).toContainText(
      'L=2,5 is not allowed: L must be a number from 0.1 to 5 m, written with a decimal point (use 2.5)',
    );
    await expect(field).toHaveValue('1');
    await expect(page).not.toHaveURL(/L=2/);
  });

  test('in the link is refused with the hint, and the default runs', async ({ page }) => {
    await page.goto('./?model=pendulum&L=2%2C5');
    await expect(page.getByTestId('error')).toContainText('written with a decimal point (use 2.5)');
    await expect(page.getByTestId('param-L')).toHaveValue('1');
  });
});

test.describe('readouts', () => {
  test('name each observable in words with its unit', async ({ page }) => {
    await page.goto('./?model=power-grid');
    await expect(page.getByTestId('observable-label-delta12')).toHaveText('angle δ₁₂ = δ₁ − δ₂ (rad)');
    await expect(page.getByTestId('observable-label-E')).toHaveText('energy E (per unit) (p.u.)');
    await waitForTime(page, 0.2);
    expect(Number(await page.getByTestId('observable-delta12').textContent())).toBeCloseTo(Math.asin(0.5), 4);
    await page.goto('./?model=kuramoto&play=0');
    await expect(page.getByTestId('observable-label-psi')).toHaveText('mean phase ψ (rad)');
    await expect(page.getByTestId('observable-label-r')).toHaveText('order parameter r');
  });

  test('follow the analogy: the drive of a series circuit is a voltage', async ({ page }) => {
    await page.goto('./?model=msd&play=0');
    await expect(page.getByTestId('observable-label-F')).toHaveText('force F(t) (N)');
    await page.getByTestId('param-analogy').selectOption('series-rlc');
    await expect(page.getByTestId('observable-label-F')).toHaveText(/\(V\)$/);
  });

  test('give a drift from 0 absolute, with its unit, and a drift from a non-zero value relative', async ({ page }) => {
    // Started at rest at the bottom, E0 = 0, then driven: a relative drift would divide by 0.
    await page.goto('./?model=pendulum&theta0=0&A=1.5');
    await waitForTime(page, 3);
    await page.getByTestId('play').click();
    await expect(page.getByTestId('drift-label-E')).toHaveText('ΔE (J/kg), absolute: E₀ = 0');
    const shown = Number(await page.getByTestId('drift-E').evaluate((element) => element.firstChild?.textContent));
    const energy = Number(await page.getByTestId('observable-E').textContent());
    // Absolute from 0: the drift is the energy itself, to the digits shown.
    expect(energy).toBeGreaterThan(0);
    expect(Math.abs(shown - energy)).toBeLessThanOrEqual(0.01 * energy);
    // The drift plot's axis says the same.
    await expect(page.getByTestId('plot-drift').locator('.ytitle')).toHaveText(strings.plots.driftTitle.all, {
      timeout: 20_000,
    });

    await page.goto('./?model=pulley-chaos');
    await waitForTime(page, 0.1);
    await expect(page.getByTestId('drift-label-H')).toHaveText('ΔH/|H₀| (relative)');
    await expect(page.getByTestId('plot-drift').locator('.ytitle')).toHaveText(strings.plots.driftTitle.none, {
      timeout: 20_000,
    });
  });

  test('give the heat plate’s mean temperature drift in °C, whatever T_mean₀ is', async ({ page }) => {
    await page.goto('./?model=heat-plate');
    await waitForTime(page, 10);
    await page.getByTestId('play').click();
    await expect(page.getByTestId('drift-label-T_mean')).toHaveText('ΔT_mean (°C), absolute: T_mean₀ = 0.775');
    const shown = Number(await page.getByTestId('drift-T_mean').evaluate((element) => element.firstChild?.textContent));
    const mean = Number(await page.getByTestId('observable-T_mean').textContent());
    expect(Math.abs(shown - (mean - 0.775146484375))).toBeLessThanOrEqual(0.01 * mean);
  });
});
