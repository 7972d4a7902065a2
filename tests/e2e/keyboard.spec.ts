import { type Model, timeUnitOf } from '../../src/core/model';
import type { Page } from '@playwright/test';
import { entries } from '../../src/models/registry';
import { expect, simTime, stagePoint, test, waitForTime } from './fixtures';

/** The page's link as parameters. */
const linkOf = (page: Page) => new URL(page.url()).searchParams;

/** Opens a model paused, with its first frame on screen (a body can be held once there is a state). */
async function openPaused(
  page: Page,
  query: string,
  model: Pick<Model, 'kind' | 'timeUnit'> = { kind: 'ode' },
): Promise<void> {
  await page.goto(`./?${query}&play=0`);
  await expect(page.getByTestId('stage')).toHaveAttribute('data-world', /scale/, { timeout: 20_000 });
  // The first frame is described (a loaded machine may take a while to load the plots before it);
  // a table's description names no time.
  await expect(page.getByTestId('stage-description')).toHaveText(
    model.kind === 'table' ? /\S/ : new RegExp(`^t = 0 ${timeUnitOf(model)}`),
    {
      timeout: 30_000,
    },
  );
}

test('Space and Enter on a focused button press that button, not play or pause', async ({ page }) => {
  await openPaused(page, 'model=pendulum');
  const play = page.getByTestId('play');
  await page.getByTestId('step').focus();
  await page.keyboard.press(' ');
  await expect.poll(() => simTime(page)).toBeGreaterThan(0);
  const stepped = await simTime(page);
  await page.keyboard.press('Enter');
  await expect.poll(() => simTime(page)).toBeGreaterThan(stepped);
  await expect(play).toHaveAttribute('aria-pressed', 'false');
  // On the play button itself, Space presses it once (a page key on top would undo it).
  await play.focus();
  await page.keyboard.press(' ');
  await expect(play).toHaveAttribute('aria-pressed', 'true');
  // Away from any control, Space is play and pause.
  await page.getByRole('heading', { level: 1 }).click();
  await page.keyboard.press(' ');
  await expect(play).toHaveAttribute('aria-pressed', 'false');
});

test('the page keys stay off while typing in a field', async ({ page }) => {
  await openPaused(page, 'model=pendulum');
  await page.getByTestId('step').click();
  await expect.poll(() => simTime(page)).toBeGreaterThan(0);
  const field = page.getByTestId('param-theta0');
  await field.fill('');
  await field.pressSequentially('r 0.5');
  await expect(field).toHaveValue('r 0.5');
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
  // r did not reset the run (a reset starts again from 0).
  expect(await simTime(page)).toBeGreaterThan(0);
});

test('? opens the list of keys, which names every page key', async ({ page }) => {
  await openPaused(page, 'model=pendulum');
  const help = page.getByTestId('keys-help');
  await expect(help).not.toHaveAttribute('open');
  await page.getByRole('heading', { level: 1 }).click();
  await page.keyboard.press('?');
  await expect(help).toHaveAttribute('open');
  await expect(help.locator('summary')).toBeFocused();
  await expect(help.locator('kbd')).toContainText(['Space', '→', 'r', '?', 'Tab', 'Arrow keys']);
});

test('a slider tells its value and unit, not its position', async ({ page }) => {
  await openPaused(page, 'model=pendulum');
  const slider = page.getByTestId('slider-Omega');
  await expect(slider).toHaveAttribute('aria-valuetext', '2 rad/s');
  await slider.focus();
  await page.keyboard.press('ArrowRight');
  const value = await page.getByTestId('param-Omega').inputValue();
  expect(value).not.toBe('2');
  await expect(slider).toHaveAttribute('aria-valuetext', `${value} rad/s`);
});

test('the keyboard moves the pendulum bob exactly as a drag to the same point would', async ({ page }) => {
  await openPaused(page, 'model=pendulum');
  const stage = page.getByTestId('stage');
  await expect(stage).toHaveAttribute('role', 'application');
  const step = Number(await stage.getAttribute('data-key-step'));
  await stage.focus();
  await page.keyboard.press('Enter');
  await expect(page.getByTestId('stage-description')).toHaveText(/^Holding the bob/);
  for (const key of ['ArrowRight', 'ArrowRight', 'ArrowRight', 'ArrowUp', 'ArrowUp']) await page.keyboard.press(key);
  await page.keyboard.press('Enter');
  // The bob at θ0 = 1 (L = 1), the pointer moved three steps right and two up: θ0 = atan2(x, −y), rounded as a drag rounds it.
  const x = Math.sin(1) + 3 * step;
  const y = -Math.cos(1) + 2 * step;
  const expected = Number((Math.round(Math.atan2(x, -y) / 0.001) * 0.001).toPrecision(12));
  await expect.poll(() => linkOf(page).get('theta0')).toBe(String(expected));
  expect(linkOf(page).get('omega0')).toBe('0');
  await expect(page.getByTestId('param-theta0')).toHaveValue(String(expected));
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
});

