import { formatNumber } from '../../ui/dom';
import { frequencyResponsePlot } from '../../ui/modal';
import type { ViewFactory } from '../../ui/modelView';
import type { PlotSpec } from '../../ui/plots';
import type { Stage } from '../../ui/stage';
import { type Theme, canvasFont, canvasLine } from '../../ui/theme';
import { capacitor, inductor, resistor, wire } from '../../ui/circuit';
import { type Analogy, analogies } from './analogies';
import { type MsdAnalysis, type MsdParams, msdAnalysis, msdObservables, msdState, steadyResponse } from './model';

/** The drawing is sized for the reach of the motion, but never beyond this (m): a huge resonance runs off the edge. */
const LARGEST_REACH = 100;
/** How long the drawing plans for an undamped resonance to grow (s): the default run. */
const GROWTH_SHOWN = 60;
/** Coils of the drawn spring. */
const COILS = 9;

/** The largest initial displacement (m), the end of z0's range: the drawing holds it whatever z0 is. */
const Z0_REACH = 2;

/**
 * How far from equilibrium the mass may go, from the parameters alone, so the drawing holds it.
 * Energy about the rest position z_s (0, or F0/k under the step) never grows without a drive, so
 * |z − z_s| ≤ √((z0 − z_s)² + (v0/ω0)²); a sine adds up to twice its steady amplitude. z0 is taken at
 * the end of its range, so that dragging the mass does not rescale the picture under the pointer.
 */
export function msdReach(p: MsdParams): number {
  const omega0 = Math.sqrt(p.k / p.m);
  const rest = p.force === 'step' ? p.F0 / p.k : 0;
  const free = Math.hypot(Z0_REACH + Math.abs(rest), p.v0 / omega0);
  let forced = Math.abs(rest);
  if (p.force === 'sine') {
    const { amplitude } = steadyResponse(p);
    forced = Number.isFinite(amplitude) ? 2 * amplitude : (GROWTH_SHOWN * p.F0) / (2 * p.m * omega0);
  }
  return Math.min(LARGEST_REACH, Math.max(0.5, free + forced));
}

/** The layout of the drawing, in world units, for a reach R: all proportional to R. */
function layoutOf(reach: number) {
  const wall = -2.6 * reach;
  return {
    wall,
    width: 0.5 * reach,
    height: 0.5 * reach,
    floor: -0.3 * reach,
    arrow: 0.6 * reach,
    cylinderStart: wall + 0.1 * reach,
    cylinderEnd: wall + 1.9 * reach,
    rod: 1.45 * reach,
  };
}
type Geometry = ReturnType<typeof layoutOf>;

function drawSpring(stage: Stage, from: number, to: number, y: number, amplitudePx: number): void {
  const context = stage.context;
  const x0 = stage.screenX(from);
  const x1 = stage.screenX(to);
  const sy = stage.screenY(y);
  const lead = Math.min(12, 0.15 * (x1 - x0));
  context.beginPath();
  context.moveTo(x0, sy);
  context.lineTo(x0 + lead, sy);
  const span = x1 - x0 - 2 * lead;
  for (let i = 0; i < 2 * COILS; i++) {
    const x = x0 + lead + ((i + 0.5) / (2 * COILS)) * span;
    context.lineTo(x, sy + (i % 2 === 0 ? -amplitudePx : amplitudePx));
  }
  context.lineTo(x1 - lead, sy);
  context.lineTo(x1, sy);
  context.stroke();
}

/**
 * A dashpot: a cylinder fixed to the wall, a piston on a rod fixed to the mass. Sized (layoutOf) so
 * that the piston stays inside the cylinder over the whole reach; past it, it rests at the end.
 */
function drawDamper(stage: Stage, geometry: Geometry, left: number, y: number, halfPx: number): void {
  const { wall, cylinderStart, cylinderEnd, rod } = geometry;
  const context = stage.context;
  const sy = stage.screenY(y);
  const piston = Math.min(Math.max(left - rod, cylinderStart + 0.02 * rod), cylinderEnd);
  context.beginPath();
  context.moveTo(stage.screenX(wall), sy);
  context.lineTo(stage.screenX(cylinderStart), sy);
  context.moveTo(stage.screenX(cylinderEnd), sy - halfPx);
  context.lineTo(stage.screenX(cylinderStart), sy - halfPx);
  context.lineTo(stage.screenX(cylinderStart), sy + halfPx);
  context.lineTo(stage.screenX(cylinderEnd), sy + halfPx);
  context.moveTo(stage.screenX(piston), sy - 0.75 * halfPx);
  context.lineTo(stage.screenX(piston), sy + 0.75 * halfPx);
  context.moveTo(stage.screenX(piston), sy);
  context.lineTo(stage.screenX(left), sy);
  context.stroke();
}

