import type { CDPSession, Page } from '@playwright/test';
import { entries } from '../../src/models/registry';
import type { PlotSpec } from '../../src/ui/plots';
import { plotSpecsOf } from '../contracts/plotSpecs';
import { expect, simTime, test, waitForData } from './fixtures';
import { axeViolations, brokenReadouts, heightFor, pageBuilt, plotTextProblems, twoFrames } from './pageChecks';

/** Plotly keeps the traces on its element, and an event scatter's canvas counts its points. */
const pointsOf = (page: Page, plot: PlotSpec) =>
  page
    .getByTestId(`plot-${plot.id}`)
    .evaluate((element) =>
      ((element as HTMLElement & { data?: { x?: ArrayLike<unknown> }[] }).data ?? []).reduce(
        (points, trace) => points + (trace.x?.length ?? 0),
        Number(element.querySelector('canvas')?.dataset.points ?? 0),
      ),
    );

/** Every plot of the page drawn, their titles and legends clear of each other once the run's traces have come, and the readouts whole. */
async function plotsDrawnAndClear(page: Page, plots: readonly PlotSpec[]): Promise<void> {
  for (const plot of plots) await expect(page.getByTestId(`plot-${plot.id}`)).toBeVisible({ timeout: 20_000 });
  // The page's own figures too (a sweep's), besides the view's and the closed forms'.
  const figures = await page.locator('.plot').count();
  await expect(page.locator('.plot .svg-container')).toHaveCount(figures, { timeout: 20_000 });
  // Events fill a plot only as they happen (a Poincaré section): allow for a loaded machine.
  await expect.poll(() => pointsOf(page, plots[0]!), { timeout: 40_000 }).toBeGreaterThan(1);
  await expect.poll(() => page.evaluate(plotTextProblems), { timeout: 10_000 }).toEqual([]);
  expect(await page.evaluate(brokenReadouts)).toEqual([]);
}

/** From the narrowest phone to a 4K screen, by way of a tablet, a laptop and a desktop. */
const WIDTHS = [320, 390, 768, 1280, 1920, 3840];
/** Browser zoom: 200 % is a window of half the CSS width at twice the device pixels. */
const ZOOMS = [1, 2];

/** The page's width beyond its window, in CSS pixels (0: no horizontal scroll). */
const overflow = (page: Page) =>
  page.evaluate(() => document.scrollingElement!.scrollWidth - document.documentElement.clientWidth);

/**
 * The window `width` device-independent pixels wide at `zoom`, as a reader's Ctrl + does it to the
 * open page: width / zoom CSS pixels at `zoom` device pixels each (Chromium's own emulation).
 */
async function zoomWindow(cdp: CDPSession, width: number, zoom: number): Promise<void> {
  await cdp.send('Emulation.setDeviceMetricsOverride', {
    width: Math.round(width / zoom),
    height: Math.round(heightFor(width) / zoom),
    deviceScaleFactor: zoom,
    mobile: false,
  });
}

/**
 * Every model of the registry, on its own page, as a laptop and a phone show it. The fixtures fail
 * a test on any console error or failed request; one page load serves every check of its width.
 */
for (const entry of entries) {
  const { model } = entry;
  test(`contract: the ${model.id} page at 1280 px opens, runs, draws every plot with clear titles and legends, and axe finds nothing; at 1920 px its plot text stays clear`, async ({
    page,
  }) => {
    test.setTimeout(120_000);
    const plots = await plotSpecsOf(entry);
    await page.setViewportSize({ width: 1280, height: heightFor(1280) });
    await page.goto(`./?model=${model.id}`);
    await expect(page.getByRole('heading', { level: 1 })).toHaveText(model.title);
    await waitForData(page, model, await simTime(page));
    await plotsDrawnAndClear(page, plots);
    expect(await axeViolations(page)).toEqual([]);
    // A projector's 1920 px: the plots are laid out again for their new widths, their text still clear.
    await page.setViewportSize({ width: 1920, height: heightFor(1920) });
    await expect.poll(() => page.evaluate(plotTextProblems), { timeout: 10_000 }).toEqual([]);
  });

  test(`contract: the ${model.id} page on a phone puts the stage first, then the transport, the controls and the plots, whose text stays clear; from 320 to 3840 px wide, at 100 % and 200 % zoom, it never scrolls sideways`, async ({
    page,
  }) => {
    test.setTimeout(90_000);
    const plots = await plotSpecsOf(entry);
    await page.setViewportSize({ width: 390, height: heightFor(390) });
    await page.goto(`./?model=${model.id}`);
    await pageBuilt(page, model);
    const top = async (selector: string) => (await page.locator(selector).first().boundingBox())!.y;
    // A table has no clock, so no transport.
    const parts = ['[data-testid="stage"]', ...(model.kind === 'table' ? [] : ['.transport']), '.controls', '.plots'];
    const order: number[] = [];
    for (const part of parts) order.push(await top(part));
    expect(order).toEqual([...order].sort((a, b) => a - b));
    expect(new Set(order).size).toBe(order.length);
    await plotsDrawnAndClear(page, plots);
    const cdp = await page.context().newCDPSession(page);
    for (const zoom of ZOOMS)
      for (const width of WIDTHS) {
        await zoomWindow(cdp, width, zoom);
        await twoFrames(page);
        expect(await overflow(page), `overflow at a ${width} px window, ${zoom * 100} % zoom`).toBeLessThanOrEqual(0);
      }
  });
}
