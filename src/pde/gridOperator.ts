/**
 * M = I − c·L_h on a rectangular grid of nx × ny nodes (boundary nodes included, row-major with y
 * outer: index p = j·nx + i), where L_h is the 5-point Laplacian. Dirichlet nodes are fixed (their
 * rows are the identity). On Neumann and Robin edges the boundary node is an unknown whose stencil
 * uses a ghost node eliminated through the boundary condition, second-order accurate:
 *   Neumann, inward flux q:        T_ghost = T_inner + 2Δ q / k
 *   Robin, −k ∂T/∂n = h (T − T∞):  T_ghost = T_inner − 2Δ (h/k)(T − T∞)
 * The linear part lands in the coefficients below; the constant part is `boundaryForcing`. With
 * the trapezoid weights W (½ on edges, ¼ at corners) W·M is symmetric, so the insulated plate
 * conserves Σ W T exactly and conjugate gradients work in the W inner product.
 *
 * Interior nodes share constant coefficients, so kernels run a tight loop over them and a short
 * list for the boundary nodes.
 */

export type EdgeName = 'left' | 'right' | 'bottom' | 'top';
export const EDGES: readonly EdgeName[] = ['left', 'right', 'bottom', 'top'];
export type BoundaryKind = 'dirichlet' | 'neumann' | 'robin';

export interface EdgeCondition {
  readonly kind: BoundaryKind;
  /** Dirichlet temperature. */
  readonly temperature: number;
  /** Neumann inward flux (W/m²). */
  readonly flux: number;
  /** Robin h/k (1/m). */
  readonly beta: number;
  /** Robin ambient temperature. */
  readonly ambient: number;
}

export type Boundaries = Readonly<Record<EdgeName, EdgeCondition>>;

export class GridOperator {
  readonly size: number;
  readonly cx: number;
  readonly cy: number;
  /** Diagonal of interior rows: 1 + 2cx + 2cy. */
  readonly diagonal: number;
  /** 1 at Dirichlet nodes. */
  readonly fixed: Uint8Array;
  /** The Dirichlet nodes' indices. */
  readonly fixedIndex: Int32Array;
  /** Non-Dirichlet boundary nodes. */
  readonly edgeIndex: Int32Array;
  readonly edgeDiagonal: Float64Array;
  /** Neighbour indices and coefficients, four per edge node (W, E, S, N); a missing neighbour has index = self, coefficient 0. */
  readonly edgeNeighbour: Int32Array;
  readonly edgeCoefficient: Float64Array;
  /** Trapezoid weights (products of ½ at the ends), for means and the W inner product. */
  readonly weight: Float64Array;
  /** Position of each node in the edge list, −1 for interior and fixed nodes. */
  readonly edgeSlot: Int32Array;
  private readonly coupledIndex: Int32Array;
  private readonly coupledNeighbour: Int32Array;
  private readonly coupledCoefficient: Float64Array;

  constructor(
    readonly nx: number,
    readonly ny: number,
    readonly dx: number,
    readonly dy: number,
    /** The c of M = I − c L (θ·Δt·α for an implicit step, −Δt·α for an explicit one). */
    readonly c: number,
    readonly boundaries: Boundaries,
  ) {
    this.size = nx * ny;
    this.cx = c / (dx * dx);
    this.cy = c / (dy * dy);
    this.diagonal = 1 + 2 * this.cx + 2 * this.cy;
    this.fixed = new Uint8Array(this.size);
    this.weight = new Float64Array(this.size);
    const edges: number[] = [];
    for (let j = 0; j < ny; j++) {
      for (let i = 0; i < nx; i++) {
        const p = j * nx + i;
        this.weight[p] = (i === 0 || i === nx - 1 ? 0.5 : 1) * (j === 0 || j === ny - 1 ? 0.5 : 1);
        const onEdge = i === 0 || i === nx - 1 || j === 0 || j === ny - 1;
        if (!onEdge) continue;
        if (this.isDirichlet(i, j)) this.fixed[p] = 1;
        else edges.push(p);
      }
    }
    const fixedNodes: number[] = [];
    this.forEachFixed((p) => fixedNodes.push(p));
    this.fixedIndex = Int32Array.from(fixedNodes);
    this.edgeIndex = Int32Array.from(edges);
    const count = this.edgeIndex.length;
    this.edgeDiagonal = new Float64Array(count);
    this.edgeNeighbour = new Int32Array(4 * count);
    this.edgeCoefficient = new Float64Array(4 * count);
    for (let m = 0; m < count; m++) this.fillEdgeRow(m);
    this.edgeSlot = new Int32Array(this.size).fill(-1);
    for (let m = 0; m < count; m++) this.edgeSlot[this.edgeIndex[m]!] = m;
    // Free nodes with a fixed neighbour, and the coefficients that couple them to it.
    const coupled: [number, number[], number[]][] = [];
    for (let p = 0; p < this.size; p++) {
      if (this.fixed[p]) continue;
      const neighbours: number[] = [];
      const coefficients: number[] = [];
      this.forEachNeighbour(p, (q, coefficient) => {
        if (this.fixed[q] && coefficient !== 0) {
          neighbours.push(q);
          coefficients.push(coefficient);
        }
      });
      if (neighbours.length > 0) coupled.push([p, neighbours, coefficients]);
    }
    this.coupledIndex = Int32Array.from(coupled.map(([p]) => p));
    this.coupledNeighbour = new Int32Array(4 * coupled.length);
    this.coupledCoefficient = new Float64Array(4 * coupled.length);
    coupled.forEach(([p, neighbours, coefficients], m) => {
      for (let k = 0; k < 4; k++) {
        this.coupledNeighbour[4 * m + k] = neighbours[k] ?? p;
        this.coupledCoefficient[4 * m + k] = coefficients[k] ?? 0;
      }
    });
  }

