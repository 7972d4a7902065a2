/**
 * Locates a root of `fn` inside [a, b], where fn(a) and fn(b) have opposite signs (or one is 0),
 * by the Illinois variant of regula falsi: superlinear like the secant method, yet it never leaves
 * the bracket. Stops when the bracket is narrower than `tolerance`, and returns the end of the
 * bracket where |fn| is smaller.
 */
export function locateRoot(
  fn: (t: number) => number,
  a: number,
  fa: number,
  b: number,
  fb: number,
  tolerance: number,
): number {
  if (fb === 0) return b;
  if (fa === 0) return a;
  // Illinois scales the weight of a stale end; the true values decide which end is returned.
  let weightA = fa;
  let weightB = fb;
  let side = 0;
  for (let iteration = 0; iteration < 200 && Math.abs(b - a) > tolerance; iteration++) {
    let c = (a * weightB - b * weightA) / (weightB - weightA);
    // Keep the secant point strictly inside; fall back to bisection when it lands on an end.
    if (!(c > Math.min(a, b) && c < Math.max(a, b))) c = 0.5 * (a + b);
    const fc = fn(c);
    if (fc === 0) return c;
    if (fc * fb > 0) {
      b = c;
      fb = fc;
      weightB = fc;
      if (side === -1) weightA *= 0.5;
      side = -1;
    } else {
      a = c;
      fa = fc;
      weightA = fc;
      if (side === 1) weightB *= 0.5;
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

/**
 * The interior critical points, in (0, 1) and in order, of the cubic Hermite p(x) with p(0) = g0,
 * p(1) = g1, p'(0) = d0, p'(1) = d1 (slopes already scaled by the step). Between them and the ends
 * the cubic is monotonic, so its sign changes can only lie in those pieces. Writes up to two
 * points into `out` and returns how many.
 */
export function cubicCriticalPoints(g0: number, d0: number, g1: number, d1: number, out: Float64Array): number {
  const c = 3 * (g1 - g0) - 2 * d0 - d1;
  const d = 2 * (g0 - g1) + d0 + d1;
  // p'(x) = d0 + 2c x + 3d x²
  const qa = 3 * d;
  const qb = 2 * c;
  const qc = d0;
  let count = 0;
  const keep = (x: number) => {
    if (x > 0 && x < 1) out[count++] = x;
  };
  if (Math.abs(qa) < 1e-14 * (Math.abs(qb) + Math.abs(qc))) {
    if (qb !== 0) keep(-qc / qb);
    return count;
  }
  const discriminant = qb * qb - 4 * qa * qc;
  if (discriminant < 0) return 0;
  // The numerically stable pair of roots.
  const q = -0.5 * (qb + Math.sign(qb || 1) * Math.sqrt(discriminant));
  const r1 = q / qa;
  const r2 = q !== 0 ? qc / q : r1;
  const lo = Math.min(r1, r2);
  const hi = Math.max(r1, r2);
  keep(lo);
  if (hi !== lo) keep(hi);
  return count;
}

/** The cubic Hermite through (0, g0, d0) and (1, g1, d1) at x. */
export function cubicAt(g0: number, d0: number, g1: number, d1: number, x: number): number {
  const c = 3 * (g1 - g0) - 2 * d0 - d1;
  const d = 2 * (g0 - g1) + d0 + d1;
  return g0 + x * (d0 + x * (c + x * d));
}
