import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/**/*.test.ts', 'src/**/*.test.ts'],
    exclude: ['tests/e2e/**'],
    environment: 'node',
    // Tests run any model, as the command line does: each model's code is loaded before them.
    setupFiles: ['tests/loadModels.ts'],
    // Generous: the heaviest numerics tests (a 20,000-oscillator sweep) take 20 s on an idle machine
    // and several times that on a loaded one; a timeout is a guard against a hang, not a speed test.
    testTimeout: 300_000,
    // Two files at a time, whatever the core count: many tests wait on a child process (the command
    // line, python3, octave), so a second file runs while one waits. Vitest's default on two cores is one.
    maxWorkers: 2,
    // The files of a worker share their modules: each file would otherwise load every model's code
    // (mathjs among it) again, half of the whole run's time (253 s isolated, 124 s shared, on two
    // cores). The tests hold no state between files: no mocks, no stubbed globals.
    isolate: false,
  },
});