  /** Calls `action` with each neighbour of free node p and its coefficient in M. */
  private forEachNeighbour(p: number, action: (q: number, coefficient: number) => void): void {
    const slot = this.edgeSlot[p]!;
    if (slot >= 0) {
      for (let k = 0; k < 4; k++) action(this.edgeNeighbour[4 * slot + k]!, this.edgeCoefficient[4 * slot + k]!);
      return;
    }
    action(p - 1, -this.cx);
    action(p + 1, -this.cx);
    action(p - this.nx, -this.cy);
    action(p + this.nx, -this.cy);
  }

  isDirichlet(i: number, j: number): boolean {
    const { boundaries: b, nx, ny } = this;
    return (
      (i === 0 && b.left.kind === 'dirichlet') ||
      (i === nx - 1 && b.right.kind === 'dirichlet') ||
      (j === 0 && b.bottom.kind === 'dirichlet') ||
      (j === ny - 1 && b.top.kind === 'dirichlet')
    );
  }

  /** Fixed values: an edge's temperature; at a corner of two Dirichlet edges, their mean. */
  dirichletValue(i: number, j: number): number {
    const { boundaries: b, nx, ny } = this;
    let sum = 0;
    let count = 0;
    const add = (edge: EdgeCondition, on: boolean) => {
      if (on && edge.kind === 'dirichlet') {
        sum += edge.temperature;
        count++;
      }
    };
    add(b.left, i === 0);
    add(b.right, i === nx - 1);
    add(b.bottom, j === 0);
    add(b.top, j === ny - 1);
    return count === 0 ? Number.NaN : sum / count;
  }

  /** The constant part of L_h at each node from Neumann fluxes and Robin ambients (k divides q). */
  boundaryForcing(conductivity: number, out: Float64Array): void {
    out.fill(0);
    const { nx, ny, dx, dy, boundaries: b } = this;
    const term = (edge: EdgeCondition, spacing: number) =>
      edge.kind === 'neumann'
        ? (2 * edge.flux) / (conductivity * spacing)
        : edge.kind === 'robin'
          ? (2 * edge.beta * edge.ambient) / spacing
          : 0;
    for (let j = 0; j < ny; j++) {
      for (let i = 0; i < nx; i++) {
        const p = j * nx + i;
        if (this.fixed[p]) continue;
        let value = 0;
        if (i === 0) value += term(b.left, dx);
        if (i === nx - 1) value += term(b.right, dx);
        if (j === 0) value += term(b.bottom, dy);
        if (j === ny - 1) value += term(b.top, dy);
        out[p] = value;
      }
    }
  }

