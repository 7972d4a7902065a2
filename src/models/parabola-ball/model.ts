import type { CompanionRun, OdeModel } from '../../core/model';
import { type ParamsOf, defineParams, num } from '../../core/paramBuilders';
import { stateLayout } from '../../core/stateLayout';
import { ballScript } from './script';
import { hypot } from '../../core/libm';

/**
 * A point ball under gravity above the floor y = a x², reflected at each impact.
 *
 * Flight is ballistic (ẍ = 0, ÿ = −g). The impact is the downward zero of y − a x², located on the
 * solver's dense output; at impact, with the unit normal n = (−2ax, 1)/√(1 + 4a²x²), the velocity
 * becomes v − (1 + e)(v·n) n. Besides the energy E = ½|v|² + g y, the gravitational billiard in a
 * parabola has a second integral K = vx·L + ½ g x², L = x vy − (y − f) vx, with f = 1/(4a) the
 * focus height: K changes at an impact unless the normal is taken at the true impact point, which
 * makes it a sharp test of event location.
 */

export const ballParams = defineParams({
  a: num({ label: 'Floor curvature a', unit: '1/m', min: 0.1, max: 5, default: 1, group: 'physical' }),
  g: num({ label: 'Gravity g', unit: 'm/s²', min: 0, max: 20, default: 9.81, group: 'physical' }),
  e: num({ label: 'Restitution e', min: 0, max: 1, default: 1, group: 'physical' }),
  x0: num({ label: 'x₀', unit: 'm', min: -2, max: 2, default: 0.3, group: 'initial' }),
  y0: num({ label: 'y₀', unit: 'm', min: 0, max: 5, default: 1.5, group: 'initial' }),
  vx0: num({ label: 'vx₀', unit: 'm/s', min: -5, max: 5, default: 0, group: 'initial' }),
  vy0: num({ label: 'vy₀', unit: 'm/s', min: -5, max: 5, default: 0, group: 'initial' }),
});
export type BallParams = ParamsOf<typeof ballParams>;

const STATE = ['x', 'y', 'vx', 'vy'] as const;
export const ballState = stateLayout(STATE);
const { x: X, y: Y, vx: VX, vy: VY } = ballState;

function energy(g: number, y: Float64Array): number {
  return 0.5 * (y[VX]! * y[VX]! + y[VY]! * y[VY]!) + g * y[Y]!;
}

function secondIntegral(a: number, g: number, y: Float64Array): number {
  const x = y[X]!;
  const height = y[Y]!;
  const vx = y[VX]!;
  const vy = y[VY]!;
  const focus = 1 / (4 * a);
  const angular = x * vy - (height - focus) * vx;
  return vx * angular + 0.5 * g * x * x;
}

/** v ← v − (1 + e)(v·n) n at a point of the floor with abscissa x. Returns the incoming v·n. */
export function reflect(a: number, e: number, x: number, velocity: Float64Array, vxIndex: number): number {
  const nx = -2 * a * x;
  const length = hypot(nx, 1);
  const ux = nx / length;
  const uy = 1 / length;
  const normalSpeed = velocity[vxIndex]! * ux + velocity[vxIndex + 1]! * uy;
  velocity[vxIndex] = velocity[vxIndex]! - (1 + e) * normalSpeed * ux;
  velocity[vxIndex + 1] = velocity[vxIndex + 1]! - (1 + e) * normalSpeed * uy;
  return normalSpeed;
}

/**
 * The slides' method, as a game loop writes it: fixed steps, and when a step ends below the floor,
 * reflect the velocity there and put the ball back on the floor. The flight update is exact for
 * uniform gravity, so every error this ball shows comes from handling the collision a step late:
 * the lesson that collision detection is the key.
 */
export const NAIVE_STEP = 0.005;

const NAIVE_COLUMNS = ['naive_x', 'naive_y', 'naive_E', 'naive_K'] as const;
/** Where the naive ball's values sit in the companion's row. */
export const naiveColumns = stateLayout(NAIVE_COLUMNS);

class NaiveBall implements CompanionRun {
  private steps = 0;
  private readonly state: Float64Array;
  constructor(
    private readonly a: number,
    private readonly g: number,
    private readonly e: number,
    initial: Float64Array,
  ) {
    this.state = initial;
  }
  advanceTo(time: number): void {
    const s = this.state;
    const dt = NAIVE_STEP;
    while ((this.steps + 1) * dt <= time + 1e-12) {
      s[X] = s[X]! + s[VX]! * dt;
      s[Y] = s[Y]! + s[VY]! * dt - 0.5 * this.g * dt * dt;
      s[VY] = s[VY]! - this.g * dt;
      const floor = this.a * s[X] * s[X];
      if (s[Y] < floor) {
        if (s[VX]! * (-2 * this.a * s[X]) + s[VY] < 0) reflect(this.a, this.e, s[X], s, VX);
        s[Y] = floor;
      }
      this.steps++;
    }
  }
  values(out: Float64Array): void {
    out[naiveColumns.naive_x] = this.state[X]!;
    out[naiveColumns.naive_y] = this.state[Y]!;
    out[naiveColumns.naive_E] = energy(this.g, this.state);
    out[naiveColumns.naive_K] = secondIntegral(this.a, this.g, this.state);
  }
}