function arrow(context: CanvasRenderingContext2D, x0: number, y: number, x1: number, headPx: number): void {
  const direction = Math.sign(x1 - x0);
  context.beginPath();
  context.moveTo(x0, y);
  context.lineTo(x1, y);
  context.moveTo(x1 - direction * headPx, y - 0.6 * headPx);
  context.lineTo(x1, y);
  context.lineTo(x1 - direction * headPx, y + 0.6 * headPx);
  context.stroke();
}

const withUnit = (label: string, unit: string) => (unit ? `${label} (${unit})` : label);

/** A plot's title and axis titles in the analogy's words (the shared axis font kept: the layout merges one level deep). */
function titles(title: string, y: string, x?: string): Record<string, unknown> {
  const font = { size: 15 };
  return {
    title: { text: title },
    yaxis: { title: { text: y, font } },
    ...(x === undefined ? {} : { xaxis: { title: { text: x, font } } }),
  };
}

const capitalised = (text: string) => text.charAt(0).toUpperCase() + text.slice(1);

/** The sliders' labels and units in the analogy's names. */
export function analogyLabels(p: MsdParams) {
  const { inertia, damping, stiffness, drive, coordinate, rate } = analogies[p.analogy];
  return {
    m: { label: `${inertia.name} ${inertia.symbol}`, unit: inertia.unit },
    k: { label: `${stiffness.name} ${stiffness.symbol}`, unit: stiffness.unit },
    c: { label: `${damping.name} ${damping.symbol}`, unit: damping.unit },
    force: { label: `${drive.name} ${drive.symbol}(t)` },
    F0: { label: `${drive.name} amplitude ${drive.symbol}₀`, unit: drive.unit },
    z0: { label: `${coordinate.symbol}(0)`, unit: coordinate.unit },
    v0: { label: `${rate.symbol}(0)`, unit: rate.unit },
  };
}

/** The equations in the analogy's symbols. */
export function analogyEquations(p: MsdParams): readonly string[] {
  const a = analogies[p.analogy];
  const [I, C, K, F, x] = [a.inertia.tex, a.damping.tex, a.stiffness.tex, a.drive.tex, a.coordinate.tex];
  return [
    String.raw`${I}\,\ddot{${x}} + ${C}\,\dot{${x}} + ${K}\,${x} = ${F}(t)`,
    String.raw`\omega_0 = ${a.omega0Tex},\qquad \zeta = ${a.zetaTex}`,
    String.raw`E = ${a.kineticTex} + ${a.potentialTex}`,
    String.raw`\left|\frac{X}{${F}}\right| = \frac{1}{\sqrt{\left(${K} - ${I}\,\Omega^2\right)^2 + \left(${C}\,\Omega\right)^2}}`,
  ];
}

const isCircuit = (p: MsdParams) => p.analogy === 'series-rlc' || p.analogy === 'parallel-rlc';

/** The drawing's world, from the reach of the motion (the circuits use the same rectangle). */
function worldOf(p: MsdParams) {
  const reach = msdReach(p);
  const { wall, height, floor, arrow } = layoutOf(reach);
  return {
    xMin: wall - 0.15 * reach,
    xMax: reach + 0.5 * height + arrow + 0.2 * reach,
    yMin: floor - 0.15 * reach,
    yMax: floor + 1.9 * height,
  };
}

