import { formatNumber } from '../../ui/dom';
import { EDGES } from '../../pde/gridOperator';
import { h } from '../../ui/dom';
import type { ViewFactory } from '../../ui/modelView';
import type { Stage } from '../../ui/stage';
import { type Theme, canvasFont, translucent, canvasLine } from '../../ui/theme';
import { type PlateAnalysis, type PlateParams, aboveEdgeLimit } from './model';

type Ramp = Theme['fieldRamp'];

/** The colour of `fraction` ∈ [0, 1] on the theme's field ramp, written as RGBA at `offset` (no allocation: it runs per pixel). */
function colour(RAMP: Ramp, fraction: number, out: Uint8ClampedArray, offset: number): void {
  const f = Math.min(1, Math.max(0, fraction));
  let k = 1;
  while (k < RAMP.length - 1 && RAMP[k]![0] < f) k++;
  const [f0, r0, g0, b0] = RAMP[k - 1]!;
  const [f1, r1, g1, b1] = RAMP[k]!;
  const s = (f - f0) / (f1 - f0);
  out[offset] = r0 + s * (r1 - r0);
  out[offset + 1] = g0 + s * (g1 - g0);
  out[offset + 2] = b0 + s * (b1 - b0);
  out[offset + 3] = 255;
}

/** The colour scale: every temperature the parameters name, widened if the field leaves it. */
function temperatureRange(p: PlateParams, field: Float64Array): [number, number] {
  const values = [p.T0, 0];
  for (const edge of EDGES) {
    if (p[`bc_${edge}`] === 'dirichlet') values.push(p[`T_${edge}`]);
    if (p[`bc_${edge}`] === 'robin') values.push(p[`Tinf_${edge}`]);
  }
  let lo = Math.min(...values);
  let hi = Math.max(...values);
  for (let i = 0; i < field.length; i++) {
    if (field[i]! < lo) lo = field[i]!;
    if (field[i]! > hi) hi = field[i]!;
  }
  return hi > lo ? [lo, hi] : [lo - 1, hi + 1];
}

/** Grids finer than this many nodes a side are drawn from every k-th node: the screen shows no more. */
const MAX_IMAGE_SIDE = 320;

type FieldImage = {
  canvas: OffscreenCanvas | HTMLCanvasElement;
  context: CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D;
  data: ImageData;
};

/** The image the field is painted into: `image` if it has the size, a new one otherwise. */
function imageFor(image: FieldImage | null, nx: number, ny: number): FieldImage {
  if (image && image.data.width === nx && image.data.height === ny) return image;
  const canvas =
    typeof OffscreenCanvas !== 'undefined'
      ? new OffscreenCanvas(nx, ny)
      : Object.assign(document.createElement('canvas'), { width: nx, height: ny });
  const context = canvas.getContext('2d') as CanvasRenderingContext2D | OffscreenCanvasRenderingContext2D;
  return { canvas, context, data: context.createImageData(nx, ny) };
}

/**
 * Isotherms by marching squares, on every `stride`-th node so the cost stays bounded on big grids.
 * Runs every frame: no allocation per cell.
 */
function drawIsotherms(
  stage: Stage,
  stroke: string,
  lineWidth: number,
  field: Float64Array,
  nx: number,
  ny: number,
  dx: number,
  dy: number,
  levels: readonly number[],
): void {
  const context = stage.context;
  const stride = Math.max(1, Math.ceil(Math.max(nx, ny) / 128));
  context.strokeStyle = stroke;
  context.lineWidth = lineWidth;
  context.beginPath();
  let pending = false;
  let px = 0;
  let py = 0;
  // Each crossing on the cell's edge a→b: the first of a pair starts a segment, the second ends it.
  const crossing = (level: number, a: number, b: number, xa: number, ya: number, xb: number, yb: number) => {
    if (a < level === b < level) return;
    const s = (level - a) / (b - a);
    const x = stage.screenX((xa + s * (xb - xa)) * dx);
    const y = stage.screenY((ya + s * (yb - ya)) * dy);
    if (pending) {
      context.moveTo(px, py);
      context.lineTo(x, y);
    } else {
      px = x;
      py = y;
    }
    pending = !pending;
  };
  for (let j = 0; j + stride < ny; j += stride) {
    for (let i = 0; i + stride < nx; i += stride) {
      const v00 = field[j * nx + i]!;
      const v10 = field[j * nx + i + stride]!;
      const v11 = field[(j + stride) * nx + i + stride]!;
      const v01 = field[(j + stride) * nx + i]!;
      const i1 = i + stride;
      const j1 = j + stride;
      for (const level of levels) {
        pending = false;
        crossing(level, v00, v10, i, j, i1, j);
        crossing(level, v10, v11, i1, j, i1, j1);
        crossing(level, v11, v01, i1, j1, i, j1);
        crossing(level, v01, v00, i, j1, i, j);
      }
    }
  }
  context.stroke();
}