function initialState(p: BallParams): Float64Array {
  const y = new Float64Array(STATE.length);
  y[X] = p.x0;
  y[Y] = p.y0;
  y[VX] = p.vx0;
  y[VY] = p.vy0;
  return y;
}

/** The highest the ball can rise, E/g, or null without gravity. */
export function ceilingHeight(p: BallParams): number | null {
  return p.g > 0 ? energy(p.g, initialState(p)) / p.g : null;
}

export function ballAnalysis(p: BallParams) {
  const y0 = initialState(p);
  return { focusHeight: 1 / (4 * p.a), E0: energy(p.g, y0), K0: secondIntegral(p.a, p.g, y0) };
}
export type BallAnalysis = ReturnType<typeof ballAnalysis>;

export const parabolaBall: OdeModel<BallParams, BallAnalysis> = {
  kind: 'ode',
  id: 'parabola-ball',
  title: 'Elastic ball on a parabola',
  chapter: 'A',
  chapterTitle: 'The Art of Computer Simulation',
  tryThis: "Try the “Lossy floor” preset, then set e back to 1 and watch the naive method's energy climb.",
  summary:
    'A ball dropped onto a parabola-shaped floor: impacts located exactly, against the naive step-and-reflect method.',
  params: ballParams.specs,
  presets: [
    { name: 'default', label: 'Drop off-centre', values: {} },
    { name: 'vertical', label: 'Drop on the axis (1-D bouncing)', values: { x0: 0, y0: 1.5 } },
    { name: 'throw', label: 'Sideways throw', values: { x0: -1, y0: 2, vx0: 2, vy0: 1 } },
    { name: 'lossy', label: 'Lossy floor (e = 0.8)', values: { e: 0.8 } },
  ],
  stateNames: STATE,
  observableNames: ['E', 'K'],
  observableInfo: {
    E: { label: 'energy per unit mass E', symbol: 'E', unit: 'J/kg' },
    K: { label: 'second integral K', symbol: 'K', unit: 'm³/s²' },
  },
  invariants: [
    { observable: 'E', conservedWhen: (p) => p.e === 1 },
    { observable: 'K', conservedWhen: (p) => p.e === 1 },
  ],
  eventNames: ['bounce'],
  defaults: { tEnd: 20, every: 0.01 },
  solverDefaults: { method: 'dopri5', rtol: 1e-9, atol: 1e-12, dt: 0.001 },
  checkParams(p) {
    const { a, x0, y0 } = p;
    const floor = a * x0 * x0;
    return y0 > floor
      ? null
      : `y0=${y0} is not above the floor at x0=${x0}: with a=${a} the floor there is at a·x0² = ${floor.toPrecision(4)} m, so y0 must be larger`;
  },
  create(p) {
    const { a, g, e } = p;
    return {
      initialState: () => initialState(p),
      derivative(_t, y, dydt) {
        dydt[X] = y[VX]!;
        dydt[Y] = y[VY]!;
        dydt[VX] = 0;
        dydt[VY] = -g;
      },
      observe(_t, y, out) {
        out[0] = energy(g, y);
        out[1] = secondIntegral(a, g, y);
      },
      // The flight is a polynomial that the solver integrates exactly, so its error estimate is
      // zero and the step would grow without bound; a cap keeps the root finding well conditioned.
      maxStep: 0.05,
      events: [
        {
          name: 'bounce',
          direction: -1,
          action: 'jump',
          valueNames: ['x', 'y', 'vx', 'vy'],
          value: (_t, y) => y[Y]! - a * y[X]! * y[X]!,
          values(_t, y, out) {
            out.set(y);
          },
          apply(t, y) {
            const incoming = reflect(a, e, y[X]!, y, VX);
            const speed = hypot(y[VX]!, y[VY]!);
            // An outgoing normal speed at round-off level means the ball now slides along the floor.
            return e * Math.abs(incoming) <= 1e-9 * Math.max(1, speed)
              ? `the ball stays on the floor at t = ${t.toFixed(6)} s (e = ${e}): this model covers flight and impacts, not sliding`
              : null;
          },
        },
      ],
    };
  },
  analysis: ballAnalysis,
  companions: [
    {
      name: 'naive',
      title: 'Naive method: fixed step, detect penetration, reflect',
      columns: NAIVE_COLUMNS,
      create: (p) => new NaiveBall(p.a, p.g, p.e, initialState(p)),
    },
  ],
  script: ballScript,
};
