import { describe, expect, it } from 'vitest';
import { modelToPrepare, workerName } from '../../src/engine/protocol';
import { models } from '../../src/models/registry';

describe('a worker name', () => {
  it('carries the model a worker prepares, for every model, and a plain one carries none', () => {
    for (const { id } of models) expect(modelToPrepare(workerName('simlab-sim-x1-2-abc', id))).toBe(id);
    expect(modelToPrepare('simlab-sim-x1-2-abc')).toBeNull();
  });
});
