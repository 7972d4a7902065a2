import type { Modes, OdeModel, TimeEvent } from '../../core/model';
import { type ParamsOf, choice, defineParams, int, num } from '../../core/paramBuilders';
import { stateBlocks } from '../../core/stateLayout';
import { type EqualArea, equalArea } from './equalArea';
import { lineEnergy, linePower, networkOf, operatingPoint } from './network';
import { gridScript } from './script';

/**
 * Swing equations of synchronous machines: Mi δ̈i + Di δ̇i = Pi − Σj aij sin(δi − δj), state δi and
 * Δωi = δ̇i. A fault multiplies every line by fault_factor from t_fault to t_clear: the fault is
 * a mode, switched by two time events, so the stepper lands on both times, restarts there, and no
 * step straddles a jump in the equations.
 */

/** The one mode: 1 while the fault is on. */
const FAULT = 0;

const FAULT_TIME_SLIDER = { scale: 'log', logFloor: 0.01, group: 'initial' } as const;

const twoMachines = (p: { readonly n: number }) => p.n === 2;
const gridOnly = (p: { readonly n: number }) => p.n !== 2;

export const gridParams = defineParams(
  {
    n: int({ label: 'machines n', min: 2, max: 50, default: 2, group: 'physical' }),
    // Two machines share one line whatever the network; the default must still be valid once n grows
    // (a slider dragged from 2 to 3 would otherwise meet an error on a control it cannot see yet).
    topology: choice(['pair', 'ring', 'star', 'complete'] as const, {
      label: 'network (n > 2)',
      default: 'complete',
      group: 'physical',
    }),
    M1: num({ label: 'inertia M₁ (odd machines)', unit: 's', min: 0.1, max: 20, default: 1, group: 'physical' }),
    M2: num({ label: 'inertia M₂ (even machines)', unit: 's', min: 0.1, max: 20, default: 1, group: 'physical' }),
    D1: num({ label: 'damping D₁', min: 0, max: 5, default: 0.1, group: 'physical' }),
    D2: num({ label: 'damping D₂', min: 0, max: 5, default: 0.1, group: 'physical' }),
    P1: num({ label: 'power P₁ (generators)', unit: 'p.u.', min: -5, max: 5, default: 0.5, group: 'physical' }),
    P2: num({ label: 'power P₂ (loads)', unit: 'p.u.', min: -5, max: 5, default: -0.5, group: 'physical' }),
    a12: num({ label: 'line capacity a₁₂', unit: 'p.u.', min: 0, max: 10, default: 1, group: 'physical' }),
    a: num({ label: 'line capacity a', unit: 'p.u.', min: 0, max: 10, default: 1, group: 'physical' }),
    // Log sliders from 10 ms: the clearing exercise needs hundredths of a second near 1 s, and
    // 10,000 s (a fault that never comes) stays one drag away.
    t_fault: num({ label: 'fault at', unit: 's', min: 0, max: 10000, default: 5, ...FAULT_TIME_SLIDER }),
    t_clear: num({ label: 'cleared at', unit: 's', min: 0, max: 10000, default: 5.2, ...FAULT_TIME_SLIDER }),
    fault_factor: num({ label: 'lines during the fault ×', min: 0, max: 1, default: 0, group: 'initial' }),
  },
  { topology: gridOnly, a12: twoMachines, a: gridOnly },
);
export type GridParams = ParamsOf<typeof gridParams>;

/** The state: the n angles δ, then the n frequency deviations Δω. */
export const gridState = (p: GridParams) => stateBlocks(['delta', 'domega'], p.n);

/** The equal-area figures of a two-machine run (null for more machines, or with no equilibrium). */
export function equalAreaOf(p: GridParams): EqualArea | null {
  if (!twoMachines(p)) return null;
  return equalArea(p.M1, p.M2, p.P1, p.P2, p.a12, p.fault_factor);
}
/** The fault exists when it lasts: t_clear > t_fault. */
const hasFault = (p: GridParams) => p.t_clear > p.t_fault;

export function gridAnalysis(p: GridParams) {
  const start = operatingPoint(networkOf(p));
  const criterion = equalAreaOf(p);
  return { synchronous: start.synchronous, frequency: start.frequency, ...(criterion ? { equalArea: criterion } : {}) };
}
export type GridAnalysis = ReturnType<typeof gridAnalysis>;

