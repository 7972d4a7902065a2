import type { OdeModel } from '../../core/model';
import { type ParamsOf, defineParams, num } from '../../core/paramBuilders';
import { stateLayout } from '../../core/stateLayout';
import { ExplicitRungeKutta } from '../../solvers/explicitRungeKutta';
import { methods } from '../../solvers/methods';
import { wrapAngle } from '../../core/angles';
import { doublePendulumScript } from './script';
import { sin, cos, log, log10 } from '../../core/libm';

/**
 * Two point masses m₁, m₂ on massless rods l₁, l₂, the upper hung from a fixed pivot, the lower
 * from the upper bob; angles θ₁, θ₂ from the downward vertical. With Δ = θ₁ − θ₂ the Lagrangian
 *   L = ½(m₁+m₂)l₁²ω₁² + ½m₂l₂²ω₂² + m₂l₁l₂ω₁ω₂ cos Δ + (m₁+m₂)g l₁ cos θ₁ + m₂g l₂ cos θ₂
 * gives the reader's (2.26), linear in the accelerations:
 *   (m₁+m₂)l₁ θ̈₁ + m₂l₂ cos Δ θ̈₂ = −m₂l₂ω₂² sin Δ − (m₁+m₂)g sin θ₁
 *   m₂l₁ cos Δ θ̈₁ + m₂l₂ θ̈₂      =  m₂l₁ω₁² sin Δ − m₂g sin θ₂
 * solved by Cramer's rule; the determinant m₂l₁l₂(m₁ + m₂ sin²Δ) never vanishes.
 *
 * A twin pendulum started `delta` away in θ₂ is part of the same system (state: both pendulums),
 * so both take the very same steps: the difference of the two numerical solutions is then the
 * same Runge–Kutta method applied to the difference equation, accurate relative to its own size
 * even at 1e-9, instead of being swamped by two independent error sequences of size tol.
 */

export const doublePendulumParams = defineParams({
  m1: num({ label: 'm₁ (upper bob)', unit: 'kg', min: 0.1, max: 10, default: 1, group: 'physical' }),
  m2: num({ label: 'm₂ (lower bob)', unit: 'kg', min: 0.1, max: 10, default: 1, group: 'physical' }),
  l1: num({ label: 'l₁ (upper rod)', unit: 'm', min: 0.1, max: 3, default: 1, group: 'physical' }),
  l2: num({ label: 'l₂ (lower rod)', unit: 'm', min: 0.1, max: 3, default: 1, group: 'physical' }),
  g: num({ label: 'g', unit: 'm/s²', min: 0, max: 20, default: 9.81, group: 'physical' }),
  theta1: num({ label: 'θ₁(0)', unit: 'rad', min: -Math.PI, max: Math.PI, default: 2, group: 'initial' }),
  theta2: num({ label: 'θ₂(0)', unit: 'rad', min: -Math.PI, max: Math.PI, default: 2.5, group: 'initial' }),
  omega1: num({ label: 'ω₁(0)', unit: 'rad/s', min: -10, max: 10, default: 0, group: 'initial' }),
  omega2: num({ label: 'ω₂(0)', unit: 'rad/s', min: -10, max: 10, default: 0, group: 'initial' }),
  delta: num({
    label: 'δ (twin’s head start in θ₂)',
    unit: 'rad',
    min: 0,
    max: 1e-3,
    default: 1e-9,
    // 0 (the twin is the pendulum) has its own position; then from 1e-15 rad, a few ulps of θ₂, up.
    scale: 'log',
    logFloor: 1e-15,
    group: 'initial',
  }),
});
export type DoublePendulumParams = ParamsOf<typeof doublePendulumParams>;

/** One pendulum's state, in the order of the catalogue. */
const PENDULUM = ['theta1', 'theta2', 'omega1', 'omega2'] as const;
/** The twin's block follows the pendulum's: the same names with a prefix, the same order. */
const STATE = [...PENDULUM, ...PENDULUM.map((name) => `twin_${name}` as const)] as const;
export const doublePendulumState = stateLayout(STATE);
const { theta1: THETA1, theta2: THETA2, omega1: OMEGA1, omega2: OMEGA2 } = doublePendulumState;
/** Offset of the twin's block; each block is (θ₁, θ₂, ω₁, ω₂). */
export const TWIN = doublePendulumState.twin_theta1;

/** The masses, lengths and gravity: what the equations of motion and the energy read. */
export interface Physics {
  readonly m1: number;
  readonly m2: number;
  readonly l1: number;
  readonly l2: number;
  readonly g: number;
}

