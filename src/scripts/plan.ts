import { observableNamesOf, stateNamesOf } from '../core/model';
import type { OdeModel, ParamValues, SolverSettings } from '../core/model';
import { methodTable } from '../solvers/methods';
import { HELPERS, type Language, calledFunctions } from './expressions';
import type { ScriptSystem, ScriptValue } from './spec';

/** What a script reproduces: a model's run with these parameters, solver settings and output times. */
export interface ScriptRequest {
  readonly model: OdeModel;
  readonly params: ParamValues;
  readonly solver: SolverSettings;
  readonly tEnd: number;
  readonly every: number;
  /** The `simlab run` command the script stands for, quoted in its header. */
  readonly command: string;
}

/** A state variable's place in the state vector: 0-based offset and size (1 for a scalar). */
export interface StateSlot {
  readonly name: string;
  readonly offset: number;
  readonly size: number;
  readonly block: boolean;
}

/**
 * The description of a request, checked and laid out once for both languages: where each state
 * variable sits, the output columns, the helpers its expressions call, the solver to use.
 */
export interface ScriptPlan {
  readonly request: ScriptRequest;
  readonly system: ScriptSystem;
  readonly slots: readonly StateSlot[];
  readonly stateSize: number;
  readonly columns: readonly string[];
  /** Whether the rows hold the state (not for the models whose state is too large to print). */
  readonly printsState: boolean;
  readonly helpers: readonly string[];
  /** The names of the constants that hold vectors or matrices (indexable). */
  readonly vectors: ReadonlySet<string>;
  /** Time events in time order; those at or before t = 0 apply to the initial modes. */
  readonly timeEvents: NonNullable<ScriptSystem['timeEvents']>;
  /** The modes' initial values, from the model's own system. */
  readonly initialModes: readonly number[];
  /** A line on how the script's solver stands to SimLab's. */
  readonly solverNote: string;
  /** The script's solver: solve_ivp's method, or the Octave function. */
  readonly integrator: string;
}

/**
 * The script's solver of the same kind as the run's method: in Python, explicit Runge–Kutta for an
 * explicit method, Radau IIA for rodas5p, and LSODA, which switches as auto does, for auto. Octave
 * runs ode45 for every method: its ode15s (SUNDIALS IDA) fails at the first step on Robertson's
 * network at rtol 1e-8, atol 1e-12, and on the viscoelastic solids at their atol of 1e-16.
 */
export function scriptIntegrator(solver: SolverSettings, language: Language): string {
  const formulation = methodTable.find((entry) => entry.name === solver.method)?.formulation ?? 'explicit';
  if (language === 'octave') return 'ode45';
  return { explicit: 'DOP853', implicit: 'Radau', switching: 'LSODA' }[formulation];
}

const INTEGRATOR_NAMES: Readonly<Record<string, string>> = {
  DOP853: "solve_ivp's DOP853",
  Radau: "solve_ivp's Radau (implicit Runge–Kutta, order 5)",
  LSODA: "solve_ivp's LSODA (Adams, switching to BDF when stiff)",
  ode45: 'ode45 (Dormand–Prince 5(4))',
};

/** The method in the script's solver, and how it compares with the engine's. */
export function solverNote(solver: SolverSettings, language: Language): string {
  const tolerances = `rtol = ${solver.rtol}, atol = ${solver.atol}`;
  const script = INTEGRATOR_NAMES[scriptIntegrator(solver, language)]!;
  if (solver.method === 'rk4')
    return `SimLab ran fixed-step RK4 (dt = ${solver.dt} s); ${script} has adaptive steps, so it runs at the run's ${tolerances}: it follows the exact solution, which the RK4 run approaches to O(dt^4).`;
  return `SimLab ran ${solver.method} at ${tolerances}; ${script} runs at the same tolerances, so the numbers agree to about them, not digit for digit.`;
}

const isMatrix = (value: ScriptValue): value is readonly (readonly number[])[] =>
  Array.isArray(value) && value.length > 0 && Array.isArray(value[0]);

