import { describe, expect, it } from 'vitest';
import { runCommand } from '../../src/cli/commands';

function refused(argv: string[], pattern: RegExp) {
  const result = runCommand(argv);
  expect(result.code).toBe(2);
  expect(result.stdout).toBe('');
  expect(result.stderr.trim().split('\n')).toHaveLength(1);
  expect(result.stderr).toMatch(pattern);
}

describe('simlab script', () => {
  it('prints the Python script of the parameters, preset and times given', () => {
    const result = runCommand([
      'script',
      'pulley-chaos',
      '--lang',
      'python',
      '--preset',
      'linear',
      '--set',
      'omega=2',
      '--t-end',
      '7',
      '--every',
      '0.5',
    ]);
    expect(result.code, result.stderr).toBe(0);
    expect(result.stdout).toContain('from scipy.integrate import solve_ivp');
    expect(result.stdout).toMatch(/^omega = 2$/m);
    expect(result.stdout).toMatch(/^x1 = 0.4$/m);
    expect(result.stdout).toContain('t_end, every = 7, 0.5');
    expect(result.stdout).toContain(
      'simlab run pulley-chaos --set omega=2 --set x1=0.4 --set x2=-0.2 --t-end 7 --every 0.5 --format csv',
    );
  });

  it('prints the Octave script with the solver settings given', () => {
    const result = runCommand(['script', 'msd', '--lang', 'octave', '--rtol', '1e-8']);
    expect(result.code, result.stderr).toBe(0);
    expect(result.stdout).toContain('ode45(');
    expect(result.stdout).toMatch(/^rtol = 1e-8;$/m);
  });

  it('refuses what it cannot do with one line naming the option, the value and what is allowed', () => {
    refused(['script', 'msd'], /script needs --lang python\|octave/);
    refused(['script', 'msd', '--lang', 'ruby'], /--lang=ruby is not allowed: --lang must be python or octave/);
    refused(['script', 'msd', '--lang', 'python', '--set', 'c=-1'], /c=-1 is not allowed/);
    refused(['script', 'msd', '--lang', 'python', '--t-end', 'x'], /--t-end=x is not allowed/);
    refused(['script', 'msd', '--lang', 'python', '--preset', 'nope'], /unknown preset 'nope' for msd/);
    refused(['script', 'msd', '--lang', 'python', '--format', 'csv'], /unknown option '--format' for script/);
    refused(['script', 'heat-plate', '--lang', 'python'], /heat-plate has no script: it advances with its own stepper/);
    refused(['script', '--lang', 'python'], /script needs a model id/);
  });
});
