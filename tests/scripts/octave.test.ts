import { describe, it } from 'vitest';
import { TOLERANCE_FACTOR, available, casesOf, compare, odeModels, runScript } from './harness';

const hasOctave = available('octave', ['--version']);
if (!hasOctave)
  console.log(
    'tests/scripts/octave.test.ts: GNU Octave is not installed (apt-get install -y octave); the Octave scripts are not run',
  );

/** The jumps' times, which the script refines by the secant method on the solution (ode45 in Octave only interpolates them linearly). */
const EVENT_TOLERANCE = 1e-8;

describe.skipIf(!hasOctave)('the Octave script reproduces the engine’s run', () => {
  for (const model of odeModels)
    describe(model.id, () => {
      it.each(casesOf(model).map((c) => [c.label, c] as const))('%s', (label, { params }) => {
        const agreement = compare(
          model,
          params,
          'octave',
          (script) => runScript('octave', ['--no-gui', '--quiet', '--no-init-file'], 'run.m', script),
          { factor: TOLERANCE_FACTOR, eventTolerance: EVENT_TOLERANCE },
        );
        console.log(
          `octave ${model.id} ${label}: worst ${agreement.worst.toExponential(1)} bounds (${agreement.column}), events within ${agreement.eventTime.toExponential(1)} s, ${agreement.seconds.toFixed(1)} s`,
        );
      });
    });
});
