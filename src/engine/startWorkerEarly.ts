import { prepareWorker } from './simClient';

/**
 * main.ts imports this first, so it runs before the rest of the page's code is evaluated: a link
 * that names a model gets its simulation worker started at once, and the worker's own start-up
 * (its thread, its code, and a model's code that loads apart) overlaps the page's. The page's
 * SimClient takes this worker; main.ts ends it when no model page is built (an unknown id shows
 * the gallery). Checking the id here would mean evaluating the registry first, which is what this
 * module runs ahead of.
 */
const named = new URLSearchParams(window.location.search).getAll('model');
if (named.length === 1) prepareWorker(named[0]!);
