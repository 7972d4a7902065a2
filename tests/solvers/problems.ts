/** Test problems with closed-form solutions, independent of the code under test. */
export interface Problem {
  readonly name: string;
  readonly n: number;
  readonly t0: number;
  readonly y0: Float64Array;
  /** A property, not a method: the tests hand it to steppers detached, as the engine does. */
  readonly derivative: (t: number, y: Float64Array, dydt: Float64Array) => void;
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

const MU = 0.012277471;
/** The Arenstorf orbit of the restricted three-body problem: closed, with period ARENSTORF_PERIOD. */
export const ARENSTORF_PERIOD = 17.0652165601579625588917206249;
export const arenstorf: Problem = {
  name: 'Arenstorf orbit',
  n: 4,
  t0: 0,
  y0: Float64Array.of(0.994, 0, 0, -2.00158510637908252240537862224),
  derivative: (_t, y, d) => {
    const x = y[0]!;
    const yy = y[1]!;
    const d1 = ((x + MU) ** 2 + yy * yy) ** 1.5;
    const d2 = ((x - 1 + MU) ** 2 + yy * yy) ** 1.5;
    d[0] = y[2]!;
    d[1] = y[3]!;
    d[2] = x + 2 * y[3]! - ((1 - MU) * (x + MU)) / d1 - (MU * (x - 1 + MU)) / d2;
    d[3] = yy - 2 * y[2]! - ((1 - MU) * yy) / d1 - (MU * yy) / d2;
  },
  // Known only at whole periods, where it returns to its start.
  exact: () => Float64Array.of(0.994, 0, 0, -2.00158510637908252240537862224),
};

/** Robertson's chemical kinetics (Hairer & Wanner, Solving ODEs II, IV.1), the classic stiff test. */
export const robertson = (_t: number, y: Float64Array, dydt: Float64Array): void => {
  const [a, b, c] = [y[0]!, y[1]!, y[2]!];
  dydt[0] = -0.04 * a + 1e4 * b * c;
  dydt[1] = 0.04 * a - 1e4 * b * c - 3e7 * b * b;
  dydt[2] = 3e7 * b * b;
};
export const robertsonJacobian = (_t: number, y: Float64Array, J: Float64Array): void => {
  const [b, c] = [y[1]!, y[2]!];
  J.set([-0.04, 1e4 * c, 1e4 * b, 0.04, -1e4 * c - 6e7 * b, -1e4 * b, 0, 6e7 * b, 0]);
};
/** y(40), from Hairer & Wanner's stiff test set (computed there at tolerance 1e-14). */
export const ROBERTSON_40 = [0.7158270687193996, 9.185534764557e-6, 0.2841637457458];

export function maxError(a: Float64Array, b: Float64Array): number {
  let worst = 0;
  for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(a[i]! - b[i]!));
  return worst;
}
