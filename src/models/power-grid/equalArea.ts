import { ExplicitRungeKutta } from '../../solvers/explicitRungeKutta';
import { methods } from '../../solvers/methods';
import { sin, cos, asin, acos } from '../../core/libm';

/**
 * The equal-area criterion for two machines without damping. Their angle difference obeys the
 * one-machine equation Meq δ̈ = Peq − f a sin δ, Meq = M1M2/(M1 + M2),
 * Peq = (M2P1 − M1P2)/(M1 + M2), with f = fault_factor during the fault and 1 otherwise.
 * Cleared at δc, the machine stays synchronous when the area it gained while faulted,
 * ∫δ0..δc (Peq − f a sin δ) dδ, does not exceed what the cleared line can take back before the
 * unstable equilibrium π − δ0, ∫δc..π−δ0 (a sin δ − Peq) dδ.
 */
export interface EqualArea {
  readonly meq: number;
  readonly peq: number;
  /** Pre-fault stable equilibrium asin(Peq/a) and the unstable one π − δ0. */
  readonly delta0: number;
  readonly deltaMax: number;
  /** Critical clearing angle and time after the fault starts; null when any clearing time is safe (or the integration failed). */
  readonly criticalAngle: number | null;
  readonly criticalTime: number | null;
}

export function equalArea(m1: number, m2: number, p1: number, p2: number, a: number, factor: number): EqualArea | null {
  const meq = (m1 * m2) / (m1 + m2);
  const peq = (m2 * p1 - m1 * p2) / (m1 + m2);
  if (!(a > 0) || Math.abs(peq) >= a) return null;
  // The construction is symmetric in the sign of Peq: work with |Peq| and give the angles its sign.
  const sign = peq < 0 ? -1 : 1;
  const p = Math.abs(peq);
  const delta0 = asin(p / a);
  const deltaMax = Math.PI - delta0;
  // Gained minus available area, as a function of the clearing angle, rises monotonically: if it is
  // still ≤ 0 at δmax, the faulted machine never gets that far.
  const surplusAtMax = p * (deltaMax - delta0) + factor * a * (cos(deltaMax) - cos(delta0));
  if (surplusAtMax <= 0 || factor >= 1)
    return { meq, peq, delta0: sign * delta0, deltaMax: sign * deltaMax, criticalAngle: null, criticalTime: null };
  const cosine = ((p / a) * (deltaMax - delta0) + cos(deltaMax) - factor * cos(delta0)) / (1 - factor);
  const critical = acos(Math.min(1, Math.max(-1, cosine)));
  const time =
    factor === 0 ? Math.sqrt((2 * meq * (critical - delta0)) / p) : timeToReach(meq, p, factor * a, delta0, critical);
  if (!Number.isFinite(time))
    return { meq, peq, delta0: sign * delta0, deltaMax: sign * deltaMax, criticalAngle: null, criticalTime: null };
  return {
    meq,
    peq,
    delta0: sign * delta0,
    deltaMax: sign * deltaMax,
    criticalAngle: sign * critical,
    criticalTime: time,
  };
}

/** When Meq δ̈ = P − b sin δ, from rest at δ0, reaches `target` (integrated: there is no closed form for b > 0). */
function timeToReach(meq: number, p: number, b: number, delta0: number, target: number): number {
  const stepper = new ExplicitRungeKutta(
    methods.dop853,
    (_t, y, dydt) => {
      dydt[0] = y[1]!;
      dydt[1] = (p - b * sin(y[0]!)) / meq;
    },
    2,
    { rtol: 1e-12, atol: 1e-14, fixedStep: 0 },
  );
  stepper.reset(0, Float64Array.of(delta0, 0));
  const probe = new Float64Array(2);
  for (let steps = 0; steps < 100000 && stepper.y[0]! < target; steps++) {
    if (!stepper.step(Number.POSITIVE_INFINITY)) return Number.NaN;
    // Turned back before the target: it swings about the faulted equilibrium and never gets there.
    if (stepper.y[1]! < 0) return Number.POSITIVE_INFINITY;
  }
  if (stepper.y[0]! < target) return Number.NaN;
  // Bisect on the dense output of the step that passed the target.
  let lo = stepper.tOld;
  let hi = stepper.t;
  for (let i = 0; i < 60; i++) {
    const mid = 0.5 * (lo + hi);
    stepper.denseAt(mid, probe);
    if (probe[0]! < target) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}
