import type { ParamSpec } from './model';
import { type MethodName, findMethod, methodNames, methodTable } from '../solvers/methods';

const fixedStepMethods = methodTable
  .filter((method) => method.stepControl === 'fixed')
  .map((method) => method.name.toUpperCase());

/**
 * Solver settings are validated like model parameters (same function, same messages), by the URL
 * (as ode.<name>), the page's solver panel and the command line (--<name>). The method's choices
 * come from the method table; which of the others matter comes from the chosen method's entry.
 */
export const solverSpecs: readonly ParamSpec[] = [
  { name: 'method', label: 'Method', unit: '', kind: 'choice', choices: methodNames, default: 'dopri5' },
  {
    name: 'rtol',
    label: 'Relative tolerance',
    unit: '',
    kind: 'number',
    min: 1e-14,
    max: 1e-2,
    default: 1e-9,
    scale: 'log',
  },
  {
    name: 'atol',
    label: 'Absolute tolerance',
    unit: '',
    kind: 'number',
    min: 1e-16,
    max: 1,
    default: 1e-12,
    scale: 'log',
  },
  {
    name: 'dt',
    label: `Fixed step (${fixedStepMethods.join(', ')})`,
    unit: 's',
    kind: 'number',
    min: 1e-6,
    max: 1,
    default: 1e-3,
    scale: 'log',
  },
];

/** Whether a solver setting changes what `method` computes (the page greys out those that do not). */
export function solverSettingApplies(method: MethodName, settingName: string): boolean {
  return settingName === 'method' || (findMethod(method).settings as readonly string[]).includes(settingName);
}

/** Playback speed: simulated seconds per real second ('max' in the URL: as fast as the worker can). */
export const speedSpec: ParamSpec = {
  name: 'speed',
  label: 'Speed',
  unit: '×',
  kind: 'number',
  min: 0.01,
  max: 1e6,
  default: 1,
  scale: 'log',
};