  private fillEdgeRow(m: number): void {
    const { nx, ny, cx, cy, dx, dy, boundaries: b } = this;
    const p = this.edgeIndex[m]!;
    const i = p % nx;
    const j = (p - i) / nx;
    let diagonal = 1;
    const set = (slot: number, neighbour: number, coefficient: number) => {
      this.edgeNeighbour[4 * m + slot] = neighbour;
      this.edgeCoefficient[4 * m + slot] = coefficient;
    };
    for (let slot = 0; slot < 4; slot++) set(slot, p, 0);
    // x direction: slots 0 (west), 1 (east)
    if (i === 0) {
      set(1, p + 1, -2 * cx);
      diagonal += 2 * cx + (b.left.kind === 'robin' ? 2 * cx * dx * b.left.beta : 0);
    } else if (i === nx - 1) {
      set(0, p - 1, -2 * cx);
      diagonal += 2 * cx + (b.right.kind === 'robin' ? 2 * cx * dx * b.right.beta : 0);
    } else {
      set(0, p - 1, -cx);
      set(1, p + 1, -cx);
      diagonal += 2 * cx;
    }
    // y direction: slots 2 (south), 3 (north)
    if (j === 0) {
      set(3, p + nx, -2 * cy);
      diagonal += 2 * cy + (b.bottom.kind === 'robin' ? 2 * cy * dy * b.bottom.beta : 0);
    } else if (j === ny - 1) {
      set(2, p - nx, -2 * cy);
      diagonal += 2 * cy + (b.top.kind === 'robin' ? 2 * cy * dy * b.top.beta : 0);
    } else {
      set(2, p - nx, -cy);
      set(3, p + nx, -cy);
      diagonal += 2 * cy;
    }
    this.edgeDiagonal[m] = diagonal;
  }

  /**
   * out = M x (identity rows at fixed nodes). This is the explicit step's kernel: interior rows go
   * four at a time with the horizontal neighbours carried in registers, so each output costs about
   * two fresh loads instead of five (a third of a plain triad's speed here, against a quarter).
   */
  apply(x: Float64Array, out: Float64Array): void {
    const { nx, ny, cx, cy, diagonal } = this;
    const n2 = 2 * nx;
    const n3 = 3 * nx;
    let j = 1;
    for (; j + 3 < ny - 1; j += 4) {
      const r0 = j * nx;
      let left0 = x[r0]!;
      let centre0 = x[r0 + 1]!;
      let left1 = x[r0 + nx]!;
      let centre1 = x[r0 + nx + 1]!;
      let left2 = x[r0 + n2]!;
      let centre2 = x[r0 + n2 + 1]!;
      let left3 = x[r0 + n3]!;
      let centre3 = x[r0 + n3 + 1]!;
      for (let p = r0 + 1; p < r0 + nx - 1; p++) {
        const right0 = x[p + 1]!;
        const right1 = x[p + nx + 1]!;
        const right2 = x[p + n2 + 1]!;
        const right3 = x[p + n3 + 1]!;
        out[p] = diagonal * centre0 - cx * (left0 + right0) - cy * (x[p - nx]! + centre1);
        out[p + nx] = diagonal * centre1 - cx * (left1 + right1) - cy * (centre0 + centre2);
        out[p + n2] = diagonal * centre2 - cx * (left2 + right2) - cy * (centre1 + centre3);
        out[p + n3] = diagonal * centre3 - cx * (left3 + right3) - cy * (centre2 + x[p + 4 * nx]!);
        left0 = centre0;
        centre0 = right0;
        left1 = centre1;
        centre1 = right1;
        left2 = centre2;
        centre2 = right2;
        left3 = centre3;
        centre3 = right3;
      }
    }
    for (; j < ny - 1; j++) {
      const row = j * nx;
      for (let p = row + 1; p < row + nx - 1; p++)
        out[p] = diagonal * x[p]! - cx * (x[p - 1]! + x[p + 1]!) - cy * (x[p - nx]! + x[p + nx]!);
    }
    const fixedNodes = this.fixedIndex;
    for (let m = 0; m < fixedNodes.length; m++) out[fixedNodes[m]!] = x[fixedNodes[m]!]!;
    const { edgeIndex, edgeDiagonal, edgeNeighbour: nb, edgeCoefficient: co } = this;
    for (let m = 0; m < edgeIndex.length; m++) {
      const p = edgeIndex[m]!;
      const q = 4 * m;
      out[p] =
        edgeDiagonal[m]! * x[p]! +
        co[q]! * x[nb[q]!]! +
        co[q + 1]! * x[nb[q + 1]!]! +
        co[q + 2]! * x[nb[q + 2]!]! +
        co[q + 3]! * x[nb[q + 3]!]!;
    }
  }

