import type { CrossingEvent, Modes, SolverSettings } from './model';
import { findMethod } from '../solvers/methods';
import { log1p, pow } from './libm';

/**
 * Hertz's law for a sphere of radius R pressed into a rigid flat by w: P = (4/3) E* √R w^{3/2},
 * stored energy (8/15) E* √R w^{5/2}, and what follows from it for an impact at speed v: the
 * deepest compression, the contact time, and the Hunt–Crossley restitution. Shared by the bouncing
 * ball (the floor) and the bouncing pendulum (the wall).
 */

/** k in P = k w^{3/2}: (4/3) E* √R (N/m^{3/2}). */
export function hertzStiffness(Estar: number, R: number): number {
  return (4 / 3) * Estar * Math.sqrt(R);
}

/** P = k w^{3/2} (N); zero when there is no overlap, so a state just past the release is force-free. */
export function hertzForce(stiffness: number, w: number): number {
  return w > 0 ? stiffness * w * Math.sqrt(w) : 0;
}

/** The elastic energy ∫P dw = (2/5) k w^{5/2} = (8/15) E* √R w^{5/2} (J). */
export function hertzEnergy(stiffness: number, w: number): number {
  return w > 0 ? 0.4 * stiffness * w * w * Math.sqrt(w) : 0;
}

/**
 * Hertz's deepest compression for an impact at speed v, gravity left out: ½ m v² = (8/15) E* √R δ^{5/2},
 * so δ = (15 m v²/(16 E* √R))^{2/5} (m).
 */
export function hertzMaxDeformation(m: number, v: number, Estar: number, R: number): number {
  return pow((15 * m * v * v) / (16 * Estar * Math.sqrt(R)), 0.4);
}

/**
 * The contact lasts 2∫₀^δ dw/ẇ with ẇ = v√(1 − (w/δ)^{5/2}), that is (δ/v)·2∫₀¹ ds/√(1 − s^{5/2})
 * = (δ/v)·(4/5)B(2/5, 1/2) = (δ/v)·(4/5)√π Γ(2/5)/Γ(9/10): the "2.94" of the textbooks.
 */
export const HERTZ_TIME_FACTOR = 2.9432751843247047;

/** Hertz's contact time for an impact at speed v with the deepest compression δ (s). */
export function hertzContactTime(deformation: number, v: number): number {
  return (HERTZ_TIME_FACTOR * deformation) / v;
}

/**
 * The Hunt–Crossley coefficient of restitution, gravity left out. With P_d = 1.5·c·P·ẇ the
 * equation m ẅ = −k w^{3/2}(1 + βẇ), β = 1.5c, separates: ẇ dẇ/(1 + βẇ) = −(k/m) w^{3/2} dw.
 * Integrated from the impact (ẇ = v, w = 0) to the release (ẇ = −e v, w = 0 again) the right side
 * vanishes, so Φ(v) = Φ(−e v) with Φ(u) = u/β − ln(1 + βu)/β². Its series is e = 1 − c v + (c v)² − …,
 * the classic e ≈ 1 − c v for small c v. Solved here by bisection on e in [0, 1]; Φ(−e v) grows
 * monotonically with e, and the outgoing speed stays below 1/β, where the force would turn tensile.
 */