/**
 * Writes the time derivative of the pendulum block at `offset` (θ₁, θ₂, ω₁, ω₂) into the same
 * offsets of dydt, from (2.26) solved by Cramer's rule. Allocates nothing.
 */
export function pendulumDerivative(p: Physics, y: Float64Array, dydt: Float64Array, offset: number): void {
  const { m1, m2, l1, l2, g } = p;
  const theta1 = y[offset + THETA1]!;
  const theta2 = y[offset + THETA2]!;
  const omega1 = y[offset + OMEGA1]!;
  const omega2 = y[offset + OMEGA2]!;
  const s = sin(theta1 - theta2);
  const c = cos(theta1 - theta2);
  // A x = b with A = [[(m₁+m₂)l₁, m₂l₂c], [m₂l₁c, m₂l₂]]: divided by m₂, det = l₁l₂(m₁/m₂ + 1 − c²).
  const total = (m1 + m2) / m2;
  const b1 = -l2 * omega2 * omega2 * s - total * g * sin(theta1);
  const b2 = l1 * omega1 * omega1 * s - g * sin(theta2);
  // m₁/m₂ + s² rather than total − c²: no cancellation when m₁ ≪ m₂ and the rods are in line.
  const det = l1 * l2 * (m1 / m2 + s * s);
  dydt[offset + THETA1] = omega1;
  dydt[offset + THETA2] = omega2;
  dydt[offset + OMEGA1] = (b1 * l2 - l2 * c * b2) / det;
  dydt[offset + OMEGA2] = (total * l1 * b2 - l1 * c * b1) / det;
}

/**
 * The total energy (J) of the pendulum block at `offset`, zero hanging at rest: kinetic
 * ½(m₁+m₂)l₁²ω₁² + ½m₂l₂²ω₂² + m₂l₁l₂ω₁ω₂cos Δ, potential (m₁+m₂)g l₁(1 − cos θ₁) + m₂g l₂(1 − cos θ₂),
 * with 1 − cos θ written 2 sin²(θ/2) so that small swings keep their digits.
 */
export function pendulumEnergy(p: Physics, y: ArrayLike<number>, offset: number): number {
  const { m1, m2, l1, l2, g } = p;
  const theta1 = y[offset + THETA1]!;
  const theta2 = y[offset + THETA2]!;
  const omega1 = y[offset + OMEGA1]!;
  const omega2 = y[offset + OMEGA2]!;
  const kinetic =
    0.5 * (m1 + m2) * l1 * l1 * omega1 * omega1 +
    0.5 * m2 * l2 * l2 * omega2 * omega2 +
    m2 * l1 * l2 * omega1 * omega2 * cos(theta1 - theta2);
  const half1 = sin(0.5 * theta1);
  const half2 = sin(0.5 * theta2);
  return kinetic + 2 * g * ((m1 + m2) * l1 * half1 * half1 + m2 * l2 * half2 * half2);
}

/**
 * The Euclidean distance between the pendulum and its twin in (θ₁, θ₂, ω₁, ω₂), the angle
 * differences taken round the circle (wrapped into (−π, π]): once the twins have parted, one
 * turning over more often than the other does not make them ever farther apart, so sep saturates
 * at the size of the motion instead of growing with the count of turns.
 */
export function twinSeparation(y: ArrayLike<number>): number {
  let sum = 0;
  for (let i = 0; i < TWIN; i++) {
    const difference = y[TWIN + i]! - y[i]!;
    const distance = i === THETA1 || i === THETA2 ? wrapAngle(difference) : difference;
    sum += distance * distance;
  }
  return Math.sqrt(sum);
}

/** Both pendulums' starts: the model's initial values, the twin `delta` further in θ₂. */
function initialState(p: DoublePendulumParams): Float64Array {
  const y = new Float64Array(STATE.length);
  for (const offset of [0, TWIN]) {
    y[offset + THETA1] = p.theta1;
    y[offset + THETA2] = p.theta2;
    y[offset + OMEGA1] = p.omega1;
    y[offset + OMEGA2] = p.omega2;
  }
  y[TWIN + THETA2] = p.theta2 + p.delta;
  return y;
}

/**
 * The small-oscillation angular frequencies (rad/s, ascending): det(K − ω²M) = 0 with the mass
 * matrix M = [[(m₁+m₂)l₁², m₂l₁l₂], [m₂l₁l₂, m₂l₂²]] and K = diag((m₁+m₂)g l₁, m₂g l₂), i.e.
 * m₁ λ² − (m₁+m₂)(g/l₁ + g/l₂) λ + (m₁+m₂) g²/(l₁l₂) = 0 for λ = ω² (after dividing by m₂l₁²l₂²).
 * For equal masses and lengths λ = (g/l)(2 ∓ √2).
 */