  /** r = b − M x at free nodes, 0 at fixed ones; returns ‖r‖₂. Interior rows two at a time, as in apply. */
  residual(x: Float64Array, b: Float64Array, r: Float64Array): number {
    const { nx, ny, cx, cy, diagonal } = this;
    let sum = 0;
    let j = 1;
    for (; j + 1 < ny - 1; j += 2) {
      const r0 = j * nx;
      const r1 = r0 + nx;
      let left0 = x[r0]!;
      let centre0 = x[r0 + 1]!;
      let left1 = x[r1]!;
      let centre1 = x[r1 + 1]!;
      for (let i = 1; i < nx - 1; i++) {
        const p = r0 + i;
        const q = r1 + i;
        const right0 = x[p + 1]!;
        const right1 = x[q + 1]!;
        const value0 = b[p]! - (diagonal * centre0 - cx * (left0 + right0) - cy * (x[p - nx]! + centre1));
        const value1 = b[q]! - (diagonal * centre1 - cx * (left1 + right1) - cy * (centre0 + x[q + nx]!));
        r[p] = value0;
        r[q] = value1;
        sum += value0 * value0 + value1 * value1;
        left0 = centre0;
        centre0 = right0;
        left1 = centre1;
        centre1 = right1;
      }
    }
    for (; j < ny - 1; j++) {
      const row = j * nx;
      for (let p = row + 1; p < row + nx - 1; p++) {
        const value = b[p]! - (diagonal * x[p]! - cx * (x[p - 1]! + x[p + 1]!) - cy * (x[p - nx]! + x[p + nx]!));
        r[p] = value;
        sum += value * value;
      }
    }
    const fixedNodes = this.fixedIndex;
    for (let m = 0; m < fixedNodes.length; m++) r[fixedNodes[m]!] = 0;
    const { edgeIndex, edgeDiagonal, edgeNeighbour: nb, edgeCoefficient: co } = this;
    for (let m = 0; m < edgeIndex.length; m++) {
      const p = edgeIndex[m]!;
      const q = 4 * m;
      const value =
        b[p]! -
        (edgeDiagonal[m]! * x[p]! +
          co[q]! * x[nb[q]!]! +
          co[q + 1]! * x[nb[q + 1]!]! +
          co[q + 2]! * x[nb[q + 2]!]! +
          co[q + 3]! * x[nb[q + 3]!]!);
      r[p] = value;
      sum += value * value;
    }
    return Math.sqrt(sum);
  }

  /**
   * The norm of the right side with the fixed nodes' known contributions moved into it,
   * ‖b − M x_fixed‖ over the free nodes (x_fixed: x at fixed nodes, 0 elsewhere). Relative
   * residuals are measured against it: at large Δt the solution is set by the boundary values,
   * not by b, and ‖b‖ alone would ask for more digits than floating point has. Only nodes next to
   * a fixed node differ from b, so this is one pass over b and a walk along the boundary.
   */
  rightSideNorm(x: Float64Array, b: Float64Array): number {
    const { size, coupledIndex, coupledNeighbour, coupledCoefficient } = this;
    // Sum over every node, then take the fixed ones back out: no branch in the long loop.
    let sum = 0;
    for (let p = 0; p < size; p++) sum += b[p]! * b[p]!;
    const fixedNodes = this.fixedIndex;
    for (let m = 0; m < fixedNodes.length; m++) sum -= b[fixedNodes[m]!]! * b[fixedNodes[m]!]!;
    for (let m = 0; m < coupledIndex.length; m++) {
      const p = coupledIndex[m]!;
      let coupling = 0;
      for (let k = 4 * m; k < 4 * m + 4; k++) coupling += coupledCoefficient[k]! * x[coupledNeighbour[k]!]!;
      const corrected = b[p]! - coupling;
      sum += corrected * corrected - b[p]! * b[p]!;
    }
    return sum > 0 ? Math.sqrt(sum) : 1;
  }

  /**
   * One Gauss–Seidel sweep in red–black order, over-relaxed by ω (ω = 1: plain red–black GS), the
   * smoother multigrid wants. The two colours go in one pass over memory: the red nodes of row j,
   * then the black nodes of row j − 1, whose red neighbours are all new by then. That gives exactly
   * the red-then-black sweep, at the cost of one pass instead of two.
   */
  sweepRedBlack(x: Float64Array, b: Float64Array, omega: number): void {
    const { ny } = this;
    this.relaxRow(x, b, omega, 0, 0);
    for (let j = 1; j < ny; j++) {
      if (j >= 2 && j <= ny - 2) this.relaxRowPair(x, b, omega, j);
      else {
        this.relaxRow(x, b, omega, j, 0);
        this.relaxRow(x, b, omega, j - 1, 1);
      }
    }
    this.relaxRow(x, b, omega, ny - 1, 1);
  }

