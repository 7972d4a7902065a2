import { entries } from '../../src/models/registry';
import { expect, test, waitForTime } from './fixtures';

/** From the narrowest phone to a 4K screen. */
const WIDTHS = [320, 390, 1280, 1920, 3840];

for (const { model } of entries) {
  test(`${model.id}: no horizontal scroll from 320 to 3840 px wide`, async ({ page }) => {
    for (const width of WIDTHS) {
      await page.setViewportSize({ width, height: width < 900 ? 844 : Math.round((width * 9) / 16) });
      await page.goto(`./?model=${model.id}`);
      await expect(page.locator('.katex').first()).toBeVisible();
      await expect(page.locator('.plot .main-svg').first()).toBeVisible({ timeout: 20_000 });
      await waitForTime(page, 0);
      const { scrollWidth, innerWidth } = await page.evaluate(() => ({
        scrollWidth: document.scrollingElement!.scrollWidth,
        innerWidth: window.innerWidth,
      }));
      expect(scrollWidth, `page width at a ${width} px window`).toBeLessThanOrEqual(innerWidth);
    }
  });

  test(`${model.id}: on a phone the stage comes first, then the transport, the controls and the plots`, async ({
    page,
  }) => {
    await page.setViewportSize({ width: 390, height: 844 });
    await page.goto(`./?model=${model.id}`);
    await expect(page.locator('.plot .main-svg').first()).toBeVisible({ timeout: 20_000 });
    const top = async (selector: string) => (await page.locator(selector).first().boundingBox())!.y;
    const order = [
      await top('[data-testid="stage"]'),
      await top('.transport'),
      await top('.controls'),
      await top('.plots'),
    ];
    expect(order).toEqual([...order].sort((a, b) => a - b));
    expect(new Set(order).size).toBe(order.length);
  });
}
