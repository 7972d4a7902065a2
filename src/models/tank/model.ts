import { log } from '../../core/libm';
import type { OdeModel } from '../../core/model';
import { type ParamsOf, choice, defineParams, num } from '../../core/paramBuilders';
import { stateLayout } from '../../core/stateLayout';
import { tankScript } from './script';

/**
 * The mass balance of a control volume: an open cylindrical tank of diameter D and height H,
 * filled through inlet 1 and drained through outlets 2 and 3,
 *   A dh/dt = Q_in − Q_out,   A = πD²/4,  Q_i = a_i v_i,  a_i = π d_i²/4.
 * The outlet speeds are prescribed (pumps), or outlet 3 runs by gravity at Torricelli's speed
 * Cd √(2 g h) (Bernoulli from the free surface to the jet, with a discharge coefficient).
 * The level cannot leave [0, H]: at h = 0 the tank is empty and the outlets take only what comes
 * in; at h = H it overflows and the surplus spills over the rim. Both are modes entered at
 * located events (`empty`, `overflow`). With the inflow and the outflows fixed, neither mode is
 * ever left: a level that reached 0 with more going out than in stays there.
 */

/** Gravity (m/s²). */
export const G = 9.81;

export const tankParams = defineParams(
  {
    D: num({ label: 'Tank diameter D', unit: 'm', min: 0.1, max: 10, default: 2, group: 'physical' }),
    H: num({ label: 'Tank height H', unit: 'm', min: 0.1, max: 20, default: 5, group: 'physical' }),
    d1: num({ label: 'Inlet diameter d₁', unit: 'm', min: 0, max: 1, default: 0.1, group: 'physical' }),
    v1: num({ label: 'Inlet speed v₁', unit: 'm/s', min: 0, max: 50, default: 10, group: 'physical' }),
    d2: num({ label: 'Outlet 2 diameter d₂', unit: 'm', min: 0, max: 1, default: 0.05, group: 'physical' }),
    v2: num({ label: 'Outlet 2 speed v₂', unit: 'm/s', min: 0, max: 50, default: 4, group: 'physical' }),
    d3: num({ label: 'Outlet 3 diameter d₃', unit: 'm', min: 0, max: 1, default: 0.12, group: 'physical' }),
    outflow: choice(['prescribed', 'torricelli'] as const, {
      label: 'Outlet 3 flow',
      default: 'prescribed',
      group: 'physical',
    }),
    v3: num({ label: 'Outlet 3 speed v₃', unit: 'm/s', min: 0, max: 50, default: 7, group: 'physical' }),
    Cd: num({ label: 'Discharge coefficient Cd', unit: '', min: 0.1, max: 1, default: 0.6, group: 'physical' }),
    h0: num({ label: 'Initial level h₀', unit: 'm', min: 0, max: 20, default: 1, group: 'initial' }),
  },
  {
    v3: (p) => p.outflow === 'prescribed',
    Cd: (p) => p.outflow === 'torricelli',
  },
);
export type TankParams = ParamsOf<typeof tankParams>;

const STATE = ['h'] as const;
export const tankState = stateLayout(STATE);

/** The two modes, each 0 or 1: the tank is empty, the tank is full (spilling). */
export const EMPTY = 0;
export const FULL = 1;

const area = (d: number) => (Math.PI * d * d) / 4;

/** The tank's flows as functions of the level. */
export function tankFlows(p: TankParams) {
  const A = area(p.D);
  const inflow = area(p.d1) * p.v1;
  const pumped = area(p.d2) * p.v2 + (p.outflow === 'prescribed' ? area(p.d3) * p.v3 : 0);
  /** Torricelli's coefficient c in Q₃ = c √h (m^{5/2}/s); 0 when outlet 3 is pumped. */
  const gravity = p.outflow === 'torricelli' ? area(p.d3) * p.Cd * Math.sqrt(2 * G) : 0;
  return {
    A,
    inflow,
    /** What the outlets would take at level h (m³/s). √|h|: the level's continuation below 0 stays smooth, for the event. */
    demand: (h: number) => pumped + gravity * Math.sqrt(Math.abs(h)),
    pumped,
    gravity,
  };
}