/** The mass on its spring and damper between the wall and the drive's arrow (mechanical and rotational). */
function drawMechanical(stage: Stage, theme: Theme, params: MsdParams, state: Float64Array, F: number): void {
  const reach = msdReach(params);
  const geometry = layoutOf(reach);
  const { wall, width, height, floor, arrow: arrowLength } = geometry;
  const names = analogies[params.analogy];
  const context = stage.begin(theme.background);
  const ppu = stage.pixelsPerUnit;
  // The mass as drawn stays in the picture, even where a resonance has grown past the planned reach.
  const z = Math.max(-reach, Math.min(reach, state[msdState.z]!));
  const left = z - 0.5 * width;
  const right = z + 0.5 * width;

  // Wall and floor, hatched.
  context.strokeStyle = theme.dark;
  context.lineWidth = canvasLine(theme, 3);
  context.beginPath();
  context.moveTo(stage.screenX(wall), stage.screenY(floor));
  context.lineTo(stage.screenX(wall), stage.screenY(floor + 1.6 * height));
  context.moveTo(stage.screenX(wall), stage.screenY(floor));
  context.lineTo(stage.screenX(reach + width + arrowLength), stage.screenY(floor));
  context.stroke();
  context.lineWidth = canvasLine(theme, 1);
  context.beginPath();
  for (let i = 0; i < 8; i++) {
    const y = stage.screenY(floor + ((i + 1) / 8) * 1.6 * height);
    context.moveTo(stage.screenX(wall), y);
    context.lineTo(stage.screenX(wall) - 10, y + 10);
  }
  context.stroke();

  // Equilibrium (and, under the step, the static position) as dashed verticals.
  context.strokeStyle = theme.faint;
  context.setLineDash([5, 5]);
  context.lineWidth = canvasLine(theme, 1.5);
  context.beginPath();
  context.moveTo(stage.screenX(0), stage.screenY(floor));
  context.lineTo(stage.screenX(0), stage.screenY(floor + 1.45 * height));
  if (params.force === 'step') {
    const rest = Math.max(-reach, Math.min(reach, params.F0 / params.k));
    context.moveTo(stage.screenX(rest), stage.screenY(floor));
    context.lineTo(stage.screenX(rest), stage.screenY(floor + 1.45 * height));
  }
  context.stroke();
  context.setLineDash([]);

  const springY = floor + 0.72 * height;
  const damperY = floor + 0.28 * height;
  context.strokeStyle = theme.muted;
  context.lineWidth = canvasLine(theme, 2);
  context.lineJoin = 'round';
  drawSpring(stage, wall, left, springY, 0.09 * height * ppu);
  drawDamper(stage, geometry, left, damperY, 0.09 * height * ppu);

  // The mass.
  const boxX = stage.screenX(left);
  const boxY = stage.screenY(floor + height);
  context.fillStyle = theme.accent;
  context.strokeStyle = theme.accentDeep;
  context.lineWidth = canvasLine(theme, 2);
  context.fillRect(boxX, boxY, width * ppu, height * ppu);
  context.strokeRect(boxX, boxY, width * ppu, height * ppu);

  context.font = canvasFont(theme, 600, 17);
  context.textAlign = 'center';
  context.textBaseline = 'middle';
  context.fillStyle = theme.background;
  context.fillText(names.inertia.symbol, stage.screenX(z), stage.screenY(floor + 0.5 * height));
  context.fillStyle = theme.muted;
  context.textBaseline = 'bottom';
  const labelX = stage.screenX(0.5 * (wall + left));
  context.fillText(names.stiffness.symbol, labelX, stage.screenY(springY) - 0.1 * height * ppu - 2);
  context.textBaseline = 'top';
  context.fillText(names.damping.symbol, labelX, stage.screenY(damperY) + 0.1 * height * ppu + 2);

  // The drive, as an arrow from the mass's face, scaled by F/F0.
  if (params.force !== 'none' && params.F0 > 0) {
    const length = (F / params.F0) * arrowLength;
    const start = F >= 0 ? right : left;
    const y = stage.screenY(floor + 1.2 * height);
    context.strokeStyle = theme.contrast;
    context.lineWidth = canvasLine(theme, 3);
    if (Math.abs(length) * ppu > 2) arrow(context, stage.screenX(start), y, stage.screenX(start + length), 10);
    context.fillStyle = theme.contrast;
    context.textAlign = 'center';
    context.textBaseline = 'bottom';
    context.fillText(`${names.drive.symbol} = ${F.toFixed(2)} ${names.drive.unit}`, stage.screenX(z), y - 8);
  }

  context.textAlign = 'left';
  context.textBaseline = 'top';
  context.fillStyle = theme.ink;
  context.font = canvasFont(theme, 600, 15);
  context.fillText(`${names.coordinate.symbol} = ${state[msdState.z]!.toFixed(3)} ${names.coordinate.unit}`, 12, 10);
}

