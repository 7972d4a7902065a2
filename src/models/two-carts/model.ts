import { FreeResponse, type LinearSystem, naturalModes } from '../../core/modal';
import type { OdeModel } from '../../core/model';
import { type ParamsOf, defineParams, num } from '../../core/paramBuilders';
import { stateLayout } from '../../core/stateLayout';
import { twoCartsScript } from './script';

/**
 * Two carts on a frictionless track between two walls: wall – (k1, b1) – cart 1 – (k2, b2) –
 * cart 2 – (k3, b3) – wall, each link a linear spring beside a viscous damper. With x the carts'
 * displacements from rest,
 *   M ẍ + B ẋ + K x = 0,  M = diag(m1, m2),  B = [[b1+b2, −b2], [−b2, b2+b3]],  K = [[k1+k2, −k2], [−k2, k2+k3]].
 * The natural frequencies and mass-normalised modes come from (K − ω²M)v = 0; the exact motion is
 * their superposition when undamped, and the state matrix's exponential when damped.
 */

export const twoCartsParams = defineParams({
  m1: num({ label: 'm₁', unit: 'kg', min: 0.1, max: 10, default: 1, group: 'physical' }),
  m2: num({ label: 'm₂', unit: 'kg', min: 0.1, max: 10, default: 1, group: 'physical' }),
  k1: num({ label: 'k₁ (left wall)', unit: 'N/m', min: 0, max: 20, default: 1, group: 'physical' }),
  k2: num({ label: 'k₂ (between)', unit: 'N/m', min: 0, max: 20, default: 2, group: 'physical' }),
  k3: num({ label: 'k₃ (right wall)', unit: 'N/m', min: 0, max: 20, default: 1, group: 'physical' }),
  b1: num({ label: 'b₁ (left wall)', unit: 'N·s/m', min: 0, max: 5, default: 0, group: 'physical' }),
  b2: num({ label: 'b₂ (between)', unit: 'N·s/m', min: 0, max: 5, default: 0, group: 'physical' }),
  b3: num({ label: 'b₃ (right wall)', unit: 'N·s/m', min: 0, max: 5, default: 0, group: 'physical' }),
  x1: num({ label: 'x₁(0)', unit: 'm', min: -2, max: 2, default: 0.5, group: 'initial' }),
  x2: num({ label: 'x₂(0)', unit: 'm', min: -2, max: 2, default: 0, group: 'initial' }),
  v1: num({ label: 'v₁(0)', unit: 'm/s', min: -5, max: 5, default: 0, group: 'initial' }),
  v2: num({ label: 'v₂(0)', unit: 'm/s', min: -5, max: 5, default: 0, group: 'initial' }),
});
export type TwoCartsParams = ParamsOf<typeof twoCartsParams>;

const STATE = ['x1', 'x2', 'v1', 'v2'] as const;
export const twoCartsState = stateLayout(STATE);
const { x1: X1, x2: X2, v1: V1, v2: V2 } = twoCartsState;

/** M, B and K of the carts. */
export function twoCartsSystem(p: TwoCartsParams): LinearSystem {
  return {
    M: [
      [p.m1, 0],
      [0, p.m2],
    ],
    B: [
      [p.b1 + p.b2, -p.b2],
      [-p.b2, p.b2 + p.b3],
    ],
    K: [
      [p.k1 + p.k2, -p.k2],
      [-p.k2, p.k2 + p.k3],
    ],
  };
}

/** ½m1v1² + ½m2v2² + ½k1x1² + ½k2(x2 − x1)² + ½k3x2²: the kinetic energy and each spring's. */
export function twoCartsEnergy(p: TwoCartsParams, x1: number, x2: number, v1: number, v2: number): number {
  const stretch = x2 - x1;
  return 0.5 * (p.m1 * v1 * v1 + p.m2 * v2 * v2 + p.k1 * x1 * x1 + p.k2 * stretch * stretch + p.k3 * x2 * x2);
}

export function twoCartsAnalysis(p: TwoCartsParams) {
  const { M, K } = twoCartsSystem(p);
  const { omega, modes } = naturalModes(M, K);
  return {
    /** Natural angular frequencies (rad/s), ascending. */
    omega,
    /** modes[k] = (x1, x2) of mode k, mass-normalised: m1x1² + m2x2² = 1. */
    modes,
    /** Initial energy (J). */
    E0: twoCartsEnergy(p, p.x1, p.x2, p.v1, p.v2),
  };
}
export type TwoCartsAnalysis = ReturnType<typeof twoCartsAnalysis>;