export function huntCrossleyRestitution(c: number, v: number): number {
  const beta = 1.5 * c;
  const speed = Math.abs(v);
  if (beta * speed === 0) return 1;
  const target = phi(beta * speed);
  let lo = 0;
  let hi = Math.min(1, 1 / (beta * speed));
  for (let i = 0; i < 200 && hi - lo > 4 * Number.EPSILON; i++) {
    const mid = 0.5 * (lo + hi);
    if (phi(-beta * speed * mid) < target) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

/**
 * x − ln(1 + x) (= β²Φ(u) at x = βu). Near 0 the difference cancels to x²/2, so there it is summed
 * from its series Σ (−1)^k x^k/k, k ≥ 2, whose twelfth term is below round-off for |x| < 0.01.
 */
function phi(x: number): number {
  if (Math.abs(x) >= 0.01) return x - log1p(x);
  let sum = 0;
  let power = x * x;
  for (let k = 2; k <= 12; k++, power *= -x) sum += power / k;
  return sum;
}

/** Index of the contact mode in both models' `modes`: 1 while the bodies touch, 0 in flight. */
export const CONTACT = 0;

/**
 * A release so slow that the body would rise less than this share of R before falling back: the
 * next contact would start within a few ulps of the release, where its crossing cannot be told
 * from the round-off of the release itself.
 */
const GRAZE = 1e-12;

/**
 * Whether leaving the surface at the normal speed `speed`, pulled back with the acceleration
 * `pullBack` (≥ 0 towards the surface), would lift the body by less than GRAZE·R before it returns.
 */
export function grazes(speed: number, pullBack: number, R: number): boolean {
  return pullBack > 0 && speed * speed < 2 * pullBack * GRAZE * R;
}

/**
 * The mode at the start: touching (gap = 0) and moving into the surface, or resting and pulled
 * into it, is contact; anything else is flight (a start inside the surface is refused before).
 */
export function startsInContact(gap: number, rate: number, acceleration: number): boolean {
  return gap <= 0 && (rate < 0 || (rate === 0 && acceleration <= 0));
}

/** What the events need of a model's geometry; function-typed, as they are called detached. */
export interface ContactGeometry {
  /** Names of the values both events report. */
  readonly valueNames: readonly string[];
  /** The gap between the surfaces (m): positive apart, negative overlapping (w = −gap). */
  readonly gap: (t: number, y: Float64Array) => number;
  readonly values: (t: number, y: Float64Array, out: Float64Array) => void;
  /** Why leaving contact here is not a bounce (a graze the next contact could not be located from), or null. */
  readonly grazing: (t: number, y: Float64Array, modes: Modes) => string | null;
}

/**
 * The `contact` and `release` events: the gap closing in flight and opening in contact, each a
 * located crossing that switches the contact mode, so the equations are smooth within every step
 * and no step integrates across the onset of contact (w^{3/2} has no second derivative at w = 0).
 * The event of the other mode is parked at a constant that cannot cross; the engine re-reads both
 * after each switch, so the gap's round-off at the switch (a few ulps either side of zero) can
 * never fire the event that just took over.
 */
export function contactEvents(geometry: ContactGeometry): readonly CrossingEvent[] {
  const { valueNames, values, gap, grazing } = geometry;
  return [
    {
      name: 'contact',
      direction: -1,
      action: 'jump',
      valueNames,
      values,
      value: (t: number, y: Float64Array, modes: Modes) => (modes[CONTACT] === 0 ? gap(t, y) : 1),
      apply(_t, _y, modes) {
        modes[CONTACT] = 1;
        return null;
      },
    },
    {
      name: 'release',
      direction: 1,
      action: 'jump',
      valueNames,
      values,
      value: (t: number, y: Float64Array, modes: Modes) => (modes[CONTACT] === 1 ? gap(t, y) : -1),
      apply(t, y, modes) {
        const reason = grazing(t, y, modes);
        if (reason === null) modes[CONTACT] = 0;
        return reason;
      },
    },
  ];
}

/** Steps of a fixed-step method across a contact, below which it cannot follow Hertz's spring. */
const STEPS_PER_CONTACT = 20;

/** A warning when a fixed-step method would cross a contact of `contactTime` in too few steps. */
export function fixedStepWarnings(
  solver: SolverSettings | null | undefined,
  contactTime: number | undefined,
): string[] {
  if (!solver || findMethod(solver.method).stepControl !== 'fixed' || contactTime === undefined) return [];
  if (solver.dt <= contactTime / STEPS_PER_CONTACT) return [];
  return [
    `A fixed step of ${solver.dt} s against a contact of about ${contactTime.toPrecision(3)} s: fewer than ${STEPS_PER_CONTACT} steps per contact cannot follow Hertz's spring, expect wrong bounces or a blow-up. An adaptive method shrinks its step to the contact by itself.`,
  ];
}
