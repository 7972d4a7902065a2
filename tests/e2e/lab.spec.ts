import { models } from '../../src/models/registry';
import { expect, simTime, test, waitForData, waitForTime } from './fixtures';

test('the gallery lists each model by chapter, each card links to its page, and a card opens it', async ({
  page,
  problems,
}) => {
  await page.goto('./');
  await expect(page.getByRole('heading', { name: /Chapter A/ })).toBeVisible();
  // Every page at its link is opened and checked by its contract (contracts.spec.ts); here, one by a click.
  for (const { id, title } of models) {
    const card = page.getByTestId(`model-${id}`);
    await expect(card).toHaveAttribute('href', `?model=${id}`);
    await expect(card).toContainText(title);
  }
  const last = models.at(-1)!;
  await page.getByTestId(`model-${last.id}`).click();
  await expect(page.getByRole('heading', { level: 1 })).toHaveText(last.title);
  await waitForData(page, last, 0.5);
  await expect(page.locator('.katex').first()).toBeVisible();
  expect(problems).toEqual([]);
});

test('the canvas animates while playing', async ({ page }) => {
  await page.goto('./?model=pulley-chaos');
  await waitForTime(page, 0.2);
  const canvas = page.getByTestId('stage');
  const first = await canvas.evaluate((c: HTMLCanvasElement) => c.toDataURL());
  await page.waitForTimeout(500);
  const second = await canvas.evaluate((c: HTMLCanvasElement) => c.toDataURL());
  expect(second).not.toBe(first);
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'true');
});

test('a slider changes the simulation and the URL, and a reload restores it', async ({ page }) => {
  await page.goto('./?model=pulley-chaos&speed=1');
  await waitForTime(page, 1);
  const field = page.getByTestId('param-omega');
  await field.fill('2.5');
  await field.press('Enter');
  await expect(page).toHaveURL(/omega=2.5/);
  // The run restarted with the new parameter.
  expect(await simTime(page)).toBeLessThan(1);
  await page.getByTestId('slider-x1').focus();
  await page.keyboard.press('ArrowLeft');
  await expect(page).not.toHaveURL(/x1=1.6&/);
  const url = page.url();
  const x1 = await page.getByTestId('param-x1').inputValue();
  await page.reload();
  await expect(page.getByTestId('param-omega')).toHaveValue('2.5');
  await expect(page.getByTestId('param-x1')).toHaveValue(x1);
  expect(page.url()).toBe(url);
});

test('a bad URL value shows a message naming it, and the default runs', async ({ page }) => {
  await page.goto('./?model=pulley-chaos&omega=12&x2=oops');
  const alert = page.getByTestId('error');
  await expect(alert).toBeVisible();
  await expect(alert).toContainText('omega=12 is not allowed: omega must be a number from 0.1 to 5 rad/s');
  await expect(alert).toContainText('x2=oops');
  await expect(page.getByTestId('param-omega')).toHaveValue('1');
  await waitForTime(page, 0.5);
  await expect(page).toHaveURL(/omega=1&/);
});

test('an unknown model in the URL shows the gallery with a message', async ({ page }) => {
  await page.goto('./?model=warp-drive');
  await expect(page.getByTestId('error')).toContainText("unknown model 'warp-drive'");
  await expect(page.getByTestId('model-pulley-chaos')).toBeVisible();
});

test('a bad typed value is rejected and the run goes on with the last good state', async ({ page }) => {
  await page.goto('./?model=pulley-chaos');
  await waitForTime(page, 0.5);
  const field = page.getByTestId('param-omega');
  await field.fill('-3');
  await field.press('Enter');
  await expect(page.getByTestId('error')).toContainText('omega=-3 is not allowed');
  await expect(field).toHaveValue('1');
  const before = await simTime(page);
  await waitForTime(page, before + 0.3);
  await expect(page).toHaveURL(/omega=1&/);
});

