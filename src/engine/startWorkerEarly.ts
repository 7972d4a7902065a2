import { prepareWorker } from './preparedWorker';

/**
 * Starts a model link's simulation worker before the page's own code has loaded, so that the
 * worker's start-up (its thread, its code, and a model's code that loads apart) overlaps the
 * page's. The built page runs this from a chunk of its own, ahead of the main chunk (vite.config's
 * startWorkerFirst); main.ts imports it first too, which is how it runs on the dev server, and
 * once either way. The page's SimClient takes this worker; main.ts ends it when no model page is
 * built (an unknown id shows the gallery). Checking the id here would mean evaluating the
 * registry first, which is what this module runs ahead of.
 */
const named = new URLSearchParams(window.location.search).getAll('model');
if (named.length === 1) prepareWorker(named[0]!);
