/**
 * The cost of reaching `target` error, read off a work–precision envelope of [error, cost] points:
 * points ordered by cost, each holding the best error reached at that cost or less (error is not
 * monotonic in the tolerance), interpolated log–log where the envelope passes the target. NaN
 * where it never does.
 */
export function costAt(points: readonly (readonly [number, number])[], target: number): number {
  const byCost = [...points].sort((a, b) => a[1] - b[1]);
  let best = Number.POSITIVE_INFINITY;
  let previous: readonly [number, number] | null = null;
  for (const [error, cost] of byCost) {
    if (error >= best) continue;
    if (error <= target) {
      if (!previous) return cost;
      const [e0, n0] = previous;
      const fraction = Math.log(target / e0) / Math.log(error / e0);
      return Math.round(Math.exp(Math.log(n0) + fraction * (Math.log(cost) - Math.log(n0))));
    }
    best = error;
    previous = [error, cost];
  }
  return Number.NaN;
}
