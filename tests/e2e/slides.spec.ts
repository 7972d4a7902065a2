import type { Page } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from '../../scripts/chromium.mjs';
import { runCommand } from '../../src/cli/commands';
import { expect, simTime, test, waitForTime } from './fixtures';

/** A message the top page received: which of its iframes sent it (data-lab), from which origin, and what. */
interface Received {
  readonly from: string;
  readonly origin: string;
  readonly data: { readonly type?: string; readonly [key: string]: unknown };
}

interface LabState {
  readonly type: 'simlab:state';
  readonly t: number;
  readonly params: Record<string, number | string>;
  readonly playing: boolean;
  readonly values: Record<string, number>;
}

// The origin rule's deck below is answered by Playwright, not from an address of this machine, so
// Chromium would refuse its iframes from 127.0.0.1 as a public page reaching into the local network.
test.use({
  launchOptions: {
    executablePath: findChromium()!,
    args: [...CHROMIUM_ARGS, '--disable-features=LocalNetworkAccessChecks'],
  },
});

/** A lab is ready once its first frame is in: on a busy machine, seconds after the page. */
const READY = { timeout: 30_000 };

/** Before any script of the page: the top page keeps every message it receives, with its sender. */
async function recordMessages(page: Page): Promise<void> {
  await page.addInitScript(() => {
    if (window !== window.top) return;
    const received: unknown[] = [];
    (window as unknown as { received: unknown[] }).received = received;
    window.addEventListener('message', (event) => {
      const frame = [...document.querySelectorAll('iframe')].find((f) => f.contentWindow === event.source);
      const from = frame ? (frame.dataset.lab ?? frame.id) : event.source === window ? 'self' : 'other';
      received.push({ from, origin: event.origin, data: event.data as unknown });
    });
  });
}

async function received(page: Page, from: string, type: string): Promise<Received['data'][]> {
  const all = await page.evaluate(() => (window as unknown as { received: Received[] }).received);
  return all.filter((message) => message.from === from && message.data?.type === type).map((m) => m.data);
}

/** Posts `message` from the top page to its iframe `[data-lab=name]` (or to itself, for 'self'). */
async function post(page: Page, name: string, message: object, origin?: string): Promise<void> {
  await page.evaluate(
    ([name, message, origin]) => {
      const target =
        name === 'self'
          ? window
          : document.querySelector<HTMLIFrameElement>(`iframe[data-lab="${name}"]`)!.contentWindow!;
      target.postMessage(message, origin ?? window.location.origin);
    },
    [name, message, origin] as const,
  );
}

/** Sends simlab:get and waits for the one state that answers it. */
async function stateOf(page: Page, name: string, origin?: string): Promise<LabState> {
  const before = (await received(page, name, 'simlab:state')).length;
  await post(page, name, { type: 'simlab:get' }, origin);
  await expect.poll(async () => (await received(page, name, 'simlab:state')).length).toBe(before + 1);
  return (await received(page, name, 'simlab:state'))[before] as unknown as LabState;
}

/** The last row of `simlab run <id> --t-end <t>`, by column, as the command line prints it. */
function commandLineRow(id: string, t: number, sets: readonly string[]): { t: number; values: Record<string, number> } {
  const result = runCommand(['run', id, ...sets.flatMap((set) => ['--set', set]), '--t-end', String(t)]);
  expect(result.code, result.stderr).toBe(0);
  const { columns, rows } = JSON.parse(result.stdout) as { columns: string[]; rows: number[][] };
  const row = rows.at(-1)!;
  const values: Record<string, number> = {};
  columns.forEach((name, i) => {
    if (name !== 't') values[name] = row[i]!;
  });
  return { t: row[0]!, values };
}

