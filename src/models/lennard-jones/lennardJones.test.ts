import { describe, expect, it } from 'vitest';
import { defaultParams, parseParam } from '../../core/params';
import { seededRandom } from '../../core/random';
import { createRun } from '../../engine/createRun';
import { LennardJonesBox } from './md';
import { type FluidParams, lennardJones } from './model';
import { placeParticles } from './start';
import { LennardJonesFluid, RDF_BINS, SPEED_BINS, SPEED_RANGE, maxwellBoltzmann, stateLayout } from './system';

const params = (values: Partial<FluidParams> = {}): FluidParams => ({
  ...(defaultParams(lennardJones.params) as FluidParams),
  ...values,
});
const fluid = (values: Partial<FluidParams> = {}) => lennardJones.create(params(values)) as LennardJonesFluid;
const observe = (system: LennardJonesFluid) => {
  const out = new Float64Array(5);
  system.observe(0, out);
  return { KE: out[0]!, PE: out[1]!, E: out[2]!, T: out[3]!, P: out[4]! };
};
const run = (system: LennardJonesFluid, steps: number, each?: (step: number) => void) => {
  for (let s = 0; s < steps; s++) {
    expect(system.step(s * system.dt, system.dt)).toBeNull();
    each?.(s);
  }
};

describe('the pair potential', () => {
  const box = new LennardJonesBox({ n: 2, rho: 0.05, rc: 2.5, skin: 0.3, pairs: 'cells' });
  it('has its minimum at 2^(1/6) with V″ = 57.146 there, and is shifted to 0 at rc', () => {
    const r0 = 2 ** (1 / 6);
    const h = 1e-4;
    const k = 1e-5;
    const slope = (box.pairPotential(r0 + k) - box.pairPotential(r0 - k)) / (2 * k);
    const curvature = (box.pairPotential(r0 + h) - 2 * box.pairPotential(r0) + box.pairPotential(r0 - h)) / (h * h);
    expect(Math.abs(slope)).toBeLessThan(1e-7);
    expect(curvature).toBeCloseTo(57.146, 2);
    expect(box.pairPotential(2.5 - 1e-12)).toBeCloseTo(0, 9);
    expect(box.pairPotential(2.6)).toBe(0);
    // Unshifted, V(r0) = −1; the shift is V(2.5) = 4(2.5⁻¹² − 2.5⁻⁶).
    expect(box.pairPotential(r0)).toBeCloseTo(-1 - 4 * (2.5 ** -12 - 2.5 ** -6), 12);
  });

  it('holds a bound pair to its oscillation about r = 2^(1/6) at ω = √(57.146/μ), μ = ½', () => {
    const system = fluid({ N: 2, rho: 0.05, dt: 0.0005, T0: 0.01 });
    const { box: pair } = system;
    const r0 = 2 ** (1 / 6);
    const amplitude = 0.004;
    pair.x.set([2, 2 + r0 + amplitude]);
    pair.y.set([3, 3]);
    pair.vx.fill(0);
    pair.vy.fill(0);
    pair.refresh();
    // Zero crossings of r − r0, upward: one a period.
    const crossings: number[] = [];
    let previous = amplitude;
    for (let s = 1; s <= 20000; s++) {
      pair.step(system.dt);
      const r = pair.x[1]! - pair.x[0]! - r0;
      if (previous < 0 && r >= 0) crossings.push(s * system.dt - (r / (r - previous)) * system.dt);
      previous = r;
    }
    const period = (crossings[crossings.length - 1]! - crossings[0]!) / (crossings.length - 1);
    const omega = (2 * Math.PI) / period;
    expect(omega / Math.sqrt(57.146 / 0.5)).toBeCloseTo(1, 3);
  });
});

