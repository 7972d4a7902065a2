import { describe, expect, it } from 'vitest';
import { runModel } from '../../src/engine/run';
import { kuramoto, kuramotoParams, phaseVelocities } from '../../src/models/kuramoto/model';
import { ballParams, ceilingHeight, parabolaBall } from '../../src/models/parabola-ball/model';
import { pulleyChaos, pulleyParams, pulleyReach } from '../../src/models/pulley-chaos/model';

/** What the views draw from, exported by the models: checked against the runs they bound. */
describe('physics the views read from their models', () => {
  it('bounds both pulleys by the reach their energy allows, and the reach is nearly met', () => {
    const params = { ...pulleyParams.defaults, x1: 1.6, x2: -0.4 };
    const result = runModel(pulleyChaos, params, { tEnd: 200, every: 0.05, solver: pulleyChaos.solverDefaults });
    const reach = pulleyReach(params);
    const largest = Math.max(
      ...result.rows.flatMap((row) => [
        Math.abs(row[result.columns.indexOf('x1')]!),
        Math.abs(row[result.columns.indexOf('x2')]!),
      ]),
    );
    expect(largest).toBeLessThanOrEqual(reach);
    expect(largest).toBeGreaterThan(0.5 * reach);
  });

  it('puts the ball below E/g, and at its apex there when it starts at rest', () => {
    const params = { ...ballParams.defaults, x0: 0 };
    const result = runModel(parabolaBall, params, { tEnd: 5, every: 0.001, solver: parabolaBall.solverDefaults });
    const highest = Math.max(...result.rows.map((row) => row[result.columns.indexOf('y')]!));
    expect(highest).toBeLessThanOrEqual(ceilingHeight(params)! + 1e-9);
    expect(highest).toBeCloseTo(params.y0, 6);
    expect(ceilingHeight({ ...params, g: 0 })).toBeNull();
  });

  it("gives the Kuramoto page the model's θ̇: the right-hand side without inertia, the rate block with it", () => {
    const first = { ...kuramotoParams.defaults, N: 50, K: 2 };
    const system = kuramoto.create(first);
    const y = system.initialState();
    const dydt = new Float64Array(y.length);
    system.derivative(0, y, dydt);
    expect(Array.from(phaseVelocities(first)(y))).toEqual(Array.from(dydt));

    const inertial = { ...first, M: 2 };
    const state = kuramoto.create(inertial).initialState();
    expect(Array.from(phaseVelocities(inertial)(state))).toEqual(Array.from(state.subarray(50, 100)));
  });
});
