import { cos, log } from './libm';

/**
 * A small, fast, seeded generator (mulberry32): every run from the same seed is the same run, in
 * the browser, in the worker and on the command line. Returns uniform numbers in [0, 1).
 */
export function seededRandom(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A standard normal variate by Box–Muller (1 − u keeps the logarithm finite). */
export function normalVariate(random: () => number): number {
  return Math.sqrt(-2 * log(1 - random())) * cos(2 * Math.PI * random());
}
