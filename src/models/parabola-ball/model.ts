import { type CompanionRun, type OdeModel, type ParamValues, numberParam } from '../../core/model';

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

function energy(g: number, y: Float64Array): number {
  return 0.5 * (y[2]! * y[2]! + y[3]! * y[3]!) + g * y[1]!;
}

function secondIntegral(a: number, g: number, y: Float64Array): number {
  const [x, height, vx, vy] = y as unknown as [number, number, number, number];
  const focus = 1 / (4 * a);
  const angular = x * vy - (height - focus) * vx;
  return vx * angular + 0.5 * g * x * x;
}

/** v ← v − (1 + e)(v·n) n at a point of the floor with abscissa x. Returns the incoming v·n. */
export function reflect(a: number, e: number, x: number, velocity: Float64Array, vxIndex: number): number {
  const nx = -2 * a * x;
  const length = Math.hypot(nx, 1);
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

class NaiveBall implements CompanionRun {
  private steps = 0;
  private readonly state: Float64Array;
  constructor(private readonly a: number, private readonly g: number, private readonly e: number, initial: Float64Array) {
    this.state = initial;
  }
  advanceTo(time: number): void {
    const s = this.state;
    const dt = NAIVE_STEP;
    while ((this.steps + 1) * dt <= time + 1e-12) {
      s[0] = s[0]! + s[2]! * dt;
      s[1] = s[1]! + s[3]! * dt - 0.5 * this.g * dt * dt;
      s[3] = s[3]! - this.g * dt;
      const floor = this.a * s[0]! * s[0]!;
      if (s[1]! < floor) {
        if (s[2]! * (-2 * this.a * s[0]!) + s[3]! < 0) reflect(this.a, this.e, s[0]!, s, 2);
        s[1] = floor;
      }
      this.steps++;
    }
  }
  values(out: Float64Array): void {
    out[0] = this.state[0]!;
    out[1] = this.state[1]!;
    out[2] = energy(this.g, this.state);
    out[3] = secondIntegral(this.a, this.g, this.state);
  }
}

function initialState(p: ParamValues): Float64Array {
  return Float64Array.of(numberParam(p, 'x0'), numberParam(p, 'y0'), numberParam(p, 'vx0'), numberParam(p, 'vy0'));
}

export const parabolaBall: OdeModel = {
  kind: 'ode',
  id: 'parabola-ball',
  title: 'Elastic ball on a parabola',
  chapter: 'A',
  chapterTitle: 'The Art of Computer Simulation',
  summary: 'A ball dropped onto a parabola-shaped floor: impacts located exactly, against the naive step-and-reflect method.',
  params: [
    { name: 'a', label: 'Floor curvature a', unit: '1/m', kind: 'number', min: 0.1, max: 5, default: 1, group: 'physical' },
    { name: 'g', label: 'Gravity g', unit: 'm/s²', kind: 'number', min: 0, max: 20, default: 9.81, group: 'physical' },
    { name: 'e', label: 'Restitution e', unit: '', kind: 'number', min: 0, max: 1, default: 1, group: 'physical' },
    { name: 'x0', label: 'x₀', unit: 'm', kind: 'number', min: -2, max: 2, default: 0.3, group: 'initial' },
    { name: 'y0', label: 'y₀', unit: 'm', kind: 'number', min: 0, max: 5, default: 1.5, group: 'initial' },
    { name: 'vx0', label: 'vx₀', unit: 'm/s', kind: 'number', min: -5, max: 5, default: 0, group: 'initial' },
    { name: 'vy0', label: 'vy₀', unit: 'm/s', kind: 'number', min: -5, max: 5, default: 0, group: 'initial' },
  ],
  presets: [
    { name: 'default', label: 'Drop off-centre', values: {} },
    { name: 'vertical', label: 'Drop on the axis (1-D bouncing)', values: { x0: 0, y0: 1.5 } },
    { name: 'throw', label: 'Sideways throw', values: { x0: -1, y0: 2, vx0: 2, vy0: 1 } },
    { name: 'lossy', label: 'Lossy floor (e = 0.8)', values: { e: 0.8 } },
  ],
  stateNames: ['x', 'y', 'vx', 'vy'],
  observableNames: ['E', 'K'],
  invariants: [
    { observable: 'E', conservedWhen: (p) => p.e === 1 },
    { observable: 'K', conservedWhen: (p) => p.e === 1 },
  ],
  eventNames: ['bounce'],
  defaults: { tEnd: 20, every: 0.01 },
  solverDefaults: { method: 'dopri5', rtol: 1e-9, atol: 1e-12, dt: 0.001 },
  checkParams(p) {
    const a = numberParam(p, 'a');
    const x0 = numberParam(p, 'x0');
    const y0 = numberParam(p, 'y0');
    const floor = a * x0 * x0;
    return y0 > floor
      ? null
      : `y0=${y0} is not above the floor at x0=${x0}: with a=${a} the floor there is at a·x0² = ${floor.toPrecision(4)} m, so y0 must be larger`;
  },
  create(p) {
    const a = numberParam(p, 'a');
    const g = numberParam(p, 'g');
    const e = numberParam(p, 'e');
    return {
      initialState: () => initialState(p),
      derivative(_t, y, dydt) {
        dydt[0] = y[2]!;
        dydt[1] = y[3]!;
        dydt[2] = 0;
        dydt[3] = -g;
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
          value: (_t, y) => y[1]! - a * y[0]! * y[0]!,
          values(_t, y, out) {
            out.set(y);
          },
          apply(t, y) {
            const incoming = reflect(a, e, y[0]!, y, 2);
            const speed = Math.hypot(y[2]!, y[3]!);
            // An outgoing normal speed at round-off level means the ball now slides along the floor.
            return e * Math.abs(incoming) <= 1e-9 * Math.max(1, speed)
              ? `the ball stays on the floor at t = ${t.toFixed(6)} s (e = ${e}): this model covers flight and impacts, not sliding`
              : null;
          },
        },
      ],
    };
  },
  analysis(p) {
    const a = numberParam(p, 'a');
    const g = numberParam(p, 'g');
    const y0 = initialState(p);
    return { focusHeight: 1 / (4 * a), E0: energy(g, y0), K0: secondIntegral(a, g, y0) };
  },
  companions: [
    {
      name: 'naive',
      title: 'Naive method: fixed step, detect penetration, reflect',
      columns: ['naive_x', 'naive_y', 'naive_E', 'naive_K'],
      create: (p) => new NaiveBall(numberParam(p, 'a'), numberParam(p, 'g'), numberParam(p, 'e'), initialState(p)),
    },
  ],
};
