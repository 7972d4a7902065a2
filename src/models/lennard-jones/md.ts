/**
 * Two-dimensional Lennard-Jones molecular dynamics in reduced units (ε = σ = m = 1), the way
 * LAMMPS does it with `pair_style lj/cut`, `pair_modify shift yes`, `neighbor <skin> bin` and
 * `fix nve`, so that the numbers compare one to one:
 * - V(r) = 4 (r⁻¹² − r⁻⁶) − V(rc) for r < rc, and 0 beyond;
 * - velocity Verlet in a periodic square box with minimum-image distances;
 * - a Verlet neighbour list of the pairs within rc + skin, built from cell lists (or from all
 *   pairs, `pairs=all`, for teaching the difference), and rebuilt only when a particle has moved
 *   more than half the skin since the last build (LAMMPS's `check yes`);
 * - Newton's third law: each pair once, its force on both.
 * Positions and velocities are struct-of-arrays; a step allocates nothing (a neighbour list that
 * outgrows its arrays is reallocated at a rebuild, with room to spare).
 */

export type PairMethod = 'cells' | 'all';

export interface BoxOptions {
  readonly n: number;
  /** Number density N/A. */
  readonly rho: number;
  readonly rc: number;
  /** LAMMPS's `neighbor` skin. */
  readonly skin: number;
  readonly pairs: PairMethod;
}

/** Pair sums of the last force evaluation. */
export interface PairSums {
  /** Σ over pairs of the shifted potential. */
  potential: number;
  /** Σ over pairs of r_ij · f_ij, the virial of the pressure. */
  virial: number;
}

/**
 * The minimum image of a difference d of two coordinates in [0, L): one comparison does it, which
 * is faster than d − L·round(d/L) in the pair loops. `half` is L/2, passed in so that it is
 * computed once a loop.
 */
export function nearestImage(d: number, side: number, half: number): number {
  return d > half ? d - side : d < -half ? d + side : d;
}

export class LennardJonesBox {
  readonly n: number;
  /** Side of the square box, √(N/ρ); changed only by `setDensity`. */
  side: number;
  readonly x: Float64Array;
  readonly y: Float64Array;
  readonly vx: Float64Array;
  readonly vy: Float64Array;
  readonly fx: Float64Array;
  readonly fy: Float64Array;
  readonly sums: PairSums = { potential: 0, virial: 0 };
  /** Neighbour-list builds so far. */
  builds = 0;
  /** A particle held by a spring to a point (the pointer's drag), or −1. */
  tethered = -1;
  tetherX = 0;
  tetherY = 0;
  /** The drag spring's stiffness (ε/σ²): firm enough to pull a particle out of a solid. */
  tetherStiffness = 50;

  private readonly rc2: number;
  private readonly shift: number;
  private readonly listRange: number;
  private readonly pairs: PairMethod;
  private readonly xAtBuild: Float64Array;
  private readonly yAtBuild: Float64Array;
  /** The pairs (i, j > i) within rc + skin: j = neighbours[k] for k in [start[i], start[i + 1]). */
  private readonly start: Int32Array;
  private neighbours: Int32Array;
  private cellHead = new Int32Array(0);
  private readonly cellNext: Int32Array;

  /**
   * @param storage Where positions and velocities live, when the caller wants them in its own
   *   buffer (the state the page draws, without a copy a step).
   */
  constructor(
    options: BoxOptions,
    storage?: {
      readonly x: Float64Array;
      readonly y: Float64Array;
      readonly vx: Float64Array;
      readonly vy: Float64Array;
    },
  ) {
    const { n, rho, rc, skin, pairs } = options;
    this.n = n;
    this.side = Math.sqrt(n / rho);
    this.rc2 = rc * rc;
    const inverse6 = 1 / (this.rc2 * this.rc2 * this.rc2);
    this.shift = 4 * inverse6 * (inverse6 - 1);
    this.listRange = rc + skin;
    this.pairs = pairs;
    this.x = storage?.x ?? new Float64Array(n);
    this.y = storage?.y ?? new Float64Array(n);
    this.vx = storage?.vx ?? new Float64Array(n);
    this.vy = storage?.vy ?? new Float64Array(n);
    this.fx = new Float64Array(n);
    this.fy = new Float64Array(n);
    this.xAtBuild = new Float64Array(n);
    this.yAtBuild = new Float64Array(n);
    this.start = new Int32Array(n + 1);
    this.cellNext = new Int32Array(n);
    // π (rc + skin)² ρ / 2 neighbours a particle on average, with room for fluctuations.
    this.neighbours = new Int32Array(Math.ceil(n * (0.8 * Math.PI * this.listRange * this.listRange * rho + 8)));
  }

