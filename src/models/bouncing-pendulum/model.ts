import type { OdeModel, TimeEvent } from '../../core/model';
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
  startsInContact,
} from '../../core/hertz';
import { bouncingPendulumScript } from './script';
import { sin, cos, asin } from '../../core/libm';

/**
 * A pendulum (point bob of mass m and radius R on a massless rod of length L, θ from the downward
 * vertical, positive towards +x) swinging against a rigid wall, the plane x = xw, with the bob on
 * its +x side. The bob's centre is at x = L sin θ; it overlaps the wall by w = max(0, R − (L sin θ − xw)),
 * and Hertz's force P = (4/3) E* √R w^{3/2} pushes it horizontally away from the wall, towards +x.
 * About the pivot that force has the lever arm L cos θ (the bob sits L cos θ below the pivot), so
 *   θ̈ = −(g/L) sin θ − α θ̇ + A cos(Ω t)·[t ≥ t_ext] + P cos θ/(m L),
 * the torque P L cos θ over the moment of inertia m L². Contact is a mode switched by the located
 * `contact` and `release` events, as for the bouncing ball; the drive is a mode switched on by a
 * time event at t_ext. E = ½ m L² ω² + m g L (1 − cos θ) + (8/15) E* √R w^{5/2} is conserved when
 * α = 0 and A = 0: the wall's force is the gradient of its elastic energy.
 */

export const bouncingPendulumParams = defineParams({
  g: num({ label: 'Gravity g', unit: 'm/s²', min: 0, max: 20, default: 9.81, group: 'physical' }),
  L: num({ label: 'Length L', unit: 'm', min: 0.1, max: 5, default: 1, group: 'physical' }),
  m: num({ label: 'Bob mass m', unit: 'kg', min: 0.01, max: 10, default: 1, scale: 'log', group: 'physical' }),
  R: num({ label: 'Bob radius R', unit: 'm', min: 0.001, max: 0.5, default: 0.05, scale: 'log', group: 'physical' }),
  Estar: num({
    label: 'Contact modulus E*',
    unit: 'Pa',
    min: 1e5,
    max: 1e11,
    default: 1e7,
    scale: 'log',
    group: 'physical',
  }),
  alpha: num({ label: 'Damping α', unit: '1/s', min: 0, max: 5, default: 0, group: 'physical' }),
  xw: num({ label: 'Wall position x_w', unit: 'm', min: -1, max: 1, default: -0.1, group: 'physical' }),
  A: num({ label: 'Drive A', unit: 'rad/s²', min: 0, max: 20, default: 0, group: 'physical' }),
  Omega: num({ label: 'Drive frequency Ω', unit: 'rad/s', min: 0, max: 10, default: 2, group: 'physical' }),
  t_ext: num({ label: 'Drive starts at t_ext', unit: 's', min: 0, max: 100, default: 0, group: 'physical' }),
  theta0: num({ label: 'θ(0)', unit: 'rad', min: -Math.PI, max: Math.PI, default: 0.6, group: 'initial' }),
  omega0: num({ label: 'ω(0)', unit: 'rad/s', min: -10, max: 10, default: 0, group: 'initial' }),
});
export type BouncingPendulumParams = ParamsOf<typeof bouncingPendulumParams>;

const STATE = ['theta', 'omega'] as const;
export const bouncingPendulumState = stateLayout(STATE);
const { theta: THETA, omega: OMEGA } = bouncingPendulumState;
/** The drive's mode: 1 from t_ext on. */
const DRIVE = 1;

/** The gap between the bob's surface and the wall, L sin θ − xw − R (m); negative when they overlap. */
export function wallGap(p: BouncingPendulumParams, theta: number): number {
  return p.L * sin(theta) - p.xw - p.R;
}

/**
 * E = ½ m L² ω² + m g L (1 − cos θ) + (8/15) E* √R w^{5/2} (J); 1 − cos θ is written 2 sin²(θ/2),
 * which keeps its digits at small angles.
 */
function energy(m: number, g: number, L: number, stiffness: number, theta: number, omega: number, w: number): number {
  const s = sin(0.5 * theta);
  return 0.5 * m * L * L * omega * omega + 2 * m * g * L * s * s + hertzEnergy(stiffness, w);
}

