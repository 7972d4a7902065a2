import type { SampleHistory } from './sampleHistory';
export interface WorldRect {
  readonly xMin: number;
  readonly xMax: number;
  readonly yMin: number;
  readonly yMax: number;
}

/**
 * A HiDPI canvas that maps a world rectangle (y up) onto its element, keeping the aspect ratio,
 * and follows the element's size.
 */
export class Stage {
  readonly context: CanvasRenderingContext2D;
  width = 0;
  height = 0;
  private scale = 1;
  private offsetX = 0;
  private offsetY = 0;
  private readonly observer: ResizeObserver;

  constructor(
    readonly canvas: HTMLCanvasElement,
    private world: WorldRect,
  ) {
    const context = canvas.getContext('2d');
    if (!context) throw new Error('this browser cannot draw on a canvas');
    this.context = context;
    this.observer = new ResizeObserver(() => this.resize());
    this.observer.observe(canvas);
    this.resize();
  }

  setWorld(world: WorldRect): void {
    this.world = world;
    this.fit();
  }

  /** World units to CSS pixels. */
  get pixelsPerUnit(): number {
    return this.scale;
  }

  screenX(x: number): number {
    return this.offsetX + (x - this.world.xMin) * this.scale;
  }

  screenY(y: number): number {
    return this.offsetY + (this.world.yMax - y) * this.scale;
  }

  worldX(screenX: number): number {
    return this.world.xMin + (screenX - this.offsetX) / this.scale;
  }

  worldY(screenY: number): number {
    return this.world.yMax - (screenY - this.offsetY) / this.scale;
  }

  /** Clears the canvas and sets the transform so drawing is in CSS pixels. */
  begin(background: string): CanvasRenderingContext2D {
    const ratio = window.devicePixelRatio || 1;
    const context = this.context;
    context.setTransform(ratio, 0, 0, ratio, 0, 0);
    context.fillStyle = background;
    context.fillRect(0, 0, this.width, this.height);
    return context;
  }

  private resize(): void {
    const ratio = window.devicePixelRatio || 1;
    const rect = this.canvas.getBoundingClientRect();
    this.width = Math.max(1, rect.width);
    this.height = Math.max(1, rect.height);
    this.canvas.width = Math.round(this.width * ratio);
    this.canvas.height = Math.round(this.height * ratio);
    this.fit();
  }

  /** Stops following the element's size. */
  dispose(): void {
    this.observer.disconnect();
  }

  /** Changes whenever the canvas was resized or refitted (and so cleared): time to redraw. */
  version = 0;

  private fit(): void {
    this.version++;
    const { xMin, xMax, yMin, yMax } = this.world;
    this.scale = Math.min(this.width / (xMax - xMin), this.height / (yMax - yMin));
    this.offsetX = (this.width - (xMax - xMin) * this.scale) / 2;
    this.offsetY = (this.height - (yMax - yMin) * this.scale) / 2;
    // The mapping, for browser tests that point at a body by its world coordinates.
    this.canvas.dataset.world = JSON.stringify({
      xMin,
      yMax,
      scale: this.scale,
      offsetX: this.offsetX,
      offsetY: this.offsetY,
    });
  }
}

/** Strokes y = f(x) over [x0, x1] in world coordinates. */
export function strokeCurve(stage: Stage, f: (x: number) => number, x0: number, x1: number, segments = 200): void {
  const context = stage.context;
  context.beginPath();
  for (let i = 0; i <= segments; i++) {
    const x = x0 + ((x1 - x0) * i) / segments;
    const sx = stage.screenX(x);
    const sy = stage.screenY(f(x));
    if (i === 0) context.moveTo(sx, sy);
    else context.lineTo(sx, sy);
  }
  context.stroke();
}

export function fillCircle(
  stage: Stage,
  x: number,
  y: number,
  radiusPx: number,
  fill: string,
  stroke?: { readonly colour: string; readonly width: number },
): void {
  const context = stage.context;
  context.beginPath();
  context.arc(stage.screenX(x), stage.screenY(y), radiusPx, 0, 2 * Math.PI);
  context.fillStyle = fill;
  context.fill();
  if (stroke) {
    context.strokeStyle = stroke.colour;
    context.lineWidth = stroke.width;
    context.stroke();
  }
}

/** Where `strokeTrail` asks a row to be drawn, in world coordinates. */
export interface TrailPoint {
  x: number;
  y: number;
}

/**
 * Strokes a trail, in the current stroke style, through the newest `rows` samples of `history` up
 * to time t, each placed by `place(row, point)`. Rows after t are left out: while a drag previews a
 * start at t = 0, the run before it leaves no trail.
 */
export function strokeTrail(
  stage: Stage,
  history: SampleHistory,
  t: number,
  rows: number,
  place: (row: number, point: TrailPoint) => void,
): void {
  const context = stage.context;
  const time = history.index('t');
  const from = Math.max(0, history.length - rows);
  const point: TrailPoint = { x: 0, y: 0 };
  context.beginPath();
  for (let i = from; i < history.length; i++) {
    if (history.at(i, time) > t) break;
    place(i, point);
    const sx = stage.screenX(point.x);
    const sy = stage.screenY(point.y);
    if (i === from) context.moveTo(sx, sy);
    else context.lineTo(sx, sy);
  }
  context.stroke();
}