/**
 * The circuit of an electrical analogy, in the same world rectangle: the series loop (source e, R, L
 * and C, the current i round it and the charge q on C), or the four parallel branches (current
 * source iₛ, R, L, C) across the voltage u.
 */
function drawCircuit(stage: Stage, theme: Theme, params: MsdParams, state: Float64Array, drive: number): void {
  const world = worldOf(params);
  const context = stage.begin(theme.background);
  const spanX = world.xMax - world.xMin;
  const spanY = world.yMax - world.yMin;
  const left = world.xMin + 0.12 * spanX;
  const right = world.xMax - 0.12 * spanX;
  const bottom = world.yMin + 0.15 * spanY;
  const top = world.yMax - 0.2 * spanY;
  const middle = 0.5 * (bottom + top);
  const size = 0.12 * (top - bottom);
  const names = analogies[params.analogy];
  const coordinate = state[msdState.z]!;
  const rate = state[msdState.v]!;
  const x = (fraction: number) => left + fraction * (right - left);
  const sourceRadius = 1.4 * size;
  const label = (text: string, wx: number, wy: number, align: CanvasTextAlign, colour = theme.ink) => {
    context.fillStyle = colour;
    context.textAlign = align;
    context.fillText(text, stage.screenX(wx), stage.screenY(wy));
  };
  context.strokeStyle = theme.dark;
  context.lineWidth = canvasLine(theme, 2.5);
  context.lineJoin = 'round';
  context.font = canvasFont(theme, 600, Math.max(12, Math.min(17, 0.6 * size * stage.pixelsPerUnit)));
  context.textBaseline = 'middle';
  context.beginPath();
  if (params.analogy === 'series-rlc') {
    wire(stage, left, bottom, left, middle - sourceRadius);
    wire(stage, left, middle + sourceRadius, left, top);
    wire(stage, left, top, x(0.2), top);
    resistor(stage, x(0.2), top, x(0.4), top, size);
    wire(stage, x(0.4), top, x(0.55), top);
    inductor(stage, x(0.55), top, x(0.8), top);
    wire(stage, x(0.8), top, right, top);
    capacitor(stage, right, top, right, bottom, 2 * size);
    wire(stage, right, bottom, left, bottom);
  } else {
    wire(stage, left, top, right, top);
    wire(stage, left, bottom, right, bottom);
    wire(stage, left, bottom, left, middle - sourceRadius);
    wire(stage, left, middle + sourceRadius, left, top);
    resistor(stage, x(0.45), top, x(0.45), bottom, size);
    inductor(stage, x(0.72), top, x(0.72), bottom);
    capacitor(stage, right, top, right, bottom, 2 * size);
  }
  context.stroke();
  // The source, a circle marked with its kind.
  context.beginPath();
  context.arc(stage.screenX(left), stage.screenY(middle), sourceRadius * stage.pixelsPerUnit, 0, 2 * Math.PI);
  context.fillStyle = theme.fill;
  context.fill();
  context.stroke();
  label(params.analogy === 'series-rlc' ? '~' : '↑', left, middle, 'center');
  label(
    `${names.drive.symbol} = ${drive.toFixed(2)} ${names.drive.unit}`,
    left + 1.8 * sourceRadius,
    middle,
    'left',
    theme.contrast,
  );
  if (params.analogy === 'series-rlc') {
    context.textBaseline = 'bottom';
    label('R', x(0.3), top + 1.6 * size, 'center');
    label('L', x(0.675), top + 2 * size, 'center');
    context.textBaseline = 'middle';
    label(`C = ${formatNumber(1 / params.k, 3)} F`, right - 2.6 * size, middle + 1.2 * size, 'right');
    label(
      `${names.coordinate.symbol} = ${coordinate.toFixed(3)} ${names.coordinate.unit}`,
      right - 2.6 * size,
      middle - 1.2 * size,
      'right',
    );
    label(
      `${names.rate.symbol} = ${rate.toFixed(3)} ${names.rate.unit}`,
      x(0.5),
      bottom + 1.4 * size,
      'center',
      theme.accent,
    );
  } else {
    label('R', x(0.45) + 1.6 * size, middle, 'left');
    label('L', x(0.72) + 2.2 * size, middle, 'left');
    label('C', right + 2.4 * size, middle, 'left');
    context.textBaseline = 'bottom';
    label(
      `${names.rate.symbol} = ${rate.toFixed(3)} ${names.rate.unit},  ${names.coordinate.symbol} = ${coordinate.toFixed(3)} ${names.coordinate.unit}`,
      x(0.5),
      top + 0.8 * size,
      'center',
      theme.accent,
    );
  }
}