/** One view per lab: the probe line, the pointer's gesture, the brush and the image buffer are its own. */
export const createView: ViewFactory<PlateParams, PlateAnalysis> = (host) => {
  const { theme } = host;
  /** Where the probe line is, as a fraction of the plate's height. */
  let probeFraction = 0.5;
  let draggingProbe = false;
  let painting = false;
  const brush = { mode: 'off' as 'off' | 'paint-temperature' | 'paint-source', value: 500, radius: 0.08 };
  let image: FieldImage | null = null;
  /** Nine isotherms, evenly between the ends of the colour scale. */
  const LEVELS = new Array<number>(9).fill(0);
  const RAMP = theme.fieldRamp;
  const isotherm = translucent(theme.background, 0.75);

  return {
    world(p) {
      const { Lx, Ly } = p;
      // Room on the right for the colour bar.
      return { xMin: -0.04 * Lx, xMax: Lx * 1.28, yMin: -0.05 * Ly, yMax: Ly * 1.05 };
    },
    draw({ stage, state, params }) {
      const context = stage.begin(theme.background);
      const { nx, ny, Lx, Ly } = params;
      if (state.length !== nx * ny) return;
      const [lo, hi] = temperatureRange(params, state);
      // One image pixel per node, or per every k-th node on grids finer than the screen shows.
      const stride = Math.max(1, Math.ceil(Math.max(nx, ny) / MAX_IMAGE_SIDE));
      const width = Math.ceil(nx / stride);
      const height = Math.ceil(ny / stride);
      image = imageFor(image, width, height);
      const { canvas, context: imageContext, data } = image;
      const pixels = data.data;
      for (let J = 0; J < height; J++) {
        const j = Math.min(ny - 1, J * stride);
        const row = (height - 1 - J) * width;
        for (let I = 0; I < width; I++)
          colour(RAMP, (state[j * nx + Math.min(nx - 1, I * stride)]! - lo) / (hi - lo), pixels, 4 * (row + I));
      }
      imageContext.putImageData(data, 0, 0);
      const x0 = stage.screenX(0);
      const y0 = stage.screenY(Ly);
      const plateWidth = stage.screenX(Lx) - x0;
      const plateHeight = stage.screenY(0) - y0;
      context.imageSmoothingEnabled = true;
      context.drawImage(canvas, x0, y0, plateWidth, plateHeight);
      for (let k = 0; k < LEVELS.length; k++) LEVELS[k] = lo + ((k + 1) * (hi - lo)) / (LEVELS.length + 1);
      drawIsotherms(stage, isotherm, canvasLine(theme, 1.2), state, nx, ny, Lx / (nx - 1), Ly / (ny - 1), LEVELS);
      context.strokeStyle = theme.strong;
      context.lineWidth = canvasLine(theme, 2);
      context.strokeRect(x0, y0, plateWidth, plateHeight);

      // Probe line.
      const probeY = stage.screenY(probeFraction * Ly);
      context.setLineDash([8, 6]);
      context.strokeStyle = theme.background;
      context.lineWidth = canvasLine(theme, 3);
      context.beginPath();
      context.moveTo(x0, probeY);
      context.lineTo(x0 + plateWidth, probeY);
      context.stroke();
      context.strokeStyle = theme.strong;
      context.lineWidth = canvasLine(theme, 1.5);
      context.stroke();
      context.setLineDash([]);

      // Colour bar with five labels, moved towards the plate where a narrow canvas leaves the labels no room.
      context.font = canvasFont(theme, 600, 15);
      const labelWidth = Math.max(
        context.measureText(`${Number(lo.toPrecision(4))} °C`).width,
        context.measureText(`${Number(hi.toPrecision(4))} °C`).width,
      );
      const barWidth = Math.max(14, 0.05 * plateWidth);
      const barX = Math.max(
        x0 + plateWidth + 4,
        Math.min(stage.screenX(Lx * 1.07), stage.width - labelWidth - barWidth - 10),
      );
      const gradient = context.createLinearGradient(0, y0 + plateHeight, 0, y0);
      for (const [f, r, g, b] of RAMP) gradient.addColorStop(f, `rgb(${r}, ${g}, ${b})`);
      context.fillStyle = gradient;
      context.fillRect(barX, y0, barWidth, plateHeight);
      context.strokeRect(barX, y0, barWidth, plateHeight);
      context.fillStyle = theme.ink;
      context.textBaseline = 'middle';
      for (let k = 0; k <= 4; k++) {
        const value = lo + (k * (hi - lo)) / 4;
        context.fillText(
          `${Number(value.toPrecision(4))} °C`,
          barX + barWidth + 6,
          y0 + plateHeight - (k * plateHeight) / 4,
        );
      }
    },
    tools() {
      const mode = h(
        'select',
        { 'data-testid': 'paint-mode', 'aria-label': 'Paint with the pointer' },
        ...[
          ['off', 'Pointer: move the probe'],
          ['paint-temperature', 'Paint temperature (°C)'],
          ['paint-source', 'Paint heat source (W/m³)'],
        ].map(([value, text]) => h('option', { value, text })),
      );
      const value = h('input', {
        type: 'number',
        'data-testid': 'paint-value',
        value: brush.value,
        step: 'any',
        'aria-label': 'Brush value',
        class: 'param-field',
      });
      const radius = h('input', {
        type: 'number',
        'data-testid': 'paint-radius',
        value: brush.radius,
        step: 'any',
        min: 0,
        'aria-label': 'Brush radius (m)',
        class: 'param-field',
      });
      mode.addEventListener('change', () => {
        brush.mode = mode.value as typeof brush.mode;
        value.value = String((brush.value = brush.mode === 'paint-source' ? 1e4 : 500));
      });
      value.addEventListener('change', () => {
        const parsed = Number(value.value);
        if (Number.isFinite(parsed)) brush.value = parsed;
        else value.value = String(brush.value);
      });
      radius.addEventListener('change', () => {
        const parsed = Number(radius.value);
        if (Number.isFinite(parsed) && parsed > 0) brush.radius = parsed;
        else radius.value = String(brush.radius);
      });
      return h('div', { class: 'tools' }, mode, h('label', {}, 'value ', value), h('label', {}, 'radius (m) ', radius));
    },
    pointer(event) {
      const { Lx, Ly } = host.params();
      const inside = event.x >= 0 && event.x <= Lx && event.y >= 0 && event.y <= Ly;
      if (event.phase === 'up') {
        const used = draggingProbe || painting;
        draggingProbe = false;
        painting = false;
        return used;
      }
      if (brush.mode === 'off') {
        const near = Math.abs(event.y - probeFraction * Ly) < 12 * event.unitsPerPixel;
        if (event.phase === 'down' && inside) draggingProbe = true;
        if (!draggingProbe) return near;
        probeFraction = Math.min(1, Math.max(0, event.y / Ly));
        host.invalidatePlots();
        return true;
      }
      if (event.phase === 'down' && inside) painting = true;
      if (!painting || !inside) return painting;
      host.interact({ kind: brush.mode, x: event.x, y: event.y, radius: brush.radius, value: brush.value });
      return true;
    },
    describe({ observable }) {
      const T = (name: string) => `${formatNumber(observable(name), 4)} °C`;
      return `The plate's centre is at ${T('T_center')}, its mean ${T('T_mean')}, its hottest point ${T('T_max')}`;
    },
    plots: [
      {
        kind: 'custom',
        id: 'probe',
        title: 'Temperature along the probe line',
        xLabel: 'x (m)',
        yLabel: 'T (°C)',
        traces({ state, params }) {
          const { nx, ny, Lx, Ly } = params;
          if (!state || state.length !== nx * ny) return [];
          const j = Math.round(probeFraction * (ny - 1));
          const x = Array.from({ length: nx }, (_, i) => (i * Lx) / (nx - 1));
          const y = Array.from({ length: nx }, (_, i) => state[j * nx + i]!);
          return [
            {
              type: 'scatter',
              mode: 'lines',
              name: `y = ${((j * Ly) / (ny - 1)).toPrecision(3)} m`,
              x,
              y,
              line: { color: theme.contrast, width: 2.5 },
            },
          ];
        },
      },
      {
        kind: 'series',
        id: 'temperatures',
        title: 'Temperatures',
        columns: ['T_center', 'T_mean', 'T_max'],
        labels: ['centre', 'mean', 'max'],
        yLabel: 'T (°C)',
      },
      {
        kind: 'series',
        id: 'iterations',
        title: 'Solver iterations per step',
        columns: ['iterations'],
        labels: ['iterations (multigrid: V-cycles; SOR sweeps at Fo ≤ ¼)'],
        yLabel: 'iterations',
      },
      {
        kind: 'series',
        id: 'residual',
        title: 'Final relative residual per step',
        columns: ['residual'],
        labels: ['residual'],
        yLabel: '‖r‖/‖b‖',
        logY: true,
      },
    ],
    equations: [
      String.raw`\frac{\partial T}{\partial t} = \alpha\,\nabla^2 T + \frac{q}{\rho c_p},\qquad \rho c_p = k/\alpha`,
      String.raw`\left(I - \theta\,\Delta t\,\alpha L_h\right) T^{n+1} = \left(I + (1-\theta)\,\Delta t\,\alpha L_h\right) T^{n} + \Delta t\left(\alpha g + \tfrac{\alpha}{k} q\right),\qquad \theta = 0,\ 1,\ \tfrac12`,
      String.raw`(L_h T)_{ij} = \frac{T_{i-1,j} - 2T_{ij} + T_{i+1,j}}{\Delta x^2} + \frac{T_{i,j-1} - 2T_{ij} + T_{i,j+1}}{\Delta y^2}`,
      String.raw`\text{Neumann: } -k\,\partial_n T = -q_{\text{in}},\qquad \text{Robin: } -k\,\partial_n T = h\,(T - T_\infty),\qquad \mathrm{Fo} = \frac{\alpha\,\Delta t}{2}\Big(\frac{1}{\Delta x^2} + \frac{1}{\Delta y^2}\Big) \le \tfrac14`,
    ],
    notes(p, analysis) {
      const a = analysis;
      const f = (v: number) => Number(v.toPrecision(4));
      const explicit = p.scheme === 'explicit';
      return `<h3>Grid and time step</h3>
        <p data-testid="fourier">Δx = ${f(a.dx)} m, Δy = ${f(a.dy)} m, Δt = ${f(a.dt)} s:
        Fourier number <b>Fo = ${f(a.fourier)}</b>; the explicit scheme needs Fo ≤ ${a.fourierLimit}, i.e. Δt ≤ ${f(a.explicitLimit)} s.
        ${explicit ? explicitVerdict(a) : 'Implicit and Crank–Nicolson are stable at any Δt; their accuracy still needs a small one.'}</p>
        <p>Drag the dashed probe line to move the profile; choose a paint mode to set temperatures or heat sources with the pointer
        (painting changes the running state; it is not part of the link).</p>
        <p>Boundary nodes on Neumann and Robin edges are unknowns whose stencil uses a ghost node removed through the
        boundary condition, so the scheme stays second order and an insulated plate keeps its heat exactly. Implicit
        steps are solved to the relative residual <i>tol</i>, warm-started by extrapolating from the last three steps; at Fo ≤ ¼ multigrid needs no coarse grids, and its cycles are over-relaxed red–black sweeps.</p>`;
    },
  };
};

/** What the note says of an explicit step: above Fo ≤ ¼, above the limit the Robin edges lower, or stable. */
function explicitVerdict(a: PlateAnalysis): string {
  const f = (v: number) => Number(v.toPrecision(4));
  if (a.fourier > a.fourierLimit) return '<b>Above the limit: this run will blow up.</b>';
  if (aboveEdgeLimit(a))
    return `<b>Within Fo ≤ ${a.fourierLimit}, but the Robin edges' film coefficients lower the limit: Δt ≤ ${f(a.explicitLimitWithEdges)} s is stable for certain, and this run may blow up.</b>`;
  return 'Within the limit.';
}