  /** The shifted pair potential, for tests and the page's readout. */
  pairPotential(r: number): number {
    const r2 = r * r;
    if (r2 >= this.rc2) return 0;
    const inverse6 = 1 / (r2 * r2 * r2);
    return 4 * inverse6 * (inverse6 - 1) - this.shift;
  }

  /** Σ ½ v². */
  kineticEnergy(): number {
    const { n, vx, vy } = this;
    let sum = 0;
    for (let i = 0; i < n; i++) sum += vx[i]! * vx[i]! + vy[i]! * vy[i]!;
    return 0.5 * sum;
  }

  /** Positions and velocities changed from outside (a start, a drag, a piston): forces and list anew. */
  refresh(): void {
    this.wrapAll();
    this.buildList();
    this.computeForces();
  }

  /**
   * One velocity-Verlet step of dt, unless it would move a particle farther than `largestMove`
   * (σ): a step that moves one by a good part of σ has not resolved the collision, and the next
   * is a blow-up. Returns the largest distance the step moves a particle; one over the limit (or
   * not finite) leaves the state as it was.
   */
  step(dt: number, largestMove = Number.POSITIVE_INFINITY): number {
    const { n, x, y, vx, vy, fx, fy } = this;
    const halfStep = 0.5 * dt;
    const L = this.side;
    let fastest = 0;
    for (let i = 0; i < n; i++) {
      const ux = vx[i]! + halfStep * fx[i]!;
      const uy = vy[i]! + halfStep * fy[i]!;
      const speed2 = ux * ux + uy * uy;
      if (!(speed2 <= fastest)) fastest = speed2;
    }
    const moved = dt * Math.sqrt(fastest);
    if (!(moved <= largestMove) || !(moved < L)) return Number.isFinite(moved) ? moved : Number.POSITIVE_INFINITY;
    for (let i = 0; i < n; i++) {
      vx[i]! += halfStep * fx[i]!;
      vy[i]! += halfStep * fy[i]!;
      let xi = x[i]! + dt * vx[i]!;
      let yi = y[i]! + dt * vy[i]!;
      if (xi >= L) xi -= L;
      else if (xi < 0) xi += L;
      if (yi >= L) yi -= L;
      else if (yi < 0) yi += L;
      x[i] = xi;
      y[i] = yi;
    }
    if (this.pairs === 'cells' && this.movedTooFar()) this.buildList();
    this.computeForces();
    for (let i = 0; i < n; i++) {
      vx[i]! += halfStep * fx[i]!;
      vy[i]! += halfStep * fy[i]!;
    }
    return moved;
  }

  /**
   * Adds to counts[k] the pairs at distances in [k·w, (k + 1)·w), w = range / counts.length, for
   * range ≤ rc: from the neighbour list (which holds every pair within rc), or from all pairs.
   */
  histogramPairs(counts: Float64Array, range: number): void {
    const { n, x, y, start, neighbours } = this;
    const L = this.side;
    const half = 0.5 * L;
    const bins = counts.length;
    const perBin = bins / range;
    const range2 = range * range;
    const everyPair = this.pairs === 'all';
    for (let i = 0; i < n; i++) {
      const xi = x[i]!;
      const yi = y[i]!;
      const first = everyPair ? i + 1 : start[i]!;
      const end = everyPair ? n : start[i + 1]!;
      for (let k = first; k < end; k++) {
        const j = everyPair ? k : neighbours[k]!;
        const dx = nearestImage(xi - x[j]!, L, half);
        const dy = nearestImage(yi - y[j]!, L, half);
        const r2 = dx * dx + dy * dy;
        if (r2 < range2) counts[Math.min(bins - 1, Math.floor(Math.sqrt(r2) * perBin))]! += 1;
      }
    }
  }

