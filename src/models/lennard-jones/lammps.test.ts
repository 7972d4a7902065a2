import { describe, expect, it } from 'vitest';
import { defaultParams } from '../../core/params';
import { type LammpsSettings, lammpsAvailable, runLammps } from './lammps';
import { type FluidParams, lennardJones } from './model';
import type { LennardJonesFluid } from './system';

/**
 * The lab against LAMMPS, the reference engine of molecular dynamics: the same box, from the same
 * positions and velocities, with the same cut-off, shift, neighbour list, integrator and
 * thermostat. Needs Debian's `lammps` (`lmp`); without it these are skipped with a note.
 */
const available = lammpsAvailable();
if (!available)
  console.log(
    'lennard-jones: LAMMPS (lmp) is not installed here; the comparisons with it are skipped (apt-get install lammps)',
  );

const fluid = (values: Partial<FluidParams>) =>
  lennardJones.create({ ...(defaultParams(lennardJones.params) as FluidParams), ...values }) as LennardJonesFluid;

/** Our thermo rows (step, temp, pe, ke, etotal, press) every `every` steps, LAMMPS's columns. */
function ownRows(system: LennardJonesFluid, steps: number, every: number): number[][] {
  const out = new Float64Array(5);
  const row = (step: number) => {
    system.observe(0, out);
    return [step, out[3]!, out[1]!, out[0]!, out[2]!, out[4]!];
  };
  const rows = [row(0)];
  for (let s = 1; s <= steps; s++) {
    const failed = system.step((s - 1) * system.dt, system.dt);
    if (failed) throw new Error(failed);
    if (s % every === 0) rows.push(row(s));
  }
  return rows;
}

/** Mean and standard error of a correlated series by blocking into 10 blocks. */
function blockMean(values: readonly number[]): { mean: number; error: number } {
  const blocks = 10;
  const size = Math.floor(values.length / blocks);
  const means = Array.from({ length: blocks }, (_, b) => {
    const block = values.slice(b * size, (b + 1) * size);
    return block.reduce((a, v) => a + v, 0) / block.length;
  });
  const mean = means.reduce((a, v) => a + v, 0) / blocks;
  const variance = means.reduce((a, v) => a + (v - mean) * (v - mean), 0) / (blocks - 1);
  return { mean, error: Math.sqrt(variance / blocks) };
}

const column = (rows: readonly (readonly number[])[], index: number, from: number) =>
  rows.filter((row) => row[0]! >= from).map((row) => row[index]!);

describe.runIf(available)('lennard-jones against LAMMPS', () => {
  for (const { rho, rc, T0, lattice, berendsen } of [
    { rho: 0.5, rc: 2.5, T0: 1, lattice: 'square' },
    { rho: 0.8, rc: 3, T0: 0.5, lattice: 'hex' },
    { rho: 0.2, rc: 2.5, T0: 2, lattice: 'random' },
    { rho: 0.5, rc: 2.5, T0: 1, lattice: 'square', berendsen: { temperature: 0.5, tau: 0.1 } },
  ] as const)
    it(`follows LAMMPS step for step from the same start (ρ = ${rho}, rc = ${rc}, T₀ = ${T0}, ${lattice}${berendsen ? ', Berendsen at T = 0.5' : ''}): T, PE, KE, E and P over 100 steps`, () => {
      const system = fluid({
        rho,
        rc,
        T0,
        N: 400,
        lattice,
        ...(berendsen ? { thermostat: 'berendsen', T_target: berendsen.temperature, tau: berendsen.tau } : {}),
      });
      const settings: LammpsSettings = {
        rc,
        dt: 0.005,
        steps: 100,
        thermoEvery: 10,
        ...(berendsen ? { berendsen } : {}),
      };
      const reference = runLammps(system.box, settings).rows;
      const ours = ownRows(system, settings.steps, settings.thermoEvery);
      expect(reference.length).toBe(ours.length);
      reference.forEach((row, r) =>
        row.forEach((value, c) => {
          if (c === 0) return;
          const scale = Math.max(1, Math.abs(value));
          expect(Math.abs(ours[r]![c]! - value) / scale, `step ${row[0]}, column ${c}`).toBeLessThan(1e-9);
        }),
      );
    });

  for (const { rho, T0, berendsen } of [
    { rho: 0.5, T0: 1, berendsen: undefined },
    { rho: 0.7, T0: 1, berendsen: { temperature: 0.5, tau: 0.5 } },
  ])
    it(`agrees with LAMMPS on the mean pressure and potential energy within statistical error (ρ = ${rho}, ${berendsen ? `Berendsen at T = ${berendsen.temperature}` : 'NVE'})`, () => {
      const values: Partial<FluidParams> = berendsen
        ? { rho, T0, thermostat: 'berendsen', T_target: berendsen.temperature, tau: berendsen.tau }
        : { rho, T0 };
      const system = fluid({ N: 400, ...values });
      const settings: LammpsSettings = {
        rc: 2.5,
        dt: 0.005,
        steps: 10000,
        thermoEvery: 10,
        ...(berendsen ? { berendsen } : {}),
      };
      const reference = runLammps(system.box, settings).rows;
      const ours = ownRows(system, settings.steps, settings.thermoEvery);
      // After the lattice has melted: the last 8000 steps.
      for (const [name, index] of [
        ['P', 5],
        ['PE', 2],
      ] as const) {
        const a = blockMean(column(ours, index, 2000));
        const b = blockMean(column(reference, index, 2000));
        const allowed = 3 * Math.hypot(a.error, b.error);
        expect(
          Math.abs(a.mean - b.mean),
          `${name}: ours ${a.mean} ± ${a.error}, LAMMPS ${b.mean} ± ${b.error}`,
        ).toBeLessThan(allowed);
      }
    });

  it('holds the NVE energy as tightly as LAMMPS does on the same system: the same spread (N = 400, ρ = 0.5, T₀ = 1, 10,000 steps)', () => {
    const system = fluid({ N: 400, rho: 0.5, T0: 1 });
    const settings: LammpsSettings = { rc: 2.5, dt: 0.005, steps: 10000, thermoEvery: 10 };
    const reference = runLammps(system.box, settings).rows;
    const ours = ownRows(system, settings.steps, settings.thermoEvery);
    // The spread of E about its mean, over KE0: the largest excursion is one rare collision, and
    // the trajectories part after a few thousand steps (chaos), so that one is compared as an RMS.
    const spread = (rows: readonly (readonly number[])[]) => {
      const energies = rows.map((row) => row[4]!);
      const mean = energies.reduce((a, v) => a + v, 0) / energies.length;
      const rms = Math.sqrt(energies.reduce((a, v) => a + (v - mean) * (v - mean), 0) / energies.length);
      const largest = Math.max(...energies.map((v) => Math.abs(v - energies[0]!)));
      return { rms: rms / rows[0]![3]!, largest: largest / rows[0]![3]! };
    };
    const own = spread(ours);
    const lammps = spread(reference);
    console.log(
      `lennard-jones NVE over 10,000 steps, (E − E0)/KE0: RMS ours ${own.rms.toExponential(2)}, LAMMPS ${lammps.rms.toExponential(2)}; largest ours ${own.largest.toExponential(2)}, LAMMPS ${lammps.largest.toExponential(2)}`,
    );
    expect(own.rms).toBeLessThan(1.1 * lammps.rms);
    expect(own.largest).toBeLessThan(2e-3);
  });
});
