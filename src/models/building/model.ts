import { type LinearSystem, modalDamping, naturalModes } from '../../core/modal';
import type { OdeModel } from '../../core/model';
import { type ParamsOf, choice, defineParams, num } from '../../core/paramBuilders';
import { stateLayout } from '../../core/stateLayout';
import { buildingScript } from './script';
import { sin } from '../../core/libm';

/**
 * A 4-storey shear building: each floor a lumped mass, the walls between floors springs that
 * shear without bending the floors. Floor 1 is the roof, floor 4 the one above the ground; each
 * storey has two walls, hence the 2k's. In displacements x relative to the ground,
 *   m1 ẍ1 = 2k1(x2 − x1),  m2 ẍ2 = 2k1(x1 − x2) + 2k2(x3 − x2),
 *   m3 ẍ3 = 2k2(x2 − x3) + 2k3(x4 − x3),  m4 ẍ4 = 2k3(x3 − x4) − 2k4 x4,
 * that is M ẍ + B ẋ + K x = −M·1·a_g(t): a ground acceleration a_g acts on every floor as the
 * inertial force −m_i a_g. B is modal damping: every mode gets the damping ratio ζ.
 */

const mass = (label: string, value: number) =>
  num({ label, unit: 'kg', min: 100, max: 20000, default: value, scale: 'log', group: 'physical' });
const stiffness = (label: string, value: number) =>
  num({ label, unit: 'N/m', min: 1e4, max: 1e7, default: value, scale: 'log', group: 'physical' });
const initial = (label: string) => num({ label, unit: 'm', min: -0.1, max: 0.1, default: 0, group: 'initial' });

export const buildingParams = defineParams(
  {
    m1: mass('m₁ (roof)', 1500),
    m2: mass('m₂', 3000),
    m3: mass('m₃', 3000),
    m4: mass('m₄ (first floor)', 4500),
    k1: stiffness('k₁ (a wall of the top storey)', 400e3),
    k2: stiffness('k₂', 800e3),
    k3: stiffness('k₃', 1200e3),
    k4: stiffness('k₄ (a wall of the bottom storey)', 1600e3),
    zeta: num({ label: 'ζ (modal damping)', min: 0, max: 0.2, default: 0, group: 'physical' }),
    ground: choice(['none', 'sine'] as const, { label: 'ground motion', default: 'none', group: 'physical' }),
    ag: num({ label: 'a_g (amplitude)', unit: 'm/s²', min: 0, max: 10, default: 1, group: 'physical' }),
    Omega_g: num({ label: 'Ω_g (ground)', unit: 'rad/s', min: 0, max: 60, default: 10, group: 'physical' }),
    x1_0: initial('x₁(0) (roof)'),
    x2_0: initial('x₂(0)'),
    x3_0: initial('x₃(0)'),
    x4_0: initial('x₄(0)'),
  },
  { ag: (p) => p.ground === 'sine', Omega_g: (p) => p.ground === 'sine' },
);
export type BuildingParams = ParamsOf<typeof buildingParams>;

const STATE = ['x1', 'x2', 'x3', 'x4', 'v1', 'v2', 'v3', 'v4'] as const;
export const buildingState = stateLayout(STATE);
/** Floors, roof first. */
export const FLOORS = 4;

export const buildingObservables = ['E', 'base_shear', 'drift_1', 'drift_2', 'drift_3', 'drift_4'] as const;
const observableIndex = stateLayout(buildingObservables);

export function buildingMasses(p: BuildingParams): [number, number, number, number] {
  return [p.m1, p.m2, p.m3, p.m4];
}