  /**
   * Red nodes of interior row j and black nodes of interior row j − 1 in one loop: they sit at
   * the same columns (i ≡ j mod 2), and each black update uses the red value just computed
   * above it, so the pair shares its loads.
   */
  private relaxRowPair(x: Float64Array, b: Float64Array, omega: number, j: number): void {
    const { nx, cx, cy, diagonal, edgeSlot } = this;
    const row = j * nx;
    const below = row - nx;
    const parity = j % 2;
    // Column 0: red (0, j) when j is even, black (0, j − 1) then too.
    if (parity === 0) {
      const red = edgeSlot[row]!;
      if (red >= 0) this.relaxEdgeNode(x, b, omega, red);
      const black = edgeSlot[below]!;
      if (black >= 0) this.relaxEdgeNode(x, b, omega, black);
    }
    const weight = omega / diagonal;
    const keep = 1 - omega;
    const first = parity === 0 ? 2 : 1;
    // The other colour's neighbours to the left carry over from the previous column pair.
    let leftRed = x[row + first - 1]!;
    let leftBlack = x[below + first - 1]!;
    for (let i = first; i < nx - 1; i += 2) {
      const p = row + i;
      const q = below + i;
      const rightRed = x[p + 1]!;
      const rightBlack = x[q + 1]!;
      const oldBelow = x[q]!;
      const red = keep * x[p]! + weight * (b[p]! + cx * (leftRed + rightRed) + cy * (oldBelow + x[p + nx]!));
      x[p] = red;
      x[q] = keep * oldBelow + weight * (b[q]! + cx * (leftBlack + rightBlack) + cy * (x[q - nx]! + red));
      leftRed = rightRed;
      leftBlack = rightBlack;
    }
    if ((nx - 1) % 2 === parity) {
      const red = edgeSlot[row + nx - 1]!;
      if (red >= 0) this.relaxEdgeNode(x, b, omega, red);
      const black = edgeSlot[below + nx - 1]!;
      if (black >= 0) this.relaxEdgeNode(x, b, omega, black);
    }
  }

  /** Relaxes the nodes of row j with (i + j) % 2 === colour. */
  private relaxRow(x: Float64Array, b: Float64Array, omega: number, j: number, colour: number): void {
    const { nx, ny, cx, cy, diagonal, edgeSlot } = this;
    const row = j * nx;
    const first = (colour + j) % 2; // first i of this colour
    if (j === 0 || j === ny - 1) {
      for (let i = first; i < nx; i += 2) {
        const m = edgeSlot[row + i]!;
        if (m >= 0) this.relaxEdgeNode(x, b, omega, m);
      }
      return;
    }
    if (first === 0) {
      const m = edgeSlot[row]!;
      if (m >= 0) this.relaxEdgeNode(x, b, omega, m);
    }
    const inverse = 1 / diagonal;
    for (let p = row + (first === 0 ? 2 : 1); p < row + nx - 1; p += 2) {
      const update = (b[p]! + cx * (x[p - 1]! + x[p + 1]!) + cy * (x[p - nx]! + x[p + nx]!)) * inverse;
      x[p] = x[p]! + omega * (update - x[p]!);
    }
    if ((nx - 1 - first) % 2 === 0) {
      const m = edgeSlot[row + nx - 1]!;
      if (m >= 0) this.relaxEdgeNode(x, b, omega, m);
    }
  }

  private relaxEdgeNode(x: Float64Array, b: Float64Array, omega: number, m: number): void {
    const { edgeIndex, edgeDiagonal, edgeNeighbour: nb, edgeCoefficient: co } = this;
    const p = edgeIndex[m]!;
    const q = 4 * m;
    const offDiagonal =
      co[q]! * x[nb[q]!]! + co[q + 1]! * x[nb[q + 1]!]! + co[q + 2]! * x[nb[q + 2]!]! + co[q + 3]! * x[nb[q + 3]!]!;
    const update = (b[p]! - offDiagonal) / edgeDiagonal[m]!;
    x[p] = x[p]! + omega * (update - x[p]!);
  }

  /** Diagonal of M at every node (1 at fixed nodes), for Jacobi. */
  diagonalEntries(out: Float64Array): void {
    out.fill(this.diagonal);
    this.forEachFixed((p) => (out[p] = 1));
    for (let m = 0; m < this.edgeIndex.length; m++) out[this.edgeIndex[m]!] = this.edgeDiagonal[m]!;
  }

  forEachFixed(action: (p: number) => void): void {
    const { nx, ny, fixed } = this;
    for (let i = 0; i < nx; i++) {
      if (fixed[i]) action(i);
      const top = (ny - 1) * nx + i;
      if (fixed[top]) action(top);
    }
    for (let j = 1; j < ny - 1; j++) {
      const left = j * nx;
      const right = left + nx - 1;
      if (fixed[left]) action(left);
      if (fixed[right]) action(right);
    }
  }
}
