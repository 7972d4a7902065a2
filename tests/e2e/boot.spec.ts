import { expect, test } from '@playwright/test';

// Not the page fixtures: from a file the browser refuses the page's modules and logs that, which is
// the situation under test. What matters is that the reader is told why, and what to do.
test('opened from a file, the page says it must be served over http, and how', async ({ page }) => {
  const built = new URL('../../dist/index.html', import.meta.url);
  await page.goto(`${built.href}?model=msd`);
  const notice = page.getByTestId('file-notice');
  await expect(notice).toBeVisible();
  await expect(notice).toContainText('npm run build && npm run preview');
});

test('served over http, the page does not show the notice', async ({ page }) => {
  await page.goto('./?model=msd');
  await expect(page.getByTestId('sim-time')).toBeVisible();
  await expect(page.getByTestId('file-notice')).toHaveCount(0);
});
