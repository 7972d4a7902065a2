import { spawn } from 'node:child_process';
import { readFile } from 'node:fs/promises';
import type { Page } from '@playwright/test';
import jsQR from 'jsqr';
import { entries } from '../../src/models/registry';
import { expect, simTime, test, waitForData } from './fixtures';

// The export menu: the run's files from t = 0 to now, byte for byte what the copied command line
// prints, the canvas and the plots as images, the link and its QR code.

test.beforeEach(async ({ context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
});

async function openMenu(page: Page): Promise<void> {
  const summary = page.getByTestId('export-menu');
  if ((await summary.locator('xpath=..').getAttribute('open')) === null) await summary.click();
  await expect(page.getByTestId('export-csv')).toBeVisible();
}

/** Clicks `testid` in the menu and reads the file it downloads. */
async function downloaded(page: Page, testid: string): Promise<{ name: string; bytes: Buffer }> {
  await openMenu(page);
  const [download] = await Promise.all([
    page.waitForEvent('download', { timeout: 60_000 }),
    page.getByTestId(testid).click(),
  ]);
  return { name: download.suggestedFilename(), bytes: await readFile(await download.path()) };
}

const clipboard = (page: Page) => page.evaluate(() => navigator.clipboard.readText());

/** Runs a copied command line in a shell, in the project, as a reader would paste it; resolves with what it printed. */
function shell(command: string): Promise<string> {
  return new Promise((resolve, reject) => {
    const child = spawn('bash', ['-c', command]);
    const out: Buffer[] = [];
    const err: Buffer[] = [];
    child.stdout.on('data', (chunk: Buffer) => out.push(chunk));
    child.stderr.on('data', (chunk: Buffer) => err.push(chunk));
    child.on('close', (status) => {
      if (status === 0) resolve(Buffer.concat(out).toString('utf8'));
      else reject(new Error(`${command} exited with ${status}:\n${Buffer.concat(err).toString('utf8')}`));
    });
  });
}

/**
 * The command's CSV and the page's, line by line (so that a difference is shown where it is), then
 * byte for byte. Chromium's engine and Node's round Math.sin, Math.exp, `**` … differently in the
 * last bit; the numerics take them from src/core/libm.ts instead, so there is no tolerance to give.
 */
function expectSameBytes(printed: string, exported: string): void {
  const expected = printed.split('\n');
  const actual = exported.split('\n');
  expected.forEach((line, row) => expect(actual[row], `row ${row}`).toBe(line));
  expect(exported).toBe(printed);
}

/**
 * Opens the link with t=: the page runs to t (a model with fixed steps, the heat plate, to its last
 * step before t) and pauses, deterministically however busy the machine, and the export is of the
 * run up to there.
 */
async function runTo(page: Page, url: string, t: number): Promise<void> {
  await page.goto(`${url}&t=${t}`);
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
  await expect.poll(() => simTime(page), { timeout: 60_000 }).toBeGreaterThan(0);
}

/**
 * Long enough for engine-dependent rounding to show in every model's file: with Math.sin in place of
 * libm's in the pendulum's equation, 37 of the 53 rows of its first second differ, and none of its
 * first 0.06 s.
 */
const EXPORT_TIME = 2;

/** Every model whose run the link reproduces (a painted heat plate does not: see below). */
for (const { model } of entries)
  test(`${model.id}: the CSV and JSON are what the copied command line prints, byte for byte`, async ({ page }) => {
    test.setTimeout(120_000);
    // The first preset's values change parameters from their defaults, so the command carries --set.
    const values = Object.entries(model.presets[0]?.values ?? {}).map(([name, value]) => [name, String(value)]);
    const url = `./?${new URLSearchParams([['model', model.id], ...values]).toString()}`;
    // A table has no time to run to: its rows are the whole export.
    const table = model.kind === 'table';
    if (table) {
      await page.goto(url);
      await waitForData(page, model);
    } else await runTo(page, url, EXPORT_TIME);
    const csv = await downloaded(page, 'export-csv');
    const json = await downloaded(page, 'export-json');
    expect(csv.name).toMatch(new RegExp(table ? `^${model.id}\\.csv$` : `^${model.id}-t[0-9.e+-]+\\.csv$`));
    await page.getByTestId('copy-command').click();
    await expect(page.getByTestId('export-status')).toContainText('copied');
    const command = await clipboard(page);
    // A log-spaced page (reaction-kinetics) exports its sampling too.
    const times = table ? '' : ' --t-end \\S+ --every \\S+(?: --per-decade \\d+)?';
    expect(command).toMatch(new RegExp(`^npx simlab run ${model.id}(?: .*)?${times} --format csv$`));
    // The end time is the page's time (its readout shows three decimals).
    if (!table) expect(Number(/--t-end (\S+)/.exec(command)![1])).toBeCloseTo(await simTime(page), 2);
    // Both formats at once: each command is a process of its own, and the paused page waits.
    const [printed, printedJson] = await Promise.all([
      shell(command),
      shell(command.replace(/--format csv$/, '--format json')),
    ]);
    expect(printed.split('\n').length).toBeGreaterThan(3);
    expectSameBytes(printed, csv.bytes.toString('utf8'));
    expectSameBytes(printedJson, json.bytes.toString('utf8'));
  });

test('a parameter and solver setting from the controls reach the command line, quoted for the shell', async ({
  page,
}) => {
  await runTo(page, './?model=pendulum&theta0=2.5&ode.method=rk4&ode.dt=0.002', 0.2);
  await openMenu(page);
  await page.getByTestId('copy-command').click();
  await expect(page.getByTestId('export-status')).toContainText('copied');
  const command = await clipboard(page);
  expect(command).toContain('--set theta0=2.5');
  expect(command).toContain('--method rk4 --dt 0.002');
  const csv = await downloaded(page, 'export-csv');
  const [printed, printedDefaults] = await Promise.all([
    shell(command),
    shell(command.replace(/ --set theta0=2\.5| --method rk4/g, '')),
  ]);
  expectSameBytes(printed, csv.bytes.toString('utf8'));
  expect(csv.bytes.toString('utf8')).not.toBe(printedDefaults);
});

test('a painted heat plate says its link does not reproduce it, and its JSON warns', async ({ page }) => {
  await page.goto('./?model=heat-plate&T_bottom=0&play=0');
  await expect(page.getByTestId('observable-T_max')).toHaveText('0', { timeout: 20_000 });
  await openMenu(page);
  await expect(page.getByTestId('export-note')).toContainText('reproduce this run');
  await page.getByTestId('export-menu').click();
  await page.getByTestId('paint-mode').selectOption('paint-temperature');
  const box = (await page.getByTestId('stage').boundingBox())!;
  await page.mouse.move(box.x + box.width * 0.35, box.y + box.height * 0.5);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.38, box.y + box.height * 0.52, { steps: 4 });
  await page.mouse.up();
  await expect.poll(async () => Number(await page.getByTestId('observable-T_max').textContent())).toBeGreaterThan(100);
  await page.getByTestId('step').click();
  await openMenu(page);
  await expect(page.getByTestId('export-note')).toContainText('do not reproduce it');
  const json = JSON.parse((await downloaded(page, 'export-json')).bytes.toString('utf8')) as {
    warnings?: string[];
    rows: number[][];
    columns: string[];
  };
  expect(json.warnings?.join(' ')).toMatch(/painting.*do not reproduce it/);
  // The file is the painted run, as the page shows it: its hottest point is the paint's, not 0.
  const hottest = json.columns.indexOf('T_max');
  expect(json.rows.at(-1)![hottest]).toBeGreaterThan(100);
  await page.getByTestId('copy-command').click();
  await expect(page.getByTestId('export-status')).toContainText('does not reproduce this run');
});