export function normalModes(p: Physics): readonly [number, number] {
  const { m1, m2, l1, l2, g } = p;
  const total = m1 + m2;
  const b = total * (g / l1 + g / l2);
  const c = (total * g * g) / (l1 * l2);
  // Both roots positive; the smaller by c/(larger) to keep its digits when the two are far apart.
  const larger = (b + Math.sqrt(Math.max(0, b * b - 4 * m1 * c))) / (2 * m1);
  const smaller = larger > 0 ? c / (m1 * larger) : 0;
  return [Math.sqrt(smaller), Math.sqrt(larger)];
}

/** The analysis integrates this many characteristic periods at most. */
const HORIZON_PERIODS = 15;
/** ln(sep) is sampled this many times a characteristic period for the fit. */
const SAMPLES_PER_PERIOD = 40;
/** sep has saturated at this fraction of the motion's size (the state's standard deviation). */
const SATURATION_FRACTION = 1e-2;
/** The first quarter of the decades from delta to saturation is the transient, left out of the fit. */
const TRANSIENT_SHARE = 0.25;
/** Fewer decades than this between delta and saturation leave nothing to fit. */
const MIN_DECADES = 1;
/**
 * The analysis' integration ends after this many steps whatever its horizon: a tiny g makes the
 * slow period long while a spin makes the steps short (about 400 steps reach saturation for the
 * defaults, 1000 cover the 39 s of a small swing).
 */
const MAX_ANALYSIS_STEPS = 10000;
/** Seconds as the notes print them: three significant digits. */
const formatTime = (t: number) => Number(t.toPrecision(3)).toString();
/** The analysis' own integration: the model's method, a decade looser (see README, Numerics). */
const ANALYSIS_TOLERANCE = { rtol: 1e-10, atol: 1e-12, fixedStep: 0 } as const;

/**
 * What the twins' separation did in the analysis' own run: `exponential` when it grew from delta
 * to saturation, `none` when it did not within the horizon (regular motion: tori separate at most
 * polynomially), `no-twin` when delta = 0 or nothing moves.
 */
export type Growth = 'exponential' | 'none' | 'no-twin';

export interface LyapunovFit {
  readonly growth: Growth;
  /** Least-squares slope of ln(sep) against t over the window (1/s); absent without a twin. */
  readonly lyapunov?: number;
  /** The window [t_start, t_end] (s; t_end is also how far the analysis integrated) and the fitted line ln(sep) = intercept + lyapunov·t. */
  readonly t_start?: number;
  readonly t_end?: number;
  readonly intercept?: number;
  /** The separation taken as saturated, 1e-2 of the motion's size. */
  readonly saturation?: number;
  /** Why the window is what it is, in a sentence for the page. */
  readonly note: string;
}

/**
 * The characteristic period (s): of the slow normal mode, or of the initial spin when that is
 * faster (a rotor kicked under weak gravity turns many times in one slow period).
 */
function characteristicPeriod(p: DoublePendulumParams): number {
  const [slow] = normalModes(p);
  const rate = Math.max(slow, Math.abs(p.omega1), Math.abs(p.omega2));
  return rate > 0 ? (2 * Math.PI) / rate : Number.POSITIVE_INFINITY;
}

/**
 * Least squares of values[i] against the sample index i over [from, to): slope per sample and the
 * intercept at i = 0. Indices, not times: sums of squared times of 1e307 s (a spin of 1e-307 rad/s
 * paces the run) would overflow.
 */
function lineFit(values: Float64Array, from: number, to: number): [number, number] {
  const n = to - from;
  const meanIndex = (from + to - 1) / 2;
  let meanValue = 0;
  for (let i = from; i < to; i++) meanValue += values[i]!;
  meanValue /= n;
  let sii = 0;
  let siv = 0;
  for (let i = from; i < to; i++) {
    sii += (i - meanIndex) * (i - meanIndex);
    siv += (i - meanIndex) * (values[i]! - meanValue);
  }
  const slope = sii > 0 ? siv / sii : 0;
  return [slope, meanValue - slope * meanIndex];
}

/**
 * The largest Lyapunov exponent as a student would fit it: integrate the twins, sample ln(sep)
 * uniformly, and fit a line over the stretch where sep grows from a quarter of the decades above
 * delta (the transient, in which the initial offset turns into the stretching direction, is over)
 * to 1e-2 of the motion's size (beyond which sep saturates and ln(sep) bends over). The run stops
 * at saturation, after HORIZON_PERIODS slow periods or after MAX_ANALYSIS_STEPS steps, whichever comes first.
 */
