import { spawnSync } from 'node:child_process';
import { describe, expect, it } from 'vitest';
import { runCommand } from '../../src/cli/commands';
import type { Interaction, Model } from '../../src/core/model';
import { modelDefaults, presetParams } from '../../src/core/params';
import { createRun } from '../../src/engine/createRun';
import {
  type ExportRecipe,
  COMMAND_PREFIX,
  commandArguments,
  commandLine,
  endTimeOf,
  exportRun,
} from '../../src/engine/exportRecipe';
import { shellQuote } from '../../src/core/shell';
import { entries, findModel } from '../../src/models/registry';

/** A short run of each model with its first preset (so --set is exercised), ending between two samples. */
function recipeOf(model: Model): ExportRecipe {
  const preset = model.presets[0];
  const params = preset ? presetParams(model, preset) : modelDefaults(model);
  const every = model.displayEvery?.(params) ?? model.defaults.every;
  return {
    modelId: model.id,
    params,
    solver: model.kind === 'ode' ? { ...model.solverDefaults } : null,
    tEnd: endTimeOf(12.37 * every).value,
    every,
  };
}

describe('the export is what the command line prints', () => {
  for (const { model } of entries)
    it(`${model.id}: CSV and JSON byte for byte`, () => {
      const recipe = recipeOf(model);
      const files = exportRun(model, recipe);
      for (const format of ['csv', 'json'] as const) {
        const printed = runCommand(commandArguments(model, recipe, format));
        expect(printed.stderr).not.toMatch(/refused|internal error/);
        expect(files[format]).toBe(printed.stdout);
      }
      expect(files.csv.split('\n').length).toBeGreaterThan(3);
    });

  it('the solver settings that differ from the defaults are on the command line, and the run uses them', () => {
    const model = findModel('pendulum')!;
    const recipe = { ...recipeOf(model), solver: { method: 'rk4', rtol: 1e-11, atol: 1e-12, dt: 0.004 } } as const;
    const args = commandArguments(model, recipe, 'json');
    expect(args).not.toContain('--rtol');
    expect(args).toEqual(expect.arrayContaining(['--method', 'rk4', '--dt', '0.004']));
    expect(exportRun(model, recipe).json).toBe(runCommand(args).stdout);
    expect(exportRun(model, recipe).json).not.toBe(exportRun(model, recipeOf(model)).json);
  });

  it('the end time is six digits, read back as the command line reads it', () => {
    expect(endTimeOf(12.3456789)).toEqual({ text: '12.3457', value: 12.3457 });
    expect(endTimeOf(0)).toEqual({ text: '0', value: 0 });
    expect(endTimeOf(1234567.8).text).toBe('1234570');
    expect(endTimeOf(1234567.8).value).toBe(1234570);
  });
});

describe('the command line is quoted for a shell', () => {
  const awkward = ["it's", 'two words', '$HOME', '`ls`', 'a"b', 'back\\slash', 'new\nline', 'ω=2', '*', '!x', ''];

  it('leaves plain words alone and quotes the rest', () => {
    expect(shellQuote('omega=1.5e-3')).toBe('omega=1.5e-3');
    expect(shellQuote('two words')).toBe("'two words'");
    expect(shellQuote("it's")).toBe(`'it'\\''s'`);
    expect(shellQuote('')).toBe("''");
  });

  it('gives each word back unchanged through bash', () => {
    const script = `printf '%s\\0' ${awkward.map(shellQuote).join(' ')}`;
    const printed = spawnSync('bash', ['-c', script], { encoding: 'utf8' });
    expect(printed.status).toBe(0);
    expect(printed.stdout.split('\0').slice(0, -1)).toEqual(awkward);
  });

  it('names the model, the changed parameters and the output, after the project’s command', () => {
    const model = findModel('pendulum')!;
    const line = commandLine(model, { ...recipeOf(model), params: { ...modelDefaults(model), theta0: 2 } });
    expect(line.startsWith(`${COMMAND_PREFIX} run pendulum --set theta0=2 --t-end `)).toBe(true);
    expect(line.endsWith('--format csv')).toBe(true);
  });
});

describe('a painted run', () => {
  const model = findModel('heat-plate')!;
  const base = recipeOf(model);
  const stroke: Interaction = { kind: 'paint-temperature', x: 0.2, y: 0.2, radius: 0.1, value: 500 };

  it('is exported as the page ran it, in slices with the painting between them, and says it is not reproducible', () => {
    const every = base.every;
    const paintedAt = 3 * every;
    const files = exportRun(model, { ...base, interactions: [{ t: paintedAt, action: stroke }] });

    // The page's way: frames that end wherever the clock was, the stroke applied between two of them.
    const run = createRun(model, base.params, { solver: null, every });
    const rows: string[] = [];
    const sink = (t: number, _state: Float64Array, observables: Float64Array) => {
      rows.push([t, ...observables].join(','));
    };
    for (const target of [0.7 * every, 2.2 * every, paintedAt]) run.advanceTo(target, sink);
    run.interact!(stroke);
    for (const target of [5.05 * every, base.tEnd]) run.advanceTo(target, sink);
    const exported = files.csv.trim().split('\n').slice(1);
    // The export ends on its end time with a last row; the page's samples stop at the last multiple of every.
    expect(exported.slice(0, rows.length)).toEqual(rows);

    const unpainted = exportRun(model, base);
    expect(files.csv).not.toBe(unpainted.csv);
    const warnings = (JSON.parse(files.json) as { warnings?: string[] }).warnings ?? [];
    expect(warnings.join(' ')).toMatch(/painting.*do not reproduce it/);
    expect((JSON.parse(unpainted.json) as { warnings?: string[] }).warnings).toBeUndefined();
  });

  it('painting after the end time changes nothing before it, and is not mentioned', () => {
    const files = exportRun(model, { ...base, interactions: [{ t: base.tEnd + 1, action: stroke }] });
    expect(files).toEqual(exportRun(model, base));
  });
});
