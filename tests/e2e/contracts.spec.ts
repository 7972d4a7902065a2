import { entries } from '../../src/models/registry';
import { plotSpecsOf } from '../contracts/plotSpecs';
import { expect, simTime, test } from './fixtures';

/** Every model of the registry, on its own page: no console error or failed request (the fixture checks), time runs, plots draw. */
for (const entry of entries) {
  const { model } = entry;
  test(`contract: the ${model.id} page opens, runs and plots`, async ({ page }) => {
    // Events fill a plot only as they happen (a Poincaré section): allow for a loaded machine.
    test.setTimeout(90_000);
    const plots = await plotSpecsOf(entry);
    await page.goto(`./?model=${model.id}`);
    await expect(page.getByRole('heading', { level: 1 })).toHaveText(model.title);
    const start = await simTime(page);
    await expect.poll(() => simTime(page), { timeout: 20_000 }).toBeGreaterThan(start);
    for (const plot of plots) await expect(page.getByTestId(`plot-${plot.id}`)).toBeVisible();
    const first = page.getByTestId(`plot-${plots[0]!.id}`);
    // Plotly keeps the traces on its element, and an event scatter's canvas counts its points: the first plot has points.
    await expect
      .poll(
        () =>
          first.evaluate((element) =>
            ((element as HTMLElement & { data?: { x?: ArrayLike<unknown> }[] }).data ?? []).reduce(
              (points, trace) => points + (trace.x?.length ?? 0),
              Number(element.querySelector('canvas')?.dataset.points ?? 0),
            ),
          ),
        { timeout: 40_000 },
      )
      .toBeGreaterThan(1);
  });
}
