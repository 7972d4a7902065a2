import fc from 'fast-check';
import {
  type Model,
  type ParamSpec,
  type ParamValues,
  type SimulationRun,
  type SolverSettings,
  timeUnitOf,
} from '../../src/core/model';
import { ParamError, findSpec, parseParam, specsFor } from '../../src/core/params';
import { solverSpecs } from '../../src/core/solverSettings';
import { createRun } from '../../src/engine/createRun';
import { formatTime } from '../../src/engine/finite';
import { methodNames } from '../../src/solvers/methods';

/**
 * The fuzzing harness of every model: what a random draw is (parameters from the model's own
 * specs, solver settings from the method table, a short run) and what a run must do with it.
 */
/** Wall time one run may take (advanceTo's deadline): heavy draws stop there, still running. */
const BUDGET_MS = 100;

/**
 * Where one draw would outlast any deadline, the fuzz narrows a range. A single implicit step looks
 * at no clock inside its linear solve, so the field driver's deadline, checked between steps,
 * cannot bound it: on a 1025² plate one CG step takes 164 s, and Jacobi to tol = 1e-12 takes 8 s
 * on 129². At 65² the slowest step (20,000 Jacobi sweeps) stays under half a second.
 */
const NARROWED: Readonly<Record<string, Readonly<Record<string, number>>>> = {
  'heat-plate': { nx: 65, ny: 65 },
};

/** log-uniform on [lo, hi] (lo > 0), as a log slider spreads its values. */
function logUniform(lo: number, hi: number): fc.Arbitrary<number> {
  return fc
    .double({ min: Math.log(lo), max: Math.log(hi), noNaN: true })
    .map((x) => Math.min(hi, Math.max(lo, Math.exp(x))));
}

/**
 * A valid value of a spec: its ends and default often, then uniform (and log-uniform on log scales
 * or wide ranges). Text with a syntax of its own (a reaction network) is one of `examples` (the
 * default and the presets' values): random text would almost never read.
 */
function validValue(
  spec: ParamSpec,
  narrowedMax?: number,
  examples: readonly string[] = [],
): fc.Arbitrary<number | string> {
  switch (spec.kind) {
    case 'choice':
      return fc.constantFrom(...spec.choices!);
    case 'text':
      return spec.check ? fc.constantFrom(String(spec.default), ...examples) : fc.string({ maxLength: 40 });
    case 'number':
    case 'integer': {
      const min = spec.min!;
      const max = Math.min(spec.max!, narrowedMax ?? Number.POSITIVE_INFINITY);
      const integer = spec.kind === 'integer';
      const ends = fc.constantFrom(...new Set([min, max, Math.min(max, spec.default as number)]));
      const uniform = integer ? fc.integer({ min, max }) : fc.double({ min, max, noNaN: true });
      const parts: fc.WeightedArbitrary<number>[] = [
        { arbitrary: ends, weight: 1 },
        { arbitrary: uniform, weight: 2 },
      ];
      const lo = min > 0 ? min : max * 1e-12;
      if ((spec.scale === 'log' || max / Math.max(lo, 1) >= 100) && max > lo) {
        const spread = logUniform(lo, max);
        parts.push({
          arbitrary: integer ? spread.map((x) => Math.min(max, Math.max(min, Math.round(x)))) : spread,
          weight: 2,
        });
      }
      return fc.oneof(...parts);
    }
  }
}

/** Values for the model's parameters, and then for those that exist for these values only (a species' concentration). */
function paramsOf(model: Model): fc.Arbitrary<ParamValues> {
  const narrowed = NARROWED[model.id] ?? {};
  const examples = (name: string) =>
    model.presets.flatMap((preset) => {
      const value = (preset.values as ParamValues)[name];
      return typeof value === 'string' ? [value] : [];
    });
  const valuesFor = (specs: readonly ParamSpec[]) =>
    fc.record(
      Object.fromEntries(specs.map((spec) => [spec.name, validValue(spec, narrowed[spec.name], examples(spec.name))])),
    );
  const own = valuesFor(model.params);
  if (!model.paramsFor) return own;
  return own.chain((values) =>
    valuesFor(specsFor(model, values).filter((spec) => !findSpec(model.params, spec.name))).map((more) => ({
      ...values,
      ...more,
    })),
  );
}