export function lyapunovFit(p: DoublePendulumParams): LyapunovFit {
  const period = characteristicPeriod(p);
  if (p.delta === 0) return { growth: 'no-twin', note: 'δ = 0: the twin starts on the pendulum and stays there.' };
  const y0 = initialState(p);
  if (y0[TWIN + THETA2] === y0[THETA2])
    return {
      growth: 'no-twin',
      note: `δ = ${p.delta} is below the resolution of θ₂ = ${p.theta2}: the twin starts on the pendulum.`,
    };
  // 15 periods must be a time a double can hold: a spin of 1e-308 rad/s without gravity is no motion.
  if (!Number.isFinite(HORIZON_PERIODS * period))
    return { growth: 'no-twin', note: 'Without gravity and without initial spin nothing moves.' };
  const count = HORIZON_PERIODS * SAMPLES_PER_PERIOD + 1;
  const every = period / SAMPLES_PER_PERIOD;
  const times = new Float64Array(count);
  const logSep = new Float64Array(count);
  const stepper = new ExplicitRungeKutta(
    methods.vern9,
    (_t, y, dydt) => {
      pendulumDerivative(p, y, dydt, 0);
      pendulumDerivative(p, y, dydt, TWIN);
    },
    STATE.length,
    ANALYSIS_TOLERANCE,
  );
  stepper.reset(0, y0);
  const sample = new Float64Array(STATE.length);
  // Welford's running mean and variance of the pendulum's state: the motion's size so far.
  const mean = new Float64Array(TWIN);
  const squares = new Float64Array(TWIN);
  const decades = (saturation: number) => log10(saturation / p.delta);
  let saturation = Number.NaN;
  let saturated = false;
  let end = 0;
  let cutShort = false;
  for (let i = 0; i < count; i++) {
    const t = i * every;
    // The stepper may run past the last sample: the dense output covers it.
    // A step that cannot be taken (times near 1e306 s, paced by a spin of 1e-307 rad/s) ends the run
    // where it got to, like the budget: the fit takes the samples it has.
    while (stepper.t < t && !cutShort)
      cutShort = !stepper.step(Number.POSITIVE_INFINITY) || stepper.steps >= MAX_ANALYSIS_STEPS;
    if (stepper.t < t) break;
    if (i === 0) sample.set(y0);
    else stepper.denseAt(t, sample);
    // So is an interpolant that has lost its numbers there.
    if (!sample.every(Number.isFinite)) {
      cutShort = true;
      break;
    }
    times[i] = t;
    // A separation that shrank below the smallest double (a δ of 1e-300) counts as that, not as −∞.
    logSep[i] = log(Math.max(twinSeparation(sample), Number.MIN_VALUE));
    let variance = 0;
    for (let k = 0; k < TWIN; k++) {
      const d = sample[k]! - mean[k]!;
      mean[k] = mean[k]! + d / (i + 1);
      squares[k] = squares[k]! + d * (sample[k]! - mean[k]!);
      variance += squares[k]! / (i + 1);
    }
    saturation = SATURATION_FRACTION * Math.sqrt(variance);
    end = i + 1;
    // Stop at saturation, once a slow period has shown the size of the motion.
    saturated = t >= period && decades(saturation) >= MIN_DECADES && logSep[i]! >= log(saturation);
    if (saturated) break;
  }
  const tooClose = !(decades(saturation) >= MIN_DECADES);
  let start = 0;
  if (saturated) {
    const level = log(p.delta) + TRANSIENT_SHARE * (log(saturation) - log(p.delta));
    while (start < end - 1 && logSep[start]! < level) start++;
  }
  const exponential = saturated && end - start >= 3;
  if (!exponential) start = 0;
  // ln(sep) = intercept + slope·i at t = i·every.
  const [slopePerSample, intercept] = lineFit(logSep, start, end);
  const slope = slopePerSample / every;
  const percent = `${100 * SATURATION_FRACTION} %`;
  const note = exponential
    ? `sep grew exponentially from ${p.delta.toPrecision(2)} to ${saturation.toPrecision(2)} (${percent} of the motion's size); the fit leaves out the first ${100 * TRANSIENT_SHARE} % of those decades as the transient.`
    : saturation === 0
      ? 'The pendulum hangs at rest: only the twin moves, δ away, and their distance cannot grow.'
      : tooClose
        ? `δ = ${p.delta.toPrecision(2)} is within a decade of ${percent} of the motion's size (${saturation.toPrecision(2)}): too close to saturation to see any growth.`
        : `No exponential growth in ${formatTime(times[end - 1]!)} s${cutShort ? ` (the analysis stopped after ${stepper.steps} steps${stepper.failure ? `: ${stepper.failure}` : ''})` : ` (${HORIZON_PERIODS} slow periods)`}: the motion is regular, or too weakly chaotic to show in that time; the slope over the whole run is near zero.`;
  return {
    growth: exponential ? 'exponential' : 'none',
    lyapunov: slope,
    t_start: times[start]!,
    t_end: times[end - 1]!,
    intercept,
    saturation,
    note,
  };
}

