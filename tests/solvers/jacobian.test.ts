import { describe, expect, it } from 'vitest';
import { FiniteDifferenceJacobian, jacobianOf } from '../../src/solvers/jacobian';
import type { Derivative } from '../../src/solvers/stepper';

/** Robertson's stiff chemistry (Hairer & Wanner II, §IV.1) and its Jacobian, worked by hand. */
const robertson: Derivative = (_t, y, dydt) => {
  const [a, b, c] = [y[0]!, y[1]!, y[2]!];
  dydt[0] = -0.04 * a + 1e4 * b * c;
  dydt[1] = 0.04 * a - 1e4 * b * c - 3e7 * b * b;
  dydt[2] = 3e7 * b * b;
};
function robertsonJacobian(y: Float64Array): number[] {
  const [b, c] = [y[1]!, y[2]!];
  return [-0.04, 1e4 * c, 1e4 * b, 0.04, -1e4 * c - 6e7 * b, -1e4 * b, 0, 6e7 * b, 0];
}

/** A pendulum with time-dependent forcing: the t argument must reach f unchanged. */
const forcedPendulum: Derivative = (t, y, dydt) => {
  dydt[0] = y[1]!;
  dydt[1] = -Math.sin(y[0]!) - 0.1 * y[1]! + Math.cos(2 * t) * y[0]! * y[0]!;
};
const forcedPendulumJacobian = (t: number, y: Float64Array) => [
  0,
  1,
  -Math.cos(y[0]!) + 2 * Math.cos(2 * t) * y[0]!,
  -0.1,
];

function relativeError(approx: Float64Array, exact: number[]): number {
  const scale = Math.max(...exact.map(Math.abs));
  return Math.max(...exact.map((value, i) => Math.abs(approx[i]! - value))) / scale;
}

describe('finite-difference Jacobian', () => {
  it('matches the analytic Jacobian of a stiff system whose components differ by nine orders of magnitude', () => {
    const y = Float64Array.of(0.98, 3.4e-5, 0.02);
    const fd = new FiniteDifferenceJacobian(robertson, 3);
    const out = new Float64Array(9);
    fd.evaluate(0, y, out);
    expect(fd.evaluations).toBe(4);
    const exact = robertsonJacobian(y);
    // The linear entries come out to round-off (ε·|f|/h); the quadratic −3e7 b² term is off by its forward
    // difference's truncation, −3e7 h_b with RADAU5's increment h_b = √(ε · max(1e-5, b²)).
    for (const i of [0, 1, 2, 3, 5, 6, 8])
      expect(Math.abs(out[i]! - exact[i]!)).toBeLessThan(1e-7 * Math.max(1, Math.abs(exact[i]!)));
    const hb = Math.sqrt(Number.EPSILON * 1e-5);
    expect((out[4]! - exact[4]!) / (-3e7 * hb)).toBeCloseTo(1, 2);
    expect((out[7]! - exact[7]!) / (3e7 * hb)).toBeCloseTo(1, 2);
  });

  it('handles components at exactly zero and uses a known f(t, y) without evaluating it again', () => {
    const y = Float64Array.of(0, 0);
    const fd = new FiniteDifferenceJacobian(forcedPendulum, 2);
    const f0 = new Float64Array(2);
    forcedPendulum(0.3, y, f0);
    const out = new Float64Array(4);
    fd.evaluate(0.3, y, out, f0);
    expect(fd.evaluations).toBe(2);
    expect(relativeError(out, forcedPendulumJacobian(0.3, y))).toBeLessThan(1e-6);
    const far = Float64Array.of(2.5, -1.7);
    fd.evaluate(1.1, far, out);
    expect(relativeError(out, forcedPendulumJacobian(1.1, far))).toBeLessThan(1e-6);
    expect(Array.from(far)).toEqual([2.5, -1.7]);
  });

  it('is replaced by the analytic Jacobian when the problem offers one', () => {
    const analytic = jacobianOf({
      n: 3,
      derivative: robertson,
      jacobian: (_t, y, out) => out.set(robertsonJacobian(y)),
    });
    const y = Float64Array.of(0.5, 1e-4, 0.5);
    const out = new Float64Array(9);
    analytic.evaluate(0, y, out);
    expect(Array.from(out)).toEqual(robertsonJacobian(y));
    expect(analytic.evaluations).toBe(0);
    const fallback = jacobianOf({ n: 3, derivative: robertson });
    fallback.evaluate(0, y, out);
    expect(fallback.evaluations).toBe(4);
    expect(relativeError(out, robertsonJacobian(y))).toBeLessThan(1e-6);
  });
});