test('keyboard: space plays and pauses, the right arrow steps, r resets', async ({ page }) => {
  await page.goto('./?model=pulley-chaos');
  await waitForTime(page, 0.5);
  const play = page.getByTestId('play');
  await page.keyboard.press(' ');
  await expect(play).toHaveAttribute('aria-pressed', 'false');
  await expect(page).toHaveURL(/play=0/);
  // A frame asked for before the pause may still arrive (behind Plotly's loading, say): the time
  // settles on it, and then stays.
  await expect
    .poll(async () => {
      const before = await simTime(page);
      await page.waitForTimeout(150);
      return (await simTime(page)) - before;
    })
    .toBe(0);
  const paused = await simTime(page);
  await page.waitForTimeout(300);
  expect(await simTime(page)).toBe(paused);
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => simTime(page)).toBeGreaterThan(paused);
  await page.getByTestId('step').click();
  // A click leaves the Step button focused, and Space on a focused button presses it (keyboard.spec):
  // the page's own keys act once the focus is off the controls.
  await page.getByTestId('step').blur();
  await page.keyboard.press('r');
  await expect.poll(() => simTime(page)).toBe(0);
  await page.keyboard.press(' ');
  await expect(play).toHaveAttribute('aria-pressed', 'true');
  await waitForTime(page, 0.2);
});

test('presets, solver choice and speed go through the store and the URL', async ({ page }) => {
  await page.goto('./?model=pulley-chaos');
  await page.getByTestId('preset').selectOption('linear');
  await expect(page.getByTestId('param-x1')).toHaveValue('0.4');
  await expect(page).toHaveURL(/x1=0.4&x2=-0.2/);
  await page.getByTestId('solver-method').selectOption('rk4');
  await expect(page).toHaveURL(/ode.method=rk4/);
  await page.getByTestId('speed').selectOption('5');
  await expect(page).toHaveURL(/speed=5/);
  await waitForTime(page, 3);
  await expect(page.getByTestId('drift-H')).toBeVisible();
});

test('the Poincaré map fills in live', async ({ page }) => {
  await page.goto('./?model=pulley-chaos&speed=20');
  // The points are painted on a canvas over the plot's axes, which counts them.
  const canvas = page.getByTestId('plot-poincare').locator('canvas');
  await expect
    .poll(async () => Number(await canvas.getAttribute('data-points')), { timeout: 20_000 })
    .toBeGreaterThan(5);
});

test('the parabola page runs the naive method beside the located one', async ({ page }) => {
  await page.goto('./?model=parabola-ball&speed=2');
  await waitForTime(page, 3);
  await expect(page.getByTestId('plot-energy').locator('.legendtext')).toHaveText([
    'E, located impacts',
    'E, naive method',
  ]);
  const drift = Number(await page.getByTestId('drift-E').evaluate((element) => element.firstChild?.textContent));
  expect(Math.abs(drift)).toBeLessThan(1e-12);
});

test('a run the model cannot continue pauses and says why', async ({ page }) => {
  await page.goto('./?model=parabola-ball&e=0');
  await expect(page.getByTestId('status')).toContainText('stays on the floor', { timeout: 20_000 });
  await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
});

test('embedded, the page shows the simulation without the chrome', async ({ page }) => {
  await page.goto('./?model=pulley-chaos&embed=1');
  await expect(page.locator('.topbar')).toBeHidden();
  await expect(page.getByTestId('stage')).toBeVisible();
  await waitForTime(page, 0.3);
  await expect(page).toHaveURL(/embed=1/);
});