test('copy link and its QR code give the page’s link; a refused clipboard shows the link to copy by hand', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await page.goto('./?model=pulley-chaos&omega=1.2');
  await openMenu(page);
  await page.getByTestId('copy-link').click();
  await expect(page.getByTestId('export-status')).toContainText('Link copied');
  expect(await clipboard(page)).toBe(page.url());
  expect(page.url()).toContain('omega=1.2');

  await page.getByTestId('show-qr').click();
  const dialog = page.getByTestId('qr-dialog');
  await expect(dialog).toBeVisible();
  const code = page.getByTestId('qr-code');
  // Large on the screen, for the back of a lecture room.
  expect((await code.boundingBox())!.width).toBeGreaterThan(500);
  const image = await code.evaluate((canvas: HTMLCanvasElement) => {
    const data = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height);
    return { width: data.width, height: data.height, pixels: Array.from(data.data) };
  });
  const decoded = jsQR(Uint8ClampedArray.from(image.pixels), image.width, image.height);
  expect(decoded?.data).toBe(page.url());
  await page.keyboard.press('Escape');
  await expect(dialog).toHaveCount(0);

  // A browser that refuses the clipboard: the link is shown, selected, to copy with Ctrl+C.
  await page.evaluate(() => {
    Object.defineProperty(navigator.clipboard, 'writeText', {
      value: () => Promise.reject(new DOMException('refused', 'NotAllowedError')),
    });
  });
  await openMenu(page);
  await page.getByTestId('copy-link').click();
  await expect(page.getByTestId('export-status')).toContainText('refused the clipboard');
  const fallback = page.getByTestId('copy-fallback');
  await expect(fallback).toBeVisible();
  await expect(fallback).toHaveValue(page.url());
  await expect(fallback).toBeFocused();
  expect(await fallback.evaluate((area: HTMLTextAreaElement) => area.selectionEnd - area.selectionStart)).toBe(
    page.url().length,
  );
});

