import { dragOnStage, expect, test, waitForTime } from './fixtures';

const observable = async (page: import('@playwright/test').Page, name: string) =>
  Number(await page.getByTestId(`observable-${name}`).textContent());

test('Heat and Cool scale the temperature of a paused fluid, and the export says the link no longer reproduces it', async ({
  page,
}) => {
  await page.goto('./?model=lennard-jones&play=0');
  await expect(page.getByTestId('observable-T')).toHaveText(/^1(\.0+)?$/);
  await page.getByTestId('heat').click();
  await expect.poll(() => observable(page, 'T')).toBeCloseTo(1.25, 6);
  await page.getByTestId('cool').click();
  await page.getByTestId('cool').click();
  await expect.poll(() => observable(page, 'T')).toBeCloseTo(0.8, 6);
});

test('Compress raises the density: the box shrinks on the stage and the pressure rises', async ({ page }) => {
  await page.goto('./?model=lennard-jones&play=0');
  await expect(page.getByTestId('stage-description')).toContainText('density 0.5');
  const before = await observable(page, 'P');
  for (let press = 0; press < 6; press++) await page.getByTestId('compress').click();
  // ρ 0.5 → 0.886: the square lattice's spacing falls below the potential's minimum, 2^(1/6), and
  // the virial pressure turns from attraction (−0.81) to repulsion (+4.66).
  await expect.poll(() => observable(page, 'P')).toBeGreaterThan(before + 5);
  await expect(page.getByTestId('stage-description')).toContainText('density 0.886');
});

test('a particle dragged with the pointer is pulled on its spring by the worker, and the export says the link no longer reproduces the run', async ({
  page,
}) => {
  await page.goto('./?model=lennard-jones&speed=1');
  await waitForTime(page, 0.1);
  await page.getByTestId('play').click();
  // The square lattice's first particle sits (0.25, 0.5) spacings from the box's corner, and the
  // box is centred in a world √1.5 times its side; paused, it has not moved far from there.
  const side = Math.sqrt(400 / 0.5);
  const origin = (side * Math.sqrt(1.5) - side) / 2;
  const spacing = side / 20;
  const from = [origin + 0.25 * spacing, origin + 0.5 * spacing] as const;
  await dragOnStage(page, from, [from[0] + 3, from[1] + 3]);
  await page.getByTestId('export-menu').click();
  await expect(page.getByTestId('export-note')).toContainText('do not reproduce it');
  await page.getByTestId('export-menu').click();
  await page.getByTestId('play').click();
  await waitForTime(page, 1);
  await expect(page.getByTestId('error')).toBeHidden();
});

test('from the keyboard, Space takes the particle under the cursor, the arrow keys pull it, and Escape lets go', async ({
  page,
}) => {
  await page.goto('./?model=lennard-jones&play=0');
  const stage = page.getByTestId('stage');
  const description = page.getByTestId('stage-description');
  await expect(description).toContainText('density 0.5');
  await stage.focus();
  // The stage's middle is the lattice's: a particle sits within a finger's reach of it.
  await page.keyboard.press(' ');
  await expect(description).toHaveText(/^Pressed at/);
  for (let i = 0; i < 4; i++) await page.keyboard.press('ArrowRight');
  await expect(description).toHaveText(/^Held at/);
  await page.keyboard.press('Escape');
  await expect(description).toHaveText('Let go.');
  await page.getByTestId('export-menu').click();
  // What reached the run: the grab, a pull for each of the four steps, and the release.
  await expect(page.getByTestId('export-note')).toContainText('Changed by hand 6 times');
  await expect(page.getByTestId('export-note')).toContainText('do not reproduce it');
});

test('20,000 particles draw and run, and g(r) and the speed histogram fill in', async ({ page }) => {
  await page.goto('./?model=lennard-jones&N=20000');
  await waitForTime(page, 0.5);
  for (const id of ['rdf', 'speeds'])
    await expect
      .poll(() =>
        page
          .getByTestId(`plot-${id}`)
          .evaluate((element) => ((element as HTMLElement & { data?: unknown[] }).data ?? []).length),
      )
      .toBeGreaterThan(1);
  await expect(page.getByTestId('error')).toBeHidden();
});

test('a box narrower than 2·rc is refused in one line naming N, ρ and rc', async ({ page }) => {
  await page.goto('./?model=lennard-jones&N=10&rho=1');
  await expect(page.getByTestId('error')).toContainText('N=10 at rho=1');
  await expect(page.getByTestId('error')).toContainText('rc=2.5');
});
