import type { Page } from '@playwright/test';
import { entries } from '../../src/models/registry';
import { PRESENT_STROKE_SCALE } from '../../src/ui/theme';
import { expect, test, waitForTime } from './fixtures';
import { brokenReadouts, twoFrames } from './pageChecks';

/** The colour of the stage canvas's corner pixel (where every view fills its background), as [r, g, b]. */
const stageCorner = (page: Page) =>
  page.getByTestId('stage').evaluate((canvas: HTMLCanvasElement) => {
    // Copied onto a canvas of its own: reading the stage itself again and again makes Chromium warn.
    const pixel = document.createElement('canvas');
    pixel.width = pixel.height = 1;
    const context = pixel.getContext('2d', { willReadFrequently: true })!;
    context.drawImage(canvas, 2, 2, 1, 1, 0, 0, 1, 1);
    return [...context.getImageData(0, 0, 1, 1).data.slice(0, 3)];
  });

/** The background colour Plotly gave the first plot. */
const plotBackground = (page: Page) =>
  page
    .locator('.plot .main-svg')
    .first()
    .evaluate((svg) => (svg as SVGElement).style.background);

test('the theme button cycles light, dark and high contrast; a paused canvas and the plots redraw in each', async ({
  page,
}) => {
  await page.emulateMedia({ colorScheme: 'light' });
  await page.goto('./?model=pendulum&play=0');
  await expect(page.locator('.plot .main-svg').first()).toBeVisible({ timeout: 20_000 });
  const button = page.getByTestId('theme');
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'light');
  await expect.poll(() => stageCorner(page)).toEqual([255, 255, 255]);
  const lightPlot = await plotBackground(page);

  await button.click();
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'dark');
  await expect(button).toHaveText(/dark/);
  await expect.poll(() => stageCorner(page)).toEqual([0x12, 0x14, 0x17]);
  await expect.poll(() => plotBackground(page)).not.toBe(lightPlot);
  const background = await page.evaluate(() => getComputedStyle(document.documentElement).backgroundColor);
  expect(background).toBe('rgb(18, 20, 23)');

  await button.click();
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'contrast');
  await expect(button).toHaveText(/high contrast/);
  await expect.poll(() => stageCorner(page)).toEqual([255, 255, 255]);
  await button.click();
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'light');
});

test('the dark theme follows prefers-color-scheme, and theme= in the link overrides it', async ({ page }) => {
  await page.emulateMedia({ colorScheme: 'dark' });
  await page.goto('./?model=msd');
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'dark');
  await page.emulateMedia({ colorScheme: 'light' });
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'light');
  await page.goto('./?model=msd&theme=dark');
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'dark');
  // Kept in the page's own link.
  await expect(page.getByTestId('share')).toHaveAttribute('href', /theme=dark/);
});

test('a refused theme= or present= value is named in a message with what is allowed', async ({ page }) => {
  await page.goto('./?model=msd&theme=purple&present=yes');
  const alert = page.getByTestId('error');
  await expect(alert).toContainText('theme=purple is not allowed');
  await expect(alert).toContainText('light, dark, contrast');
  await expect(alert).toContainText('present=yes is not allowed: present must be 1 or 0');
  await page.goto('./?theme=purple');
  await expect(page.getByTestId('error')).toContainText('theme=purple is not allowed');
});

test('in presentation mode every model draws its stage with strokes as much thicker as the plots’ lines, and its readouts whole', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1920, height: 1080 });
  // Each line width the page's canvases are given, as the drawing code sets it.
  await page.addInitScript(() => {
    const widths: number[] = [];
    (window as unknown as { lineWidths: number[] }).lineWidths = widths;
    const property = Object.getOwnPropertyDescriptor(CanvasRenderingContext2D.prototype, 'lineWidth')!;
    Object.defineProperty(CanvasRenderingContext2D.prototype, 'lineWidth', {
      ...property,
      set(value: number) {
        widths.push(value);
        property.set!.call(this, value);
      },
    });
  });
  const drawn = () => page.evaluate(() => (window as unknown as { lineWidths: number[] }).lineWidths.length);
  /** The widest line of the next drawing: a paused page draws once after a change, wholly by the next two frames. */
  const widestDrawn = async () => {
    await expect.poll(drawn).toBeGreaterThan(0);
    await twoFrames(page);
    return page.evaluate(() => Math.max(...(window as unknown as { lineWidths: number[] }).lineWidths.splice(0)));
  };
  for (const { model } of entries) {
    await page.goto(`./?model=${model.id}&play=0`);
    const plain = await widestDrawn();
    await page.getByTestId('present').click();
    expect(await widestDrawn(), model.id).toBeCloseTo(plain * PRESENT_STROKE_SCALE, 6);
    // Large type must not break a readout's number over lines.
    expect(await page.evaluate(brokenReadouts), model.id).toEqual([]);
  }
});

