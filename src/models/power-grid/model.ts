import { type Modes, type OdeModel, type ParamValues, type TimeEvent, numberParam } from '../../core/model';
import { type EqualArea, equalArea } from './equalArea';
import { lineEnergy, linePower, networkOf, operatingPoint } from './network';

/**
 * Swing equations of synchronous machines: Mi δ̈i + Di δ̇i = Pi − Σj aij sin(δi − δj), state δi and
 * Δωi = δ̇i. A fault multiplies every line by fault_factor from t_fault to t_clear: the fault is
 * a mode, switched by two time events, so the stepper lands on both times, restarts there, and no
 * step straddles a jump in the equations.
 */

/** The one mode: 1 while the fault is on. */
const FAULT = 0;

const twoMachines = (p: ParamValues) => p.n === 2;

/** The equal-area figures of a two-machine run (null for more machines, or with no equilibrium). */
export function equalAreaOf(p: ParamValues): EqualArea | null {
  if (!twoMachines(p)) return null;
  return equalArea(numberParam(p, 'M1'), numberParam(p, 'M2'), numberParam(p, 'P1'), numberParam(p, 'P2'), numberParam(p, 'a12'), numberParam(p, 'fault_factor'));
}
const gridOnly = (p: ParamValues) => p.n !== 2;
/** The fault exists when it lasts: t_clear > t_fault. */
const hasFault = (p: ParamValues) => numberParam(p, 't_clear') > numberParam(p, 't_fault');