  /** Rescales the box and the positions with it to density rho (a piston), keeping the velocities. */
  setDensity(rho: number): void {
    const factor = Math.sqrt(this.n / rho) / this.side;
    this.side *= factor;
    for (let i = 0; i < this.n; i++) {
      this.x[i]! *= factor;
      this.y[i]! *= factor;
    }
    this.refresh();
  }

  private wrapAll(): void {
    const { n, x, y } = this;
    const L = this.side;
    for (let i = 0; i < n; i++) {
      x[i] = x[i]! - L * Math.floor(x[i]! / L);
      y[i] = y[i]! - L * Math.floor(y[i]! / L);
      // x − L·floor(x/L) can round up to L itself.
      if (x[i]! >= L) x[i] = 0;
      if (y[i]! >= L) y[i] = 0;
    }
  }

  /** Has any particle moved more than half the skin (minimum image) since the list was built? */
  private movedTooFar(): boolean {
    const { n, x, y, xAtBuild, yAtBuild } = this;
    const L = this.side;
    const half = 0.5 * L;
    const halfSkin = 0.5 * (this.listRange - Math.sqrt(this.rc2));
    const limit = halfSkin * halfSkin;
    for (let i = 0; i < n; i++) {
      const dx = nearestImage(x[i]! - xAtBuild[i]!, L, half);
      const dy = nearestImage(y[i]! - yAtBuild[i]!, L, half);
      if (dx * dx + dy * dy > limit) return true;
    }
    return false;
  }

  private buildList(): void {
    if (this.pairs === 'all') return;
    const { n, x, start } = this;
    this.builds++;
    this.xAtBuild.set(x);
    this.yAtBuild.set(this.y);
    const L = this.side;
    const range2 = this.listRange * this.listRange;
    const cellsPerSide = Math.floor(L / this.listRange);
    // Fewer than three cells a side would visit a neighbour cell twice: the list from all pairs then.
    const useCells = cellsPerSide >= 3;
    let count: number;
    for (;;) {
      count = useCells ? this.listFromCells(cellsPerSide, range2) : this.listFromAllPairs(range2);
      if (count >= 0) break;
      this.neighbours = new Int32Array(Math.ceil(this.neighbours.length * 1.5) + n);
    }
    start[n] = count;
  }

  /** Fills the list from all pairs; −1 when it does not fit. */
  private listFromAllPairs(range2: number): number {
    const { n, x, y, start, neighbours } = this;
    const L = this.side;
    const half = 0.5 * L;
    const capacity = neighbours.length;
    let count = 0;
    for (let i = 0; i < n; i++) {
      start[i] = count;
      const xi = x[i]!;
      const yi = y[i]!;
      for (let j = i + 1; j < n; j++) {
        const dx = nearestImage(xi - x[j]!, L, half);
        const dy = nearestImage(yi - y[j]!, L, half);
        if (dx * dx + dy * dy < range2) {
          if (count === capacity) return -1;
          neighbours[count++] = j;
        }
      }
    }
    return count;
  }