/** The model's own solver defaults sometimes; otherwise any method with settings anywhere in their ranges. */
function solverOf(model: Model): fc.Arbitrary<SolverSettings | null> {
  if (model.kind !== 'ode') return fc.constant(null);
  const drawn = fc.record(
    Object.fromEntries(
      solverSpecs.map((spec) => [
        spec.name,
        spec.name === 'method' ? fc.constantFrom(...methodNames) : validValue(spec),
      ]),
    ),
  ) as unknown as fc.Arbitrary<SolverSettings>;
  return fc.oneof({ arbitrary: fc.constant(model.solverDefaults), weight: 1 }, { arbitrary: drawn, weight: 3 });
}

/** A short run: up to the model's default end time, sampled 1 to 40 times or at its default interval (a table has no times). */
function windowOf(model: Model): fc.Arbitrary<{ tEnd: number; every: number }> {
  const { tEnd, every } = model.defaults;
  if (model.kind === 'table') return fc.constant({ tEnd, every });
  return fc
    .tuple(logUniform(1e-3 * tEnd, tEnd), fc.oneof(fc.integer({ min: 1, max: 40 }), fc.constant(0)))
    .map(([end, count]) => ({ tEnd: end, every: count === 0 ? Math.min(every, end) : end / count }));
}

/** Where `values` holds a non-finite number, as `label[i] = value`. */
function nonFinite(label: string, values: ArrayLike<number>, out: string[]): void {
  for (let i = 0; i < values.length; i++) if (!Number.isFinite(values[i]!)) out.push(`${label}[${i}] = ${values[i]}`);
}

/** Every non-finite number in a plain value (analysis, stats, event records), with where it sits. */
function nonFiniteIn(value: unknown, path: string, out: string[]): void {
  if (typeof value === 'number') {
    if (!Number.isFinite(value)) out.push(`${path} = ${value}`);
  } else if (Array.isArray(value) || ArrayBuffer.isView(value))
    Array.from(value as ArrayLike<unknown>).forEach((item, i) => nonFiniteIn(item, `${path}[${i}]`, out));
  else if (value !== null && typeof value === 'object')
    for (const [key, item] of Object.entries(value)) nonFiniteIn(item, `${path}.${key}`, out);
}

export interface Draw {
  readonly params: ParamValues;
  readonly solver: SolverSettings | null;
  readonly window: { tEnd: number; every: number };
}

/**
 * One draw, run as the command line and the worker run it. Returns the problems found (empty when
 * the run kept its promise); throws only if the code under test throws.
 */
