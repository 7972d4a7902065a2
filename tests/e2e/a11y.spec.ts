import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import { entries } from '../../src/models/registry';
import { expect, test, waitForTime } from './fixtures';

/** Each violation as one line a reader can act on: the rule, what it says, and where. */
async function violations(page: Page): Promise<string[]> {
  const results = await new AxeBuilder({ page }).analyze();
  return results.violations.flatMap((violation) =>
    violation.nodes.map((node) => `${violation.id}: ${violation.help} at ${node.target.join(' ')}`),
  );
}

test('axe finds nothing on the gallery', async ({ page }) => {
  await page.goto('./');
  await expect(page.getByRole('heading', { level: 1 })).toBeVisible();
  expect(await violations(page)).toEqual([]);
});

/**
 * Every model of the registry, on its page with its plots drawn, and embedded as a slide shows it
 * by default: the stage and the transport alone (show= adds parts).
 */
for (const { model } of entries) {
  for (const embedded of [false, true]) {
    const link = `?model=${model.id}${embedded ? '&embed=1' : ''}`;
    test(`axe finds nothing on ${link}`, async ({ page }) => {
      // axe reads the whole page, Plotly's plots included: slow on a loaded machine.
      test.setTimeout(180_000);
      await page.goto(`./${link}`);
      if (!embedded) await expect(page.locator('.plot .main-svg').first()).toBeVisible({ timeout: 20_000 });
      await waitForTime(page, 0);
      expect(await violations(page)).toEqual([]);
    });
  }
}
