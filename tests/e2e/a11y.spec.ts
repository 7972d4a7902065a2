import { entries } from '../../src/models/registry';
import { expect, test, waitForTime } from './fixtures';
import { axeViolations } from './pageChecks';

test('axe finds nothing on the gallery', async ({ page }) => {
  await page.goto('./');
  await expect(page.getByRole('heading', { level: 1 })).toBeVisible();
  expect(await axeViolations(page)).toEqual([]);
});

/**
 * Every model of the registry embedded as a slide shows it by default: the stage and the transport
 * alone (show= adds parts). Each whole page is checked by its contract (contracts.spec.ts).
 */
for (const { model } of entries) {
  const link = `?model=${model.id}&embed=1`;
  test(`axe finds nothing on ${link}`, async ({ page }) => {
    await page.goto(`./${link}`);
    await waitForTime(page, 0);
    expect(await axeViolations(page)).toEqual([]);
  });
}
