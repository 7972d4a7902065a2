import type { Lab } from './lab';

/**
 * Animation frames the canvas draws of the run before the page's heavy parts are built: the reader
 * sees the run moving first. Plotly's parse and set-up hold the main thread for about a second on
 * a 2-core laptop, and the equations' KaTeX layout for a few hundred milliseconds; started at
 * once, they held back the first moving frame by as much.
 */
const FRAMES_FIRST = 6;
/** ... or this long after the first animation frame, if the run sends no frame (it could not start). */
const AT_LATEST_MS = 1500;

/** Runs `work` in a task of its own once the browser is idle (Safari has no requestIdleCallback). */
export function whenIdle(work: () => void): void {
  if (typeof requestIdleCallback === 'function') requestIdleCallback(work, { timeout: 250 });
  else setTimeout(work, 0);
}

/** Runs `work` once, in an idle task, after the canvas has drawn the run's first frames. */
export function afterRunShown(lab: Lab, work: () => void): void {
  let firstTick: number | null = null;
  /** Animation frames drawn since the run's first frame arrived, or null before it did. */
  let framesShown: number | null = null;
  const stopFrames = lab.on('frame', () => (framesShown ??= 0));
  const stopTicks = lab.on('tick', (now) => {
    firstTick ??= now;
    if (framesShown !== null) framesShown++;
    if ((framesShown ?? 0) < FRAMES_FIRST && now - firstTick < AT_LATEST_MS) return;
    stopFrames();
    stopTicks();
    whenIdle(work);
  });
}
