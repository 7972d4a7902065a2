/**
 * Locates a root of `fn` inside [a, b], where fn(a) and fn(b) have opposite signs (or fn(b) = 0),
 * by the Illinois variant of regula falsi: superlinear like the secant method, yet it never leaves
 * the bracket. Stops when the bracket is narrower than `tolerance`, and returns the end of the
 * bracket where |fn| is smaller.
 */
export function locateRoot(fn: (t: number) => number, a: number, fa: number, b: number, fb: number, tolerance: number): number {
  if (fb === 0) return b;
  if (fa === 0) return a;
  let side = 0;
  for (let iteration = 0; iteration < 200 && Math.abs(b - a) > tolerance; iteration++) {
    let c = (a * fb - b * fa) / (fb - fa);
    // Keep the secant point strictly inside; fall back to bisection when it lands on an end.
    if (!(c > Math.min(a, b) && c < Math.max(a, b))) c = 0.5 * (a + b);
    const fc = fn(c);
    if (fc === 0) return c;
    if (fc * fb > 0) {
      b = c;
      fb = fc;
      if (side === -1) fa *= 0.5;
      side = -1;
    } else {
      a = c;
      fa = fc;
      if (side === 1) fb *= 0.5;
      side = 1;
    }
  }
  return Math.abs(fa) < Math.abs(fb) ? a : b;
}

/** Whether the move from ga to gb crosses zero in the wanted direction (+1 up, -1 down, 0 either). */
export function crosses(ga: number, gb: number, direction: -1 | 0 | 1): boolean {
  const up = ga < 0 && gb >= 0;
  const down = ga > 0 && gb <= 0;
  return direction === 1 ? up : direction === -1 ? down : up || down;
}