describe('the pair search', () => {
  for (const [n, rho, rc] of [
    [900, 0.3, 2.5],
    [900, 0.6, 2.5],
    [900, 0.9, 3],
    // Three cells a side (the half shell's smallest case), and two: the list then comes from all pairs.
    [50, 0.5, 2.5],
    [20, 0.5, 2.5],
  ] as const)
    it(`finds every pair within rc once with cells as with all pairs (N = ${n}, ρ = ${rho}, rc = ${rc}): the same forces, potential and virial`, () => {
      const make = (pairs: 'cells' | 'all') => {
        const box = new LennardJonesBox({ n, rho, rc, skin: 0.3, pairs });
        const random = seededRandom(7);
        placeParticles(box, 'square', random);
        // Jiggle the lattice so that many pairs sit near rc.
        for (let i = 0; i < box.n; i++) {
          box.x[i]! += 0.3 * (random() - 0.5);
          box.y[i]! += 0.3 * (random() - 0.5);
        }
        box.refresh();
        return box;
      };
      const cells = make('cells');
      const all = make('all');
      // And after 200 steps, through the rebuilds of the list.
      for (let s = 0; s < 200; s++) {
        cells.step(0.005);
        all.step(0.005);
      }
      expect(cells.builds).toBeGreaterThan(1);
      // The sums run in another order, and 200 chaotic steps grow that round-off to about 1e-10; a
      // pair missed at a rebuild would differ by its force, 0.04 even at rc.
      const near = (a: number, b: number) => expect(Math.abs(a - b)).toBeLessThan(1e-8 * Math.max(1, Math.abs(b)));
      near(cells.sums.potential, all.sums.potential);
      near(cells.sums.virial, all.sums.virial);
      for (let i = 0; i < cells.n; i++) {
        near(cells.fx[i]!, all.fx[i]!);
        near(cells.fy[i]!, all.fy[i]!);
      }
    });

  it('keeps Newton’s third law: the forces sum to zero, and the total momentum stays zero', () => {
    const system = fluid({ rho: 0.7 });
    run(system, 500);
    const { fx, fy, vx, vy, n } = system.box;
    let force = 0;
    let px = 0;
    let py = 0;
    for (let i = 0; i < n; i++) {
      force += fx[i]! + fy[i]!;
      px += vx[i]!;
      py += vy[i]!;
    }
    expect(Math.abs(force)).toBeLessThan(1e-9);
    expect(Math.abs(px) + Math.abs(py)).toBeLessThan(1e-10);
  });

  it('rebuilds the neighbour list only when a particle has moved more than half the skin', () => {
    const system = fluid();
    run(system, 1000);
    const builds = system.box.builds;
    // At T ≈ 1 a particle moves about 0.007 σ a step and half the skin is 0.15 σ: a rebuild every
    // ten to fifty steps, where a list rebuilt every step would make 1000.
    expect(builds).toBeGreaterThan(20);
    expect(builds).toBeLessThan(300);
  });
});

describe('velocity Verlet without a thermostat', () => {
  it('conserves the energy with an O(dt²) fluctuation and no drift', () => {
    const fluctuation = (dt: number, time: number) => {
      const system = fluid({ dt });
      const start = observe(system);
      let worst = 0;
      const early: number[] = [];
      const late: number[] = [];
      const steps = Math.round(time / dt);
      run(system, steps, (s) => {
        const { E } = observe(system);
        worst = Math.max(worst, Math.abs(E - start.E) / start.KE);
        (s < steps / 2 ? early : late).push(E);
      });
      const mean = (values: number[]) => values.reduce((a, b) => a + b, 0) / values.length;
      return { worst, drift: Math.abs(mean(late) - mean(early)) / start.KE };
    };
    const coarse = fluctuation(0.005, 25);
    const fine = fluctuation(0.0025, 25);
    expect(coarse.worst).toBeLessThan(2e-3);
    expect(coarse.worst / fine.worst).toBeGreaterThan(2.5);
    expect(coarse.worst / fine.worst).toBeLessThan(6);
    // No drift: the mean energy of the second half is that of the first, within the fluctuation.
    expect(coarse.drift).toBeLessThan(coarse.worst);
  });

  it('gives the same numbers, byte for byte, from the same seed; another seed, other numbers', () => {
    const rows = (seed: number) => {
      const created = createRun(lennardJones, params({ seed, lattice: 'random' }), {
        every: 0.5,
        tEnd: 2,
        solver: null,
      });
      created.advanceTo(2);
      return JSON.stringify(Array.from(created.observables));
    };
    expect(rows(3)).toBe(rows(3));
    expect(rows(3)).not.toBe(rows(4));
  });
});