/**
 * The time to reach the bound the level is heading for, from A dh/dt = q − c√h with q = Q_in − (pumped):
 * linear when c = 0; with Torricelli's outlet, ∫ A dh/(q − c√h), in s = √h,
 *   t = (2A/c) [ (q/c) ln((q − c s₀)/(q − c s)) − (s − s₀) ]  from s₀ = √h₀ to s.
 * Infinity when the level never gets there (it settles at Torricelli's equilibrium h* = (q/c)² first).
 */
export function timeToLevel(p: TankParams, target: number): number {
  const { A, inflow, pumped, gravity: c } = tankFlows(p);
  const q = inflow - pumped;
  const h0 = p.h0;
  if (target === h0) return 0;
  if (c === 0) {
    const rate = q / A;
    const t = (target - h0) / rate;
    return t > 0 && Number.isFinite(t) ? t : Number.POSITIVE_INFINITY;
  }
  const s0 = Math.sqrt(h0);
  const s = Math.sqrt(target);
  if (q === 0) return target < h0 ? ((2 * A) / c) * (s0 - s) : Number.POSITIVE_INFINITY;
  const equilibrium = q > 0 ? (q / c) * (q / c) : -1;
  // The level moves towards h* (or towards 0 when q < 0) and never passes it.
  const reachable = target < h0 ? target > equilibrium : q > 0 && target < equilibrium;
  if (!reachable) return Number.POSITIVE_INFINITY;
  return ((2 * A) / c) * ((q / c) * log((q - c * s0) / (q - c * s)) - (s - s0));
}

/** `{ [name]: value }` when value is finite, else nothing: JSON has no Infinity. */
const whenFinite = <K extends string>(name: K, value: number): Partial<Record<K, number>> =>
  Number.isFinite(value) ? ({ [name]: value } as Record<K, number>) : {};

/** Figures from the parameters alone, as the reader's worked example gives them. */
export function tankAnalysis(p: TankParams) {
  const { A, inflow, demand, gravity, pumped } = tankFlows(p);
  const q = inflow - pumped;
  return {
    /** Cross-section A = πD²/4 (m²). */
    A,
    /** The flows at the start (m³/s). */
    Q_in: inflow,
    Q_out: demand(p.h0),
    /** dh/dt at the start (m/s): the reader's −2.7 mm/s for the defaults. */
    dhdt0: (inflow - demand(p.h0)) / A,
    /** When the tank empties or overflows (s), when it does (closed forms; absent when never). */
    ...whenFinite('t_empty', timeToLevel(p, 0)),
    ...whenFinite('t_overflow', timeToLevel(p, p.H)),
    /** Where Torricelli's outlet balances the rest (m), when it can (q > 0). */
    ...(gravity > 0 && q > 0 ? { h_equilibrium: (q / gravity) * (q / gravity) } : {}),
  };
}
export type TankAnalysis = ReturnType<typeof tankAnalysis>;

/** The modes a run starts in: at a bound the flows push against, it starts there. */
function initialModes(p: TankParams): { empty: number; full: number } {
  const { inflow, demand } = tankFlows(p);
  const net = inflow - demand(p.h0);
  return { empty: p.h0 <= 0 && net <= 0 ? 1 : 0, full: p.h0 >= p.H && net >= 0 ? 1 : 0 };
}

