import { normalVariate, seededRandom } from '../../core/random';
import type { LennardJonesBox } from './md';

export type Lattice = 'square' | 'hex' | 'random';

/** Closest approach allowed between two particles of a random start (V(0.9) ≈ 2.2). */
const RANDOM_CLOSEST = 0.9;

/**
 * Puts the particles on a lattice filling the box: `square` (⌈√N⌉ a row), `hex` (rows offset by
 * half a spacing, row spacing √3/2 of the in-row one as near as the box allows), or `random`
 * (uniform, a new draw for any particle closer than 0.9 to one placed before). Returns null, or
 * why a random start cannot be had (too dense to place without overlaps).
 */
export function placeParticles(box: LennardJonesBox, lattice: Lattice, random: () => number): string | null {
  const { n, x, y } = box;
  const L = box.side;
  if (lattice === 'random') {
    const closest2 = RANDOM_CLOSEST * RANDOM_CLOSEST;
    const attempts = 200;
    for (let i = 0; i < n; i++) {
      let placed = false;
      for (let attempt = 0; attempt < attempts && !placed; attempt++) {
        const xi = random() * L;
        const yi = random() * L;
        placed = true;
        for (let j = 0; j < i && placed; j++) {
          let dx = xi - x[j]!;
          let dy = yi - y[j]!;
          dx -= L * Math.round(dx / L);
          dy -= L * Math.round(dy / L);
          if (dx * dx + dy * dy < closest2) placed = false;
        }
        if (placed) {
          x[i] = xi;
          y[i] = yi;
        }
      }
      if (!placed)
        return `a random start cannot place ${n} particles at least ${RANDOM_CLOSEST} apart in a box of side ${Number(L.toPrecision(4))}: use lattice=square or hex, or a lower density`;
    }
    return null;
  }
  // Columns and rows: square ⌈√N⌉ × ⌈N / columns⌉; hex with rows √3/2 closer than columns.
  const columns =
    lattice === 'square' ? Math.ceil(Math.sqrt(n)) : Math.max(1, Math.round(Math.sqrt((n * 2) / Math.sqrt(3))));
  const rows = Math.ceil(n / columns);
  const dx = L / columns;
  const dy = L / rows;
  for (let i = 0; i < n; i++) {
    const row = Math.floor(i / columns);
    const column = i - row * columns;
    const offset = lattice === 'hex' && row % 2 === 1 ? 0.5 : 0;
    x[i] = (column + 0.25 + offset) * dx;
    y[i] = (row + 0.5) * dy;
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

export { seededRandom };