describe('the thermostat and the distributions', () => {
  it('brings the temperature to T_target with Berendsen’s thermostat', () => {
    const system = fluid({ thermostat: 'berendsen', T_target: 0.6, tau: 0.2 });
    run(system, 1000);
    let sum = 0;
    run(system, 1000, () => (sum += observe(system).T));
    expect(sum / 1000).toBeCloseTo(0.6, 1);
    expect(Math.abs(sum / 1000 / 0.6 - 1)).toBeLessThan(0.02);
  });

  it('draws speeds from the 2-D Maxwell–Boltzmann distribution u e^{−u²/2} (u = v/√T) in a gas', () => {
    const system = fluid({ N: 2500, rho: 0.05, lattice: 'random' });
    run(system, 2000);
    const layout = stateLayout(2500);
    const width = SPEED_RANGE / SPEED_BINS;
    let difference = 0;
    for (let k = 0; k < SPEED_BINS; k++)
      difference += Math.abs(system.state[layout.speeds + k]! - maxwellBoltzmann((k + 0.5) * width)) * width;
    expect(difference).toBeLessThan(0.1);
    // Its mean is √(π/2) (a 3-D Maxwell–Boltzmann's would be √(8/π), a Gaussian's in one component 0.8).
    let mean = 0;
    for (let k = 0; k < SPEED_BINS; k++) mean += system.state[layout.speeds + k]! * (k + 0.5) * width * width;
    expect(mean / Math.sqrt(Math.PI / 2)).toBeCloseTo(1, 1);
    expect(Math.abs(mean / Math.sqrt(Math.PI / 2) - 1)).toBeLessThan(0.02);
  });

  it('shows a gas as g(r) ≈ 1 beyond the core, and a hexagonal solid as sharp peaks at its spacings', () => {
    const gas = fluid({ N: 2500, rho: 0.05, lattice: 'random' });
    run(gas, 2000);
    const solid = fluid({ N: 900, rho: 0.9, T0: 0.1, lattice: 'hex', thermostat: 'berendsen', T_target: 0.1 });
    run(solid, 1000);
    const g = (system: LennardJonesFluid, n: number) =>
      Array.from(system.state.subarray(stateLayout(n).rdf, stateLayout(n).rdf + RDF_BINS));
    const at = (values: number[], r: number) => values[Math.floor((r / 2.5) * RDF_BINS)]!;
    const gasG = g(gas, 2500);
    expect(at(gasG, 0.5)).toBe(0);
    const tail = gasG.slice(Math.floor(0.7 * RDF_BINS));
    expect(Math.abs(tail.reduce((a, b) => a + b, 0) / tail.length - 1)).toBeLessThan(0.15);
    const solidG = g(solid, 900);
    const peak = Math.max(...solidG);
    const where = ((solidG.indexOf(peak) + 0.5) / RDF_BINS) * 2.5;
    // A triangular lattice at ρ = 0.9: spacing √(2/(√3 ρ)) = 1.13 σ.
    expect(peak).toBeGreaterThan(4);
    expect(Math.abs(where - Math.sqrt(2 / (Math.sqrt(3) * 0.9)))).toBeLessThan(0.03);
  });
});

