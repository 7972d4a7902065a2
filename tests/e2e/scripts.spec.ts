import { expect, test, waitForTime } from './fixtures';

test('the code tab shows the script of the current parameters, in Python and Octave, and copies it', async ({
  page,
  context,
}) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.goto('./?model=pulley-chaos&omega=2.5');
  await waitForTime(page, 0.2);
  const panel = page.getByTestId('code-panel');
  await panel.locator('summary').click();
  const code = page.getByTestId('code-script');
  await expect(code).toContainText('solve_ivp(');
  await expect(code).toContainText('omega = 2.5');
  await expect(code).toContainText('simlab run pulley-chaos --set omega=2.5');

  // A new value rewrites the open script.
  const field = page.getByTestId('param-omega');
  await field.fill('1.5');
  await field.press('Enter');
  await expect(code).toContainText('omega = 1.5');

  await page.getByTestId('code-octave').click();
  await expect(page.getByTestId('code-octave')).toHaveAttribute('aria-selected', 'true');
  await expect(code).toContainText('ode45(');
  await expect(code).toContainText('omega = 1.5;');

  await page.getByTestId('copy-script').click();
  await expect(panel.getByRole('status')).toHaveText('Copied.');
  const copied = await page.evaluate(() => navigator.clipboard.readText());
  expect(copied).toBe(await code.textContent());
});

test('the heat plate says it has no script', async ({ page }) => {
  await page.goto('./?model=heat-plate');
  await page.getByTestId('code-panel').locator('summary').click();
  await expect(page.getByTestId('code-none')).toContainText('no short script');
  await expect(page.getByTestId('code-script')).toHaveCount(0);
});

test('an open code tab scrolls its long lines inside its box on a phone', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto('./?model=double-pendulum');
  await page.getByTestId('code-panel').locator('summary').click();
  await expect(page.getByTestId('code-script')).toContainText('solve_ivp(');
  const widths = await page.evaluate(() => ({ page: document.documentElement.scrollWidth, view: window.innerWidth }));
  expect(widths.page).toBeLessThanOrEqual(widths.view);
});
