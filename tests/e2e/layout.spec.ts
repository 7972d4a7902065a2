import type { Browser, Page } from '@playwright/test';
import { entries } from '../../src/models/registry';
import { plotSpecsOf } from '../contracts/plotSpecs';
import { expect, test, waitForTime } from './fixtures';

/** From the narrowest phone to a 4K screen, by way of a tablet, a laptop and a desktop. */
const WIDTHS = [320, 390, 768, 1280, 1920, 3840];
/** Browser zoom: 200 % is a window of half the CSS width at twice the device pixels. */
const ZOOMS = [1, 2];
/** The slide sizes an embed must fill without a scrollbar. */
const SLIDES = [
  { width: 960, height: 540 },
  { width: 1280, height: 720 },
];

const heightFor = (width: number) => (width < 900 ? 844 : Math.round((width * 9) / 16));

/** The page's width beyond its window, in CSS pixels (0: no horizontal scroll). */
const overflow = (page: Page) =>
  page.evaluate(() => document.scrollingElement!.scrollWidth - document.documentElement.clientWidth);

/** Waits until the page is fully built: equations typeset, a plot drawn, the run going. */
async function pageBuilt(page: Page): Promise<void> {
  await expect(page.locator('.katex').first()).toBeVisible({ timeout: 20_000 });
  await expect(page.locator('.plot .main-svg').first()).toBeVisible({ timeout: 20_000 });
  await waitForTime(page, 0);
}

/** A page in a context of its own at a device scale, with its errors collected as the fixtures do. */
async function zoomedPage(browser: Browser, zoom: number, baseURL: string) {
  const context = await browser.newContext({ baseURL, deviceScaleFactor: zoom, viewport: { width: 390, height: 844 } });
  const page = await context.newPage();
  const problems: string[] = [];
  page.on('pageerror', (error) => problems.push(`pageerror: ${error.message}`));
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(`console.error: ${message.text()}`);
  });
  return { context, page, problems };
}

