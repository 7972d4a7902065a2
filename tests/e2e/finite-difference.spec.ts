import { expect, test, waitForData } from './fixtures';

const model = { kind: 'table' } as const;

test('a table has no clock: no transport, no readouts, and the keyboard’s play does nothing', async ({ page }) => {
  await page.goto('./?model=finite-difference');
  await waitForData(page, model);
  await expect(page.locator('.plots')).toHaveAttribute('data-samples', String(12 * 20 + 1));
  await expect(page.locator('.transport')).toBeHidden();
  await expect(page.locator('.readouts')).toBeHidden();
  await expect(page).not.toHaveURL(/play=|speed=/);
  await page.keyboard.press(' ');
  await expect(page).not.toHaveURL(/play=1/);
  // The notes hold the exact derivatives and the fitted slopes, 1, 1, 2, 2 and 4.
  const notes = page.getByTestId('notes');
  await expect(notes).toContainText('f′(x) = cos(x)');
  for (const slope of ['1.001', '0.999', '2.000', '4.000']) await expect(notes).toContainText(slope);
  // Five curves and a diamond at each optimal h.
  await expect(page.getByTestId('plot-errors').locator('.legendtext')).toHaveText([
    'forward',
    'backward',
    'central',
    'central, f″',
    'Richardson',
  ]);
  await expect(page.getByTestId('plot-errors').locator('.scatterlayer .trace')).toHaveCount(10);
});

test('a typed function is differentiated at once; a mistake is named under the box and the text stays', async ({
  page,
}) => {
  await page.goto('./?model=finite-difference');
  await waitForData(page, model);
  const box = page.getByTestId('param-f');
  await box.fill('x^3');
  await box.press('Control+Enter');
  await expect(page).toHaveURL(/f=x%5E3/);
  await expect(page.getByTestId('notes')).toContainText('f′ = 3');
  await expect(page.getByTestId('notes')).toContainText('f″ = 6');

  await box.fill('sin(x');
  await box.blur();
  await expect(page.getByTestId('problem-f')).toContainText('column 6');
  await expect(box).toHaveValue('sin(x');
  // The page goes on with the last function that read.
  await expect(page.getByTestId('notes')).toContainText('f′ = 3');

  await box.fill('log(x)');
  await box.press('Control+Enter');
  await expect(page.getByTestId('problem-f')).toContainText('finite on [x0 − 1, x0 + 1]');
});

test('an embed shows the stage and the error plot, and t= is named as not applying', async ({ page }) => {
  await page.setViewportSize({ width: 960, height: 540 });
  await page.goto('./?model=finite-difference&embed=1&t=3');
  await waitForData(page, model);
  await expect(page.getByTestId('plot-errors')).toBeVisible();
  await expect(page.getByTestId('plot-local-slopes')).toHaveCount(0);
  await expect(page.getByTestId('error')).toContainText('t=3 does not apply to finite-difference');
});

test('a deck’s simlab:play is answered: a table has no clock to play', async ({ page }) => {
  await page.goto('./?model=finite-difference');
  await waitForData(page, model);
  await page.evaluate(() => window.postMessage({ type: 'simlab:play' }, window.location.origin));
  await expect(page.getByTestId('error')).toContainText(
    'simlab:play does not apply to finite-difference: it is a table over h, with no clock to play',
  );
});