test('the built site works from a sub-path and inside an iframe', async ({ page }) => {
  // Serve dist/ under /courses/dynamics/lab/ through the browser's own router, as a static host would.
  const { readFile } = await import('node:fs/promises');
  const types: Record<string, string> = {
    html: 'text/html',
    js: 'text/javascript',
    css: 'text/css',
    svg: 'image/svg+xml',
    woff2: 'font/woff2',
    woff: 'font/woff',
    ttf: 'font/ttf',
  };
  await page.route('http://lab.test/**', async (route) => {
    const path = new URL(route.request().url()).pathname;
    if (path === '/slides.html') {
      await route.fulfill({
        contentType: 'text/html',
        body: '<h1>Lecture 3</h1><iframe src="/courses/dynamics/lab/?model=pulley-chaos&embed=1&speed=2" width="1000" height="700"></iframe>',
      });
      return;
    }
    const file = path.replace(/^\/courses\/dynamics\/lab\//, '') || 'index.html';
    try {
      await route.fulfill({
        body: await readFile(`dist/${file}`),
        contentType: types[file.split('.').pop()!] ?? 'application/octet-stream',
      });
    } catch {
      await route.fulfill({ status: 404, body: 'not found' });
    }
  });
  await page.goto('http://lab.test/slides.html');
  const frame = page.frameLocator('iframe');
  await expect(frame.getByTestId('stage')).toBeVisible();
  await expect
    .poll(async () => Number(await frame.getByTestId('sim-time').textContent()), { timeout: 20_000 })
    .toBeGreaterThan(1);
  await expect(frame.locator('.topbar')).toBeHidden();
  // The lab goes on loading its plots and equations: the requests in flight are answered first.
  await page.unrouteAll({ behavior: 'wait' });
});

test('when the physics cannot keep up, the clock slows and the page says so', async ({ page }) => {
  // RK4 with a 1 µs step at 20× asks for 2·10⁷ steps a second: more than a worker can do.
  await page.goto('./?model=pulley-chaos&ode.method=rk4&ode.dt=0.000001&speed=20');
  await expect(page.getByTestId('clock-status')).toContainText('slowed', { timeout: 15_000 });
  const before = await simTime(page);
  await page.waitForTimeout(1000);
  const after = await simTime(page);
  expect(after).toBeGreaterThan(before);
  expect(after - before).toBeLessThan(20);
});

test('the canvas is sharp on HiDPI screens and follows the window size', async ({ browser }) => {
  const context = await browser.newContext({ deviceScaleFactor: 2, viewport: { width: 1200, height: 900 } });
  const page = await context.newPage();
  await page.goto('./?model=parabola-ball');
  const canvas = page.getByTestId('stage');
  const size = () =>
    canvas.evaluate((c: HTMLCanvasElement) => ({ width: c.width, css: c.getBoundingClientRect().width }));
  await expect.poll(async () => (await size()).width).toBeGreaterThan(0);
  const wide = await size();
  expect(wide.width).toBe(Math.round(wide.css * 2));
  await page.setViewportSize({ width: 800, height: 900 });
  await expect.poll(async () => (await size()).css).toBeLessThan(wide.css);
  const narrow = await size();
  expect(narrow.width).toBe(Math.round(narrow.css * 2));
  await context.close();
});

test.describe('heat plate', () => {
  test('draws the plate, steps, and reports the Fourier number', async ({ page }) => {
    await page.goto('./?model=heat-plate');
    await expect(page.getByRole('heading', { level: 1 })).toHaveText('Heat conduction in a plate');
    await waitForTime(page, 50);
    await expect(page.getByTestId('fourier')).toContainText('Fo = 0.25');
    await expect(page.getByTestId('warning')).toBeHidden();
    const centre = Number(await page.getByTestId('observable-T_center').textContent());
    expect(centre).toBeGreaterThan(0);
    expect(centre).toBeLessThan(25);
    await expect(page.getByTestId('plot-probe').locator('.scatterlayer .trace')).toHaveCount(1);
    // Only the controls of the chosen boundary conditions are shown.
    await expect(page.getByTestId('param-T_left')).toBeVisible();
    await expect(page.getByTestId('param-h_left')).toBeHidden();
    await page.getByTestId('param-bc_left').selectOption('robin');
    await expect(page.getByTestId('param-h_left')).toBeVisible();
    await expect(page).toHaveURL(/bc_left=robin/);
  });

  test('the time-step slider, log-scaled with 0 meaning the explicit limit, gives valid steps', async ({ page }) => {
    await page.goto('./?model=heat-plate&play=0');
    const slider = page.getByTestId('slider-dt');
    await expect(slider).toHaveValue('0');
    await slider.focus();
    for (let i = 0; i < 700; i += 100) await slider.press('PageUp');
    const dt = Number(await page.getByTestId('param-dt').inputValue());
    expect(dt).toBeGreaterThan(0);
    expect(dt).toBeLessThanOrEqual(1e6);
    await expect(page.getByTestId('error')).toBeHidden();
    await expect(page).toHaveURL(new RegExp(`dt=${dt}`));
    await slider.press('Home');
    await expect(page.getByTestId('param-dt')).toHaveValue('0');
  });

  test('warns before an explicit step above its limit, then stops the blow-up with the reason', async ({ page }) => {
    await page.goto('./?model=heat-plate&scheme=explicit&dt=0.7324&speed=max');
    await expect(page.getByTestId('warning')).toContainText('Fo = 0.3 > 0.25');
    await expect(page.getByTestId('status')).toContainText('unstable at Fourier number Fo = 0.3', { timeout: 20_000 });
    await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
    expect(Number.isFinite(Number(await page.getByTestId('observable-T_max').textContent()))).toBe(true);
  });

  test('paints a hot spot with the pointer', async ({ page }) => {
    await page.goto('./?model=heat-plate&T_bottom=0&play=0');
    await expect(page.getByTestId('observable-T_max')).toHaveText('0');
    await page.getByTestId('paint-mode').selectOption('paint-temperature');
    await page.getByTestId('paint-value').fill('800');
    await page.getByTestId('paint-value').press('Enter');
    const box = (await page.getByTestId('stage').boundingBox())!;
    // The plate sits in the left part of the canvas; paint near the middle of it.
    await page.mouse.move(box.x + box.width * 0.35, box.y + box.height * 0.5);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.38, box.y + box.height * 0.52, { steps: 4 });
    await page.mouse.up();
    // Paused: the paint shows at once, without a step.
    await expect
      .poll(async () => Number(await page.getByTestId('observable-T_max').textContent()))
      .toBeGreaterThan(100);
  });
});

