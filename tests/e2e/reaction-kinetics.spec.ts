import { expect, test, waitForTime } from './fixtures';

test('the reader’s network shows its matrix, rank and law, and each curve beside e^{Kt}c0', async ({ page }) => {
  await page.goto('./?model=reaction-kinetics');
  await waitForTime(page, 1);
  const matrix = page.getByTestId('stoichiometry');
  await expect(matrix).toContainText('rank 3');
  await expect(matrix.locator('tbody tr')).toHaveCount(4);
  await expect(page.getByTestId('notes')).toContainText('A + B + C + D');
  // Four curves and their closed forms: the legend names the curves, each exact one dashed in its group.
  await expect(page.getByTestId('plot-concentrations').locator('.legendtext')).toHaveText(['A', 'B', 'C', 'D']);
  await expect(page.getByTestId('plot-concentrations').locator('.scatterlayer .trace')).toHaveCount(8);
});

test('a typed network brings its species’ controls; a mistake is named under the box and the text stays', async ({
  page,
}) => {
  await page.goto('./?model=reaction-kinetics&play=0');
  const box = page.getByTestId('param-network');
  await box.fill('X + Y -> Z : 2');
  await box.blur();
  await expect(page.getByTestId('param-c0_Z')).toBeVisible();
  await expect(page.getByTestId('param-c0_A')).toHaveCount(0);
  await expect(page).toHaveURL(/c0_Y=0/);
  await page.getByTestId('param-c0_Y').fill('0.5');
  await page.getByTestId('param-c0_Y').press('Enter');
  await expect(page.getByTestId('stoichiometry').locator('tbody tr')).toHaveCount(3);

  const typed = 'X + Y -> Z : 2\nZ => X : 1';
  await box.fill(typed);
  await box.blur();
  const problem = page.getByTestId('problem-network');
  await expect(problem).toContainText("line 2, column 1: expected '->' or '<=>'");
  await expect(box).toHaveValue(typed);
  await expect(box).toHaveAttribute('aria-invalid', '');
  // The run goes on with the last network that read.
  await expect(page.getByTestId('param-c0_Z')).toBeVisible();

  await box.fill('X + Y -> Z : 2\nZ -> X : 1');
  await box.press('Control+Enter');
  await expect(problem).toBeHidden();
  await expect(page.getByTestId('stoichiometry').locator('tbody tr')).toHaveCount(3);
});

test('an explicit method on Robertson’s network says it is stiff, and what to use', async ({ page }) => {
  await page.goto('./?model=reaction-kinetics&preset=robertson&ode.method=dopri5&speed=max');
  await expect(page.getByTestId('error')).toContainText('stiff for dopri5');
  await expect(page.getByTestId('error')).toContainText('an implicit method (rodas5p or radau9)');
});

// `auto` (the default, switching to rodas5p) and the other implicit method: each runs on past the
// eleven decades without a notice.
for (const method of ['auto', 'radau9'])
  test(`Robertson’s network at speed max under ${method} fills the log-t plot from a microsecond over eleven decades`, async ({
    page,
  }) => {
    await page.goto(`./?model=reaction-kinetics&preset=robertson&speed=max&ode.method=${method}`);
    await waitForTime(page, 1e11);
    const plot = page.getByTestId('plot-concentrations-log');
    // The samples are log-spaced (40 a decade from 1e-6 s), so every decade is on the plot.
    const decades = () =>
      plot.evaluate((element) => {
        const x = ((element as HTMLElement & { data?: { x?: number[] }[] }).data ?? [])[0]?.x ?? [];
        const positive = x.filter((t) => t > 0);
        return positive.length > 0 ? Math.log10(Math.max(...positive) / Math.min(...positive)) : 0;
      });
    await expect.poll(decades, { timeout: 20_000 }).toBeGreaterThan(16);
    await expect(page.getByTestId('error')).toBeHidden();
  });