test('a body held from the keyboard while playing pauses the run; Escape puts it back and the run goes on', async ({
  page,
}) => {
  await page.goto('./?model=pendulum&speed=0.05');
  await waitForTime(page, 0.01);
  const stage = page.getByTestId('stage');
  await stage.focus();
  await page.keyboard.press(' ');
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
  // While held, the page keys are the stage's: r does not reset, Tab does not leave.
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('r');
  await page.keyboard.press('Tab');
  await expect(stage).toBeFocused();
  await page.keyboard.press('Escape');
  await expect(page.getByTestId('stage-description')).toHaveText('Put back where it was.');
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'true');
  expect(linkOf(page).get('theta0')).toBe('1');
  const resumed = await simTime(page);
  await waitForTime(page, resumed);
});

/** Every model whose bodies a pointer drags: the keyboard takes each one and moves it, and the link follows. */
for (const { model } of entries)
  test(`${model.id}: every pointer action on the stage has a keyboard alternative, and the list of keys names the page's own`, async ({
    page,
  }) => {
    await openPaused(page, `model=${model.id}`, model);
    const stage = page.getByTestId('stage');
    const mode = await stage.getAttribute('data-keyboard');
    const pointerCursor = await stage.evaluate((canvas) => canvas.style.touchAction);
    // A stage that takes the pointer (its touch-action is none) is worked from the keyboard too.
    expect(mode !== null).toBe(pointerCursor === 'none');
    // The list of keys names the keys this page has: a run's (a table has none), and the stage's.
    await expect(page.getByTestId('keys-help').locator('kbd')).toHaveText([
      ...(model.kind === 'table' ? [] : ['Space', '→', 'r']),
      '?',
      ...(mode === null ? [] : ['Tab', 'Arrow keys']),
    ]);
    if (mode !== 'grab') return;
    await stage.focus();
    await page.keyboard.press('Enter');
    const before = linkOf(page).toString();
    // Each body in turn (Tab), three steps in each direction until one is accepted.
    const bodies = new Set<string>();
    for (let body = 0; body < 4; body++) {
      const description = (await page.getByTestId('stage-description').textContent()) ?? '';
      bodies.add(description.split(':')[0]!);
      for (const key of ['ArrowRight', 'ArrowRight', 'ArrowRight', 'ArrowUp', 'ArrowUp', 'ArrowUp'])
        await page.keyboard.press(key);
      await page.keyboard.press('Tab');
    }
    await page.keyboard.press('Enter');
    await expect.poll(() => linkOf(page).toString()).not.toBe(before);
    expect([...bodies].every((text) => text.startsWith('Holding '))).toBe(true);
  });

test('the heat plate: the arrow keys move a cursor, Space presses there, the arrows paint a stroke, and Space lets go', async ({
  page,
}) => {
  await openPaused(page, 'model=heat-plate');
  await page.getByTestId('paint-mode').selectOption('paint-temperature');
  const centre = page.getByTestId('observable-T_center');
  await expect.poll(async () => Number(await centre.textContent())).toBeLessThan(100);
  const stage = page.getByTestId('stage');
  const description = page.getByTestId('stage-description');
  await stage.focus();
  // The cursor starts at the middle of the stage, right of the plate's centre (the colour bar takes room).
  // It goes to x = 0.2, well left of the centre, presses, and paints a stroke right to the centre.
  const step = Number(await stage.getAttribute('data-key-step'));
  const world = JSON.parse((await stage.getAttribute('data-world'))!) as { xMin: number };
  const middle = (world.xMin + 1.28) / 2;
  // Right of the plate, over the colour bar, there is nothing to paint.
  for (let i = 0; i < Math.ceil((1.28 - middle) / step); i++) await page.keyboard.press('ArrowRight');
  await page.keyboard.press(' ');
  await expect(description).toHaveText(/^Nothing to take at x = 1\.28/);
  const mean = page.getByTestId('observable-T_mean');
  await expect.poll(async () => Number(await mean.textContent())).toBeGreaterThan(0);
  const meanUnpainted = Number(await mean.textContent());
  const toStart = Math.round((1.28 - 0.2) / step);
  for (let i = 0; i < toStart; i++) await page.keyboard.press('ArrowLeft');
  await page.keyboard.press(' ');
  await expect(description).toHaveText(/^Pressed at x = 0\.[12]/);
  expect(Number(await centre.textContent())).toBeLessThan(100);
  // The press paints a disc, in one frame: the mean is read once that shows (the readouts update a
  // few times a second, and one read before it counted the disc as the later moves' heat).
  await expect.poll(async () => Number(await mean.textContent())).toBeGreaterThan(meanUnpainted);
  const meanPressed = Number(await mean.textContent());
  // A mouse passing over the plate meanwhile paints nothing: the press is the keyboard's. Swept
  // over half the plate's width, it would raise the mean by tens of degrees; one key step adds about 2.
  for (let i = 0; i <= 10; i++) {
    const point = await stagePoint(page, [0.4 + i * 0.05, 0.85]);
    await page.mouse.move(point.x, point.y);
  }
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('ArrowDown');
  await expect(description).toHaveText(/^Held at x = 0\.[12]/);
  await expect.poll(async () => Number(await mean.textContent())).not.toBe(meanPressed);
  expect(Number(await mean.textContent())).toBeLessThan(meanPressed + 10);
  // The stroke's keys in one go, as a key held down repeats them: the frame asked for by the first
  // is still on its way when the last come, and the centre is reached only by the last few.
  await stage.evaluate(
    (canvas, presses) => {
      for (let i = 0; i < presses; i++)
        canvas.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowRight', bubbles: true, cancelable: true }));
    },
    Math.round(0.3 / step),
  );
  await expect(description).toHaveText(/^Held at x = 0\.[45]/);
  await expect.poll(async () => Number(await centre.textContent())).toBeGreaterThan(400);
  // While pressed, the page's keys are the stage's: r does not reset the painting away.
  await page.keyboard.press('r');
  await page.keyboard.press(' ');
  await expect(description).toHaveText('Let go.');
  // A step's frame comes after any a reset would have made: the painted heat is still there.
  await page.getByTestId('step').click();
  await expect.poll(() => simTime(page)).toBeGreaterThan(0);
  expect(Number(await centre.textContent())).toBeGreaterThan(400);
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
});

