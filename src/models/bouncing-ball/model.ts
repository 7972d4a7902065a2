import type { OdeModel } from '../../core/model';
import { type ParamsOf, defineParams, num } from '../../core/paramBuilders';
import { stateLayout } from '../../core/stateLayout';
import {
  CONTACT,
  contactEvents,
  fixedStepWarnings,
  grazes,
  hertzContactTime,
  hertzEnergy,
  hertzForce,
  hertzMaxDeformation,
  hertzStiffness,
  huntCrossleyRestitution,
  startsInContact,
} from '../../core/hertz';
import { bouncingBallScript } from './script';

/**
 * A ball of mass m and radius R falling on a rigid floor, its centre at height z. In contact the
 * overlap w = R − z presses it back with Hertz's force P = (4/3) E* √R w^{3/2} and the
 * Hunt–Crossley damping P_d = 1.5·c·P·(−ż):
 *   m z̈ = −m g + P + P_d   (P = P_d = 0 in flight).
 * Contact is a mode, switched by the located events `contact` and `release` (z = R), so every
 * step sees smooth equations: a parabola in flight, Hertz's spring in contact.
 * E = ½ m v² + m g z + (8/15) E* √R w^{5/2} is conserved without damping.
 */

export const bouncingBallParams = defineParams({
  m: num({ label: 'Mass m', unit: 'kg', min: 0.001, max: 10, default: 0.05, scale: 'log', group: 'physical' }),
  R: num({ label: 'Radius R', unit: 'm', min: 0.001, max: 0.5, default: 0.02, scale: 'log', group: 'physical' }),
  Estar: num({
    label: 'Contact modulus E*',
    unit: 'Pa',
    min: 1e5,
    max: 1e11,
    default: 1e8,
    scale: 'log',
    group: 'physical',
  }),
  g: num({ label: 'Gravity g', unit: 'm/s²', min: 0, max: 20, default: 9.81, group: 'physical' }),
  damping: num({ label: 'Hunt–Crossley damping c', unit: 's/m', min: 0, max: 2, default: 0, group: 'physical' }),
  z0: num({ label: 'Height z₀', unit: 'm', min: 0.02, max: 5, default: 1, group: 'initial' }),
  v0: num({ label: 'Velocity v₀', unit: 'm/s', min: -10, max: 10, default: 0, group: 'initial' }),
});
export type BouncingBallParams = ParamsOf<typeof bouncingBallParams>;

const STATE = ['z', 'v'] as const;
export const bouncingBallState = stateLayout(STATE);
const { z: Z, v: V } = bouncingBallState;

/** The overlap with the floor, w = max(0, R − z) (m): how far the ball is squashed. */
export function deformation(R: number, z: number): number {
  return Math.max(0, R - z);
}

/** E = ½ m v² + m g z + (8/15) E* √R w^{5/2} (J). */
function energy(m: number, g: number, R: number, stiffness: number, z: number, v: number): number {
  return 0.5 * m * v * v + m * g * z + hertzEnergy(stiffness, deformation(R, z));
}

/** The speed at the first impact, from the energy: √(v0² + 2g(z0 − R)) (zero if the ball never falls). */
export function impactSpeed(p: BouncingBallParams): number {
  const { g, R, z0, v0 } = p;
  if (v0 > 0 && g === 0) return 0;
  return Math.sqrt(v0 * v0 + 2 * g * Math.max(0, z0 - R));
}

/** Hertz theory for the first impact, from the parameters alone (gravity left out during contact). */
export function bouncingBallAnalysis(p: BouncingBallParams) {
  const { m, R, Estar, g, damping } = p;
  const v = impactSpeed(p);
  return {
    /** Speed at the first impact (m/s); 0 when the ball never reaches the floor. */
    impact_speed: v,
    ...(v * v > 0 ? hertzImpact(m, R, Estar, g, damping, v) : {}),
  };
}

/** Hertz's figures for an impact at speed v (gravity left out during the contact). */
function hertzImpact(m: number, R: number, Estar: number, g: number, damping: number, v: number) {
  const deepest = hertzMaxDeformation(m, v, Estar, R);
  return {
    /** Hertz's deepest compression (15 m v²/(16 E* √R))^{2/5} (m). */
    max_deformation: deepest,
    /** Hertz's contact time 2.9433 δ/v (s). */
    contact_time: hertzContactTime(deepest, v),
    /** The largest force, P at δ (N). */
    peak_force: hertzForce(hertzStiffness(Estar, R), deepest),
    /** The Hunt–Crossley coefficient of restitution at this speed, gravity left out, and its first order 1 − c v. */
    restitution: huntCrossleyRestitution(damping, v),
    restitution_linear: 1 - damping * v,
    /** 2gδ/v²: gravity's share of the energy in the contact, the size of its correction to Hertz's figures. */
    gravity_share: (2 * g * deepest) / (v * v),
  };
}
export type BouncingBallAnalysis = ReturnType<typeof bouncingBallAnalysis>;