test.describe('t= and play=0', () => {
  test('play=0 starts paused at t = 0', async ({ page }) => {
    await page.goto('./?model=pendulum&play=0');
    await expect(page.getByTestId('stage')).toBeVisible();
    await page.waitForTimeout(800);
    await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
    expect(await simTime(page)).toBe(0);
    await page.getByTestId('play').click();
    await waitForTime(page, 0.1);
  });

  // An ODE model with impacts located as events, a chaotic one, a compact one (rk4) and a field model.
  for (const [id, t, sets] of [
    ['bouncing-ball', 0.75, []],
    ['pulley-chaos', 3.3, ['omega=1.5']],
    ['kuramoto', 7.5, ['N=500']],
    ['heat-plate', 60, ['nx=17', 'ny=17', 'dt=1']],
  ] as const) {
    test(`${id}: t=${t} runs there and pauses, in the state simlab run --t-end ${t} ends in`, async ({ page }) => {
      await recordMessages(page);
      const query = sets.map((set) => `&${set}`).join('');
      await page.goto(`./?model=${id}${query}&t=${t}`);
      await expect(page.getByTestId('sim-time')).toHaveText(t.toFixed(3), { timeout: 30_000 });
      await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
      const state = await stateOf(page, 'self');
      const engine = commandLineRow(id, t, sets);
      expect(state.playing).toBe(false);
      expect(state.t).toBe(engine.t);
      expect(Object.keys(state.values).sort()).toEqual(Object.keys(engine.values).sort());
      expect(Object.keys(state.values).length).toBeGreaterThan(1);
      // The page sliced time its own way, the command line went in one go: in one JavaScript engine the
      // two are equal to the bit (tests/engine/simulation.test.ts). Chromium's Math.exp, sin and pow
      // round differently from Node's in the last bit, so here they agree to round-off, and the
      // solver's step sizes, which feed back on those bits, to a millionth.
      for (const [name, value] of Object.entries(engine.values)) {
        const tolerance = (name === 'h_step' ? 1e-6 : 1e-10) * Math.max(1, Math.abs(value));
        expect(
          Math.abs(state.values[name]! - value),
          `${name}: ${state.values[name]} against ${value}`,
        ).toBeLessThanOrEqual(tolerance);
      }
      // And the run goes on from there.
      await page.getByTestId('play').click();
      await waitForTime(page, t + 0.01);
    });
  }

  test('a bad t= gets one message naming t, the value and what is allowed; the run starts at 0', async ({ page }) => {
    for (const [value, allowed] of [
      ['-1', 't=-1 is not allowed: t must be a number from 0 to 1000 s'],
      ['soon', 't=soon is not allowed: t must be a number from 0 to 1000 s'],
      ['5000', 't=5000 is not allowed: t must be a number from 0 to 1000 s'],
    ]) {
      await page.goto(`./?model=pulley-chaos&t=${value}`);
      await expect(page.getByTestId('error').locator('p')).toHaveText([allowed!]);
      await waitForTime(page, 0.2);
    }
  });

  test('a t= too far to reach in reasonable time pauses where it got to, and says so', async ({ page }) => {
    await page.goto('./?model=kuramoto&N=100000&coupling=ring&k_neighbors=100&t=1000');
    const alert = page.getByTestId('error');
    await expect(alert).toContainText(
      't=1000 is not allowed: t must be a start time this machine reaches within 10 s, about ',
      { timeout: 30_000 },
    );
    await expect(alert).toContainText('the run is paused at t = ');
    await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
    const paused = await simTime(page);
    expect(paused).toBeLessThan(1000);
    await page.waitForTimeout(500);
    expect(await simTime(page)).toBe(paused);
  });
});

