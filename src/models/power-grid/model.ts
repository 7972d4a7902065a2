import type { CrossingEvent, OdeModel } from '../../core/model';
import { type ParamsOf, choice, defineParams, int, num } from '../../core/paramBuilders';
import { stateBlocks } from '../../core/stateLayout';
import { type EqualArea, equalArea } from './equalArea';
import { lineEnergy, linePower, networkOf, operatingPoint } from './network';

/**
 * Swing equations of synchronous machines: Mi δ̈i + Di δ̇i = Pi − Σj aij sin(δi − δj), state δi and
 * Δωi = δ̇i. A fault multiplies every line by fault_factor from t_fault to t_clear; the engine
 * locates both switching times and restarts the integration there, so no step straddles a jump
 * in the equations.
 */

const twoMachines = (p: { readonly n: number }) => p.n === 2;
const gridOnly = (p: { readonly n: number }) => p.n !== 2;

export const gridParams = defineParams(
  {
    n: int({ label: 'machines n', min: 2, max: 50, default: 2, group: 'physical' }),
    // Two machines share one line whatever the network; the default must still be valid once n grows
    // (a slider dragged from 2 to 3 would otherwise meet an error on a control it cannot see yet).
    topology: choice(['pair', 'ring', 'star', 'complete'] as const, { label: 'network (n > 2)', default: 'complete', group: 'physical' }),
    M1: num({ label: 'inertia M₁ (odd machines)', unit: 's', min: 0.1, max: 20, default: 1, group: 'physical' }),
    M2: num({ label: 'inertia M₂ (even machines)', unit: 's', min: 0.1, max: 20, default: 1, group: 'physical' }),
    D1: num({ label: 'damping D₁', min: 0, max: 5, default: 0.1, group: 'physical' }),
    D2: num({ label: 'damping D₂', min: 0, max: 5, default: 0.1, group: 'physical' }),
    P1: num({ label: 'power P₁ (generators)', unit: 'p.u.', min: -5, max: 5, default: 0.5, group: 'physical' }),
    P2: num({ label: 'power P₂ (loads)', unit: 'p.u.', min: -5, max: 5, default: -0.5, group: 'physical' }),
    a12: num({ label: 'line capacity a₁₂', unit: 'p.u.', min: 0, max: 10, default: 1, group: 'physical' }),
    a: num({ label: 'line capacity a', unit: 'p.u.', min: 0, max: 10, default: 1, group: 'physical' }),
    t_fault: num({ label: 'fault at', unit: 's', min: 0, max: 10000, default: 5, group: 'initial' }),
    t_clear: num({ label: 'cleared at', unit: 's', min: 0, max: 10000, default: 5.2, group: 'initial' }),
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
  summary: 'Synchronous machines swing against each other; a line fault cleared too late makes them slip out of step.',
  params: gridParams.specs,
  presets: [
    { name: 'stable-clearing', label: 'Undamped, cleared before the critical time (1.29 s)', values: { D1: 0, D2: 0, t_fault: 1, t_clear: 2.29 } },
    { name: 'late-clearing', label: 'Undamped, cleared after the critical time (1.34 s)', values: { D1: 0, D2: 0, t_fault: 1, t_clear: 2.34 } },
    { name: 'slipping', label: 'P > a₁₂: no equilibrium, the machines slip', values: { P1: 1.2, P2: -1.2, t_fault: 10000, t_clear: 10000 } },
    { name: 'ring', label: 'Ring of 10 machines, partial fault', values: { n: 10, topology: 'ring', a: 2, fault_factor: 0.3, t_fault: 5, t_clear: 5.5 } },
  ],
  stateNames: gridState(gridParams.defaults).names,
  stateNamesFor: (p) => gridState(p).names,
  observableNames: ['delta12', 'E'],
  invariants: [{ observable: 'E', conservedWhen: (p) => p.D1 === 0 && p.D2 === 0 && (!hasFault(p) || p.fault_factor === 1) }],
  eventNames: ['fault', 'clear'],
  defaults: { tEnd: 30, every: 0.02 },
  solverDefaults: { method: 'dop853', rtol: 1e-10, atol: 1e-12, dt: 0.001 },
  checkParams(p) {
    const { n } = p;
    if (n > 2 && p.topology === 'pair') return `topology = pair joins exactly two machines, not n = ${n}: choose ring, star or complete`;
    if (p.t_clear < p.t_fault) return `t_clear = ${p.t_clear} s comes before t_fault = ${p.t_fault} s: a fault is cleared after it starts`;
    return null;
  },
  warnings(p) {
    return operatingPoint(networkOf(p)).synchronous
      ? []
      : ['These powers admit no synchronous state (the lines cannot carry them): the machines start at δ = 0 and slip.'];
  },
  create(p) {
    const network = networkOf(p);
    const { n, inertia, damping, power } = network;
    const start = operatingPoint(network);
    const { t_fault: tFault, t_clear: tClear, fault_factor: faultFactor } = p;
    const { delta: DELTA, domega: DOMEGA } = gridState(p).offset;
    const faulty = tClear > tFault;
    /** 0 before the fault, 1 during it, 2 after: the closure's only state, switched by the events. */
    let phase = faulty && tFault <= 0 ? 1 : 0;
    const factor = () => (phase === 1 ? faultFactor : 1);
    const flow = new Float64Array(n);
    const recordAngles = (_t: number, y: Float64Array, out: Float64Array) => {
      out[0] = y[DELTA]! - y[DELTA + 1]!;
      out[1] = y[DOMEGA]! - y[DOMEGA + 1]!;
    };
    const switching = (name: string, time: number, from: number): CrossingEvent => ({
      name,
      direction: 1,
      action: 'jump',
      valueNames: ['delta12', 'domega12'],
      // Once switched, the function stays positive: a root located a few ulps early cannot fire twice.
      value: (t) => (phase > from ? 1 : t - time),
      values: recordAngles,
      apply() {
        phase = from + 1;
        return null;
      },
    });
    const events: CrossingEvent[] = [];
    if (faulty && tFault > 0) events.push(switching('fault', tFault, 0));
    if (faulty) events.push(switching('clear', tClear, 1));
    return {
      initialState() {
        phase = faulty && tFault <= 0 ? 1 : 0;
        const y = new Float64Array(2 * n);
        y.set(start.delta, DELTA);
        y.fill(start.frequency, DOMEGA, DOMEGA + n);
        return y;
      },
      derivative(_t, y, dydt) {
        linePower(network, y, factor(), flow);
        for (let i = 0; i < n; i++) {
          const deviation = y[DOMEGA + i]!;
          dydt[DELTA + i] = deviation;
          dydt[DOMEGA + i] = (power[i]! - damping[i]! * deviation - flow[i]!) / inertia[i]!;
        }
      },
      observe(t, y, out) {
        out[0] = y[DELTA]! - y[DELTA + 1]!;
        // By the time asked for, not the phase: samples are reported after the stepper has moved on.
        let energy = lineEnergy(network, y, faulty && t >= tFault && t < tClear ? faultFactor : 1);
        for (let i = 0; i < n; i++) energy += 0.5 * inertia[i]! * y[DOMEGA + i]! ** 2 - power[i]! * y[DELTA + i]!;
        out[1] = energy;
      },
      events,
    };
  },
  analysis: gridAnalysis,
};