test('a finger stroke paints the heat plate to its end, and the page does not take the touch', async ({ page }) => {
  await openPaused(page, 'model=heat-plate');
  await page.getByTestId('paint-mode').selectOption('paint-temperature');
  const stage = page.getByTestId('stage');
  await expect(stage).toHaveCSS('touch-action', 'none');
  const centre = page.getByTestId('observable-T_center');
  await expect.poll(async () => Number(await centre.textContent())).toBeLessThan(100);
  // From a corner of the plate to its centre: only a stroke that is not cancelled midway reaches the centre.
  const from = await stagePoint(page, [0.1, 0.9]);
  const to = await stagePoint(page, [0.5, 0.5]);
  const session = await page.context().newCDPSession(page);
  const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', point: { x: number; y: number } | null) =>
    session.send('Input.dispatchTouchEvent', { type, touchPoints: point ? [point] : [] });
  await touch('touchStart', from);
  for (let i = 1; i <= 8; i++)
    await touch('touchMove', { x: from.x + ((to.x - from.x) * i) / 8, y: from.y + ((to.y - from.y) * i) / 8 });
  await touch('touchEnd', null);
  await expect.poll(async () => Number(await centre.textContent())).toBeGreaterThan(400);
});

test('with reduced motion asked for, the page starts paused, says why, and Play starts it', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  // Even a link that says play=1: every link the page writes says so, so it tells nothing of the reader's wish.
  await page.goto('./?model=pendulum&play=1');
  await expect(page.getByTestId('stage-description')).toHaveText(/^t = 0 s/, { timeout: 30_000 });
  const play = page.getByTestId('play');
  await expect(play).toHaveAttribute('aria-pressed', 'false');
  await expect(page.getByTestId('motion-note')).toBeVisible();
  await expect.poll(() => linkOf(page).get('play')).toBe('0');
  expect(await simTime(page)).toBe(0);
  await play.click();
  await waitForTime(page, 0);
  await expect(page.getByTestId('motion-note')).toBeHidden();
});

test('without reduced motion, the page plays at once', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'no-preference' });
  await page.goto('./?model=pendulum');
  await waitForTime(page, 0);
  await expect(page.getByTestId('motion-note')).toBeHidden();
});

test('the stage is described in a polite live region, a few times a second at most; the clock is not live', async ({
  page,
}) => {
  await page.goto('./?model=bouncing-ball');
  const description = page.getByTestId('stage-description');
  await expect(description).toHaveAttribute('aria-live', 'polite');
  await expect(page.getByTestId('stage')).toHaveAttribute('aria-describedby', /stage-description/);
  await waitForTime(page, 0.5);
  await expect(description).toHaveText(/^t = [\d.]+ s\. .+/);
  // Counted in the page over three seconds of its own clock: a loaded machine only makes fewer.
  const changes = await description.evaluate(
    (element) =>
      new Promise<number>((resolve) => {
        let count = 0;
        const observer = new MutationObserver(() => count++);
        observer.observe(element, { childList: true, characterData: true, subtree: true });
        setTimeout(() => {
          observer.disconnect();
          resolve(count);
        }, 3000);
      }),
  );
  expect(changes).toBeGreaterThan(0);
  expect(changes).toBeLessThanOrEqual(3 * 3);
  // The bounces so far are counted.
  await expect(description).toHaveText(/Events so far: \w+ \d+/, { timeout: 20_000 });
  const clock = page.getByTestId('sim-time');
  expect(await clock.evaluate((element) => element.closest('[aria-live], [role="status"], output'))).toBeNull();
});