export function exercise(model: Model, draw: Draw): string[] {
  const { solver, window } = draw;
  const problems: string[] = [];
  // Each value passes the one validator, as text too (the URL and the command line).
  const params: ParamValues = {};
  for (const spec of specsFor(model, draw.params)) {
    const value = draw.params[spec.name]!;
    params[spec.name] = parseParam(spec, value);
    if (spec.kind === 'number' || spec.kind === 'integer')
      if (parseParam(spec, String(value)) !== value)
        problems.push(`${spec.name}=${value} does not read back from text`);
  }
  const conflict = model.checkParams?.(params) ?? null;
  if (conflict !== null) {
    // A combination the model refuses is refused by name, before any run starts.
    if (!model.params.some((spec) => conflict.includes(spec.name)))
      problems.push(`refusal names no parameter: ${conflict}`);
    return problems;
  }
  for (const warning of model.warnings?.(params, solver) ?? [])
    if (typeof warning !== 'string' || warning === '') problems.push(`empty warning`);
  nonFiniteIn(model.analysis?.(params) ?? {}, 'analysis', problems);

  let run: SimulationRun;
  try {
    run = createRun(model, params, { solver, every: window.every, tEnd: window.tEnd });
  } catch (error) {
    // A method that cannot take the system (rodas5p's dense Jacobian for 100,000 oscillators) is
    // refused by name, as a bad value is: the command line exits 2 with it, the page shows it.
    if (error instanceof ParamError && error.param === 'method') return problems;
    throw error;
  }
  const companions = (model.companions ?? []).map((spec) => ({
    name: spec.name,
    run: spec.create(params),
    values: new Float64Array(spec.columns.length),
  }));
  let lastSample = Number.NEGATIVE_INFINITY;
  let samples = 0;
  const sink = (t: number, state: Float64Array, observables: Float64Array) => {
    if (problems.length > 5) return;
    // A table's rows run over its variable (h falling), not forward in time; a run's samples move on.
    if (!Number.isFinite(t) || (model.kind !== 'table' && !(t > lastSample)))
      problems.push(`sample time ${t} after ${lastSample}`);
    nonFinite(`sample at t = ${t}: state`, state, problems);
    nonFinite(`sample at t = ${t}: observables`, observables, problems);
    for (const companion of companions) {
      companion.run.advanceTo(t);
      companion.run.values(companion.values);
      nonFinite(`sample at t = ${t}: companion ${companion.name}`, companion.values, problems);
    }
    lastSample = t;
    samples++;
  };
  const complete = run.advanceTo(window.tEnd, sink, performance.now() + BUDGET_MS);
  const events = run.drainEvents();
  nonFiniteIn(events, 'events', problems);
  nonFiniteIn(run.stats, 'stats', problems);

  if (run.status === 'running') {
    if (run.message !== null) problems.push(`a running run has a message: ${run.message}`);
    if (complete && model.kind !== 'table' && !(Math.abs(run.t - window.tEnd) <= 1e-9 * window.tEnd))
      problems.push(`completed at t = ${run.t}, not at tEnd = ${window.tEnd}`);
    nonFinite('state', run.state, problems);
    nonFinite('observables', run.observables, problems);
    nonFiniteIn(run.drift, 'drift', problems);
    return problems;
  }
  if (run.status !== 'failed' && run.status !== 'halted') problems.push(`unknown status ${String(run.status)}`);
  if (typeof run.message !== 'string' || run.message.trim() === '') problems.push(`${run.status} without a message`);
  if (run.t < lastSample) problems.push(`stopped at t = ${run.t}, before its last sample ${lastSample}`);
  const stopped = `t = ${formatTime(run.t)} ${timeUnitOf(model)}`;
  if (run.status === 'failed' && !run.message?.includes(stopped))
    problems.push(`the message does not name the time the run stopped, ${stopped}: ${run.message}`);
  // What it reports at its end is a state it had: finite, once anything was.
  if (samples > 0) {
    nonFinite('observables at the end', run.observables, problems);
    nonFiniteIn(run.drift, 'drift at the end', problems);
    if (model.kind === 'ode') nonFinite('state at the end', run.state, problems);
  }
  return problems;
}

export function drawOf(model: Model): fc.Arbitrary<Draw> {
  return fc.record({ params: paramsOf(model), solver: solverOf(model), window: windowOf(model) });
}

/** An invalid raw value for a spec, as a boundary (URL, field, command line) might pass it. */
export function invalidValue(spec: ParamSpec): fc.Arbitrary<string | number> {
  const junk = fc.constantFrom('', ' ', 'abc', '1,5', '--1', 'NaN', 'Infinity', '-Infinity', '1e400', '2 3');
  if (spec.kind === 'choice')
    return fc.oneof(
      junk,
      fc.string({ maxLength: 20 }).filter((text) => !spec.choices!.includes(text.trim())),
      fc.constantFrom(...spec.choices!).map((choice) => choice.toUpperCase() + 'x'),
    );
  const min = spec.min!;
  const max = spec.max!;
  const scale = Math.max(Math.abs(min), Math.abs(max), 1);
  const offset = fc.double({ min: 1e-6 * scale, max: 1e6 * scale, noNaN: true });
  const outside = fc.oneof(
    offset.map((d) => min - d),
    offset.map((d) => max + d),
    fc.constantFrom(Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY),
  );
  const parts: fc.Arbitrary<string | number>[] = [junk, outside, outside.map(String)];
  if (spec.kind === 'integer') {
    const fraction = fc.integer({ min, max: max - 1 }).map((k) => k + 0.5);
    parts.push(fraction, fraction.map(String));
  }
  return fc.oneof(...parts);
}
