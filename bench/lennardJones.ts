/**
 * Lennard-Jones figures for `npm run bench`: atom-steps per second of `simlab run lennard-jones` at
 * N = 19,881 (141², ρ = 0.5) against LAMMPS's `lj/cut` on one core in the same run, and the cell
 * lists against all pairs at N = 4096. Without LAMMPS (`lmp`) the first is skipped with a note.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { LennardJonesBox } from '../src/models/lennard-jones/md';
import { lammpsAvailable } from '../src/models/lennard-jones/lammps';
import { seededRandom } from '../src/core/random';
import { drawVelocities, placeParticles } from '../src/models/lennard-jones/start';
import { best } from './timing';

type Report = (line: string) => void;

const SIDE = 141;
const STEPS = 2000;

/** Wall seconds of `simlab run` over STEPS steps at N = 141², the command a user runs. */
function simlabSeconds(): number {
  const started = performance.now();
  const result = spawnSync(
    'node',
    [
      'scripts/simlab.mjs',
      'run',
      'lennard-jones',
      '--set',
      `N=${SIDE * SIDE}`,
      '--t-end',
      String(STEPS * 0.005),
      '--every',
      '1',
      '--quiet',
    ],
    { encoding: 'utf8' },
  );
  if (result.status !== 0) throw new Error(result.stderr);
  return (performance.now() - started) / 1000;
}

/** LAMMPS's loop time over the same STEPS steps of the same state point (its own lattice and velocities). */
function lammpsSeconds(): number {
  const folder = mkdtempSync(join(tmpdir(), 'simlab-bench-'));
  try {
    const input = [
      'units lj',
      'dimension 2',
      'atom_style atomic',
      'boundary p p p',
      'lattice sq 0.5',
      `region box block 0 ${SIDE} 0 ${SIDE} -0.5 0.5`,
      'create_box 1 box',
      'create_atoms 1 box',
      'mass 1 1.0',
      'velocity all create 1.0 87287 loop geom',
      'pair_style lj/cut 2.5',
      'pair_coeff 1 1 1.0 1.0 2.5',
      'pair_modify shift yes',
      'neighbor 0.3 bin',
      'neigh_modify every 1 delay 0 check yes',
      'fix 1 all nve',
      'fix 2 all enforce2d',
      'timestep 0.005',
      'thermo 200',
      `run ${STEPS}`,
    ].join('\n');
    writeFileSync(join(folder, 'in.lj'), input + '\n');
    const started = performance.now();
    const result = spawnSync('lmp', ['-in', 'in.lj', '-log', 'none', '-screen', 'none'], { cwd: folder });
    if (result.status !== 0) throw new Error('lmp failed');
    return (performance.now() - started) / 1000;
  } finally {
    rmSync(folder, { recursive: true, force: true });
  }
}

export function lennardJonesBench(report: Report): void {
  const atoms = SIDE * SIDE;
  report(`\nlennard-jones, N = ${atoms} at ρ = 0.5, T₀ = 1, ${STEPS} steps of 0.005 (NVE, rc 2.5, skin 0.3):`);
  if (lammpsAvailable()) {
    // Alternating, the best of two each: the machine's load changes over a run.
    let lammps = Number.POSITIVE_INFINITY;
    let ours = Number.POSITIVE_INFINITY;
    for (let round = 0; round < 2; round++) {
      lammps = Math.min(lammps, lammpsSeconds());
      ours = Math.min(ours, simlabSeconds());
    }
    const rate = (seconds: number) => ((atoms * STEPS) / seconds / 1e6).toFixed(2);
    report(`  LAMMPS lmp (one core, whole process): ${rate(lammps)} M atom-steps/s (baseline 1.00×)`);
    report(
      `  simlab run lennard-jones (whole command): ${rate(ours)} M atom-steps/s, ${(lammps / ours).toFixed(2)}× LAMMPS (goal ≥ 0.5×)`,
    );
  } else report('  (LAMMPS, `lmp`, is not installed here: the comparison is skipped; apt-get install lammps)');

  // Cells against all pairs at N = 4096, per step, in the same process.
  const box = (pairs: 'cells' | 'all') => {
    const made = new LennardJonesBox({ n: 4096, rho: 0.5, rc: 2.5, skin: 0.3, pairs });
    const random = seededRandom(1);
    placeParticles(made, 'square', random);
    drawVelocities(made, 1, random);
    made.refresh();
    return made;
  };
  const cells = box('cells');
  const all = box('all');
  let cellStep = Number.POSITIVE_INFINITY;
  let allStep = Number.POSITIVE_INFINITY;
  for (let round = 0; round < 3; round++) {
    cellStep = Math.min(
      cellStep,
      best(3, () => {
        for (let s = 0; s < 50; s++) cells.step(0.005);
      }) / 50,
    );
    allStep = Math.min(
      allStep,
      best(2, () => all.step(0.005)),
    );
  }
  report(`  N = 4096, all pairs: ${allStep.toFixed(2)} ms a step (baseline 1.00×)`);
  report(
    `  N = 4096, cell and neighbour lists: ${cellStep.toFixed(3)} ms a step, ${(allStep / cellStep).toFixed(1)}× faster (goal ≥ 20×)`,
  );
}