test('present=1 and the present button: large type and strokes, the high-contrast theme, and back', async ({
  page,
}) => {
  await page.emulateMedia({ colorScheme: 'light' });
  await page.goto('./?model=pulley-chaos');
  await expect(page.locator('.plot .main-svg').first()).toBeVisible({ timeout: 20_000 });
  const fontSize = () => page.evaluate(() => Number.parseFloat(getComputedStyle(document.documentElement).fontSize));
  const titleSize = () =>
    page
      .locator('.plot .gtitle')
      .first()
      .evaluate((title) => Number.parseFloat(getComputedStyle(title).fontSize));
  const plain = { font: await fontSize(), title: await titleSize() };
  const present = page.getByTestId('present');
  await expect(present).toHaveAttribute('aria-pressed', 'false');
  await present.click();
  await expect(present).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('html')).toHaveClass(/present/);
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'contrast');
  expect(await fontSize()).toBeGreaterThan(plain.font * 1.2);
  await expect.poll(titleSize).toBeGreaterThan(plain.title * 1.2);
  await present.click();
  await expect(page.locator('html')).toHaveAttribute('data-theme', 'light');
  await expect.poll(titleSize).toBe(plain.title);

  await page.goto('./?model=pulley-chaos&present=1');
  await expect(page.locator('html')).toHaveClass(/present/);
  await expect(page.getByTestId('present')).toHaveAttribute('aria-pressed', 'true');
});

test('the fullscreen button shows the stage and plots on the whole screen, and is hidden where fullscreen is not allowed', async ({
  page,
  baseURL,
}) => {
  await page.goto('./?model=pendulum');
  const button = page.getByTestId('fullscreen');
  await expect(button).toBeVisible();
  await button.click();
  await expect
    .poll(() => page.evaluate(() => document.fullscreenElement?.classList.contains('model-page') ?? false))
    .toBe(true);
  await expect(button).toHaveAttribute('aria-pressed', 'true');
  // Only the stage and plots are on the screen now; Escape (the browser's own way out) leaves.
  await page.evaluate(() => document.exitFullscreen());
  await expect.poll(() => page.evaluate(() => document.fullscreenElement)).toBeNull();
  await expect(button).toHaveAttribute('aria-pressed', 'false');

  // An iframe whose page forbids fullscreen: the button is not offered. The lab's page goes first
  // (setContent writes over the live document, and its code would go on running in the new one),
  // for a blank page of the same origin, which may frame the lab (about:blank may not reach it).
  await page.route('**/blank.html', (route) =>
    route.fulfill({ contentType: 'text/html', body: '<!doctype html><title>deck</title>' }),
  );
  await page.goto('./blank.html');
  await page.setContent(
    `<iframe allow="fullscreen 'none'" src="${new URL('./?model=pendulum', baseURL).href}" width="900" height="600"></iframe>`,
  );
  const frame = page.frameLocator('iframe');
  await expect(frame.getByTestId('stage')).toBeVisible({ timeout: 20_000 });
  await expect(frame.getByTestId('fullscreen')).toBeHidden();
});

test('show= names an unknown part in one message listing the allowed parts, and shows the rest', async ({ page }) => {
  await page.goto('./?model=pulley-chaos&embed=1&show=canvas,graph,control:omega');
  const alert = page.getByTestId('error');
  await expect(alert).toContainText("unknown part 'graph'");
  await expect(alert).toContainText('control:<parameter>');
  await expect(page.getByTestId('param-omega')).toBeVisible();
  await expect(page.getByTestId('param-x1')).toBeHidden();
  await expect(page.locator('.plot')).toHaveCount(0);
  // The parts chosen stay in the page's own link.
  await expect(page.getByTestId('share')).toHaveAttribute('href', /show=canvas%2Cgraph%2Ccontrol%3Aomega/);
});

test('the gallery draws each model’s first frame as its cards scroll into view, with a line on what to try', async ({
  page,
}) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto('./');
  for (const { model } of entries) {
    const card = page.getByTestId(`model-${model.id}`);
    await card.scrollIntoViewIfNeeded();
    await expect(card.locator('.try-this')).toHaveText(model.tryThis!);
    const thumbnail = page.getByTestId(`thumbnail-${model.id}`);
    await expect(thumbnail).toHaveAttribute('data-drawn', 'true', { timeout: 20_000 });
    // Drawn: not one flat colour.
    const colours = await thumbnail.evaluate((canvas: HTMLCanvasElement) => {
      const { data } = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height);
      const seen = new Set<number>();
      for (let i = 0; i < data.length; i += 4 * 37) seen.add((data[i]! << 16) | (data[i + 1]! << 8) | data[i + 2]!);
      return seen.size;
    });
    expect(colours, model.id).toBeGreaterThan(3);
  }
});

test('every model has a line on what to try, at the top of its page above the stage', async ({ page }) => {
  for (const { model } of entries) {
    expect(model.tryThis, model.id).toBeTruthy();
    expect(model.tryThis!.length, model.id).toBeLessThanOrEqual(140);
  }
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto('./?model=heat-plate');
  await waitForTime(page, 0);
  const tryThis = (await page.getByTestId('try-this').boundingBox())!;
  const stage = (await page.getByTestId('stage').boundingBox())!;
  expect(tryThis.y + tryThis.height).toBeLessThanOrEqual(stage.y);
});