const observable = async (page: import('@playwright/test').Page, name: string) =>
  Number(await page.getByTestId(`observable-${name}`).textContent());

test.describe('kuramoto', () => {
  test('above Kc the oscillators lock: r grows to about √(1 − Kc/K), the histogram shows the spike', async ({
    page,
  }) => {
    await page.goto('./?model=kuramoto&N=2000&K=2&speed=20');
    await expect(page.getByTestId('kc')).toContainText('Kc = 1');
    await waitForTime(page, 30);
    await expect.poll(() => observable(page, 'r'), { timeout: 20_000 }).toBeGreaterThan(0.6);
    expect(await observable(page, 'r')).toBeLessThan(0.8);
    // The histogram's tallest bin (the locked cluster) holds most of the 2000 oscillators.
    await expect
      .poll(() =>
        page.getByTestId('plot-frequencies').evaluate((element) => {
          const traces = (element as HTMLElement & { data?: { name: string; y: number[] }[] }).data ?? [];
          return Math.max(0, ...(traces.find((trace) => trace.name === 'θ̇ now')?.y ?? []));
        }),
      )
      .toBeGreaterThan(1000);
  });

  test('on a ring of identical oscillators the phase strip shows the twisted wave as repeated colour bands', async ({
    page,
  }) => {
    await page.goto('./?model=kuramoto&coupling=ring&gamma=0&K=2&N=400&k_neighbors=5&speed=20');
    await waitForTime(page, 60);
    // Hues along the strip, under the ring: a twisted state winds through the colour wheel at least once.
    const hues = await page.getByTestId('stage').evaluate((canvas: HTMLCanvasElement) => {
      const context = canvas.getContext('2d')!;
      const ratio = canvas.width / canvas.getBoundingClientRect().width;
      const y = Math.round((canvas.getBoundingClientRect().height - 30 - 9) * ratio);
      const row = context.getImageData(0, y, canvas.width, 1).data;
      const out: number[] = [];
      for (let x = Math.round(20 * ratio); x < canvas.width - 20 * ratio; x += 4) {
        const [r, g, b] = [row[4 * x]!, row[4 * x + 1]!, row[4 * x + 2]!];
        out.push(Math.atan2(Math.sqrt(3) * (g - b), 2 * r - g - b));
      }
      return out;
    });
    let winding = 0;
    for (let i = 1; i < hues.length; i++) {
      let step = hues[i]! - hues[i - 1]!;
      if (step > Math.PI) step -= 2 * Math.PI;
      if (step < -Math.PI) step += 2 * Math.PI;
      winding += step;
    }
    expect(Math.abs(winding) / (2 * Math.PI)).toBeGreaterThan(0.9);
  });

  test('runs 100,000 oscillators: they lock, and a slowed clock says so', async ({ page }) => {
    // 1000 simulated seconds a second is 20,000 RK4 steps of 100,000 phases a second: more than a worker can do, so the clock must slow.
    await page.goto('./?model=kuramoto&N=100000&K=2&speed=1000');
    await expect.poll(() => observable(page, 'r'), { timeout: 30_000 }).toBeGreaterThan(0.6);
    await expect(page.getByTestId('clock-status')).toHaveText(
      /^slowed: the physics keeps up with \d+% of the chosen speed$/,
    );
  });

  test('too little inertia for the RK4 step: warned first, then the blow-up pauses with the reason', async ({
    page,
  }) => {
    await page.goto('./?model=kuramoto&M=0.01');
    await expect(page.getByTestId('warning')).toContainText('M = 0.01 s with an RK4 step of 0.05 s');
    await expect(page.getByTestId('status')).toContainText('non-finite', { timeout: 20_000 });
    await expect(page.getByTestId('play')).toHaveAttribute('aria-pressed', 'false');
  });

  test('below Kc r stays of order 1/√N', async ({ page }) => {
    await page.goto('./?model=kuramoto&N=5000&K=0.5&speed=20');
    await waitForTime(page, 30);
    expect(await observable(page, 'r')).toBeLessThan(0.06);
  });

  test('a bad N from the URL or a ring too small for its neighbours is named, and the last good state runs', async ({
    page,
  }) => {
    await page.goto('./?model=kuramoto&N=200000');
    await expect(page.getByTestId('error')).toContainText('N=200000 is not allowed');
    await expect(page.getByTestId('param-N')).toHaveValue('200');
    await page.getByTestId('param-coupling').selectOption('ring');
    const field = page.getByTestId('param-k_neighbors');
    await field.fill('150');
    await field.press('Enter');
    await expect(page.getByTestId('error')).toContainText('k_neighbors = 150 is not allowed with N = 200');
    await expect(field).toHaveValue('10');
    await waitForTime(page, 1);
  });

  test('the sweep runs r∞ against K across the worker pool with a progress bar and the theory curve', async ({
    page,
  }) => {
    await page.goto('./?model=kuramoto&N=1000&sampling=quantile');
    await page.getByTestId('sweep').locator('summary').click();
    for (const [name, value] of [
      ['count', '8'],
      ['t_end', '60'],
      ['K_max', '3'],
    ] as const) {
      await page.getByTestId(`sweep-${name}`).fill(value);
      await page.getByTestId(`sweep-${name}`).press('Enter');
    }
    await page.getByTestId('sweep-run').click();
    await expect(page.getByTestId('sweep-status')).toContainText('8 runs of t = 60 s', { timeout: 60_000 });
    await expect(page.getByTestId('sweep-progress')).toHaveJSProperty('value', 1);
    const sweep = page.getByTestId('plot-sweep');
    await expect(sweep.locator('.legendtext')).toContainText([/N = 1000/, /Kc = 1/, /theory/]);
    await expect.poll(() => sweep.locator('.scatterlayer .trace').first().locator('path.point').count()).toBe(8);
    // A bad sweep setting is named and refused.
    await page.getByTestId('sweep-count').fill('1');
    await page.getByTestId('sweep-count').press('Enter');
    await expect(page.getByTestId('sweep-error')).toContainText('count=1 is not allowed');
  });
});