const PNG_SIGNATURE = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
const pngSize = (bytes: Buffer) => ({ width: bytes.readUInt32BE(16), height: bytes.readUInt32BE(20) });

test('the canvas as a PNG, and each plot as a PNG and an SVG with its event points', async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto('./?model=pulley-chaos&speed=max');
  const map = page.getByTestId('plot-poincare');
  await expect
    .poll(() => map.locator('canvas').getAttribute('data-points').then(Number), { timeout: 60_000 })
    .toBeGreaterThan(100);
  await page.getByTestId('play').click();

  const canvas = await downloaded(page, 'export-png');
  expect(canvas.name).toMatch(/^pulley-chaos-t.*\.png$/);
  expect(canvas.bytes.subarray(0, 8)).toEqual(PNG_SIGNATURE);
  const stage = await page
    .getByTestId('stage')
    .evaluate((element: HTMLCanvasElement) => [element.width, element.height]);
  expect(pngSize(canvas.bytes)).toEqual({ width: stage[0], height: stage[1] });

  await openMenu(page);
  await page.getByTestId('export-plot').selectOption('plot-poincare');
  const png = await downloaded(page, 'export-plot-png');
  expect(png.name).toMatch(/^pulley-chaos-poincare-t.*\.png$/);
  expect(png.bytes.subarray(0, 8)).toEqual(PNG_SIGNATURE);
  const plotBox = (await map.boundingBox())!;
  expect(pngSize(png.bytes).width).toBe(2 * Math.round(plotBox.width));
  const svg = (await downloaded(page, 'export-plot-svg')).bytes.toString('utf8');
  expect(svg).toMatch(/^<svg/);
  // The points the page paints over the axes are in the file, as an image at their place.
  expect(svg).toMatch(/<image [^>]*href="data:image\/png;base64,/);
  // A plot without event points is Plotly's figure alone.
  await page.getByTestId('export-plot').selectOption({ index: 0 });
  const first = (await downloaded(page, 'export-plot-svg')).bytes.toString('utf8');
  expect(first).toMatch(/^<svg/);
});
