import { EXPORT_MAX_ROWS } from '../../src/ui/exportPanel';
import { expect, simTime, test } from './fixtures';

/**
 * At 1000 simulated seconds a second, the building's clock soon holds a run too long for a page to
 * export: the export stops before it starts, and says what to do.
 */
test('a long export can be cancelled, and a run too long to export says so and sends nothing', async ({ page }) => {
  test.setTimeout(180_000);
  const every = 0.01; // the building's sampling interval
  const downloads: string[] = [];
  page.on('download', (download) => downloads.push(download.suggestedFilename()));
  await page.goto('./?model=building&speed=1000');
  const status = page.getByTestId('export-status');
  const csv = page.getByTestId('export-csv');
  const cancel = page.getByTestId('export-cancel');
  const pauseAfter = async (t: number) => {
    await expect.poll(() => simTime(page), { timeout: 120_000 }).toBeGreaterThan(t);
    await page.getByTestId('play').click();
  };

  // Most of the limit's rows (the pause comes a second or two later): seconds of work in the export's worker, long enough to cancel.
  await pauseAfter(0.7 * EXPORT_MAX_ROWS * every);
  expect(await simTime(page)).toBeLessThan(EXPORT_MAX_ROWS * every);
  await page.getByTestId('export-menu').click();
  await expect(cancel).toBeHidden();
  await csv.click();
  await expect(status).toContainText('Preparing the CSV');
  await cancel.click();
  await expect(status).toHaveText('The CSV was cancelled.');
  await expect(cancel).toBeHidden();
  await expect(csv).toBeEnabled();

  await page.getByTestId('play').click();
  await pauseAfter(EXPORT_MAX_ROWS * every + 10);
  // The menu closes when the reader clicks outside it (Play).
  if (!(await csv.isVisible())) await page.getByTestId('export-menu').click();
  await csv.click();
  await expect(status).toContainText('a page can export: copy the command line and run it in a terminal');
  await expect(status).toContainText(`more than the ${EXPORT_MAX_ROWS.toLocaleString('en')}`);
  await expect(cancel).toBeHidden();
  expect(downloads).toEqual([]);
});
