import { chromium, type Page } from '@playwright/test';
import { appendFile, mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { entries } from '../../src/models/registry';
import { strings } from '../../src/ui/strings';
import { CHROMIUM_ARGS, findChromium } from '../../scripts/chromium.mjs';
import { expect, simTime, test, waitForData, waitForTime } from './fixtures';

// Every other spec blocks service workers (playwright.config.ts), so that none downloads the precache.
test.use({ serviceWorkers: 'allow' });

/** Waits until the lab's service worker controls the page: then its precache is complete. */
async function waitForServiceWorker(page: Page): Promise<void> {
  // It downloads the whole precache (about 4 MB) first, which takes seconds on a busy machine.
  await expect
    .poll(() => page.evaluate(() => navigator.serviceWorker.controller?.state ?? null), { timeout: 60_000 })
    .toBe('activated');
}

test('after one visit to the gallery, the gallery and every model page open with no network', async ({
  page,
  context,
}) => {
  // The precache's download and a walk of every model page: a budget of its own on a busy machine.
  test.setTimeout(300_000);
  await page.goto('./');
  await expect(page.getByTestId(`model-${entries[0]!.model.id}`)).toBeVisible();
  await waitForServiceWorker(page);
  // Registered from the page's own folder, so a lab on a sub-path is its own app.
  expect(await page.evaluate(async () => (await navigator.serviceWorker.getRegistration())?.scope)).toBe(
    new URL('./', page.url()).href,
  );

  await context.setOffline(true);
  await page.reload();
  for (const { model } of entries) await expect(page.getByTestId(`model-${model.id}`)).toBeVisible();

  // Each model page, none of them visited online: its worker runs, the canvas draws, Plotly's plots
  // and KaTeX's equations (its fonts) load from the precache.
  for (const { model } of entries) {
    await page.goto(`./?model=${model.id}`);
    await waitForData(page, model, 0.2);
    await expect(page.locator('.js-plotly-plot').first()).toBeVisible();
    await expect(page.locator('.katex').first()).toBeVisible();
    const colours = await page.getByTestId('stage').evaluate((canvas: HTMLCanvasElement) => {
      const { data } = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height);
      const seen = new Set<number>();
      for (let i = 0; i < data.length && seen.size < 3; i += 4)
        seen.add((data[i]! << 24) | (data[i + 1]! << 16) | (data[i + 2]! << 8) | data[i + 3]!);
      return seen.size;
    });
    expect(colours, `${model.id}: the stage is drawn`).toBeGreaterThan(2);
  }
  // An embed in a slide, offline too.
  await page.goto(`./?model=${entries[0]!.model.id}&embed=1`);
  await waitForTime(page, 0.2);
  await expect(page.locator('.topbar')).toBeHidden();
  expect(await page.evaluate(() => navigator.onLine)).toBe(false);
});

test('a new version waits: a page says so in one line and reloads into it when asked; an embed goes on', async ({
  page,
  context,
}) => {
  test.setTimeout(120_000);
  await page.goto('./?model=pendulum&omega0=3');
  await waitForServiceWorker(page);
  const slide = await context.newPage();
  await slide.goto('./?model=pendulum&embed=1');
  await waitForTime(slide, 0.2);
  // A mark that a reload would wipe.
  await slide.evaluate(() => ((window as unknown as { mark: boolean }).mark = true));

  // A new version is deployed: its service worker differs by a byte, which is what the browser compares.
  const worker = new URL('../../dist/sw.js', import.meta.url);
  const deployed = await readFile(worker);
  try {
    await appendFile(worker, '\n// the next version\n');
    await page.evaluate(async () => (await navigator.serviceWorker.getRegistration())!.update());
    await page.bringToFront();
    const notice = page.getByTestId('update-notice');
    await expect(notice).toContainText(strings.offline.updateReady, { timeout: 60_000 });
    // The run goes on in the code it has.
    const before = await simTime(page);
    await waitForTime(page, before + 0.2);
    await expect(slide.getByTestId('update-notice')).toHaveCount(0);

    // Seconds on a busy machine; a reload that has not come in 30 would not come (CI saw one hang).
    const reloaded = page.waitForEvent('load', { timeout: 30_000 });
    await page.getByTestId('update-reload').click();
    await reloaded;
    expect(new URL(page.url()).searchParams.get('omega0')).toBe('3');
    await expect(notice).toHaveCount(0);
    await expect
      .poll(() => page.evaluate(async () => (await navigator.serviceWorker.getRegistration())?.waiting ?? null))
      .toBeNull();
    await waitForTime(page, 0.2);
    // The slide was not reloaded under its lecture.
    const before2 = await simTime(slide);
    await waitForTime(slide, before2 + 0.2);
    expect(await slide.evaluate(() => (window as unknown as { mark?: boolean }).mark)).toBe(true);
    await expect(slide.getByTestId('update-notice')).toHaveCount(0);
  } finally {
    await writeFile(worker, deployed);
  }
});