export const powerGrid: OdeModel = {
  kind: 'ode',
  id: 'power-grid',
  title: 'Power grid: swing equations and transient stability',
  chapter: '3',
  chapterTitle: 'Kuramoto oscillators and power networks',
  summary: 'Synchronous machines swing against each other; a line fault cleared too late makes them slip out of step.',
  params: [
    { name: 'n', label: 'machines n', unit: '', kind: 'integer', min: 2, max: 50, default: 2, group: 'physical' },
    // Two machines share one line whatever the network; the default must still be valid once n grows
    // (a slider dragged from 2 to 3 would otherwise meet an error on a control it cannot see yet).
    { name: 'topology', label: 'network (n > 2)', unit: '', kind: 'choice', choices: ['pair', 'ring', 'star', 'complete'], default: 'complete', group: 'physical', relevantWhen: gridOnly },
    { name: 'M1', label: 'inertia M₁ (odd machines)', unit: 's', kind: 'number', min: 0.1, max: 20, default: 1, group: 'physical' },
    { name: 'M2', label: 'inertia M₂ (even machines)', unit: 's', kind: 'number', min: 0.1, max: 20, default: 1, group: 'physical' },
    { name: 'D1', label: 'damping D₁', unit: '', kind: 'number', min: 0, max: 5, default: 0.1, group: 'physical' },
    { name: 'D2', label: 'damping D₂', unit: '', kind: 'number', min: 0, max: 5, default: 0.1, group: 'physical' },
    { name: 'P1', label: 'power P₁ (generators)', unit: 'p.u.', kind: 'number', min: -5, max: 5, default: 0.5, group: 'physical' },
    { name: 'P2', label: 'power P₂ (loads)', unit: 'p.u.', kind: 'number', min: -5, max: 5, default: -0.5, group: 'physical' },
    { name: 'a12', label: 'line capacity a₁₂', unit: 'p.u.', kind: 'number', min: 0, max: 10, default: 1, group: 'physical', relevantWhen: twoMachines },
    { name: 'a', label: 'line capacity a', unit: 'p.u.', kind: 'number', min: 0, max: 10, default: 1, group: 'physical', relevantWhen: gridOnly },
    { name: 't_fault', label: 'fault at', unit: 's', kind: 'number', min: 0, max: 10000, default: 5, group: 'initial' },
    { name: 't_clear', label: 'cleared at', unit: 's', kind: 'number', min: 0, max: 10000, default: 5.2, group: 'initial' },
    { name: 'fault_factor', label: 'lines during the fault ×', unit: '', kind: 'number', min: 0, max: 1, default: 0, group: 'initial' },
  ],
  presets: [
    { name: 'stable-clearing', label: 'Undamped, cleared before the critical time (1.29 s)', values: { D1: 0, D2: 0, t_fault: 1, t_clear: 2.29 } },
    { name: 'late-clearing', label: 'Undamped, cleared after the critical time (1.34 s)', values: { D1: 0, D2: 0, t_fault: 1, t_clear: 2.34 } },
    { name: 'slipping', label: 'P > a₁₂: no equilibrium, the machines slip', values: { P1: 1.2, P2: -1.2, t_fault: 10000, t_clear: 10000 } },
    { name: 'ring', label: 'Ring of 10 machines, partial fault', values: { n: 10, topology: 'ring', a: 2, fault_factor: 0.3, t_fault: 5, t_clear: 5.5 } },
  ],
  stateNames: ['delta_1', 'delta_2', 'domega_1', 'domega_2'],
  stateNamesFor(p) {
    const n = numberParam(p, 'n');
    const index = Array.from({ length: n }, (_, i) => i + 1);
    return [...index.map((i) => `delta_${i}`), ...index.map((i) => `domega_${i}`)];
  },
  observableNames: ['delta12', 'E'],
  invariants: [{ observable: 'E', conservedWhen: (p) => numberParam(p, 'D1') === 0 && numberParam(p, 'D2') === 0 && (!hasFault(p) || numberParam(p, 'fault_factor') === 1) }],
  eventNames: ['fault', 'clear'],
  defaults: { tEnd: 30, every: 0.02 },
  solverDefaults: { method: 'dop853', rtol: 1e-10, atol: 1e-12, dt: 0.001 },
  checkParams(p) {
    const n = numberParam(p, 'n');
    if (n > 2 && p.topology === 'pair') return `topology = pair joins exactly two machines, not n = ${n}: choose ring, star or complete`;
    if (numberParam(p, 't_clear') < numberParam(p, 't_fault')) return `t_clear = ${p.t_clear} s comes before t_fault = ${p.t_fault} s: a fault is cleared after it starts`;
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
    const tFault = numberParam(p, 't_fault');
    const tClear = numberParam(p, 't_clear');
    const faultFactor = numberParam(p, 'fault_factor');
    const faulty = tClear > tFault;
    const flow = new Float64Array(n);
    const recordAngles = (_t: number, y: Float64Array, out: Float64Array) => {
      out[0] = y[0]! - y[1]!;
      out[1] = y[n]! - y[n + 1]!;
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
        y.set(start.delta);
        y.fill(start.frequency, n);
        return y;
      },
      modes: [{ name: 'fault', initial: 0 }],
      timeEvents: faulty ? [switching('fault', tFault, 1), switching('clear', tClear, 0)] : [],
      derivative(_t, y, dydt, modes) {
        linePower(network, y, lineFactor(modes!), flow);
        for (let i = 0; i < n; i++) {
          const deviation = y[n + i]!;
          dydt[i] = deviation;
          dydt[n + i] = (power[i]! - damping[i]! * deviation - flow[i]!) / inertia[i]!;
        }
      },
      observe(_t, y, out, modes) {
        out[0] = y[0]! - y[1]!;
        let energy = lineEnergy(network, y, lineFactor(modes!));
        for (let i = 0; i < n; i++) energy += 0.5 * inertia[i]! * y[n + i]! ** 2 - power[i]! * y[i]!;
        out[1] = energy;
      },
      events: [],
    };
  },
  analysis(p) {
    const start = operatingPoint(networkOf(p));
    const criterion = equalAreaOf(p);
    return { synchronous: start.synchronous, frequency: start.frequency, ...(criterion ? { equalArea: criterion } : {}) };
  },
};
