import type { Browser, Page } from '@playwright/test';
import { entries } from '../../src/models/registry';
import { plotSpecsOf } from '../contracts/plotSpecs';
import { expect, test } from './fixtures';
import { heightFor, pageBuilt } from './pageChecks';

/** From the narrowest phone to a 4K screen, by way of a tablet, a laptop and a desktop. */
const WIDTHS = [320, 390, 768, 1280, 1920, 3840];
/** Browser zoom: 200 % is a window of half the CSS width at twice the device pixels. */
const ZOOMS = [1, 2];
/** The slide sizes an embed must fill without a scrollbar. */
const SLIDES = [
  { width: 960, height: 540 },
  { width: 1280, height: 720 },
];

/** The page's width beyond its window, in CSS pixels (0: no horizontal scroll). */
const overflow = (page: Page) =>
  page.evaluate(() => document.scrollingElement!.scrollWidth - document.documentElement.clientWidth);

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
    // One load per choice: the iframe is then resized to each slide, as a deck's scaling does.
    await page.setViewportSize({ width: 1320, height: 760 });
    for (const { show, controls, fits } of choices) {
      const query = `?model=${model.id}&embed=1${show ? `&show=${show}` : ''}`;
      const first = SLIDES[0]!;
      await page.setContent(
        `<body style="margin:20px"><iframe src="${new URL(query, baseURL).href}" width="${first.width}" height="${first.height}" style="border:0"></iframe></body>`,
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
      for (const { width, height } of SLIDES) {
        await page.locator('iframe').evaluate(
          (iframe, size) => {
            iframe.setAttribute('width', String(size.width));
            iframe.setAttribute('height', String(size.height));
          },
          { width, height },
        );
        const where = `${model.id} in a ${width}×${height} frame, show=${show ?? '(none)'}`;
        // The frame lays itself out again after the resize: what must hold, polled until it settles.
        await expect
          .poll(
            () =>
              inside.evaluate(
                ({ height, fits, controls }) => {
                  const root = document.scrollingElement!;
                  const box = (selector: string) => document.querySelector(selector)?.getBoundingClientRect() ?? null;
                  const columnOverflow = (selector: string) => {
                    const element = document.querySelector<HTMLElement>(selector);
                    return element && element.offsetParent !== null ? element.scrollHeight - element.clientHeight : 0;
                  };
                  const shownControls = [...document.querySelectorAll('.controls .param')].filter(
                    (element) => (element as HTMLElement).offsetParent !== null,
                  ).length;
                  const problems: string[] = [];
                  if (window.innerHeight !== height) problems.push(`the frame is ${window.innerHeight} px high`);
                  if (root.scrollWidth > root.clientWidth) problems.push('it scrolls sideways');
                  if (root.scrollHeight > root.clientHeight) problems.push('it scrolls down');
                  const columns = Math.max(columnOverflow('.plots'), columnOverflow('.controls'));
                  if (fits && columns > 0) problems.push(`a column overflows by ${columns} px`);
                  // The stage is the slide's subject: at least half its height, and the transport within the frame.
                  const stage = box('[data-testid="stage"]')!;
                  if (stage.height < height / 2) problems.push(`the stage is only ${stage.height} px high`);
                  const transport = box('.transport')!;
                  if (transport.bottom > height) problems.push(`the transport ends at ${transport.bottom} px`);
                  if ((box('.topbar')?.height ?? 0) > 0) problems.push('the top bar shows');
                  if (controls >= 0 ? shownControls !== controls : shownControls === 0)
                    problems.push(`${shownControls} controls show`);
                  return problems;
                },
                { height, fits, controls },
              ),
            { message: where, timeout: 5_000 },
          )
          .toEqual([]);
      }
    }
  });
}