/** The Ω axis of the frequency response (rad/s): the resonance well inside, and the drive's Ω on it. */
const responseRange = (p: MsdParams): [number, number] => [
  0,
  Math.max(3 * Math.sqrt(p.k / p.m), p.force === 'sine' ? 1.25 * p.Omega : 0),
];

export const createView: ViewFactory<MsdParams, MsdAnalysis> = ({ theme }) => {
  const of = (p: MsdParams): Analogy => analogies[p.analogy];
  const ratio = (p: MsdParams) => `|${of(p).coordinate.symbol}/${of(p).drive.symbol}|`;
  // The one-degree-of-freedom case of the structural models' plot: ω0 marked, the drive's Ω as a dot under the sine.
  const response = frequencyResponsePlot<MsdParams>(theme, {
    id: 'response',
    title: 'Response |X/F|(Ω)',
    yLabel: '|X/F| (m/N)',
    driven: (p) => ({
      system: { M: [[p.m]], B: [[p.c]], K: [[p.k]] },
      force: [1],
      outputs: [{ index: 0, label: ratio(p) }],
      Omega: p.force === 'sine' ? p.Omega : null,
      range: responseRange(p),
    }),
  });
  const responseInAnalogy: PlotSpec<MsdParams> = {
    ...response,
    layout(p) {
      const shared = response.layout!(p);
      const { coordinate, drive } = of(p);
      const titled = titles(`Response ${ratio(p)}(Ω)`, `${ratio(p)} (${coordinate.unit}/${drive.unit})`);
      return { ...shared, title: titled.title, yaxis: { ...(shared.yaxis as object), ...(titled.yaxis as object) } };
    },
  };
  return {
    world: worldOf,
    draw({ stage, state, observables, params }) {
      if (isCircuit(params)) {
        drawCircuit(stage, theme, params, state, observables[msdObservables.F]!);
        return;
      }
      drawMechanical(stage, theme, params, state, observables[msdObservables.F]!);
    },
    describe({ state, params }) {
      const { coordinate, rate } = of(params);
      return `${coordinate.name} ${coordinate.symbol} = ${formatNumber(state[msdState.z]!, 3)} ${coordinate.unit}, ${rate.name} ${rate.symbol} = ${formatNumber(state[msdState.v]!, 3)} ${rate.unit}`;
    },
    plots: [
      {
        kind: 'series',
        id: 'displacement',
        title: 'Displacement z(t)',
        columns: ['z'],
        labels: ['z'],
        yLabel: 'z (m)',
        window: 30,
        layout: (p) => {
          const { name, symbol, unit } = of(p).coordinate;
          return titles(`${capitalised(name)} ${symbol}(t)`, withUnit(symbol, unit));
        },
      },
      {
        kind: 'series',
        id: 'velocity',
        title: 'Velocity v(t)',
        columns: ['v'],
        labels: ['v'],
        yLabel: 'v (m/s)',
        window: 30,
        layout: (p) => {
          const { name, symbol, unit } = of(p).rate;
          return titles(`${capitalised(name)} ${symbol}(t)`, withUnit(symbol, unit));
        },
      },
      {
        kind: 'series',
        id: 'energy',
        title: 'Stored energy E(t)',
        columns: ['E'],
        labels: ['E'],
        yLabel: 'E (J)',
        window: 30,
      },
      {
        kind: 'path',
        id: 'phase',
        title: 'Phase path (z, v)',
        x: 'z',
        y: 'v',
        xLabel: 'z (m)',
        yLabel: 'v (m/s)',
        points: 3000,
        layout: (p) => {
          const { coordinate: x, rate: y } = of(p);
          return titles(
            `Phase path (${x.symbol}, ${y.symbol})`,
            withUnit(y.symbol, y.unit),
            withUnit(x.symbol, x.unit),
          );
        },
      },
      responseInAnalogy,
      { kind: 'drift', id: 'drift', title: 'Energy drift', columns: ['E'] },
    ],
    equations: analogyEquations,
    paramLabels: analogyLabels,
    handles({ state, params }) {
      if (isCircuit(params)) return [];
      const { height, floor } = layoutOf(msdReach(params));
      const body = params.analogy === 'rotational' ? 'the flywheel' : 'the mass';
      return [{ label: body, x: state[msdState.z]!, y: floor + 0.5 * height }];
    },
    grab({ x, y, unitsPerPixel, state, params }) {
      // A circuit has no body to drag; the mass (or flywheel) does: its box, and a finger's width around it.
      if (isCircuit(params)) return null;
      const reach = msdReach(params);
      const { width, height, floor } = layoutOf(reach);
      const z = state[msdState.z]!;
      const margin = 20 * unitsPerPixel;
      const inside = Math.abs(x - z) <= 0.5 * width + margin && y >= floor - margin && y <= floor + height + margin;
      if (!inside) return null;
      // Where on the box it was taken stays under the pointer.
      const offset = x - z;
      return { move: (pointerX) => ({ z0: pointerX - offset }) };
    },
    notes(p, analysis) {
      return notesOf(p, analysis);
    },
  };
};

