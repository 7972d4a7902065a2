import { normalVariate } from '../../core/random';
import { type LennardJonesBox, nearestImage } from './md';

export type Lattice = 'square' | 'hex' | 'random';

/** Closest approach allowed between two particles of a random start (V(0.9) ≈ 2.2). */
const RANDOM_CLOSEST = 0.9;
/** The densest random start that places its particles 0.9 σ apart without fail (its coverage is 0.38, below the 0.547 at which random placement jams). */
export const RANDOM_DENSITY_LIMIT = 0.6;
/** Draws for one particle of a random start before it is given up. */
const RANDOM_ATTEMPTS = 1000;

/**
 * Puts the particles in the box (on a lattice with more sites than particles, the empty sites are
 * spread evenly):
 * - `square`: ⌈√N⌉ a row;
 * - `hex`: a triangular lattice, rows √3/2 of the in-row spacing apart and every other row offset
 *   by half a spacing, with an even number of rows so that the offset repeats across the periodic
 *   boundary; the box is square, so the lattice is stretched a little to fit it;
 * - `random`: uniform, a new draw for any particle closer than 0.9 to one placed before (a grid
 *   of cells of that side finds the near ones).
 * Returns null, or why a random start cannot be had.
 */
export function placeParticles(box: LennardJonesBox, lattice: Lattice, random: () => number): string | null {
  const { n, x, y } = box;
  const L = box.side;
  if (lattice === 'random') return placeAtRandom(box, random);
  let columns: number;
  let rows: number;
  if (lattice === 'square') {
    columns = Math.ceil(Math.sqrt(n));
    rows = Math.ceil(n / columns);
  } else {
    // rows · (√3/2) a = columns · a = L, and rows · columns ≥ N.
    rows = Math.max(2, 2 * Math.round(Math.sqrt((2 * n) / Math.sqrt(3)) / 2));
    columns = Math.ceil(n / rows);
  }
  const dx = L / columns;
  const dy = L / rows;
  // Where the lattice has more sites than particles, the empty ones are spread evenly (point
  // defects), not gathered in a last, half-filled row.
  const sites = rows * columns;
  for (let i = 0; i < n; i++) {
    const site = Math.floor((i * sites) / n);
    const row = Math.floor(site / columns);
    const column = site - row * columns;
    const offset = lattice === 'hex' && row % 2 === 1 ? 0.5 : 0;
    x[i] = (column + 0.25 + offset) * dx;
    y[i] = (row + 0.5) * dy;
  }
  return null;
}

function placeAtRandom(box: LennardJonesBox, random: () => number): string | null {
  const { n, x, y } = box;
  const L = box.side;
  const half = 0.5 * L;
  const closest2 = RANDOM_CLOSEST * RANDOM_CLOSEST;
  const perSide = Math.max(1, Math.floor(L / RANDOM_CLOSEST));
  const head = new Int32Array(perSide * perSide).fill(-1);
  const next = new Int32Array(n);
  const cellOf = (value: number) => Math.min(perSide - 1, Math.floor((value / L) * perSide));
  for (let i = 0; i < n; i++) {
    let placed = false;
    for (let attempt = 0; attempt < RANDOM_ATTEMPTS && !placed; attempt++) {
      const xi = random() * L;
      const yi = random() * L;
      const cx = cellOf(xi);
      const cy = cellOf(yi);
      placed = true;
      for (let oy = -1; oy <= 1 && placed; oy++)
        for (let ox = -1; ox <= 1 && placed; ox++) {
          const cell = ((cy + oy + perSide) % perSide) * perSide + ((cx + ox + perSide) % perSide);
          for (let j = head[cell]!; j >= 0 && placed; j = next[j]!) {
            const dx = nearestImage(xi - x[j]!, L, half);
            const dy = nearestImage(yi - y[j]!, L, half);
            if (dx * dx + dy * dy < closest2) placed = false;
          }
        }
      if (placed) {
        x[i] = xi;
        y[i] = yi;
        const cell = cy * perSide + cx;
        next[i] = head[cell]!;
        head[cell] = i;
      }
    }
    if (!placed)
      return `a random start could not place ${n} particles at least ${RANDOM_CLOSEST} σ apart in a box of side ${Number(L.toPrecision(4))} σ: use lattice=square or hex, or a lower density`;
  }
  return null;
}

/**
 * Velocities from a Gaussian at temperature T0, the centre-of-mass drift removed, then scaled so
 * that the kinetic temperature (2N − 2 degrees of freedom) is T0 exactly, as LAMMPS's `velocity
 * create` does.
 */
export function drawVelocities(box: LennardJonesBox, temperature: number, random: () => number): void {
  const { n, vx, vy } = box;
  let sx = 0;
  let sy = 0;
  for (let i = 0; i < n; i++) {
    vx[i] = normalVariate(random);
    vy[i] = normalVariate(random);
    sx += vx[i]!;
    sy += vy[i]!;
  }
  for (let i = 0; i < n; i++) {
    vx[i]! -= sx / n;
    vy[i]! -= sy / n;
  }
  const current = (2 * box.kineticEnergy()) / Math.max(1, 2 * n - 2);
  const factor = current > 0 ? Math.sqrt(temperature / current) : 0;
  for (let i = 0; i < n; i++) {
    vx[i]! *= factor;
    vy[i]! *= factor;
  }
}