export const bouncingBall: OdeModel<BouncingBallParams, BouncingBallAnalysis> = {
  kind: 'ode',
  id: 'bouncing-ball',
  title: 'Bouncing ball with Hertzian contact',
  chapter: '2',
  chapterTitle: 'Structural systems',
  tryThis: 'Try “Soft foam ball”: contact lasts longer and the step size collapses less at each bounce.',
  summary:
    'A ball bouncing on a floor through Hertz’s contact law: a millisecond of contact, located to the ulp, crossed by a step that collapses and grows again.',
  params: bouncingBallParams.specs,
  presets: [
    { name: 'rubber', label: 'Rubber-like ball (E* = 10⁸ Pa)', values: {} },
    {
      name: 'steel',
      label: 'Steel on steel (E* = 10¹¹ Pa, m = 0.05 kg, R = 1.2 cm)',
      values: { Estar: 1e11, R: 0.012 },
    },
    { name: 'soft', label: 'Soft foam ball (E* = 10⁶ Pa, R = 5 cm)', values: { Estar: 1e6, R: 0.05, m: 0.02 } },
    { name: 'damped', label: 'Hunt–Crossley damping (c = 0.1 s/m)', values: { damping: 0.1 } },
    { name: 'thrown-down', label: 'Thrown down at 5 m/s from 0.5 m', values: { z0: 0.5, v0: -5 } },
  ],
  stateNames: STATE,
  observableNames: ['E', 'w'],
  observableInfo: {
    E: { label: 'energy E (with the contact’s elastic energy)', symbol: 'E', unit: 'J' },
    w: { label: 'overlap w (compression of the contact)', symbol: 'w', unit: 'm' },
  },
  invariants: [{ observable: 'E', conservedWhen: (p) => p.damping === 0 }],
  eventNames: ['contact', 'release'],
  defaults: { tEnd: 10, every: 0.002 },
  solverDefaults: { method: 'dop853', rtol: 1e-12, atol: 1e-14, dt: 1e-5 },
  checkParams(p) {
    const { z0, R } = p;
    return z0 >= R
      ? null
      : `z0=${z0} m is below the radius R=${R} m: the ball would start pressed ${Number((R - z0).toPrecision(4))} m into the floor; z0 must be at least R`;
  },
  warnings: (p, solver) => fixedStepWarnings(solver, bouncingBallAnalysis(p).contact_time),
  create(p) {
    const { m, R, Estar, g, damping } = p;
    const stiffness = hertzStiffness(Estar, R);
    const perMass = stiffness / m;
    const dampingFactor = 1.5 * damping;
    return {
      initialState: () => Float64Array.of(p.z0, p.v0),
      modes: [{ name: 'contact', initial: startsInContact(p.z0 - R, p.v0, -g) ? 1 : 0 }],
      derivative(_t, y, dydt, modes) {
        const v = y[V]!;
        dydt[Z] = v;
        if (modes![CONTACT] === 0) {
          dydt[V] = -g;
          return;
        }
        // P(1 + 1.5 c (−ż)), per unit mass; past the release (w < 0) the force is zero.
        dydt[V] = perMass * hertzForce(1, deformation(R, y[Z]!)) * (1 - dampingFactor * v) - g;
      },
      observe(_t, y, out) {
        out[0] = energy(m, g, R, stiffness, y[Z]!, y[V]!);
        out[1] = deformation(R, y[Z]!);
      },
      events: contactEvents({
        valueNames: ['t', 'v'],
        gap: (_t, y) => y[Z]! - R,
        values(t, y, out) {
          out[0] = t;
          out[1] = y[V]!;
        },
        grazing: (t, y) =>
          grazes(y[V]!, g, R)
            ? `the ball leaves the floor at t = ${t.toFixed(6)} s at only ${y[V]!.toExponential(2)} m/s: a graze this slight cannot be told from the next contact, so the run stops here`
            : null,
      }),
      // Flight is a parabola, which DOP853 integrates exactly: its error estimate is zero and the
      // step would grow without bound. The cap keeps the samples of z(t) and h(t) meaningful.
      maxStep: 0.01,
    };
  },
  analysis: bouncingBallAnalysis,
  script: bouncingBallScript,
};