export function planScript(request: ScriptRequest, language: Language): ScriptPlan {
  const { model, params } = request;
  if (!model.script) throw new Error(`${model.id} has no script description`);
  const system = model.script(params);
  const stateNames = stateNamesOf(model, params);
  const observableNames = observableNamesOf(model, params);
  let offset = 0;
  const slots = system.state.map((variable) => {
    const size = variable.size ?? 1;
    const slot = { name: variable.name, offset, size, block: variable.size !== undefined };
    offset += size;
    return slot;
  });
  if (offset !== stateNames.length)
    throw new Error(`${model.id}'s script has ${offset} state values, the model ${stateNames.length}`);
  if (system.observables.length !== observableNames.length)
    throw new Error(
      `${model.id}'s script has ${system.observables.length} observables, the model ${observableNames.length}`,
    );
  const names = [
    ...system.constants.map((c) => c.name),
    ...system.state.map((s) => s.name),
    ...(system.modes ?? []).map((m) => m.name),
    ...(system.let ?? []).map((l) => l.name),
    ...(system.exact?.names ?? []),
  ];
  const repeated = names.find((name, i) => names.indexOf(name) !== i);
  // A state variable may share a parameter's name (x1 and its initial value x1): the state shadows it in the equations.
  const shadowing = new Set(system.state.map((s) => s.name));
  if (repeated !== undefined && !shadowing.has(repeated))
    throw new Error(`${model.id}'s script names '${repeated}' twice`);
  const reserved = RESERVED[language];
  // Octave's functions are anonymous: only the constants keep their names there (the state is y(k), lets are written out).
  const printedNames = language === 'python' ? names : system.constants.map((c) => c.name);
  const clash = printedNames.find((name) => reserved.has(name));
  if (clash !== undefined)
    throw new Error(`${model.id}'s script uses '${clash}', which ${language} scripts keep for themselves`);
  const expressions = [
    ...system.constants.flatMap((c) => (typeof c.value === 'string' ? [c.value] : [])),
    ...system.state.flatMap((s) => [s.initial, s.rate]),
    ...(system.let ?? []).map((l) => l.expr),
    ...system.observables,
    ...(system.exact ? [...system.exact.matrix.flat(), ...system.exact.initial] : []),
    ...(system.events ?? []).flatMap((e) => [
      e.value,
      ...(e.jump?.let ?? []).map((l) => l.expr),
      ...Object.values(e.jump?.state ?? {}),
    ]),
  ];
  const called = new Set(expressions.flatMap(calledFunctions));
  const printsState = !model.compactColumns;
  const engineModes = model.create(params).modes ?? [];
  const scriptModes = system.modes ?? [];
  if (engineModes.map((m) => m.name).join() !== scriptModes.map((m) => m.name).join())
    throw new Error(
      `${model.id}'s script has the modes (${scriptModes.map((m) => m.name).join(', ')}), the model (${engineModes.map((m) => m.name).join(', ')})`,
    );
  return {
    request,
    system,
    slots,
    stateSize: offset,
    columns: ['t', ...(printsState ? stateNames : []), ...observableNames, 'h_step'],
    printsState,
    helpers: Object.keys(HELPERS).filter((name) => called.has(name)),
    vectors: new Set(
      system.constants.filter((c) => typeof c.value !== 'number' && typeof c.value !== 'string').map((c) => c.name),
    ),
    timeEvents: [...(system.timeEvents ?? [])].sort((a, b) => a.time - b.time),
    initialModes: engineModes.map((mode) => mode.initial),
    solverNote: solverNote(request.solver, language),
    integrator: scriptIntegrator(request.solver, language),
  };
}

/** Names the generated code itself uses, which no constant, state variable or let may take. */
const RESERVED: Readonly<Record<Language, ReadonlySet<string>>> = {
  python: new Set(
    ['np', 'sys', 'solve_ivp', 'expm', 'state', 'modes', 'rhs', 'observe', 'simulate', 'wrap', 'ringsum', 'times']
      .concat(['rtol', 'atol', 'max_step', 't_end', 'every', 'new', 'EVENTS', 'TIME_EVENTS', 'exact', 'lambda'])
      .concat([
        'and',
        'or',
        'not',
        'if',
        'else',
        'for',
        'in',
        'is',
        'def',
        'return',
        'class',
        'len',
        'sum',
        'min',
        'max',
      ]),
  ),
  octave: new Set(
    ['y', 'modes', 'rhs', 'observe', 'events', 'opts', 'sol', 'rows', 'times', 'wrap', 'ringsum', 'pick', 'exact']
      .concat(['rtol', 'atol', 'max_step', 't_end', 'every', 'end', 'if', 'for', 'function', 'sum', 'min', 'max'])
      .concat(['row', 'j', 'count', 'due', 'stop', 'reached', 'pending', 'pending_names', 'pending_modes', 'current'])
      .concat(['tt', 'yy', 'te', 'ye', 'ie', 'found', 'where', 'values', 'jumped', 'keep', 'jumps', 'jump_modes'])
      .concat([
        'event_names',
        'event_values',
        't_start',
        'fired',
        'back',
        't_before',
        'y_before',
        'path',
        'late',
        'late_times',
        'late_path',
        's0',
        's1',
        's2',
        'g0',
        'g1',
        'iteration',
        'usable',
        'plain',
        'exact_matrix',
        'exact_initial',
      ]),
  ),
};

/** A constant's value in the language: a number, a vector (a column in Octave) or a matrix. */
export function formatValue(value: ScriptValue, language: Language): string {
  const numbers = (row: readonly number[], separator: string) => row.map((x) => String(x)).join(separator);
  if (typeof value === 'number') return String(value);
  if (isMatrix(value))
    return language === 'python'
      ? `np.array([\n${value.map((row) => `    [${numbers(row, ', ')}],`).join('\n')}\n])`
      : `[\n${value.map((row) => `  ${numbers(row, ', ')};`).join('\n')}\n]`;
  const vector = value;
  return language === 'python' ? `np.array([${wrapList(vector, ', ')}])` : `[${wrapList(vector, '; ')}]`;
}

/** A long list of numbers broken into lines of about a hundred characters. */
function wrapList(values: readonly number[], separator: string): string {
  const lines: string[] = [];
  let line = '';
  for (const value of values) {
    const item = String(value);
    if (line.length + item.length > 96) {
      lines.push(line);
      line = '';
    }
    line += (line ? separator : '') + item;
  }
  lines.push(line);
  return lines.length === 1 ? lines[0]! : `\n    ${lines.join(`${separator.trimEnd()}\n    `)}\n`;
}
