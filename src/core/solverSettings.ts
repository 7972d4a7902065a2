import type { ParamSpec } from './model';
import { methodNames } from '../solvers/methods';

/**
 * Solver settings are validated like model parameters (same function, same messages), by the URL
 * (as ode.<name>), the page's solver panel and the command line (--<name>).
 */
export const solverSpecs: readonly ParamSpec[] = [
  { name: 'method', label: 'Method', unit: '', kind: 'choice', choices: methodNames, default: 'dopri5' },
  { name: 'rtol', label: 'Relative tolerance', unit: '', kind: 'number', min: 1e-14, max: 1e-2, default: 1e-9, scale: 'log' },
  { name: 'atol', label: 'Absolute tolerance', unit: '', kind: 'number', min: 1e-16, max: 1, default: 1e-12, scale: 'log' },
  { name: 'dt', label: 'Fixed step (RK4)', unit: 's', kind: 'number', min: 1e-6, max: 1, default: 1e-3, scale: 'log' },
];

/** Playback speed: simulated seconds per real second ('max' in the URL: as fast as the worker can). */
export const speedSpec: ParamSpec = { name: 'speed', label: 'Speed', unit: '×', kind: 'number', min: 0.01, max: 1e6, default: 1, scale: 'log' };