/**
 * The bob's speed towards the wall when it first reaches it, from the energy of the free swing
 * (the drive and the damping left out), or 0 if the free swing never gets there.
 */
export function wallSpeed(p: BouncingPendulumParams): number {
  const { g, L, xw, R, theta0, omega0 } = p;
  const reach = (xw + R) / L;
  // The wall is touched at sin θ = (xw + R)/L, on the lower half of the circle first.
  if (!(reach > -1 && reach < 1)) return 0;
  const thetaWall = asin(reach);
  const s0 = sin(0.5 * theta0);
  const sw = sin(0.5 * thetaWall);
  const omegaSquared = omega0 * omega0 + (4 * g * (s0 * s0 - sw * sw)) / L;
  if (!(omegaSquared > 0)) return 0;
  return L * cos(thetaWall) * Math.sqrt(omegaSquared);
}

export function bouncingPendulumAnalysis(p: BouncingPendulumParams) {
  const v = wallSpeed(p);
  // Along the wall's normal the bob answers the contact force as a mass m/cos²θw: the rod turns
  // P into the torque P L cos θ, and the bob's normal acceleration is L cos θ·θ̈ = P cos²θ/m.
  const reach = (p.xw + p.R) / p.L;
  const effectiveMass = p.m / (1 - reach * reach);
  const deepest = hertzMaxDeformation(effectiveMass, v, p.Estar, p.R);
  return {
    /** The bob's normal speed at the first contact of the free swing (m/s); 0 if it never reaches the wall. */
    wall_speed: v,
    /** Natural angular frequency √(g/L) of small free swings (rad/s). */
    omega_n: Math.sqrt(p.g / p.L),
    ...(v * v > 0
      ? {
          /** Hertz's deepest compression for that speed, for the bob's effective mass m/cos²θw at the wall (m). */
          max_deformation: deepest,
          /** Hertz's contact time for it (s). */
          contact_time: hertzContactTime(deepest, v),
        }
      : {}),
  };
}
export type BouncingPendulumAnalysis = ReturnType<typeof bouncingPendulumAnalysis>;