export const powerGrid: OdeModel<GridParams, GridAnalysis> = {
  kind: 'ode',
  id: 'power-grid',
  title: 'Power grid: swing equations and transient stability',
  chapter: '3',
  chapterTitle: 'Kuramoto oscillators and power networks',
  tryThis: 'Compare “cleared before the critical time” with “after”: the second slips out of step.',
  summary: 'Synchronous machines swing against each other; a line fault cleared too late makes them slip out of step.',
  params: gridParams.specs,
  presets: [
    {
      name: 'stable-clearing',
      label: 'Undamped, cleared before the critical time (1.29 s)',
      values: { D1: 0, D2: 0, t_fault: 1, t_clear: 2.29 },
    },
    {
      name: 'late-clearing',
      label: 'Undamped, cleared after the critical time (1.34 s)',
      values: { D1: 0, D2: 0, t_fault: 1, t_clear: 2.34 },
    },
    {
      name: 'slipping',
      label: 'P > a₁₂: no equilibrium, the machines slip',
      values: { P1: 1.2, P2: -1.2, t_fault: 10000, t_clear: 10000 },
    },
    {
      name: 'ring',
      label: 'Ring of 10 machines, partial fault',
      values: { n: 10, topology: 'ring', a: 2, fault_factor: 0.3, t_fault: 5, t_clear: 5.5 },
    },
  ],
  stateNames: gridState(gridParams.defaults).names,
  stateNamesFor: (p) => gridState(p).names,
  observableNames: ['delta12', 'E'],
  observableInfo: {
    delta12: { label: 'angle δ₁₂ = δ₁ − δ₂', symbol: 'δ₁₂', unit: 'rad' },
    E: { label: 'energy E (per unit)', symbol: 'E', unit: 'p.u.' },
  },
  invariants: [
    { observable: 'E', conservedWhen: (p) => p.D1 === 0 && p.D2 === 0 && (!hasFault(p) || p.fault_factor === 1) },
  ],
  eventNames: ['fault', 'clear'],
  // The fault is at 5 s: at 2× it comes within 2.5 s of opening, and a swing takes about 3 s to watch.
  defaults: { tEnd: 30, every: 0.02, speed: 2 },
  solverDefaults: { method: 'dop853', rtol: 1e-10, atol: 1e-12, dt: 0.001 },
  checkParams(p) {
    const { n } = p;
    if (n > 2 && p.topology === 'pair')
      return `topology = pair joins exactly two machines, not n = ${n}: choose ring, star or complete`;
    if (p.t_clear < p.t_fault)
      return `t_clear = ${p.t_clear} s comes before t_fault = ${p.t_fault} s: a fault is cleared after it starts`;
    return null;
  },
  warnings(p) {
    return operatingPoint(networkOf(p)).synchronous
      ? []
      : [
          'These powers admit no synchronous state (the lines cannot carry them): the machines start at δ = 0 and slip.',
        ];
  },
  create(p) {
    const network = networkOf(p);
    const { n, inertia, damping, power } = network;
    const start = operatingPoint(network);
    const { t_fault: tFault, t_clear: tClear, fault_factor: faultFactor } = p;
    const { delta: DELTA, domega: DOMEGA } = gridState(p).offset;
    const faulty = tClear > tFault;
    const flow = new Float64Array(n);
    const recordAngles = (_t: number, y: Float64Array, out: Float64Array) => {
      out[0] = y[DELTA]! - y[DELTA + 1]!;
      out[1] = y[DOMEGA]! - y[DOMEGA + 1]!;
    };
    const switching = (name: string, time: number, faultOn: number): TimeEvent => ({
      name,
      time,
      valueNames: ['delta12', 'domega12'],
      values: recordAngles,
      apply(_t, _y, modes) {
        modes[FAULT] = faultOn;
        return null;
      },
    });
    const lineFactor = (modes: Modes) => (modes[FAULT] === 1 ? faultFactor : 1);
    return {
      initialState() {
        const y = new Float64Array(2 * n);
        y.set(start.delta, DELTA);
        y.fill(start.frequency, DOMEGA, DOMEGA + n);
        return y;
      },
      modes: [{ name: 'fault', initial: 0 }],
      timeEvents: faulty ? [switching('fault', tFault, 1), switching('clear', tClear, 0)] : [],
      derivative(_t, y, dydt, modes) {
        linePower(network, y, lineFactor(modes!), flow);
        for (let i = 0; i < n; i++) {
          const deviation = y[DOMEGA + i]!;
          dydt[DELTA + i] = deviation;
          dydt[DOMEGA + i] = (power[i]! - damping[i]! * deviation - flow[i]!) / inertia[i]!;
        }
      },
      observe(_t, y, out, modes) {
        out[0] = y[DELTA]! - y[DELTA + 1]!;
        let energy = lineEnergy(network, y, lineFactor(modes!));
        for (let i = 0; i < n; i++)
          energy += 0.5 * inertia[i]! * y[DOMEGA + i]! * y[DOMEGA + i]! - power[i]! * y[DELTA + i]!;
        out[1] = energy;
      },
      events: [],
    };
  },
  analysis: gridAnalysis,
  script: gridScript,
};
