import { spawnSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';
import { runCommand } from '../../src/cli/commands';
import type { MethodName, Model, ParamValues } from '../../src/core/model';
import { applyPreset, defaultParams, parseParam } from '../../src/core/params';
import { createRun } from '../../src/engine/createRun';
import { loadWorkerModel } from '../../src/engine/workerModels';
import { entries } from '../../src/models/registry';
import { methodTable } from '../../src/solvers/methods';
import { pulleyChaos } from '../../src/models/pulley-chaos/model';
import { RESERVED_KEYS, SOLVER_PREFIX, checkParamNames } from '../../src/store/urlState';
import { parseRun } from '../cli/output';
import { plotSpecsOf } from './plotSpecs';

/** The contract runs every ODE model under each implicit method, against dop853. */
const implicitMethods = methodTable.filter((method) => method.formulation === 'implicit');

/**
 * What every model of the registry must keep, checked for all of them at once: a new model gets
 * these checks by its registry line alone.
 */

/** The defaults, then each preset over them, by name. */
function parameterSets(model: Model): [string, ParamValues][] {
  return [
    ['defaults', defaultParams(model.params)],
    ...model.presets.map((preset): [string, ParamValues] => [
      `preset ${preset.name}`,
      applyPreset(model.params, preset),
    ]),
  ];
}

/** The columns the page's sample history holds for these parameters: the run's, then its companions'. */
function plottableColumns(model: Model, params: ParamValues): readonly string[] {
  const run = createRun(model, params, { solver: null, every: model.defaults.every });
  return [...run.columns, ...(model.companions ?? []).flatMap((companion) => companion.columns)];
}

/** The value names of each event the model's system declares for these parameters. */
function eventValueNames(model: Model, params: ParamValues): ReadonlyMap<string, readonly string[]> {
  if (model.kind !== 'ode') return new Map();
  return new Map(model.create(params).events.map((event) => [event.name, event.valueNames]));
}

/** Every number in `value`, with where it sits (a non-finite number prints as null in JSON). */
function nonFinite(value: unknown, path: string, out: string[] = []): string[] {
  if (value === null || (typeof value === 'number' && !Number.isFinite(value))) out.push(`${path} = ${value}`);
  else if (Array.isArray(value)) value.forEach((item, i) => nonFinite(item, `${path}[${i}]`, out));
  else if (typeof value === 'object')
    for (const [key, item] of Object.entries(value)) nonFinite(item, `${path}.${key}`, out);
  return out;
}

/**
 * The most samples a frame sends once its deadline has passed: the ODE engine looks at the clock
 * every 16 samples, after its first two steps; a field stepper's step is short.
 */
const MOST_SAMPLES_PAST_DEADLINE = 64;

/** A run long enough for a few samples, short enough for every preset of every model. */
function shortEnd(model: Model): number {
  return Math.min(model.defaults.tEnd, 20 * model.defaults.every);
}

/** The command line's flags for a short run: a table (no time) takes none. */
function shortRunFlags(model: Model): string[] {
  return model.kind === 'table' ? [] : ['--t-end', String(shortEnd(model))];
}

describe('parameter names stay out of the link’s own keys', () => {
  it('refuses a model with a parameter named like a reserved key', () => {
    const speed = { name: 'speed', label: 'speed', unit: 'm/s', kind: 'number', min: 0, max: 1, default: 0.5 } as const;
    expect(() => checkParamNames({ ...pulleyChaos, params: [...pulleyChaos.params, speed] })).toThrow(/'speed'/);
    expect(() =>
      checkParamNames({ ...pulleyChaos, params: [...pulleyChaos.params, { ...speed, name: `${SOLVER_PREFIX}rtol` }] }),
    ).toThrow(/'ode\.rtol'/);
    expect(() =>
      checkParamNames({ ...pulleyChaos, params: [...pulleyChaos.params, { ...speed, name: 'omega' }] }),
    ).toThrow(/two parameters are named 'omega'/);
    expect(() => checkParamNames(pulleyChaos)).not.toThrow();
  });

  it('reserves the page keys and every solver key', () => {
    expect(RESERVED_KEYS).toEqual(
      expect.arrayContaining([
        ...['model', 'speed', 'play', 'embed', 'show', 't', 'origin', 'present', 'theme', 'preset'],
        ...['ode.method', 'ode.rtol', 'ode.atol', 'ode.dt'],
      ]),
    );
  });
});

describe('the simulation worker finds a model by its folder', () => {
  it('refuses an id that no folder has', async () => {
    await expect(loadWorkerModel('no-such-model')).rejects.toThrow('unknown model no-such-model');
    await expect(loadWorkerModel('../registry')).rejects.toThrow('unknown model');
  });
});

describe.each(entries.map((entry) => [entry.model.id, entry] as const))('%s', (_id, entry) => {
  const { model } = entry;

  it('is what the simulation worker loads for its id: its folder is named by it', async () => {
    expect(await loadWorkerModel(model.id)).toBe(model);
  });

  it('names no parameter like a key of the link', () => {
    for (const spec of model.params) {
      expect(RESERVED_KEYS, spec.name).not.toContain(spec.name);
      expect(spec.name.startsWith(SOLVER_PREFIX), spec.name).toBe(false);
    }
    expect(() => checkParamNames(model)).not.toThrow();
  });

  it('opens, if it names one, with a preset it has', () => {
    if (model.defaults.opening !== undefined)
      expect(model.presets.map((preset) => preset.name)).toContain(model.defaults.opening);
  });

  it('has defaults and presets that pass validation and checkParams', () => {
    for (const preset of model.presets)
      for (const name of Object.keys(preset.values))
        expect(
          model.params.map((spec) => spec.name),
          `preset ${preset.name} sets ${name}`,
        ).toContain(name);
    for (const [label, params] of parameterSets(model)) {
      for (const spec of model.params)
        expect(() => parseParam(spec, params[spec.name]!), `${label}: ${spec.name}`).not.toThrow();
      expect(model.checkParams?.(params) ?? null, label).toBeNull();
    }
  });

  it('plots only columns the run has and events the model declares', async () => {
    const plots = await plotSpecsOf(entry);
    expect(plots.length).toBeGreaterThan(0);
    for (const [label, params] of parameterSets(model)) {
      const columns = plottableColumns(model, params);
      const events = eventValueNames(model, params);
      for (const plot of plots) {
        const where = `${label}, plot ${plot.id}`;
        if (plot.kind === 'series' || plot.kind === 'drift')
          for (const column of plot.columns) expect(columns, where).toContain(column);
        if (plot.kind === 'difference')
          for (const column of plot.columns)
            expect(columns, where).toEqual(expect.arrayContaining([column, `${column}_exact`]));
        if (plot.kind === 'path') expect(columns, where).toEqual(expect.arrayContaining([plot.x, plot.y]));
        if (plot.kind === 'events') {
          expect(model.eventNames, where).toContain(plot.event);
          expect(events.get(plot.event), `${where}: the system's ${plot.event} event`).toEqual(
            expect.arrayContaining([plot.x, plot.y]),
          );
        }
      }
    }
  });

  it('declares the events its system has', () => {
    for (const [label, params] of parameterSets(model))
      for (const name of eventValueNames(model, params).keys()) expect(model.eventNames, label).toContain(name);
  });

  it('runs on the command line from its defaults and each preset: every number finite, or warned of and stopped with the reason', () => {
    for (const [label, args] of [
      ['defaults', []],
      ...model.presets.map((preset) => [`preset ${preset.name}`, ['--preset', preset.name]] as const),
    ] as const) {
      const result = runCommand(['run', model.id, ...args, ...shortRunFlags(model)]);
      const output = parseRun(result.stdout);
      // A preset may show a breakdown (an explicit step above its limit), but only one the model warned of before the run.
      if (output.status === 'failed' && label !== 'defaults') {
        expect(output.warnings?.length ?? 0, `${label} failed unwarned: ${result.stderr}`).toBeGreaterThan(0);
        expect(result.code, label).toBe(1);
        expect(result.stderr, label).toContain(output.message);
      } else {
        expect(result.code, `${label}: ${result.stderr}`).toBe(0);
      }
      expect(output.rows.length, label).toBeGreaterThan(1);
      expect(
        output.rows.every((row) => row.length === output.columns.length),
        label,
      ).toBe(true);
      const { message: _message, ...numbers } = output;
      expect(nonFinite(numbers, 'output'), label).toEqual([]);
    }
  });

  // A table is made whole before its first frame, which hands it over at once: it has no steps to bound.
  it.runIf(model.kind !== 'table')(
    "keeps a page frame's work bounded when its time is up, however far its target and however long one step",
    () => {
      // The page's frame at "max" asks for a far target within a few ms. A structure at rest steps
      // 10⁴ s at a time: the samples of one such step once held the worker for seconds. (That each
      // frame still moves on is the engines' own tests'.)
      const page = (params: ParamValues) =>
        createRun(model, params, { solver: null, every: model.displayEvery?.(params) ?? model.defaults.every });
      for (const [label, params] of parameterSets(model)) {
        const run = page(params);
        for (let frame = 0; frame < 200 && run.status === 'running'; frame++) {
          const before = run.t;
          let samples = 0;
          run.advanceTo(before + 1e9, () => samples++, performance.now() - 1);
          expect(samples, `${label}, frame ${frame} from t = ${before}`).toBeLessThanOrEqual(
            MOST_SAMPLES_PAST_DEADLINE,
          );
        }
      }
    },
  );

  for (const { name: implicitMethod, maxStates } of implicitMethods)
    it.runIf(model.kind === 'ode')(
      `agrees with itself under the implicit method ${implicitMethod}: it ends where dop853 does, through the same events`,
      () => {
        const params = defaultParams(model.params);
        const tEnd = shortEnd(model);
        const finish = (method: MethodName, rtol: number) => {
          const run = createRun(model, params, {
            solver: { method, rtol, atol: rtol * 1e-2, dt: 0.01 },
            every: model.defaults.every,
            tEnd,
          });
          run.advanceTo(tEnd);
          return { state: run.state.slice(), events: run.drainEvents().map((event) => event.name), status: run.status };
        };
        const reference = finish('dop853', 1e-11);
        // A system larger than the method's dense linear algebra takes is refused, naming its size.
        if (reference.state.length > maxStates!) {
          expect(() => finish(implicitMethod, 1e-8)).toThrow(
            new RegExp(
              `method=${implicitMethod} is not allowed: .* for ${reference.state.length} states: .*allows at most`,
            ),
          );
          return;
        }
        const implicit = finish(implicitMethod, 1e-8);
        expect(implicit.status).toBe(reference.status);
        expect(implicit.events).toEqual(reference.events);
        const scale = Math.max(1, ...Array.from(reference.state, Math.abs));
        reference.state.forEach((value, i) =>
          expect(Math.abs(implicit.state[i]! - value), `state ${i}`).toBeLessThan(1e-5 * scale),
        );
      },
    );

  it('runs through npm run simlab: exit code 0 and JSON on stdout', () => {
    const child = spawnSync('npm', ['run', '--silent', 'simlab', '--', 'run', model.id, ...shortRunFlags(model)], {
      encoding: 'utf8',
    });
    expect(child.status, child.stderr).toBe(0);
    const output = parseRun(child.stdout);
    expect(output.model).toBe(model.id);
    expect(nonFinite(output.rows, 'rows')).toEqual([]);
  });
});