test.describe('copy embed code', () => {
  test('copies an iframe of the current state, paused at its time, that opens there', async ({ page, context }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await page.goto('./?model=pulley-chaos&omega=2');
    await waitForTime(page, 0.5);
    await page.getByTestId('play').click();
    await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
    const shown = await page.getByTestId('sim-time').textContent();
    await page.getByTestId('copy-embed').click();
    await expect(page.getByTestId('copy-embed-status')).toHaveText('Embed code copied: paste it into your slide');
    const snippet = await page.evaluate(() => navigator.clipboard.readText());
    expect(snippet).toMatch(/^<iframe src="http:\/\/127\.0\.0\.1:\d+\/\?model=pulley-chaos&amp;omega=2&amp;.*" /);
    expect(snippet).toContain('width="960" height="540"');
    const src = snippet.match(/src="([^"]+)"/)![1]!.replace(/&amp;/g, '&');
    const link = new URL(src);
    expect(link.searchParams.get('embed')).toBe('1');
    expect(link.searchParams.get('play')).toBe('0');
    expect(Number(link.searchParams.get('t'))).toBeGreaterThan(0.5);
    await page.goto(src);
    await expect(page.getByTestId('sim-time')).toHaveText(shown!, { timeout: 30_000 });
    await expect(page.getByTestId('param-omega')).toHaveValue('2');
  });

  test('where the clipboard is refused, the code is shown selected in a field', async ({ page }) => {
    await page.addInitScript(() =>
      Object.defineProperty(navigator, 'clipboard', {
        value: { writeText: () => Promise.reject(new DOMException('refused', 'NotAllowedError')) },
      }),
    );
    await page.goto('./?model=msd');
    await waitForTime(page, 0.2);
    await page.getByTestId('copy-embed').click();
    await expect(page.getByTestId('copy-embed-status')).toContainText('the code is selected here, press Ctrl+C');
    const field = page.getByTestId('embed-code');
    await expect(field).toBeVisible();
    await expect(field).toBeFocused();
    expect(await field.inputValue()).toMatch(/^<iframe src="[^"]*model=msd&amp;[^"]*embed=1"/);
    const selected = await field.evaluate((f: HTMLTextAreaElement) => f.value.slice(f.selectionStart, f.selectionEnd));
    expect(selected).toBe(await field.inputValue());
  });
});