describe('the page’s actions', () => {
  it('heats and cools by scaling the temperature, and the piston sets the density', () => {
    const system = fluid();
    const before = observe(system).T;
    system.interact({ kind: 'heat', x: 0, y: 0, radius: 0, value: 1.25 });
    expect(observe(system).T / before).toBeCloseTo(1.25, 12);
    system.interact({ kind: 'cool', x: 0, y: 0, radius: 0, value: 0.5 });
    expect(observe(system).T / before).toBeCloseTo(0.625, 12);
    system.interact({ kind: 'piston', x: 0, y: 0, radius: 0, value: 0.6 });
    expect(system.box.side).toBeCloseTo(Math.sqrt(400 / 0.6), 12);
    expect(system.state[0]).toBe(system.box.side);
    run(system, 100);
  });

  it('pulls a grabbed particle towards the pointer on a spring, and lets it go', () => {
    const system = fluid({ T0: 0.05 });
    const { box } = system;
    const target = { x: box.x[0]! + 1, y: box.y[0]! };
    system.interact({ kind: 'grab', x: target.x, y: target.y, radius: 0, value: 0 });
    const start = box.x[0]!;
    run(system, 200);
    expect(box.x[0]! - start).toBeGreaterThan(0.3);
    system.interact({ kind: 'release', x: 0, y: 0, radius: 0, value: 0 });
    expect(box.tethered).toBe(-1);
  });
});

describe('bad input', () => {
  it('refuses a box narrower than 2·rc, naming N, ρ and rc', () => {
    expect(lennardJones.checkParams!(params({ N: 10, rho: 1 }))).toMatch(/N=10 at rho=1 .*\(rc=2\.5\)/);
    expect(lennardJones.checkParams!(params({ lattice: 'random', rho: 0.9 }))).toMatch(/lattice=random .* rho=0\.9/);
    expect(lennardJones.checkParams!(params())).toBeNull();
  });

  it('names dt, and stops before any value is non-finite, when the step is too long for the collisions', () => {
    const created = createRun(lennardJones, params({ rho: 1.2, T0: 5, dt: 0.02, N: 400 }), {
      every: 0.1,
      tEnd: 50,
      solver: null,
    });
    created.advanceTo(50);
    expect(created.status).toBe('failed');
    expect(created.message).toMatch(/dt=0\.02 is too large/);
    // The step that would have flung a particle was not taken: the state is the last one resolved.
    const [KE, , , , P] = Array.from(created.observables);
    expect(Number.isFinite(KE) && Number.isFinite(P)).toBe(true);
    expect(KE!).toBeLessThan(1e3);
  });

  it('refuses a Berendsen time shorter than the step, naming both, and a random start it cannot place', () => {
    expect(lennardJones.checkParams!(params({ thermostat: 'berendsen', tau: 0.01, dt: 0.02 }))).toMatch(
      /tau=0\.01 is shorter than dt=0\.02/,
    );
    expect(lennardJones.checkParams!(params({ lattice: 'random', rho: 0.65 }))).toMatch(/rho=0\.65/);
    for (const seed of [1, 2, 3, 4, 5])
      expect(() => fluid({ N: 2000, rho: 0.6, lattice: 'random', seed })).not.toThrow();
  });

  it('takes the piston only within the density’s range and a box no narrower than 2·rc', () => {
    const system = fluid({ N: 100, rho: 0.5 });
    const piston = (value: number) => system.interact({ kind: 'piston', x: 0, y: 0, radius: 0, value });
    expect(piston(5)).toBe(false);
    expect(piston(Number.NaN)).toBe(false);
    // N = 100 at ρ = 1.2 is a box of side 9.1 σ, wider than 2·rc.
    expect(piston(1.2)).toBe(true);
    expect(system.interact({ kind: 'grab', x: Number.NaN, y: 0, radius: 0, value: 0 })).toBe(false);
  });

  it('answers a bad enum or number in the one-line form every parameter has', () => {
    const spec = (name: string) => lennardJones.params.find((p) => p.name === name)!;
    expect(() => parseParam(spec('pairs'), 'octree')).toThrow(/pairs=octree .* cells, all/);
    expect(() => parseParam(spec('N'), '30000')).toThrow(/N=30000/);
  });
});