export const twoCarts: OdeModel<TwoCartsParams, TwoCartsAnalysis> = {
  kind: 'ode',
  id: 'two-carts',
  title: 'Two carts, three springs, three dampers',
  chapter: '2',
  chapterTitle: 'Structural systems',
  tryThis: 'Try “Mode 1” and “Mode 2”: each keeps its shape; then “Beats” trades the motion between the carts.',
  summary:
    'Two coupled oscillators between walls: two natural frequencies, two mode shapes, the exact motion as their superposition, and the response to a force on one cart.',
  params: twoCartsParams.specs,
  presets: [
    // The defaults' modes are (1, 1)/√2 and (1, −1)/√2: started in one, the carts stay in it.
    { name: 'mode-1', label: 'Mode 1: in phase, ω = 1 rad/s', values: { x1: 0.5, x2: 0.5 } },
    { name: 'mode-2', label: 'Mode 2: in opposition, ω = √5 rad/s', values: { x1: 0.5, x2: -0.5 } },
    { name: 'beats', label: 'Beats: weak coupling (k₂ = 0.1), one cart pulled', values: { k2: 0.1, x1: 0.5 } },
    { name: 'damped', label: 'Damped walls (b₁ = b₃ = 0.2)', values: { b1: 0.2, b3: 0.2 } },
    {
      name: 'unequal',
      label: 'Unequal carts (m₂ = 4), non-proportional damping (b₂ = 0.3)',
      values: { m2: 4, b2: 0.3, x1: 0.5, x2: -0.3 },
    },
  ],
  stateNames: STATE,
  observableNames: ['E', 'x1_exact', 'x2_exact'],
  observableInfo: {
    E: { label: 'energy E', symbol: 'E', unit: 'J' },
    x1_exact: { label: 'x₁, exact', symbol: 'x₁_exact', unit: 'm' },
    x2_exact: { label: 'x₂, exact', symbol: 'x₂_exact', unit: 'm' },
  },
  invariants: [{ observable: 'E', conservedWhen: (p) => p.b1 === 0 && p.b2 === 0 && p.b3 === 0 }],
  eventNames: [],
  defaults: { tEnd: 30, every: 0.02 },
  solverDefaults: { method: 'dop853', rtol: 1e-11, atol: 1e-12, dt: 0.001 },
  create(p) {
    const { m1, m2, k1, k2, k3, b1, b2, b3 } = p;
    const exact = new FreeResponse(twoCartsSystem(p), [p.x1, p.x2], [p.v1, p.v2]);
    // The exact state (x1, x2, v1, v2) at the time observed, written in place.
    const exactState = new Float64Array(STATE.length);
    return {
      initialState: () => Float64Array.of(p.x1, p.x2, p.v1, p.v2),
      derivative(_t, y, dydt) {
        const x1 = y[X1]!;
        const x2 = y[X2]!;
        const v1 = y[V1]!;
        const v2 = y[V2]!;
        dydt[X1] = v1;
        dydt[X2] = v2;
        dydt[V1] = (-(k1 + k2) * x1 + k2 * x2 - (b1 + b2) * v1 + b2 * v2) / m1;
        dydt[V2] = (k2 * x1 - (k2 + k3) * x2 + b2 * v1 - (b2 + b3) * v2) / m2;
      },
      jacobian(_t, _y, jacobian) {
        jacobian.fill(0);
        jacobian[X1 * 4 + V1] = 1;
        jacobian[X2 * 4 + V2] = 1;
        jacobian[V1 * 4 + X1] = -(k1 + k2) / m1;
        jacobian[V1 * 4 + X2] = k2 / m1;
        jacobian[V1 * 4 + V1] = -(b1 + b2) / m1;
        jacobian[V1 * 4 + V2] = b2 / m1;
        jacobian[V2 * 4 + X1] = k2 / m2;
        jacobian[V2 * 4 + X2] = -(k2 + k3) / m2;
        jacobian[V2 * 4 + V1] = b2 / m2;
        jacobian[V2 * 4 + V2] = -(b2 + b3) / m2;
      },
      observe(t, y, out) {
        out[0] = twoCartsEnergy(p, y[X1]!, y[X2]!, y[V1]!, y[V2]!);
        exact.stateAt(t, exactState);
        out[1] = exactState[0]!;
        out[2] = exactState[1]!;
      },
      events: [],
    };
  },
  analysis: twoCartsAnalysis,
  script: twoCartsScript,
};