test('the lab is installable: a manifest with relative URLs, icons that load, no installability error', async ({
  baseURL,
}) => {
  // A window of a profile of its own: Chromium installs nothing from the private windows the other
  // tests use (their one installability error is "in-incognito").
  const profile = await mkdtemp(join(tmpdir(), 'simlab-install-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: findChromium()!,
    args: CHROMIUM_ARGS,
    baseURL: baseURL!,
    serviceWorkers: 'allow',
    colorScheme: 'light',
  });
  try {
    const page = context.pages()[0] ?? (await context.newPage());
    const problems: string[] = [];
    page.on('console', (message) => {
      if (message.type() === 'error' || message.type() === 'warning') problems.push(message.text());
    });
    await page.goto('./');
    await waitForServiceWorker(page);
    const cdp = await context.newCDPSession(page);
    const { installabilityErrors } = await cdp.send('Page.getInstallabilityErrors');
    expect(installabilityErrors).toEqual([]);

    const { url, errors, data } = await cdp.send('Page.getAppManifest');
    expect(errors).toEqual([]);
    expect(url).toBe(new URL('./manifest.webmanifest', page.url()).href);
    const manifest = JSON.parse(data!) as {
      name: string;
      short_name: string;
      start_url: string;
      scope: string;
      display: string;
      theme_color: string;
      background_color: string;
      icons: { src: string; sizes: string; type: string; purpose: string }[];
    };
    expect(manifest).toMatchObject({ short_name: 'SimLab', start_url: './', scope: './', display: 'standalone' });
    expect(manifest.name).toContain('SimLab');
    // The colours of the page's light theme, in which an installed lab opens by default.
    const themeColour = (name: string) =>
      page.evaluate((property) => getComputedStyle(document.documentElement).getPropertyValue(property), name);
    expect(manifest.theme_color).toBe(await themeColour('--accent'));
    expect(manifest.background_color).toBe(await themeColour('--background'));
    expect(await page.locator('meta[name="theme-color"]').getAttribute('content')).toBe(manifest.theme_color);
    // iOS reads no manifest icon, only this one.
    const touchIcon = await page.locator('link[rel="apple-touch-icon"]').getAttribute('href');
    expect((await page.request.get(new URL(touchIcon!, page.url()).href)).headers()['content-type']).toBe('image/png');
    expect(manifest.icons.map(({ sizes, purpose }) => `${sizes} ${purpose}`).sort()).toEqual([
      '192x192 any',
      '512x512 any',
      '512x512 maskable',
    ]);
    for (const icon of manifest.icons) {
      expect(icon.src, 'relative to the manifest').not.toMatch(/^\/|:/);
      const response = await page.request.get(new URL(icon.src, url).href);
      expect(response.headers()['content-type']).toBe('image/png');
      // The PNG's own width and height (its IHDR chunk) are what the manifest says.
      const png = await response.body();
      expect(`${png.readUInt32BE(16)}x${png.readUInt32BE(20)}`).toBe(icon.sizes);
    }
    expect(problems).toEqual([]);
  } finally {
    await context.close();
    await rm(profile, { recursive: true, force: true });
  }
});