test.describe('the slide-deck API', () => {
  test('a reveal.js deck drives two embedded labs from its slide events', async ({ page }) => {
    await recordMessages(page);
    await page.goto('./docs/deck/');
    await expect
      .poll(() => received(page, 'ball', 'simlab:ready'), READY)
      .toEqual([{ type: 'simlab:ready', model: 'bouncing-ball' }]);
    await expect
      .poll(() => received(page, 'pendulum', 'simlab:ready'), READY)
      .toEqual([{ type: 'simlab:ready', model: 'pendulum' }]);
    const ball = page.frameLocator('iframe[data-lab="ball"]');
    const pendulum = page.frameLocator('iframe[data-lab="pendulum"]');
    // The title slide: both paused, as their links say (play=0).
    await expect(ball.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
    await expect(pendulum.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');

    await page.keyboard.press('ArrowRight');
    await expect(ball.getByTestId('play')).toHaveAttribute('aria-pressed', 'true');
    await expect(pendulum.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
    // The ball lands within half a second (from z0 = 1 m): the contact comes as an event, and the deck shows it.
    await expect.poll(() => received(page, 'ball', 'simlab:event'), { timeout: 20_000 }).not.toEqual([]);
    const [contact] = await received(page, 'ball', 'simlab:event');
    expect(contact).toMatchObject({ type: 'simlab:event', name: 'contact' });
    expect(contact!.t as number).toBeGreaterThan(0.4);
    const values = Object.values(contact!.values as Record<string, number>);
    expect(values.length).toBeGreaterThan(0);
    expect(values.every(Number.isFinite)).toBe(true);
    await expect(page.locator('[data-log="ball"]')).toHaveText(/^Contact at t = \d+\.\d{3} s$/);
    const playing = await stateOf(page, 'ball');
    expect(playing).toMatchObject({ type: 'simlab:state', playing: true, params: { z0: 1 } });
    expect(playing.t).toBeGreaterThan(contact!.t as number);

    await page.keyboard.press('ArrowRight');
    await expect(ball.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
    await expect(pendulum.getByTestId('play')).toHaveAttribute('aria-pressed', 'true');
    expect((await stateOf(page, 'pendulum')).params.alpha).toBe(0);
    // The fragment sets the damping; the lab in the iframe says so, in its controls and in its state.
    await page.keyboard.press('ArrowRight');
    await expect(pendulum.getByTestId('param-alpha')).toHaveValue('0.5');
    expect((await stateOf(page, 'pendulum')).params.alpha).toBe(0.5);
    await page.keyboard.press('ArrowLeft');
    await expect(pendulum.getByTestId('param-alpha')).toHaveValue('0');

    // A bad value is refused with a message naming it, and changes nothing.
    await post(page, 'pendulum', { type: 'simlab:set', params: { alpha: -3 } });
    await expect
      .poll(() => received(page, 'pendulum', 'simlab:error'))
      .toEqual([{ type: 'simlab:error', message: 'alpha=-3 is not allowed: alpha must be a number from 0 to 5 1/s' }]);
    await expect(pendulum.getByTestId('error')).toContainText('alpha=-3 is not allowed');
    expect((await stateOf(page, 'pendulum')).params.alpha).toBe(0);

    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowRight');
    await expect(ball.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
    await expect(pendulum.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
    // reveal.js's own slide:start and slide:stop messages to the iframes got no answer: only simlab: ones are the lab's.
    const errors = [
      ...(await received(page, 'ball', 'simlab:error')),
      ...(await received(page, 'pendulum', 'simlab:error')),
    ];
    expect(errors).toHaveLength(1);
  });
});

test.describe('the origin rule', () => {
  test('only the page’s own origin and those origin= allows are answered', async ({ page, baseURL }) => {
    await recordMessages(page);
    // A deck on another origin (localhost, where the labs are on 127.0.0.1): one lab allows it with origin=, the other does not.
    const deck = new URL(baseURL!.replace('127.0.0.1', 'localhost')).origin;
    const lab = `${baseURL}?model=bouncing-ball&embed=1`;
    await page.route(`${deck}/other-deck.html`, (route) =>
      route.fulfill({
        contentType: 'text/html',
        body: `<!doctype html><title>deck</title>
          <iframe data-lab="allowed" src="${lab}&origin=${encodeURIComponent(`https://other.example.test,${deck}`)}"></iframe>
          <iframe data-lab="refused" src="${lab}"></iframe>`,
      }),
    );
    await page.goto(`${deck}/other-deck.html`);
    await expect.poll(() => received(page, 'allowed', 'simlab:ready'), READY).toHaveLength(1);
    const refused = page.frameLocator('iframe[data-lab="refused"]');
    await expect.poll(async () => Number(await refused.getByTestId('sim-time').textContent())).toBeGreaterThan(0.1);
    for (const name of ['refused', 'allowed'])
      await post(page, name, { type: 'simlab:pause' }, new URL(baseURL!).origin);
    const state = await stateOf(page, 'allowed', new URL(baseURL!).origin);
    expect(state.playing).toBe(false);
    await post(page, 'refused', { type: 'simlab:get' }, new URL(baseURL!).origin);
    await page.waitForTimeout(500);
    // The same messages from an origin it does not allow did nothing, and got no answer at all.
    await expect(refused.getByTestId('play')).toHaveAttribute('aria-pressed', 'true');
    const all = await page.evaluate(() => (window as unknown as { received: Received[] }).received);
    expect(all.filter((message) => message.from === 'refused')).toEqual([]);
    // The link keeps origin= (a reload of the iframe is still driven), refused nothing, named nothing.
    await expect(page.frameLocator('iframe[data-lab="allowed"]').getByTestId('error')).toBeHidden();
  });

  test('a malformed origin= is refused with a message, and the good ones stand', async ({ page }) => {
    await page.goto('./?model=msd&origin=https://slides.example.org/deck,https://ok.example.org');
    await expect(page.getByTestId('error').locator('p')).toHaveText([
      'origin=https://slides.example.org/deck is not allowed: origin must be a comma-separated list of origins, each http or https, a host and an optional port, with no path, such as https://slides.example.org (this one is written https://slides.example.org)',
    ]);
    await waitForTime(page, 0.2);
    await expect(page).toHaveURL(/origin=https%3A%2F%2Fok.example.org/);
  });
});