/** M and K of the equations above (K symmetric, −2k2 at row 2, column 3). */
export function buildingMatrices(p: BuildingParams): { M: number[][]; K: number[][] } {
  const [a, b, c, d] = [2 * p.k1, 2 * p.k2, 2 * p.k3, 2 * p.k4];
  const M = buildingMasses(p).map((m, i) => buildingMasses(p).map((_, j) => (i === j ? m : 0)));
  const K = [
    [a, -a, 0, 0],
    [-a, a + b, -b, 0],
    [0, -b, b + c, -c],
    [0, 0, -c, c + d],
  ];
  return { M, K };
}

/** M, the modal damping matrix of ζ, and K. */
export function buildingSystem(p: BuildingParams): LinearSystem {
  const { M, K } = buildingMatrices(p);
  return { M, B: modalDamping(M, naturalModes(M, K), p.zeta), K };
}

/** The inertial force of a unit ground acceleration, −M·1 (N per m/s²): the right-hand side a frequency response is taken of. */
export function groundForce(p: BuildingParams): number[] {
  return buildingMasses(p).map((m) => -m);
}

export function buildingAnalysis(p: BuildingParams) {
  const { M, K } = buildingMatrices(p);
  const { omega, modes } = naturalModes(M, K);
  const totalMass = buildingMasses(p).reduce((sum, m) => sum + m, 0);
  return {
    /** Natural angular frequencies (rad/s), ascending. */
    omega,
    /** modes[k] = (x1 … x4) of mode k, roof first, mass-normalised (φᵀMφ = 1). */
    modes,
    /** Natural periods 2π/ω (s). */
    periods: omega.map((w) => (2 * Math.PI) / w),
    /**
     * The share of the total mass each mode carries under ground motion, (φᵀM1)²/Σm: they add to 1,
     * and the first mode's is the largest (the code's "effective modal mass").
     */
    effective_mass_ratio: modes.map((shape) => {
      const participation = shape.reduce((sum, value, i) => sum + value * M[i]![i]!, 0);
      return (participation * participation) / totalMass;
    }),
  };
}
export type BuildingAnalysis = ReturnType<typeof buildingAnalysis>;

