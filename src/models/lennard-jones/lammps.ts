import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { LennardJonesBox } from './md';

/**
 * LAMMPS (Debian's `lammps`, the `lmp` binary) as the reference engine for the tests and the
 * benchmark: it runs the same box from the same positions and velocities, with the settings the
 * lab copies (`pair_style lj/cut rc`, `pair_modify shift yes`, `neighbor 0.3 bin`,
 * `neigh_modify every 1 delay 0 check yes`, `fix nve`, `fix enforce2d`), and prints its thermo
 * output at full precision. Node-only: the page never loads this.
 */
export function lammpsAvailable(): boolean {
  return spawnSync('lmp', ['-h'], { encoding: 'utf8' }).status === 0;
}

export interface LammpsRun {
  /** Thermo rows: step, temp, pe, ke, etotal, press. */
  readonly rows: readonly (readonly number[])[];
  /** LAMMPS's own loop time (s). */
  readonly loopSeconds: number;
}

export interface LammpsSettings {
  readonly rc: number;
  readonly dt: number;
  readonly steps: number;
  readonly thermoEvery: number;
  /** `fix temp/berendsen T T tau`, or none. */
  readonly berendsen?: { readonly temperature: number; readonly tau: number };
}

/** LAMMPS's data file of the box: atom positions and velocities, a slab of thickness 1 in z. */
function dataFile(box: LennardJonesBox): string {
  const lines = [
    'LAMMPS data file written by SimLab',
    '',
    `${box.n} atoms`,
    '1 atom types',
    '',
    `0 ${box.side} xlo xhi`,
    `0 ${box.side} ylo yhi`,
    '-0.5 0.5 zlo zhi',
    '',
    'Masses',
    '',
    '1 1.0',
    '',
    'Atoms # atomic',
    '',
  ];
  for (let i = 0; i < box.n; i++) lines.push(`${i + 1} 1 ${box.x[i]} ${box.y[i]} 0`);
  lines.push('', 'Velocities', '');
  for (let i = 0; i < box.n; i++) lines.push(`${i + 1} ${box.vx[i]} ${box.vy[i]} 0`);
  return lines.join('\n') + '\n';
}

/** Runs LAMMPS from the box's current state; throws with LAMMPS's output when it fails. */
export function runLammps(box: LennardJonesBox, settings: LammpsSettings): LammpsRun {
  const folder = mkdtempSync(join(tmpdir(), 'simlab-lammps-'));
  try {
    writeFileSync(join(folder, 'box.data'), dataFile(box));
    const input = [
      'units lj',
      'dimension 2',
      'atom_style atomic',
      'boundary p p p',
      'read_data box.data',
      `pair_style lj/cut ${settings.rc}`,
      `pair_coeff 1 1 1.0 1.0 ${settings.rc}`,
      'pair_modify shift yes',
      'neighbor 0.3 bin',
      'neigh_modify every 1 delay 0 check yes',
      'fix 1 all nve',
      ...(settings.berendsen
        ? [
            `fix 2 all temp/berendsen ${settings.berendsen.temperature} ${settings.berendsen.temperature} ${settings.berendsen.tau}`,
          ]
        : []),
      'fix 3 all enforce2d',
      `timestep ${settings.dt}`,
      'thermo_style custom step temp pe ke etotal press',
      'thermo_modify format float %.17g',
      `thermo ${settings.thermoEvery}`,
      `run ${settings.steps}`,
    ].join('\n');
    writeFileSync(join(folder, 'in.lj'), input + '\n');
    const result = spawnSync('lmp', ['-in', 'in.lj', '-log', 'log.lammps', '-screen', 'none'], {
      cwd: folder,
      encoding: 'utf8',
    });
    if (result.status !== 0) throw new Error(`lmp failed:\n${result.stdout}${result.stderr}`);
    const log = readFileSync(join(folder, 'log.lammps'), 'utf8');
    const rows: number[][] = [];
    let inTable = false;
    for (const line of log.split('\n')) {
      const words = line.trim().split(/\s+/);
      if (words[0] === 'Step') inTable = true;
      else if (words[0] === 'Loop') inTable = false;
      else if (inTable && words.length === 6 && words.every((word) => Number.isFinite(Number(word))))
        rows.push(words.map(Number));
    }
    const loop = /Loop time of ([\d.eE+-]+)/.exec(log);
    return { rows, loopSeconds: loop ? Number(loop[1]) : Number.NaN };
  } finally {
    rmSync(folder, { recursive: true, force: true });
  }
}