test('a sweep whose runs break down says which and why', async ({ page }) => {
  await page.goto('./?model=kuramoto&M=0.01&play=0');
  await page.getByTestId('sweep').locator('summary').click();
  for (const [name, value] of [
    ['count', '3'],
    ['t_end', '50'],
  ] as const) {
    await page.getByTestId(`sweep-${name}`).fill(value);
    await page.getByTestId(`sweep-${name}`).press('Enter');
  }
  await page.getByTestId('sweep-run').click();
  await expect(page.getByTestId('sweep-status')).toContainText('3 runs of t = 50 s', { timeout: 30_000 });
  // At K = 0 every oscillator starts at its fixed point θ̇ = ω and stays there; with coupling, RK4 blows up.
  await expect(page.getByTestId('sweep-error')).toContainText(
    /2 of 3 runs failed; the first, K = 1.5: the solution became non-finite at t = [\d.]+ s/,
  );
  // The failed runs have no point: each is marked at its K instead of left out silently.
  const sweep = page.getByTestId('plot-sweep');
  await expect(sweep.locator('.annotation-text')).toHaveText(['✕', '✕']);
  await expect.poll(() => sweep.locator('.scatterlayer .trace').first().locator('path.point').count()).toBe(1);
});

test('a running sweep can be cancelled, and the page goes on', async ({ page }) => {
  await page.goto('./?model=kuramoto&N=20000');
  await page.getByTestId('sweep').locator('summary').click();
  await page.getByTestId('sweep-t_end').fill('5000');
  await page.getByTestId('sweep-t_end').press('Enter');
  const run = page.getByTestId('sweep-run');
  await run.click();
  // 20,000 oscillators keep the page's main thread busy: on a loaded machine the click's handler
  // may wait seconds for its turn (CI once took more than 5 s).
  await expect(run).toHaveText('Cancel sweep', { timeout: 20_000 });
  await expect(page.getByTestId('sweep-status')).toContainText('0 of 20 runs');
  await run.click();
  await expect(page.getByTestId('sweep-status')).toHaveText('Sweep cancelled.');
  await expect(run).toHaveText('Run sweep');
  const before = await simTime(page);
  await waitForTime(page, before + 0.5);
});