export const tank: OdeModel<TankParams, TankAnalysis> = {
  kind: 'ode',
  id: 'tank',
  title: 'Tank: mass balance of a control volume',
  chapter: '4',
  chapterTitle: 'Control volumes and molecular dynamics',
  tryThis: 'Switch outlet 3 to Torricelli: the jet slows as the level falls, and the tank drains ever more slowly.',
  summary:
    'An open tank filled and drained through pipes: A dh/dt = Q_in − Q_out, with Torricelli’s outlet, and the level held between empty and the rim by located events.',
  params: tankParams.specs,
  presets: [
    { name: 'reader', label: 'The reader’s example (dh/dt = −2.7 mm/s)', values: {} },
    {
      name: 'torricelli-drain',
      label: 'Draining by gravity alone (Torricelli)',
      values: { outflow: 'torricelli', d1: 0, d2: 0, h0: 4 },
    },
    {
      name: 'torricelli-balance',
      label: 'Inflow against Torricelli: a level that settles',
      values: { outflow: 'torricelli', d1: 0.07, d2: 0, h0: 0.2 },
    },
    { name: 'overflow', label: 'Filling to the rim, then spilling', values: { d3: 0.05, h0: 4 } },
  ],
  stateNames: STATE,
  observableNames: ['dhdt', 'V', 'Q_in', 'Q_out', 'Q_spill', 'v_jet'],
  observableInfo: {
    dhdt: { label: 'rate of rise dh/dt', symbol: 'dh/dt', unit: 'm/s' },
    V: { label: 'volume of water V = A h', symbol: 'V', unit: 'm³' },
    Q_in: { label: 'inflow Q_in', symbol: 'Q_in', unit: 'm³/s' },
    Q_out: { label: 'outflow through the outlets Q_out', symbol: 'Q_out', unit: 'm³/s' },
    Q_spill: { label: 'spill over the rim Q_spill', symbol: 'Q_spill', unit: 'm³/s' },
    v_jet: { label: 'outlet 3 jet speed v₃', symbol: 'v₃', unit: 'm/s' },
  },
  invariants: [],
  eventNames: ['empty', 'overflow'],
  defaults: { tEnd: 600, every: 1, speed: 20 },
  // Torricelli's level meets 0 tangentially (h ~ (T − t)²): the empty time is known to about √atol, so atol is small.
  solverDefaults: { method: 'dop853', rtol: 1e-12, atol: 1e-15, dt: 0.1 },
  checkParams(p) {
    return p.h0 <= p.H
      ? null
      : `h0=${p.h0} m is above the tank height H=${p.H} m: the tank cannot hold it; h0 must be at most H`;
  },
  create(p) {
    const { A, inflow, demand, gravity } = tankFlows(p);
    const { H } = p;
    const start = initialModes(p);
    const between = (modes: Int32Array) => modes[EMPTY] === 0 && modes[FULL] === 0;
    /** What the outlets take: when empty, only what comes in. */
    const taken = (h: number, modes: Int32Array) => (modes[EMPTY] === 1 ? Math.min(inflow, demand(0)) : demand(h));
    return {
      initialState: () => Float64Array.of(p.h0),
      modes: [
        { name: 'empty', initial: start.empty },
        { name: 'full', initial: start.full },
      ],
      derivative(_t, y, dydt, modes) {
        dydt[0] = between(modes!) ? (inflow - demand(y[0]!)) / A : 0;
      },
      observe(_t, y, out, modes) {
        const h = y[0]!;
        const outflow = taken(h, modes!);
        out[0] = between(modes!) ? (inflow - outflow) / A : 0;
        out[1] = A * h;
        out[2] = inflow;
        out[3] = outflow;
        out[4] = modes![FULL] === 1 ? Math.max(0, inflow - outflow) : 0;
        out[5] = gravity > 0 ? p.Cd * Math.sqrt(2 * G * Math.max(0, h)) : p.v3;
      },
      events: [
        {
          name: 'empty',
          direction: -1,
          action: 'jump',
          valueNames: ['t', 'Q_in'],
          value: (_t, y, modes) => (between(modes) ? y[0]! : 1),
          apply(_t, y, modes) {
            y[0] = 0;
            modes[EMPTY] = 1;
            return null;
          },
          values(t, _y, out) {
            out[0] = t;
            out[1] = inflow;
          },
        },
        {
          name: 'overflow',
          direction: 1,
          action: 'jump',
          valueNames: ['t', 'Q_spill'],
          value: (_t, y, modes) => (between(modes) ? y[0]! - H : -1),
          apply(_t, y, modes) {
            y[0] = H;
            modes[FULL] = 1;
            return null;
          },
          values(t, _y, out) {
            out[0] = t;
            out[1] = Math.max(0, inflow - demand(H));
          },
        },
      ],
      // A level at a bound or in a straight line: the error estimate is zero there, and the
      // step would grow without bound; this keeps the samples and h(t) meaningful.
      maxStep: 5,
    };
  },
  analysis: tankAnalysis,
  script: tankScript,
};