/** The page's explanation, in the analogy's names. */
function notesOf(p: MsdParams, analysis: MsdAnalysis = msdAnalysis(p)): string {
  const f = (value: number) => formatNumber(value, 4);
  const names = analogies[p.analogy];
  const { inertia: m, damping: c, stiffness: k, drive: F, coordinate: z } = names;
  const regime = {
    undamped: 'undamped: it oscillates for ever at ω₀',
    underdamped: `underdamped: it oscillates at ω<sub>d</sub> = ω₀√(1 − ζ²) = ${f(analysis.omega_d ?? 0)} rad/s inside the envelope e<sup>−ζω₀t</sup>`,
    critical: 'critically damped: the fastest return without overshoot',
    overdamped: 'overdamped: it creeps back without oscillating, the slower exponential setting the pace',
  }[analysis.regime];
  const drive =
    p.force === 'sine'
      ? analysis.steady_amplitude !== undefined
        ? `<li><b>Drive.</b> ${F.symbol}₀ sin(Ωt) with Ω = ${f(p.Omega)} rad/s: after the transient, ${z.symbol} swings with amplitude
          ${F.symbol}₀/√((${k.symbol} − ${m.symbol}Ω²)² + (${c.symbol}Ω)²) = ${f(analysis.steady_amplitude)} ${z.unit},
          lagging the drive by φ = ${f(analysis.steady_phase ?? 0)} rad. The dashed curve is the exact motion, transient and all.</li>`
        : `<li><b>Undamped resonance.</b> Ω = ω₀ with no damping: the amplitude grows by ${f(analysis.resonant_growth ?? 0)} ${z.unit} every second, without bound.</li>`
      : p.force === 'step'
        ? `<li><b>Step.</b> ${F.symbol}₀ switched on at t = 0 moves the rest position to ${F.symbol}₀/${k.symbol} = ${f(analysis.z_static ?? 0)} ${z.unit}.</li>`
        : '';
  return `<p>${names.title}: ${m.name} ${m.symbol}, ${c.name} ${c.symbol}, ${k.name} ${k.symbol}, driven by the ${F.name} ${F.symbol}.
  The numbers are the same in every analogy; only the names and units change.</p>
  <h3>Think before you compute</h3>
  <ul>
    <li><b>Two numbers.</b> ω₀ = √(${k.symbol}/${m.symbol}) = ${f(analysis.omega0)} rad/s and ζ = ${c.symbol}/(2√(${m.symbol}${k.symbol})) = ${f(analysis.zeta)}:
    the free motion is ${regime}.</li>
    ${drive}
    <li><b>Energy.</b> ${p.c === 0 && p.force === 'none' ? 'Without damping or drive E is constant: its drift measures the solver.' : 'Damping takes energy out and the drive puts it in: E changes for physical reasons here.'}</li>
  </ul>`;
}