for (const entry of entries) {
  const { model } = entry;
  test(`${model.id}: no horizontal scroll from 320 to 3840 px wide, at 100 % and 200 % zoom`, async ({
    browser,
    baseURL,
  }) => {
    for (const zoom of ZOOMS) {
      const { context, page, problems } = await zoomedPage(browser, zoom, baseURL!);
      await page.setViewportSize({
        width: Math.round(WIDTHS[0]! / zoom),
        height: Math.round(heightFor(WIDTHS[0]!) / zoom),
      });
      await page.goto(`./?model=${model.id}`);
      await pageBuilt(page);
      for (const width of WIDTHS) {
        // A window `width` device-independent pixels wide shows width / zoom CSS pixels.
        await page.setViewportSize({ width: Math.round(width / zoom), height: Math.round(heightFor(width) / zoom) });
        await page.evaluate(
          () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
        );
        expect(await overflow(page), `overflow at a ${width} px window, ${zoom * 100} % zoom`).toBeLessThanOrEqual(0);
      }
      expect(problems).toEqual([]);
      await context.close();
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

  test(`${model.id}: embed=1 fills a 960×540 and a 1280×720 slide without a scrollbar, with the parts show= asks for`, async ({
    page,
    baseURL,
  }) => {
    const param = model.params[0]!.name;
    const plot = (await plotSpecsOf(entry))[0]!.id;
    // A slide's choice (one plot, one control) fits whole; every plot and control keeps the slide still, the column scrolling.
    const choices = [
      { show: null, controls: 0, fits: true },
      { show: `canvas,transport,plot:${plot},control:${param}`, controls: 1, fits: true },
      { show: 'canvas,transport,plots,controls', controls: -1, fits: false },
    ];
    for (const { width, height } of SLIDES)
      for (const { show, controls, fits } of choices) {
        const query = `?model=${model.id}&embed=1${show ? `&show=${show}` : ''}`;
        await page.setViewportSize({ width: width + 40, height: height + 40 });
        await page.setContent(
          `<body style="margin:20px"><iframe src="${new URL(query, baseURL).href}" width="${width}" height="${height}" style="border:0"></iframe></body>`,
        );
        const frame = page.frameLocator('iframe');
        await expect(frame.getByTestId('stage')).toBeVisible({ timeout: 20_000 });
        if (show) await expect(frame.locator('.plot .main-svg').first()).toBeVisible({ timeout: 20_000 });
        const inside = page.frames()[1]!;
        await expect
          .poll(() => inside.evaluate(() => Number(document.querySelector('[data-testid="sim-time"]')!.textContent)), {
            timeout: 20_000,
          })
          .toBeGreaterThan(0);
        const measured = await inside.evaluate(() => {
          const root = document.scrollingElement!;
          const box = (selector: string) => document.querySelector(selector)?.getBoundingClientRect() ?? null;
          const columnOverflow = (selector: string) => {
            const element = document.querySelector<HTMLElement>(selector);
            return element && element.offsetParent !== null ? element.scrollHeight - element.clientHeight : 0;
          };
          return {
            scrollX: root.scrollWidth - root.clientWidth,
            scrollY: root.scrollHeight - root.clientHeight,
            columns: Math.max(columnOverflow('.plots'), columnOverflow('.controls')),
            stage: box('[data-testid="stage"]'),
            transport: box('.transport'),
            topbar: box('.topbar'),
            shownControls: [...document.querySelectorAll('.controls .param')].filter(
              (element) => (element as HTMLElement).offsetParent !== null,
            ).length,
          };
        });
        const where = `${model.id} in a ${width}×${height} frame, show=${show ?? '(none)'}`;
        expect(measured.scrollX, where).toBeLessThanOrEqual(0);
        expect(measured.scrollY, where).toBeLessThanOrEqual(0);
        if (fits) expect(measured.columns, where).toBeLessThanOrEqual(0);
        // The stage is the slide's subject: at least half its height, and the transport within the frame.
        expect(measured.stage!.height, where).toBeGreaterThanOrEqual(height / 2);
        expect(measured.transport!.bottom, where).toBeLessThanOrEqual(height);
        expect(measured.topbar?.height ?? 0, where).toBe(0);
        if (controls >= 0) expect(measured.shownControls, where).toBe(controls);
        else expect(measured.shownControls, where).toBeGreaterThan(0);
      }
  });
}

/** Where each plot's text went wrong: a legend over the title or over the data, a title outside its figure. */
function plotTextProblems(): string[] {
  interface Box {
    left: number;
    right: number;
    top: number;
    bottom: number;
  }
  const overlap = (a: Box, b: Box) =>
    Math.min(a.right, b.right) - Math.max(a.left, b.left) > 1 &&
    Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) > 1;
  return [...document.querySelectorAll('.plot')].flatMap((figure) => {
    const id = (figure.querySelector('.plot-area') as HTMLElement).dataset.testid;
    const frame = figure.getBoundingClientRect();
    const title = figure.querySelector('.gtitle')?.getBoundingClientRect();
    const legend = figure.querySelector('.legend')?.getBoundingClientRect();
    const data = figure.querySelector('.bglayer .bg')?.getBoundingClientRect();
    const problems: string[] = [];
    if (title && (title.left < frame.left - 1 || title.right > frame.right + 1 || title.top < frame.top - 1))
      problems.push(
        `${id}: the title (${Math.round(title.left)}–${Math.round(title.right)}, top ${Math.round(title.top)}) runs past its figure (${Math.round(frame.left)}–${Math.round(frame.right)}, top ${Math.round(frame.top)})`,
      );
    if (title && legend && legend.width > 0 && overlap(title, legend))
      problems.push(`${id}: the legend covers the title`);
    // A legend above the data area must end before it; one the view placed inside is its own choice.
    if (legend && data && legend.width > 0 && legend.top < data.top && legend.bottom > data.top + 1)
      problems.push(`${id}: the legend above the plot runs into its data area`);
    return problems;
  });
}

for (const { model } of entries)
  test(`${model.id}: no plot's legend covers its title or data, and no title runs past its figure, at 390 and 1280 px`, async ({
    page,
  }) => {
    for (const width of [390, 1280]) {
      await page.setViewportSize({ width, height: heightFor(width) });
      await page.goto(`./?model=${model.id}`);
      await pageBuilt(page);
      await waitForTime(page, 1);
      const plots = await page.locator('.plot').count();
      await expect(page.locator('.plot .svg-container')).toHaveCount(plots, { timeout: 20_000 });
      // Legends fill in as the run's traces arrive: the layout must hold once they have.
      await expect.poll(() => page.evaluate(plotTextProblems), { timeout: 10_000 }).toEqual([]);
    }
  });