test.describe('power grid', () => {
  test('cleared before the critical time, the machines stay in step; the notes give the CCA and CCT', async ({
    page,
  }) => {
    await page.goto('./?model=power-grid&speed=5');
    await page.getByTestId('preset').selectOption('stable-clearing');
    await expect(page.getByTestId('cct')).toContainText('critical clearing time tc = 1.315 s');
    await expect(page.getByTestId('cct')).toContainText('79.6°');
    await waitForTime(page, 12);
    const equalArea = page.getByTestId('plot-equal-area');
    await expect(equalArea.locator('.legendtext', { hasText: 'accelerating area' })).toBeVisible();
    await expect(equalArea.locator('.legendtext', { hasText: 'decelerating area' })).toBeVisible();
    expect(Math.abs(await observable(page, 'delta12'))).toBeLessThan(Math.PI);
  });

  test('cleared after it, they slip: δ12 runs away', async ({ page }) => {
    await page.goto('./?model=power-grid&speed=5');
    await page.getByTestId('preset').selectOption('late-clearing');
    await expect(page.getByTestId('cct')).toContainText('longer than t');
    await waitForTime(page, 8);
    await expect.poll(() => observable(page, 'delta12'), { timeout: 20_000 }).toBeGreaterThan(2 * Math.PI);
  });

  test('raising n from the two-machine default just works: a complete grid of three', async ({ page }) => {
    await page.goto('./?model=power-grid&speed=5');
    await expect(page.getByTestId('param-topology')).toBeHidden();
    await page.getByTestId('param-n').fill('3');
    await page.getByTestId('param-n').press('Enter');
    await expect(page.getByTestId('error')).toBeHidden();
    await expect(page.getByTestId('param-topology')).toHaveValue('complete');
    await waitForTime(page, 1);
    await expect(page.getByTestId('plot-frequencies').locator('.legendtext')).toHaveCount(3);
  });

  test('a grid of ten machines on a ring runs, and a pair topology for it is refused by name', async ({ page }) => {
    await page.goto('./?model=power-grid&n=10&topology=ring&speed=5');
    await waitForTime(page, 3);
    await expect(page.getByTestId('plot-frequencies').locator('.legendtext')).toHaveCount(8);
    await page.getByTestId('param-topology').selectOption('pair');
    await expect(page.getByTestId('error')).toContainText('topology = pair joins exactly two machines, not n = 10');
    await expect(page.getByTestId('param-topology')).toHaveValue('ring');
  });
});
