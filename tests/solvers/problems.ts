/** Test problems with closed-form solutions, independent of the code under test. */
export interface Problem {
  readonly name: string;
  readonly n: number;
  readonly t0: number;
  readonly y0: Float64Array;
  derivative(t: number, y: Float64Array, dydt: Float64Array): void;
  exact(t: number): Float64Array;
}

/** y' = y cos t, y(0) = 1: y = exp(sin t). Nonlinear in t, scalar. */
export const expSin: Problem = {
  name: 'exp(sin t)',
  n: 1,
  t0: 0,
  y0: Float64Array.of(1),
  derivative: (t, y, dydt) => {
    dydt[0] = y[0]! * Math.cos(t);
  },
  exact: (t) => Float64Array.of(Math.exp(Math.sin(t))),
};

/** The harmonic oscillator x'' = −x, x(0) = 1: x = cos t, v = −sin t. */
export const oscillator: Problem = {
  name: 'harmonic oscillator',
  n: 2,
  t0: 0,
  y0: Float64Array.of(1, 0),
  derivative: (_t, y, dydt) => {
    dydt[0] = y[1]!;
    dydt[1] = -y[0]!;
  },
  exact: (t) => Float64Array.of(Math.cos(t), -Math.sin(t)),
};

/** The Kepler problem with eccentricity 0.5: nonlinear, with a closed form through Kepler's equation. */
export const kepler: Problem = {
  name: 'Kepler, e = 0.5',
  n: 4,
  t0: 0,
  y0: Float64Array.of(0.5, 0, 0, Math.sqrt(3)),
  derivative: (_t, y, dydt) => {
    const r3 = Math.hypot(y[0]!, y[1]!) ** 3;
    dydt[0] = y[2]!;
    dydt[1] = y[3]!;
    dydt[2] = -y[0]! / r3;
    dydt[3] = -y[1]! / r3;
  },
  exact: (t) => {
    // Semi-major axis 1, period 2π; solve Kepler's equation E − e sin E = t from perihelion.
    const e = 0.5;
    let E = t;
    for (let i = 0; i < 50; i++) E -= (E - e * Math.sin(E) - t) / (1 - e * Math.cos(E));
    const x = Math.cos(E) - e;
    const y = Math.sqrt(1 - e * e) * Math.sin(E);
    const dE = 1 / (1 - e * Math.cos(E));
    return Float64Array.of(x, y, -Math.sin(E) * dE, Math.sqrt(1 - e * e) * Math.cos(E) * dE);
  },
};

export function maxError(a: Float64Array, b: Float64Array): number {
  let worst = 0;
  for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(a[i]! - b[i]!));
  return worst;
}
