// `npm run bench`, the soak: every page of the gallery runs at max speed for SOAK_SECONDS (default
// 60) and prints, at the start and at the end, its main-thread heap after a garbage collection, its
// DOM node count, its frame rate and its worst gap between frames, with the page errors it logged.
// A page whose heap or node count climbs, or whose frames slow down, with time has a leak or a cost
// that grows with the run (20,000 SVG markers on a Poincaré map once made 8 fps out of 60).
// SOAK_MODELS=pulley-chaos,heat-plate narrows it to some models; SOAK_QUERY adds to every page's query.
import { BASE, withBuiltSite } from './site.mjs';

const SECONDS = Number(process.env.SOAK_SECONDS ?? 60);
/** How long the frame rate and the worst gap are measured at each end of the soak. */
const WINDOW_MS = 5000;

if (!(SECONDS * 1000 > 2 * WINDOW_MS))
  throw new Error(`SOAK_SECONDS=${process.env.SOAK_SECONDS}: give more than ${(2 * WINDOW_MS) / 1000} s`);

/** Counts animation frames and keeps the longest gap between two, from the page's first script on. */
function watchFrames() {
  window.soak = { frames: 0, worstGap: 0 };
  let last = performance.now();
  const count = (now) => {
    window.soak.frames++;
    window.soak.worstGap = Math.max(window.soak.worstGap, now - last);
    last = now;
    requestAnimationFrame(count);
  };
  requestAnimationFrame(count);
}

/** Heap (MB) after a forced collection and DOM nodes, as Chromium's DevTools counts them. */
async function memory(cdp) {
  await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = await cdp.send('Runtime.getHeapUsage');
  const { nodes } = await cdp.send('Memory.getDOMCounters');
  return { heap: usedSize / 2 ** 20, nodes };
}

/** Frames per second and the worst frame gap over the next `ms` milliseconds. */
async function frames(page, ms) {
  const reset = () =>
    page.evaluate(() => {
      const { frames } = window.soak;
      window.soak.worstGap = 0;
      return { frames, time: performance.now() };
    });
  const start = await reset();
  await page.waitForTimeout(ms);
  const end = await page.evaluate(() => ({ ...window.soak, time: performance.now() }));
  return { fps: (end.frames - start.frames) / ((end.time - start.time) / 1000), worstGap: end.worstGap };
}

const simTime = (page) => page.evaluate(() => document.querySelector('[data-testid="sim-time"]')?.textContent ?? '?');

async function measure(page, cdp) {
  const { fps, worstGap } = await frames(page, WINDOW_MS);
  // The collection itself is a long pause: measured after the frames, so it is not counted as a gap.
  return { ...(await memory(cdp)), fps, worstGap, t: await simTime(page) };
}

const show = ({ heap, nodes, fps, worstGap, t }) =>
  `heap ${heap.toFixed(1)} MB, ${nodes} DOM nodes, ${fps.toFixed(1)} fps, worst gap ${worstGap.toFixed(0)} ms (t = ${t} s)`;

await withBuiltSite(`soak: each page at max speed for ${SECONDS} s (SOAK_SECONDS), main thread`, async (browser) => {
  const gallery = await browser.newPage();
  await gallery.addInitScript(watchFrames);
  await gallery.goto(BASE);
  const ids = await gallery.$$eval('[data-testid^="model-"]', (links) =>
    links.map((link) => link.dataset.testid.slice(6)),
  );
  // A loaded machine lowers every page's frame rate: the idle gallery's says by how much.
  const idle = await frames(gallery, WINDOW_MS);
  console.log(
    `  idle gallery page: ${idle.fps.toFixed(1)} fps, worst gap ${idle.worstGap.toFixed(0)} ms (the baseline)`,
  );
  await gallery.close();
  const wanted = process.env.SOAK_MODELS?.split(',');
  for (const id of ids.filter((model) => !wanted || wanted.includes(model))) {
    // No service worker: a first visit's precache download would fall into the soak's first window.
    const page = await browser.newPage({ viewport: { width: 1400, height: 1000 }, serviceWorkers: 'block' });
    const errors = [];
    page.on('pageerror', (error) => errors.push(error.message));
    page.on('console', (message) => {
      if (message.type() === 'error') errors.push(message.text());
    });
    await page.addInitScript(watchFrames);
    await page.goto(`${BASE}?model=${id}&speed=max${process.env.SOAK_QUERY ?? ''}`);
    // The start is measured once every plot has been drawn: before that, Plotly's set-up is the page's start, not its run.
    await page.waitForFunction(
      () => [...document.querySelectorAll('.plot-area')].every((plot) => plot.querySelector('.main-svg')),
      null,
      { timeout: 30_000 },
    );
    const cdp = await page.context().newCDPSession(page);
    await page.waitForTimeout(2000);
    const start = await measure(page, cdp);
    console.log(`  ${id}, start: ${show(start)}`);
    await page.waitForTimeout(Math.max(0, SECONDS * 1000 - 2 * WINDOW_MS));
    const end = await measure(page, cdp);
    console.log(`  ${id}, end:   ${show(end)}`);
    const distinct = [...new Set(errors)];
    if (errors.length > 0)
      console.log(`  ${id}: ${errors.length} page errors, e.g. ${distinct.slice(0, 3).join(' | ')}`);
    await page.close();
  }
});
