// `npm run bench`, the page's part: frame rates and main-thread long tasks of the built site in
// headless Chromium, as ratios against the frame rate of an idle page measured in the same run, and
// the sweep's time on two workers against one. These are measurements, not pass/fail tests: a busy
// machine changes them, so they live here and `npm test` stays green on a loaded laptop.
import { BASE, withBuiltSite } from './site.mjs';

/** Each page: the query, a plot whose presence means the page is ready, and how long to measure. */
const PAGES = [
  { title: 'pulley-chaos, speed 1', query: '?model=pulley-chaos', ready: 'drift', ms: 4000 },
  { title: 'heat-plate 65², speed max', query: '?model=heat-plate&speed=max', ready: 'residual', ms: 3000 },
  { title: 'heat-plate 257²', query: '?model=heat-plate&nx=257&ny=257', ready: 'residual', ms: 3000 },
  { title: 'kuramoto N = 10,000', query: '?model=kuramoto&N=10000&K=2', ready: 'sweep', ms: 3000 },
  { title: 'lennard-jones N = 20,000', query: '?model=lennard-jones&N=20000', ready: 'rdf', ms: 3000 },
];

/** Counts animation frames and records long tasks from the page's first script on. */
function watchFrames() {
  window.benchLongTasks = [];
  window.benchFrames = 0;
  new PerformanceObserver((list) =>
    list.getEntries().forEach((entry) => window.benchLongTasks.push(entry.duration)),
  ).observe({
    entryTypes: ['longtask'],
  });
  // The first frame whose time readout is past 0: the canvas shows the run moving (ms since
  // navigation). A table (finite-difference) has no clock: its first frame is the one with its rows.
  window.benchFirstMotion = null;
  const runShown = () => {
    const clock = document.querySelector('[data-testid="sim-time"]');
    // A table's page hides its transport: no clock shows.
    if (clock?.offsetParent) return Number(clock.textContent) > 0;
    return Boolean(clock) && Number(document.querySelector('.plots')?.dataset.samples ?? 0) > 0;
  };
  const count = () => {
    window.benchFrames++;
    if (window.benchFirstMotion === null && runShown()) window.benchFirstMotion = performance.now();
    requestAnimationFrame(count);
  };
  requestAnimationFrame(count);
}

/**
 * Frames per second, long tasks and simulated seconds over the next `ms` milliseconds. The pace is
 * said in words where there is none to give: a table has no clock, and a run that reached its end
 * within the window stopped, and says why (reaction-kinetics at speed max: 20 s in its first second).
 */
async function measure(page, ms) {
  const read = () =>
    page.evaluate(() => {
      const clock = document.querySelector('[data-testid="sim-time"]');
      return {
        frames: window.benchFrames,
        time: performance.now(),
        longTasks: window.benchLongTasks.splice(0),
        simTime: Number(clock?.textContent ?? 0),
        clockShown: Boolean(clock?.offsetParent),
        stopped: document.querySelector('[data-testid="status"]')?.textContent ?? '',
      };
    });
  const start = await read();
  await page.waitForTimeout(ms);
  const end = await read();
  const seconds = (end.time - start.time) / 1000;
  const rate = (end.simTime - start.simTime) / seconds;
  const pace = !end.clockShown
    ? 'no clock (a table)'
    : end.stopped
      ? `stopped at t = ${end.simTime} within the window ("${end.stopped}")`
      : `${rate.toFixed(2)} simulated s per s`;
  return { fps: (end.frames - start.frames) / seconds, longTasks: end.longTasks, pace };
}

/**
 * A page to measure frame rates on. Its service worker is blocked: a first visit's precache download
 * (4 MB, once per version) would otherwise fall into the measured seconds, which are the page's own.
 */
async function openWarm(browser, query, ready) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 }, serviceWorkers: 'block' });
  await page.addInitScript(watchFrames);
  await page.goto(BASE + query);
  if (ready) await page.getByTestId(`plot-${ready}`).locator('.main-svg').first().waitFor({ timeout: 30_000 });
  await page.waitForTimeout(2000);
  return page;
}

/**
 * Milliseconds from navigation to the first frame that shows the model's default link moving, as a
 * reader meets it:
 * - `settled`: from the gallery, once its offline copy is installed (any reader who has had the
 *   lab open a few seconds before): the model page's code then comes from that copy, which the
 *   browser compiled as it stored it;
 * - `at-once`: from the gallery the moment it has loaded, before its offline copy is installed:
 *   the model page's own code comes from the network and is compiled afresh;
 * - `cold`: in a fresh browser profile (a new renderer process, nothing cached).
 */