export function doublePendulumAnalysis(p: DoublePendulumParams) {
  const [omega_slow, omega_fast] = normalModes(p);
  return {
    /** Small-oscillation angular frequencies (rad/s): in phase (slow) and in opposition (fast). */
    omega_slow,
    omega_fast,
    /** The initial total energy (J), zero hanging at rest. */
    E0: pendulumEnergy(p, initialState(p), 0),
    ...lyapunovFit(p),
  };
}
export type DoublePendulumAnalysis = ReturnType<typeof doublePendulumAnalysis>;

export const doublePendulum: OdeModel<DoublePendulumParams, DoublePendulumAnalysis> = {
  kind: 'ode',
  id: 'double-pendulum',
  title: 'Double pendulum and its twin',
  chapter: '2',
  chapterTitle: 'Structural systems',
  tryThis: 'Drag a bob a little and let go: the twin started δ away parts from it within seconds.',
  summary:
    'Two bobs on rigid rods, and a twin started a billionth of a radian away: the butterfly effect on a log axis, with the fitted Lyapunov exponent.',
  params: doublePendulumParams.specs,
  presets: [
    { name: 'chaotic', label: 'Chaotic (θ₁ = 2, θ₂ = 2.5): the twins part', values: {} },
    {
      name: 'small-swing',
      label: 'Small swing (θ₁ = θ₂ = 0.1): regular, the twins stay together',
      values: { theta1: 0.1, theta2: 0.1 },
    },
    {
      name: 'slow-mode',
      label: 'Slow normal mode (θ₂ = √2 θ₁): in phase',
      values: { theta1: 0.05, theta2: 0.05 * Math.SQRT2 },
    },
    {
      name: 'fast-mode',
      label: 'Fast normal mode (θ₂ = −√2 θ₁): in opposition',
      values: { theta1: 0.05, theta2: -0.05 * Math.SQRT2 },
    },
    { name: 'heavy-lower', label: 'Heavy lower bob (m₂ = 10 m₁)', values: { m2: 10 } },
    { name: 'heavy-upper', label: 'Heavy upper bob (m₁ = 10 m₂)', values: { m1: 10 } },
    { name: 'whip', label: 'Long upper rod, short lower (l₁ = 2, l₂ = 0.5)', values: { l1: 2, l2: 0.5 } },
    {
      name: 'over-the-top',
      label: 'Kicked from rest at the bottom (ω₁ = 10)',
      values: { theta1: 0, theta2: 0, omega1: 10 },
    },
  ],
  stateNames: STATE,
  observableNames: ['E', 'twin_E', 'sep'],
  observableInfo: {
    E: { label: 'energy E', symbol: 'E', unit: 'J' },
    twin_E: { label: 'twin’s energy E′', symbol: 'E′', unit: 'J' },
    // A distance in (θ₁, θ₂, ω₁, ω₂): radians and radians per second taken as plain numbers.
    sep: { label: 'separation of the twins in (θ, ω)', symbol: 'sep', unit: '1' },
  },
  invariants: [{ observable: 'E' }, { observable: 'twin_E' }],
  eventNames: [],
  defaults: { tEnd: 40, every: 0.02 },
  solverDefaults: { method: 'vern9', rtol: 1e-11, atol: 1e-12, dt: 0.001 },
  create(p) {
    const physics: Physics = { m1: p.m1, m2: p.m2, l1: p.l1, l2: p.l2, g: p.g };
    return {
      initialState: () => initialState(p),
      derivative(_t, y, dydt) {
        pendulumDerivative(physics, y, dydt, 0);
        pendulumDerivative(physics, y, dydt, TWIN);
      },
      observe(_t, y, out) {
        out[0] = pendulumEnergy(physics, y, 0);
        out[1] = pendulumEnergy(physics, y, TWIN);
        out[2] = twinSeparation(y);
      },
      events: [],
    };
  },
  analysis: doublePendulumAnalysis,
  script: doublePendulumScript,
};