export const bouncingPendulum: OdeModel<BouncingPendulumParams, BouncingPendulumAnalysis> = {
  kind: 'ode',
  id: 'bouncing-pendulum',
  title: 'Pendulum bouncing off a wall',
  chapter: '2',
  chapterTitle: 'Structural systems',
  tryThis: 'Try “Stiff wall”, then move the wall with x_w and watch the bounce change.',
  summary:
    'A pendulum whose bob strikes a wall through Hertz’s contact law: located contacts, energy kept through every impact, and a drive that can make it chatter.',
  params: bouncingPendulumParams.specs,
  presets: [
    { name: 'swing', label: 'Released at θ₀ = 0.6 against a wall at −0.1 m', values: {} },
    { name: 'wall-at-bottom', label: 'Wall through the lowest point (x_w = −R)', values: { xw: -0.05 } },
    { name: 'stiff-wall', label: 'Stiff wall (E* = 10¹⁰ Pa)', values: { Estar: 1e10 } },
    {
      name: 'damped',
      label: 'Damped (α = 0.3), comes to rest against the wall',
      values: { alpha: 0.3, xw: 0.1, theta0: 1 },
    },
    {
      name: 'driven',
      label: 'Driven from t = 10 s (A = 3, Ω = 4, α = 0.2)',
      values: { alpha: 0.2, A: 3, Omega: 4, t_ext: 10 },
    },
  ],
  stateNames: STATE,
  observableNames: ['E', 'w'],
  observableInfo: {
    E: { label: 'energy E (with the wall’s elastic energy)', symbol: 'E', unit: 'J' },
    w: { label: 'overlap w (compression at the wall)', symbol: 'w', unit: 'm' },
  },
  invariants: [{ observable: 'E', conservedWhen: (p) => p.alpha === 0 && p.A === 0 }],
  eventNames: ['contact', 'release', 'drive'],
  defaults: { tEnd: 30, every: 0.005 },
  solverDefaults: { method: 'dop853', rtol: 1e-12, atol: 1e-14, dt: 1e-5 },
  checkParams(p) {
    const gap = wallGap(p, p.theta0);
    if (gap >= 0) return null;
    const x = p.L * sin(p.theta0);
    return `theta0=${p.theta0} puts the bob inside the wall at xw=${p.xw} m: its centre L·sin(theta0) = ${Number(x.toPrecision(4))} m (L=${p.L} m) must be at least xw + R = ${Number((p.xw + p.R).toPrecision(4))} m (R=${p.R} m)`;
  },
  warnings: (p, solver) => fixedStepWarnings(solver, bouncingPendulumAnalysis(p).contact_time),
  create(p) {
    const { g, L, m, R, Estar, alpha, xw, A, Omega, t_ext } = p;
    const gOverL = g / L;
    const stiffness = hertzStiffness(Estar, R);
    const torquePerInertia = stiffness / (m * L);
    const overlap = (theta: number) => Math.max(0, R - (L * sin(theta) - xw));
    /** θ̈ without the wall, for the modes in force. */
    const freeAcceleration = (t: number, theta: number, omega: number, driven: boolean) =>
      -gOverL * sin(theta) - alpha * omega + (driven ? A * cos(Omega * t) : 0);
    /** The gap's second derivative in free motion: d²/dt²(L sin θ) = L(cos θ θ̈ − sin θ ω²). */
    const gapAcceleration = (t: number, theta: number, omega: number, driven: boolean) =>
      L * (cos(theta) * freeAcceleration(t, theta, omega, driven) - sin(theta) * omega * omega);
    const drivenFromStart = A > 0 && t_ext <= 0;
    const initialMode = startsInContact(
      wallGap(p, p.theta0),
      L * cos(p.theta0) * p.omega0,
      gapAcceleration(0, p.theta0, p.omega0, drivenFromStart),
    );
    const driveOn: TimeEvent = {
      name: 'drive',
      time: t_ext,
      valueNames: ['t', 'theta', 'omega'],
      values(t, y, out) {
        out[0] = t;
        out[1] = y[THETA]!;
        out[2] = y[OMEGA]!;
      },
      apply(_t, _y, modes) {
        modes[DRIVE] = 1;
        return null;
      },
    };
    return {
      initialState: () => Float64Array.of(p.theta0, p.omega0),
      modes: [
        { name: 'contact', initial: initialMode ? 1 : 0 },
        { name: 'drive', initial: 0 },
      ],
      // Without a drive the switch changes nothing, so it is not there to record.
      timeEvents: A > 0 ? [driveOn] : [],
      derivative(t, y, dydt, modes) {
        const theta = y[THETA]!;
        const omega = y[OMEGA]!;
        dydt[THETA] = omega;
        const free = freeAcceleration(t, theta, omega, modes![DRIVE] === 1);
        // In contact, the wall's torque P L cos θ over m L²; past the release (w = 0) it is zero.
        dydt[OMEGA] =
          modes![CONTACT] === 1 ? free + torquePerInertia * hertzForce(1, overlap(theta)) * cos(theta) : free;
      },
      observe(_t, y, out) {
        const w = overlap(y[THETA]!);
        out[0] = energy(m, g, L, stiffness, y[THETA]!, y[OMEGA]!, w);
        out[1] = w;
      },
      events: contactEvents({
        valueNames: ['t', 'omega', 'v'],
        gap: (_t, y) => wallGap(p, y[THETA]!),
        values(t, y, out) {
          out[0] = t;
          out[1] = y[OMEGA]!;
          // The normal velocity, d/dt(L sin θ): positive away from the wall.
          out[2] = L * cos(y[THETA]!) * y[OMEGA]!;
        },
        grazing(t, y, modes) {
          const theta = y[THETA]!;
          const omega = y[OMEGA]!;
          const normalSpeed = L * cos(theta) * omega;
          const pullBack = -gapAcceleration(t, theta, omega, modes[DRIVE] === 1);
          return grazes(normalSpeed, pullBack, R)
            ? `the bob leaves the wall at t = ${t.toFixed(6)} s at only ${normalSpeed.toExponential(2)} m/s: a graze this slight cannot be told from the next contact, so the run stops here`
            : null;
        },
      }),
      // Free swings are smooth, but an uncapped step would stride over the short contacts' approach
      // in a few steps; the cap keeps the samples of θ(t) and h(t) meaningful.
      maxStep: 0.02,
    };
  },
  analysis: bouncingPendulumAnalysis,
  script: bouncingPendulumScript,
};