export const building: OdeModel<BuildingParams, BuildingAnalysis> = {
  kind: 'ode',
  id: 'building',
  title: '4-storey shear building',
  chapter: '2',
  chapterTitle: 'Structural systems',
  tryThis: 'Try “Started in mode 1”, then shake the ground near 10.85 rad/s and run the sweep.',
  summary:
    'Four floors on shear walls: four natural frequencies and mode shapes, modal damping, and the resonance of the roof under a sinusoidal ground motion.',
  params: buildingParams.specs,
  presets: [
    { name: 'roof-pulled', label: 'Roof pulled 5 cm and let go', values: { x1_0: 0.05 } },
    // The first mode's shape scaled to a 5 cm roof: it sways as one sine, at 10.85 rad/s.
    {
      name: 'mode-1',
      label: 'Started in mode 1 (10.85 rad/s)',
      values: { x1_0: 0.05, x2_0: 0.038955, x3_0: 0.024828, x4_0: 0.011753 },
    },
    {
      name: 'resonance-1',
      label: 'Ground shaking at ω₁ = 10.85 rad/s, ζ = 2 %',
      values: { ground: 'sine', ag: 1, Omega_g: 10.85, zeta: 0.02 },
    },
    {
      name: 'resonance-2',
      label: 'Ground shaking at ω₂ = 24.22 rad/s, ζ = 2 %',
      values: { ground: 'sine', ag: 1, Omega_g: 24.22, zeta: 0.02 },
    },
    {
      name: 'off-resonance',
      label: 'Ground shaking between ω₁ and ω₂ (Ω_g = 18 rad/s)',
      values: { ground: 'sine', Omega_g: 18, zeta: 0.02 },
    },
  ],
  stateNames: STATE,
  observableNames: buildingObservables,
  observableInfo: {
    E: { label: 'energy E of the relative motion', symbol: 'E', unit: 'J' },
    base_shear: { label: 'base shear (the foundation’s load)', symbol: 'V_b', unit: 'N' },
    drift_1: { label: 'drift of storey 1 (roof), x₁ − x₂', symbol: 'd₁', unit: 'm' },
    drift_2: { label: 'drift of storey 2, x₂ − x₃', symbol: 'd₂', unit: 'm' },
    drift_3: { label: 'drift of storey 3, x₃ − x₄', symbol: 'd₃', unit: 'm' },
    drift_4: { label: 'drift of storey 4 (first floor), x₄', symbol: 'd₄', unit: 'm' },
  },
  invariants: [{ observable: 'E', conservedWhen: (p) => p.zeta === 0 && (p.ground === 'none' || p.ag === 0) }],
  eventNames: [],
  // 40 s: a sweep's window (its second half) then starts after the start-up transient has died
  // down (e^{−ζω₁t} ≈ 0.01 at ζ = 2 %), so the largest x1 there is the steady amplitude.
  // At rest by default: the page opens with the ground shaking at the first resonance.
  defaults: { tEnd: 40, every: 0.01, speed: 0.25, opening: 'resonance-1' },
  solverDefaults: { method: 'dop853', rtol: 1e-11, atol: 1e-12, dt: 0.0005 },
  create(p) {
    const { M, B, K } = buildingSystem(p);
    const n = FLOORS;
    // Row-major M⁻¹K and M⁻¹B (M is diagonal), so the derivative is two small products.
    const stiffness = Float64Array.from(K.flatMap((row, i) => row.map((value) => value / M[i]![i]!)));
    const damping = Float64Array.from(B.flatMap((row, i) => row.map((value) => value / M[i]![i]!)));
    const masses = Float64Array.from(buildingMasses(p));
    const springs = Float64Array.from(K.flat());
    const shaking = p.ground === 'sine' ? p.ag : 0;
    const { Omega_g } = p;
    const baseStiffness = 2 * p.k4;
    return {
      initialState: () => Float64Array.of(p.x1_0, p.x2_0, p.x3_0, p.x4_0, 0, 0, 0, 0),
      derivative(t, y, dydt) {
        const groundAcceleration = shaking * sin(Omega_g * t);
        for (let i = 0; i < n; i++) {
          let acceleration = -groundAcceleration;
          for (let j = 0; j < n; j++) acceleration -= stiffness[i * n + j]! * y[j]! + damping[i * n + j]! * y[n + j]!;
          dydt[i] = y[n + i]!;
          dydt[n + i] = acceleration;
        }
      },
      jacobian(_t, _y, jacobian) {
        const size = 2 * n;
        jacobian.fill(0);
        for (let i = 0; i < n; i++) {
          jacobian[i * size + n + i] = 1;
          for (let j = 0; j < n; j++) {
            jacobian[(n + i) * size + j] = -stiffness[i * n + j]!;
            jacobian[(n + i) * size + n + j] = -damping[i * n + j]!;
          }
        }
      },
      observe(_t, y, out) {
        // ½ẋᵀMẋ + ½xᵀKx, in the coordinates relative to the ground.
        let energy = 0;
        for (let i = 0; i < n; i++) {
          let restoring = 0;
          for (let j = 0; j < n; j++) restoring += springs[i * n + j]! * y[j]!;
          energy += 0.5 * (masses[i]! * y[n + i]! * y[n + i]! + y[i]! * restoring);
        }
        out[observableIndex.E] = energy;
        // The elastic shear in the bottom storey's walls: what the foundation must take.
        out[observableIndex.base_shear] = baseStiffness * y[n - 1]!;
        // Storey drift: each floor against the one below it, the bottom one against the ground.
        out[observableIndex.drift_1] = y[0]! - y[1]!;
        out[observableIndex.drift_2] = y[1]! - y[2]!;
        out[observableIndex.drift_3] = y[2]! - y[3]!;
        out[observableIndex.drift_4] = y[3]!;
      },
      events: [],
    };
  },
  analysis: buildingAnalysis,
  script: buildingScript,
};
