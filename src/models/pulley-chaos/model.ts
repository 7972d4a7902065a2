import type { OdeModel } from '../../core/model';
import { type ParamsOf, defineParams, num } from '../../core/paramBuilders';
import { stateLayout } from '../../core/stateLayout';
import { pulleyScript } from './script';

/**
 * Two pulleys of mass m run on the parabolic cable y = x² + 1 and handle y = −x² − 1 (lengths in
 * units of c, half their closest distance), joined by a rubber rope of zero natural length and
 * stiffness k; no friction, no gravity. With ω = √(k/m), Lagrange's equations give
 *   (1 + 4x₁²) v̇₁ = −4x₁v₁² − ω²[x₁ − x₂ + 2x₁(x₁² + x₂² + 2)]   (and 1 ↔ 2),
 * and the energy H = ½[(1+4x₁²)v₁² + (1+4x₂²)v₂²] + ½ω²[(x₁−x₂)² + (x₁²+x₂²+2)²] is conserved.
 * (The slides' H drops the square on the second velocity.)
 */

export const pulleyParams = defineParams({
  omega: num({ label: 'ω = √(k/m)', unit: 'rad/s', min: 0.1, max: 5, default: 1, group: 'physical' }),
  x1: num({ label: 'x₁(0)', unit: 'c', min: -4, max: 4, default: 1.6, group: 'initial' }),
  x2: num({ label: 'x₂(0)', unit: 'c', min: -4, max: 4, default: -0.4, group: 'initial' }),
  v1: num({ label: 'v₁(0)', unit: 'c/s', min: -10, max: 10, default: 0, group: 'initial' }),
  v2: num({ label: 'v₂(0)', unit: 'c/s', min: -10, max: 10, default: 0, group: 'initial' }),
});
export type PulleyParams = ParamsOf<typeof pulleyParams>;

const STATE = ['x1', 'x2', 'v1', 'v2'] as const;
export const pulleyState = stateLayout(STATE);
const { x1: X1, x2: X2, v1: V1, v2: V2 } = pulleyState;

/** H for the state (x₁, x₂, v₁, v₂): conserved, and with 2H/ω² a bound on how far the pulleys go. */
export function pulleyEnergy(omega2: number, x1: number, x2: number, v1: number, v2: number): number {
  const s = x1 * x1 + x2 * x2 + 2;
  return (
    0.5 * ((1 + 4 * x1 * x1) * v1 * v1 + (1 + 4 * x2 * x2) * v2 * v2) + 0.5 * omega2 * ((x1 - x2) * (x1 - x2) + s * s)
  );
}

/** The farthest |x| either pulley can reach with these initial values: H ≥ ½ω²(x² + 2)² for each. */
export function pulleyReach(p: PulleyParams): number {
  const omega2 = p.omega * p.omega;
  return Math.sqrt(Math.max(0, Math.sqrt((2 * pulleyEnergy(omega2, p.x1, p.x2, p.v1, p.v2)) / omega2) - 2));
}

export function pulleyAnalysis(p: PulleyParams) {
  const { omega } = p;
  return {
    linearFrequencies: { symmetric: 2 * omega, antisymmetric: Math.sqrt(6) * omega },
    linearPeriods: { symmetric: Math.PI / omega, antisymmetric: (2 * Math.PI) / (Math.sqrt(6) * omega) },
  };
}
export type PulleyAnalysis = ReturnType<typeof pulleyAnalysis>;

export const pulleyChaos: OdeModel<PulleyParams, PulleyAnalysis> = {
  kind: 'ode',
  id: 'pulley-chaos',
  title: 'Two pulleys and a rubber rope',
  chapter: 'A',
  chapterTitle: 'The Art of Computer Simulation',
  tryThis: 'Try the “Complex” preset: the Poincaré map fills with a cloud, where the “Linear” ones draw closed curves.',
  summary:
    'A frictionless two-pulley system that is periodic for small motion and chaotic for large, with a live Poincaré map.',
  params: pulleyParams.specs,
  presets: [
    { name: 'linear-symmetric', label: 'Linear, symmetric (0.2, 0.2)', values: { x1: 0.2, x2: 0.2 } },
    { name: 'linear', label: 'Linear (0.4, −0.2)', values: { x1: 0.4, x2: -0.2 } },
    { name: 'nonlinear-periodic', label: 'Nonlinear periodic (1.6, −1.6)', values: { x1: 1.6, x2: -1.6 } },
    { name: 'nonlinear-simple', label: 'Nonlinear simple (1.6, −0.8)', values: { x1: 1.6, x2: -0.8 } },
    { name: 'complex', label: 'Complex (1.6, −0.4)', values: { x1: 1.6, x2: -0.4 } },
  ],
  stateNames: STATE,
  observableNames: ['H'],
  observableInfo: {
    // Lengths in c and the mass factored out: the energy is m c² H.
    H: { label: 'energy H, in units of m c²', symbol: 'H', unit: '1/s²' },
  },
  invariants: [{ observable: 'H' }],
  eventNames: ['poincare'],
  // A Poincaré point comes about every 3 s of simulated time: at 5× the map fills within seconds.
  defaults: { tEnd: 100, every: 0.05, speed: 5 },
  solverDefaults: { method: 'dop853', rtol: 1e-11, atol: 1e-12, dt: 0.001 },
  create(p) {
    const omega2 = p.omega * p.omega;
    return {
      initialState: () => {
        const y = new Float64Array(STATE.length);
        y[X1] = p.x1;
        y[X2] = p.x2;
        y[V1] = p.v1;
        y[V2] = p.v2;
        return y;
      },
      derivative(_t, y, dydt) {
        const x1 = y[X1]!;
        const x2 = y[X2]!;
        const v1 = y[V1]!;
        const v2 = y[V2]!;
        const s = x1 * x1 + x2 * x2 + 2;
        dydt[X1] = v1;
        dydt[X2] = v2;
        dydt[V1] = -(4 * x1 * v1 * v1 + omega2 * (x1 - x2 + 2 * x1 * s)) / (1 + 4 * x1 * x1);
        dydt[V2] = -(4 * x2 * v2 * v2 + omega2 * (x2 - x1 + 2 * x2 * s)) / (1 + 4 * x2 * x2);
      },
      observe(_t, y, out) {
        out[0] = pulleyEnergy(omega2, y[X1]!, y[X2]!, y[V1]!, y[V2]!);
      },
      events: [
        {
          name: 'poincare',
          direction: 1,
          action: 'record',
          valueNames: ['x1', 'v1', 'x2'],
          value: (_t, y) => y[V2]!,
          values(_t, y, out) {
            out[0] = y[X1]!;
            out[1] = y[V1]!;
            out[2] = y[X2]!;
          },
        },
      ],
    };
  },
  analysis: pulleyAnalysis,
  script: pulleyScript,
};
