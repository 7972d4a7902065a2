import type { Locator } from '@playwright/test';
import { entries } from '../../src/models/registry';
import { plotSpecsOf } from '../contracts/plotSpecs';
import { expect, test, waitForTime } from './fixtures';

type Plotted = HTMLElement & { _fullLayout?: { xaxis: { range: number[] }; yaxis: { range: number[] } } };

/** The axis ranges Plotly laid out on a plot, once it has drawn. */
const ranges = (plot: Locator) =>
  plot.evaluate((element: Plotted) => {
    const layout = element._fullLayout;
    return layout ? [layout.xaxis.range, layout.yaxis.range] : null;
  });

const sane = ([lo, hi]: number[]) => Number.isFinite(lo) && Number.isFinite(hi) && lo! < hi!;

/** How many points the plot's canvas holds (the event scatters draw there, not in SVG). */
const canvasPoints = (plot: Locator) =>
  plot.evaluate((element) => Number(element.querySelector('canvas')?.dataset.points ?? 0));

test('a plate whose probe line holds subnormal values (1e-320) plots them on a sane axis, without Plotly errors', async ({
  page,
}) => {
  // Plotly's own autorange threw "Something went wrong with axis scaling" on every redraw of this page.
  await page.goto('./?model=heat-plate&T0=1e-320&T_bottom=0&speed=20');
  const probe = page.getByTestId('plot-probe');
  await expect
    .poll(
      () =>
        probe.evaluate((element) => {
          const y = ((element as HTMLElement & { data?: { y: number[] }[] }).data?.[0]?.y ?? []).filter((v) => v > 0);
          return y.length > 0 && Math.max(...y) < 1e-300;
        }),
      { timeout: 20_000 },
    )
    .toBe(true);
  await waitForTime(page, 20);
  for (const plot of await plotSpecsOf(entries.find((entry) => entry.model.id === 'heat-plate')!))
    await expect.poll(async () => (await ranges(page.getByTestId(`plot-${plot.id}`)))?.every(sane)).toBe(true);
});

test('a blowing-up explicit plate keeps every plot on finite axes, without Plotly errors', async ({ page }) => {
  await page.goto('./?model=heat-plate&preset=explicit-unstable&speed=max');
  await waitForTime(page, 1);
  for (const plot of await plotSpecsOf(entries.find((entry) => entry.model.id === 'heat-plate')!))
    await expect.poll(async () => (await ranges(page.getByTestId(`plot-${plot.id}`)))?.every(sane)).toBe(true);
});

test('the Poincaré map at max speed paints its points on a canvas: no SVG node a point, and it fills in', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await page.goto('./?model=pulley-chaos&speed=max');
  const map = page.getByTestId('plot-poincare');
  await expect.poll(() => canvasPoints(map), { timeout: 60_000 }).toBeGreaterThan(300);
  const nodes = () => map.evaluate((element) => element.querySelectorAll('*').length);
  const before = await nodes();
  const points = await canvasPoints(map);
  await expect.poll(() => canvasPoints(map), { timeout: 60_000 }).toBeGreaterThan(points + 300);
  expect(await map.locator('.point').count()).toBe(0);
  // Its axes may be laid out again as the cloud spreads, but the SVG does not grow with the points.
  expect(await nodes()).toBeLessThan(before + 50);
  // The canvas shows them: it has painted pixels in the plot's colour.
  const painted = await map.evaluate((element) => {
    const canvas = element.querySelector('canvas')!;
    const pixels = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height).data;
    let count = 0;
    for (let i = 3; i < pixels.length; i += 4) if (pixels[i]! > 0) count++;
    return count;
  });
  expect(painted).toBeGreaterThan(300);
  expect(sane((await ranges(map))![0]!)).toBe(true);
});

test('the canvas of points follows its plot when the window is resized', async ({ page }) => {
  await page.goto('./?model=pulley-chaos&speed=max');
  const map = page.getByTestId('plot-poincare');
  await expect.poll(() => canvasPoints(map), { timeout: 60_000 }).toBeGreaterThan(50);
  const placement = () =>
    map.evaluate((element: Plotted & { _fullLayout?: { _size?: { l: number; t: number; w: number; h: number } } }) => {
      const canvas = element.querySelector('canvas')!;
      const size = element._fullLayout!._size!;
      return {
        canvas: [canvas.offsetLeft, canvas.offsetTop, canvas.offsetWidth, canvas.offsetHeight],
        plot: [size.l, size.t, size.w, size.h].map(Math.round),
      };
    });
  const wide = await placement();
  expect(wide.canvas).toEqual(wide.plot);
  await page.setViewportSize({ width: 700, height: 1000 });
  await expect.poll(async () => (await placement()).plot[2]).not.toBe(wide.plot[2]);
  await expect
    .poll(async () => {
      const narrow = await placement();
      return narrow.canvas.join() === narrow.plot.join();
    })
    .toBe(true);
});
