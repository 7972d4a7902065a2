import { describe, expect, it } from 'vitest';
import { generateScript } from '../../src/scripts';
import { scriptIntegrator } from '../../src/scripts/plan';
import { TOLERANCE_FACTOR, available, casesOf, compare, odeModels, runScript } from './harness';

const hasScipy = available('python3', ['-c', 'import numpy, scipy']);
if (!hasScipy)
  console.log(
    'tests/scripts/python.test.ts: python3 with numpy and scipy is not installed; the Python scripts are not run',
  );

/** Event times agree to the location's accuracy, the state's error over the speed it crosses at (measured: 7e-12 s at worst). */
const EVENT_TOLERANCE = 1e-8;

describe('every ODE model has a script', () => {
  it.each(odeModels.map((model) => [model.id, model] as const))('%s', (_id, model) => {
    expect(model.script, `${model.id} has no script description`).toBeDefined();
    for (const { params } of casesOf(model)) {
      const request = { model, params, solver: model.solverDefaults, tEnd: 1, every: 0.1, command: 'simlab run' };
      expect(generateScript(request, 'python')).toContain('solve_ivp(');
      expect(generateScript(request, 'octave')).toContain(`${scriptIntegrator(request.solver, 'octave')}(`);
    }
  });
});

describe.skipIf(!hasScipy)('the Python script reproduces the engine’s run', () => {
  for (const model of odeModels)
    describe(model.id, () => {
      it.each(casesOf(model).map((c) => [c.label, c] as const))('%s', (label, { params }) => {
        const agreement = compare(model, params, 'python', (script) => runScript('python3', [], 'run.py', script), {
          factor: TOLERANCE_FACTOR,
          eventTolerance: EVENT_TOLERANCE,
        });
        console.log(
          `${model.id} ${label}: worst ${agreement.worst.toExponential(1)} bounds (${agreement.column}), events within ${agreement.eventTime.toExponential(1)} s, python ${agreement.seconds.toFixed(1)} s`,
        );
      });
    });
});
