import type { SolverSettings } from '../core/model';
import { AutoSwitching } from './autoSwitch';
import { dop853 } from './dop853';
import { dormandPrince54 } from './dormandPrince54';
import { ExplicitRungeKutta } from './explicitRungeKutta';
import { rk4 } from './rk4';
import { rodas5p } from './rodas5p';
import { RadauIIA, radauMaxStates } from './radauIIA';
import { ROSENBROCK_MAX_STATES, Rosenbrock, type RosenbrockTableau } from './rosenbrock';
import type { StepperFactory } from './stepper';
import type { Tableau } from './tableau';
import { vern7 } from './vern7';
import { vern9 } from './vern9';

/** The numeric solver settings (everything but the method itself). */
export type SolverSettingName = Exclude<keyof SolverSettings, 'method'>;

/** One integration method as the engine, the URL, the command line and the page know it. */
export interface MethodEntry<Name extends string = string> {
  readonly name: Name;
  readonly label: string;
  /** Fixed: steps of the `dt` setting; adaptive: steps chosen by an error estimate against rtol and atol. */
  readonly stepControl: 'fixed' | 'adaptive';
  /** `switching`: explicit until the problem proves stiff, then implicit (`auto`). */
  readonly formulation: 'explicit' | 'implicit' | 'switching';
  /** The settings that change what the method computes. */
  readonly settings: readonly SolverSettingName[];
  readonly create: StepperFactory;
  /** The Butcher tableau, for Runge–Kutta methods given as one. */
  readonly tableau?: Tableau;
  /** For an implicit method: the most states its dense linear algebra takes (it refuses more, by name). */
  readonly maxStates?: number;
}

const adaptiveSettings: readonly SolverSettingName[] = ['rtol', 'atol'];
const fixedSettings: readonly SolverSettingName[] = ['dt'];

/** An explicit Runge–Kutta method from its tableau: adaptive exactly when the tableau has an error estimate. */
function explicitRungeKutta<const Name extends string>(
  name: Name,
  tableau: Tableau,
): MethodEntry<Name> & { readonly tableau: Tableau } {
  const adaptive = tableau.error !== undefined;
  return {
    name,
    label: tableau.title,
    stepControl: adaptive ? 'adaptive' : 'fixed',
    formulation: 'explicit',
    settings: adaptive ? adaptiveSettings : fixedSettings,
    tableau,
    create: (problem, settings) =>
      new ExplicitRungeKutta(tableau, problem.derivative, problem.n, {
        rtol: settings.rtol,
        atol: settings.atol,
        fixedStep: settings.dt,
        ...(problem.maxStep !== undefined ? { maxStep: problem.maxStep } : {}),
      }),
  };
}

/** A Rosenbrock method: linearly implicit, for stiff systems, with the problem's Jacobian or finite differences. */
function rosenbrock<const Name extends string>(name: Name, tableau: RosenbrockTableau): MethodEntry<Name> {
  return {
    name,
    label: tableau.title,
    stepControl: 'adaptive',
    formulation: 'implicit',
    settings: adaptiveSettings,
    maxStates: ROSENBROCK_MAX_STATES,
    create: (problem, settings) =>
      new Rosenbrock(tableau, problem, {
        rtol: settings.rtol,
        atol: settings.atol,
        ...(problem.maxStep !== undefined ? { maxStep: problem.maxStep } : {}),
      }),
  };
}

/** Radau IIA with an odd number of stages: fully implicit, order 2·stages − 1, for stiff systems. */
function radau<const Name extends string>(name: Name, stages: number): MethodEntry<Name> {
  return {
    name,
    label: `Radau IIA (order ${2 * stages - 1}, ${stages} stages, L-stable)`,
    stepControl: 'adaptive',
    formulation: 'implicit',
    settings: adaptiveSettings,
    maxStates: radauMaxStates(stages),
    create: (problem, settings) =>
      new RadauIIA(name as MethodName, stages, problem, {
        rtol: settings.rtol,
        atol: settings.atol,
        ...(problem.maxStep !== undefined ? { maxStep: problem.maxStep } : {}),
      }),
  };
}

/**
 * `auto`: DOPRI5 while the problem is not stiff, then Rodas5P from where DOPRI5's stiffness test
 * fires (the engine reports the switch as the event `stiff`).
 */
function automatic<const Name extends string>(name: Name): MethodEntry<Name> {
  return {
    name,
    label: 'Automatic (DOPRI5, then Rodas5P once stiff)',
    stepControl: 'adaptive',
    formulation: 'switching',
    settings: adaptiveSettings,
    create: (problem, settings) => {
      const { rtol, atol } = settings;
      const maxStep = problem.maxStep !== undefined ? { maxStep: problem.maxStep } : {};
      return new AutoSwitching(
        new ExplicitRungeKutta(dormandPrince54, problem.derivative, problem.n, {
          rtol,
          atol,
          fixedStep: 0,
          ...maxStep,
        }),
        () => new Rosenbrock(rodas5p, problem, { rtol, atol, ...maxStep }),
      );
    },
  };
}

/** The explicit Runge–Kutta methods, each with its tableau. */
const explicitMethods = [
  explicitRungeKutta('rk4', rk4),
  explicitRungeKutta('dopri5', dormandPrince54),
  explicitRungeKutta('dop853', dop853),
  explicitRungeKutta('vern7', vern7),
  explicitRungeKutta('vern9', vern9),
] as const;

/** Every integration method, in the order they are offered. Registering a method is one line here. */
export const methodTable = [
  ...explicitMethods,
  rosenbrock('rodas5p', rodas5p),
  radau('radau9', 5),
  automatic('auto'),
] as const;

export type MethodName = (typeof methodTable)[number]['name'];

export const methodNames: readonly MethodName[] = methodTable.map((method) => method.name);

export function findMethod(name: MethodName): MethodEntry<MethodName> {
  const method = methodTable.find((entry) => entry.name === name);
  if (!method) throw new Error(`unknown method '${name}'`);
  return method;
}

/** The Butcher tableaux of the explicit Runge–Kutta methods, by method name (their tests loop over these). */
export const methods = Object.fromEntries(explicitMethods.map((method) => [method.name, method.tableau])) as Record<
  (typeof explicitMethods)[number]['name'],
  Tableau
>;
