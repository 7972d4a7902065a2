/**
 * Dense scatters (a Poincaré map, a stroboscope) that grow for as long as a run goes on. As SVG
 * markers, 20,000 points made every redraw of the page slow; here the points live in a fixed ring
 * and are painted on a canvas laid over the plot's axes, only the new ones each time.
 */

type Range = readonly [number, number];

/** A coordinate that cannot be drawn (NaN, ±∞) is within any range: it does not move its axis. */
const within = (value: number, range: Range) => !Number.isFinite(value) || (value >= range[0] && value <= range[1]);

export interface AxisRanges {
  readonly x: Range;
  readonly y: Range;
}

/**
 * The newest `capacity` points of a scatter, in a ring: its memory is fixed however long the run.
 * Its ranges hold every kept point and move only when a point falls outside them or the ring has
 * turned over (so they can shrink), so a plot's axes stay put while the points come in.
 */
export class PointStore {
  readonly xs: Float64Array;
  readonly ys: Float64Array;
  /** Points added since the last clear; the i-th sits in slot i % capacity. */
  total = 0;
  /** How many times the store was cleared (a new run): what was painted before is gone. */
  clears = 0;
  private current: AxisRanges | null = null;
  /** Points up to this total have been checked against the current ranges. */
  private checked = 0;
  /** The total when the ranges were last made from every kept point. */
  private rangedAt = 0;

  constructor(
    readonly capacity: number,
    /** Makes an axis's range from coordinates (the plots' shared `axisRange`). */
    private readonly range: (values: ArrayLike<number>) => Range,
  ) {
    this.xs = new Float64Array(capacity);
    this.ys = new Float64Array(capacity);
  }

  get length(): number {
    return Math.min(this.total, this.capacity);
  }

  push(x: number, y: number): void {
    const slot = this.total % this.capacity;
    this.xs[slot] = x;
    this.ys[slot] = y;
    this.total++;
  }

  clear(): void {
    this.clears++;
    this.total = 0;
    this.checked = 0;
    this.rangedAt = 0;
    this.current = null;
  }

  /** The axes' ranges: the same object until they change, so a caller can tell by identity. */
  ranges(): AxisRanges {
    let outside = this.current === null || this.total - this.rangedAt >= this.capacity;
    const { x, y } = this.current ?? { x: [0, 0], y: [0, 0] };
    for (let i = Math.max(this.checked, this.total - this.capacity); i < this.total && !outside; i++) {
      const px = this.xs[i % this.capacity]!;
      const py = this.ys[i % this.capacity]!;
      outside = !within(px, x) || !within(py, y);
    }
    this.checked = this.total;
    if (outside) {
      const kept = this.length;
      this.current = { x: this.range(this.xs.subarray(0, kept)), y: this.range(this.ys.subarray(0, kept)) };
      this.rangedAt = this.total;
    }
    return this.current!;
  }
}

/** Where a plot's data area is on its element (CSS pixels) and the axis ranges it spans. */
export interface PlotFrame {
  readonly left: number;
  readonly top: number;
  readonly width: number;
  readonly height: number;
  readonly x: Range;
  readonly y: Range;
}

const sameFrame = (a: PlotFrame, b: PlotFrame) =>
  a.left === b.left &&
  a.top === b.top &&
  a.width === b.width &&
  a.height === b.height &&
  a.x[0] === b.x[0] &&
  a.x[1] === b.x[1] &&
  a.y[0] === b.y[0] &&
  a.y[1] === b.y[1];

/** A point's side in CSS pixels (Plotly's markers of size 4 were discs of that diameter). */
const POINT_SIZE = 3.5;

/**
 * A canvas over a plot's data area that paints a PointStore's points. Each paint costs the points
 * added since the last one; everything is repainted only when the frame moved (new ranges, a
 * resize) or the ring turned over, so the canvas never shows points the store has dropped for long.
 */
export class PointLayer {
  readonly canvas: HTMLCanvasElement;
  private frame: PlotFrame | null = null;
  /** The store's total painted so far and at the last full paint, and its clears when painted. */
  private painted = 0;
  private paintedAllAt = 0;
  private paintedClears = 0;

  constructor(
    host: HTMLElement,
    private readonly store: PointStore,
    private readonly colour: string,
  ) {
    this.canvas = document.createElement('canvas');
    this.canvas.setAttribute('aria-hidden', 'true');
    this.canvas.className = 'point-layer';
    Object.assign(this.canvas.style, { position: 'absolute', pointerEvents: 'none', left: '0', top: '0' });
    host.style.position = 'relative';
    host.append(this.canvas);
  }

  /** Moves the canvas onto `frame` (the plot's data area and ranges), repainting if it changed, then paints what is new. */
  sync(frame: PlotFrame | null): void {
    if (frame && (this.frame === null || !sameFrame(frame, this.frame))) {
      this.frame = frame;
      const ratio = window.devicePixelRatio || 1;
      Object.assign(this.canvas.style, {
        left: `${frame.left}px`,
        top: `${frame.top}px`,
        width: `${frame.width}px`,
        height: `${frame.height}px`,
      });
      this.canvas.width = Math.max(1, Math.round(frame.width * ratio));
      this.canvas.height = Math.max(1, Math.round(frame.height * ratio));
      this.paintedAllAt = -1;
    }
    this.paint();
  }

  private paint(): void {
    const { frame, store } = this;
    const context = this.canvas.getContext('2d');
    if (!frame || !context) return;
    const all =
      this.paintedAllAt < 0 || store.clears !== this.paintedClears || store.total - this.paintedAllAt >= store.capacity;
    if (all) {
      this.paintedClears = store.clears;
      context.setTransform(1, 0, 0, 1, 0, 0);
      context.clearRect(0, 0, this.canvas.width, this.canvas.height);
      this.paintedAllAt = store.total;
    }
    const from = all ? Math.max(0, store.total - store.capacity) : this.painted;
    const ratio = this.canvas.width / frame.width;
    context.setTransform(ratio, 0, 0, ratio, 0, 0);
    const [x0, x1] = frame.x;
    const [y0, y1] = frame.y;
    const sx = frame.width / (x1 - x0);
    const sy = frame.height / (y1 - y0);
    const half = POINT_SIZE / 2;
    context.fillStyle = this.colour;
    context.beginPath();
    for (let i = from; i < store.total; i++) {
      const px = (store.xs[i % store.capacity]! - x0) * sx;
      const py = frame.height - (store.ys[i % store.capacity]! - y0) * sy;
      if (Number.isFinite(px) && Number.isFinite(py)) context.rect(px - half, py - half, POINT_SIZE, POINT_SIZE);
    }
    context.fill();
    this.painted = store.total;
    this.canvas.dataset.points = String(store.length);
  }
}