async function firstMovingFrame(browser, id, mode) {
  const context = await browser.newContext({ viewport: { width: 1400, height: 1000 } });
  const page = await context.newPage();
  if (mode !== 'cold') await page.goto(BASE);
  if (mode === 'settled') {
    const installed = await page.evaluate(() =>
      Promise.race([
        navigator.serviceWorker.ready.then(() => true),
        new Promise((resolve) => setTimeout(() => resolve(false), 30_000)),
      ]),
    );
    if (!installed) throw new Error("the gallery's offline copy (its service worker) did not install within 30 s");
  }
  await page.addInitScript(watchFrames);
  await page.goto(`${BASE}?model=${id}`);
  await page.waitForFunction(() => window.benchFirstMotion !== null, null, { timeout: 30_000 });
  const ms = await page.evaluate(() => window.benchFirstMotion);
  await context.close();
  return ms;
}

async function sweepSeconds(page, workers) {
  await page.getByTestId('sweep-workers').fill(String(workers));
  await page.getByTestId('sweep-workers').press('Enter');
  await page.getByTestId('sweep-run').click();
  const status = page.getByTestId('sweep-status');
  await page.waitForFunction(
    (text) => document.querySelector('[data-testid="sweep-status"]')?.textContent?.includes(text),
    `on ${workers} worker`,
    { timeout: 180_000 },
  );
  return Number(await status.getAttribute('data-seconds'));
}

await withBuiltSite(
  'page frame rates (built site, headless Chromium; ratio = fps against an idle page in the same run)',
  async (browser) => {
    const idle = await openWarm(browser, '', null);
    const baseline = (await measure(idle, 3000)).fps;
    // The gallery's first paint is the baseline of a page's first moving frame: what loading costs at all here.
    const galleryPaint = await idle.evaluate(
      () => performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? Number.NaN,
    );
    await idle.close();
    console.log(
      `  idle gallery page: ${baseline.toFixed(1)} fps, first paint ${galleryPaint.toFixed(0)} ms (the baselines)`,
    );
    for (const { title, query, ready, ms } of process.env.FRAMES_MODELS ? [] : PAGES) {
      const page = await openWarm(browser, query, ready);
      const { fps, longTasks, pace } = await measure(page, ms);
      const longest = longTasks.length > 0 ? `, longest ${Math.max(...longTasks).toFixed(0)} ms` : '';
      console.log(
        `  ${title}: ${fps.toFixed(1)} fps = ${(fps / baseline).toFixed(2)}× idle; ${longTasks.length} long tasks${longest}; ${pace}`,
      );
      await page.close();
    }
    // Every model of the registry (as the gallery lists it): the first moving frame of its default
    // link, as a reader meets it, then the frame rate at speed 1 once every plot has been drawn, and
    // at speed max.
    const gallery = await browser.newPage();
    await gallery.goto(BASE);
    const ids = await gallery.$$eval('[data-testid^="model-"]', (links) =>
      links.map((link) => link.dataset.testid.slice(6)),
    );
    await gallery.close();
    const wanted = process.env.FRAMES_MODELS?.split(',');
    for (const id of ids.filter((model) => !wanted || wanted.includes(model))) {
      const settled = await firstMovingFrame(browser, id, 'settled');
      const atOnce = await firstMovingFrame(browser, id, 'at-once');
      const cold = await firstMovingFrame(browser, id, 'cold');
      const page = await openWarm(browser, `?model=${id}&speed=1`, null);
      await page.waitForFunction(
        () => [...document.querySelectorAll('.plot-area')].every((plot) => plot.querySelector('.main-svg')),
        null,
        { timeout: 30_000 },
      );
      await page.waitForTimeout(1000);
      const { fps, longTasks, pace } = await measure(page, 3000);
      await page.close();
      const fastest = await openWarm(browser, `?model=${id}&speed=max`, null);
      const atMax = await measure(fastest, 3000);
      await fastest.close();
      console.log(
        `  ${id}: first moving frame ${settled.toFixed(0)} ms from the settled gallery = ${(settled / galleryPaint).toFixed(1)}× the gallery's first paint (${atOnce.toFixed(0)} ms from the gallery at once, ${cold.toFixed(0)} ms in a fresh browser profile); at speed 1 with its plots drawn ${fps.toFixed(1)} fps = ${(fps / baseline).toFixed(2)}× idle, ${longTasks.length} long tasks, ${pace}; at speed max ${atMax.fps.toFixed(1)} fps = ${(atMax.fps / baseline).toFixed(2)}× idle, ${atMax.longTasks.length} long tasks, ${atMax.pace}`,
      );
    }
    const cores = await (await browser.newPage()).evaluate(() => navigator.hardwareConcurrency);
    if (cores >= 2 && !process.env.FRAMES_MODELS) {
      const page = await openWarm(browser, '?model=kuramoto&N=2000&play=0', 'sweep');
      await page.getByTestId('sweep').locator('summary').click();
      await page.getByTestId('sweep-t_end').fill('100');
      await page.getByTestId('sweep-t_end').press('Enter');
      const one = await sweepSeconds(page, 1);
      const two = await sweepSeconds(page, 2);
      console.log(
        `  kuramoto sweep of 20 K values (N = 2000, t = 100): ${one.toFixed(2)} s on one worker, ${two.toFixed(2)} s on two = ${(one / two).toFixed(2)}× faster`,
      );
    }
  },
);
