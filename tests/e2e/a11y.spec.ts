// Every model's page is checked by axe in its contract (contracts.spec.ts), and its default embed
// (the stage and the transport alone) in its slide test (layout.spec.ts).
import { expect, test } from './fixtures';
import { axeViolations } from './pageChecks';

test('axe finds nothing on the gallery', async ({ page }) => {
  await page.goto('./');
  await expect(page.getByRole('heading', { level: 1 })).toBeVisible();
  expect(await axeViolations(page)).toEqual([]);
});