  /**
   * Fills the list from cell lists of side ≥ rc + skin: each particle's pairs with the later
   * particles of its own cell and with every particle of four of its eight neighbour cells (the
   * half shell), so each pair is found once. −1 when it does not fit.
   */
  private listFromCells(cellsPerSide: number, range2: number): number {
    const { n, x, y, start, cellNext } = this;
    const cells = cellsPerSide * cellsPerSide;
    if (this.cellHead.length !== cells) this.cellHead = new Int32Array(cells);
    const head = this.cellHead;
    head.fill(-1);
    const L = this.side;
    const half = 0.5 * L;
    const perLength = cellsPerSide / L;
    for (let i = n - 1; i >= 0; i--) {
      const cx = Math.min(cellsPerSide - 1, Math.floor(x[i]! * perLength));
      const cy = Math.min(cellsPerSide - 1, Math.floor(y[i]! * perLength));
      const cell = cy * cellsPerSide + cx;
      cellNext[i] = head[cell]!;
      head[cell] = i;
    }
    const neighbours = this.neighbours;
    const capacity = neighbours.length;
    let count = 0;
    for (let i = 0; i < n; i++) {
      start[i] = count;
      const xi = x[i]!;
      const yi = y[i]!;
      const cx = Math.min(cellsPerSide - 1, Math.floor(xi * perLength));
      const cy = Math.min(cellsPerSide - 1, Math.floor(yi * perLength));
      // Shell −1 is the later particles of its own cell; 0–3 the half shell: east, north-east,
      // north, north-west.
      for (let shell = -1; shell < 4; shell++) {
        let j: number;
        if (shell < 0) j = cellNext[i]!;
        else {
          const ox = shell === 0 ? 1 : shell === 1 ? 1 : shell === 2 ? 0 : -1;
          const oy = shell === 0 ? 0 : 1;
          let nx = cx + ox;
          let ny = cy + oy;
          if (nx >= cellsPerSide) nx -= cellsPerSide;
          else if (nx < 0) nx += cellsPerSide;
          if (ny >= cellsPerSide) ny -= cellsPerSide;
          j = head[ny * cellsPerSide + nx]!;
        }
        for (; j >= 0; j = cellNext[j]!) {
          const dx = nearestImage(xi - x[j]!, L, half);
          const dy = nearestImage(yi - y[j]!, L, half);
          if (dx * dx + dy * dy < range2) {
            if (count === capacity) return -1;
            neighbours[count++] = j;
          }
        }
      }
    }
    return count;
  }

  /**
   * Forces, the potential and the virial: from the neighbour list, or (`pairs=all`) from every
   * pair, every step. The pair loop is written once; `all` walks j from i + 1 to n.
   */
  private computeForces(): void {
    const { n, x, y, fx, fy, start, neighbours, rc2, shift } = this;
    fx.fill(0);
    fy.fill(0);
    const L = this.side;
    const half = 0.5 * L;
    const inverseL = 1 / L;
    const everyPair = this.pairs === 'all';
    let potential = 0;
    let virial = 0;
    for (let i = 0; i < n; i++) {
      const xi = x[i]!;
      const yi = y[i]!;
      let fxi = 0;
      let fyi = 0;
      const first = everyPair ? i + 1 : start[i]!;
      const end = everyPair ? n : start[i + 1]!;
      for (let k = first; k < end; k++) {
        const j = everyPair ? k : neighbours[k]!;
        const dx = nearestImage(xi - x[j]!, L, half);
        const dy = nearestImage(yi - y[j]!, L, half);
        const r2 = dx * dx + dy * dy;
        if (r2 >= rc2) continue;
        const inverse2 = 1 / r2;
        const inverse6 = inverse2 * inverse2 * inverse2;
        // f(r)/r = 48 r⁻¹⁴ − 24 r⁻⁸ = 48 r⁻⁶ (r⁻⁶ − ½) r⁻².
        const forceOverR = 48 * inverse6 * (inverse6 - 0.5) * inverse2;
        const ex = forceOverR * dx;
        const ey = forceOverR * dy;
        fxi += ex;
        fyi += ey;
        fx[j]! -= ex;
        fy[j]! -= ey;
        potential += 4 * inverse6 * (inverse6 - 1) - shift;
        virial += forceOverR * r2;
      }
      fx[i]! += fxi;
      fy[i]! += fyi;
    }
    this.sums.potential = potential;
    this.sums.virial = virial;
    const held = this.tethered;
    if (held >= 0) {
      // The pull towards the pointer, by the shortest way round the box; outside the pair sums.
      let dx = this.tetherX - x[held]!;
      let dy = this.tetherY - y[held]!;
      dx -= L * Math.round(dx * inverseL);
      dy -= L * Math.round(dy * inverseL);
      fx[held]! += this.tetherStiffness * dx;
      fy[held]! += this.tetherStiffness * dy;
    }
  }
}
