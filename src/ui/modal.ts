import { FrequencyResponse, type LinearSystem, naturalModes } from '../core/modal';
import { formatNumber } from './dom';
import { type PlotData, type PlotSpec, axisRange } from './plots';
import { strings } from './strings';
import { type Theme, translucent } from './theme';

/**
 * Plots of the linear analysis (src/core/modal.ts) for any model of the form M ẍ + B ẋ + K x = F:
 * the frequency response |X_j/F|(Ω) with the natural frequencies marked and the drive on it, and
 * the mode shapes, each swinging as cos(ω_k t). Both are `custom` plots built from the parameters.
 */

/** A forced linear system as a frequency-response plot shows it. */
export interface DrivenSystem {
  readonly system: LinearSystem;
  /** The force's amplitude on each degree of freedom (a unit force on one of them, or −M·1 for the ground). */
  readonly force: readonly number[];
  /** The outputs drawn: |X_index/F|, one curve each. */
  readonly outputs: readonly { readonly index: number; readonly label: string }[];
  /** The drive frequency of these parameters (rad/s), marked by a dot on each curve; null: no drive. */
  readonly Omega: number | null;
  /** The Ω axis (rad/s). */
  readonly range: readonly [number, number];
}

/** Evenly spaced frequencies across the axis. */
const EVEN_POINTS = 300;
/** Around each natural frequency ω_k, points at ω_k(1 ± δ) for δ from 1e-4 to 0.2, geometric: a lightly damped peak is as narrow as 2ζ·ω_k. */
const CLUSTER_POINTS = 24;
const CLUSTER_NEAREST = 1e-4;
const CLUSTER_WIDEST = 0.2;
/** The y axis spans at most this many decades below the highest value (an antiresonance dips towards zero). */
const DECADES_SHOWN = 7;

interface ResponseCurves {
  readonly omega: readonly number[];
  readonly Omega: readonly number[];
  /** Per output, |X/F| at each Ω (null where there is no steady state). */
  readonly amplitudes: readonly (number | null)[][];
  /** Per output, the drive's dot, or null. */
  readonly dots: readonly (number | null)[];
  readonly yRange: [number, number];
}

/** The frequencies a response curve is evaluated at: even across the axis, dense around each resonance. */
function responseGrid(range: readonly [number, number], omega: readonly number[]): number[] {
  const [from, to] = range;
  const points = Array.from({ length: EVEN_POINTS + 1 }, (_, i) => from + ((to - from) * i) / EVEN_POINTS);
  const ratio = (CLUSTER_WIDEST / CLUSTER_NEAREST) ** (1 / (CLUSTER_POINTS - 1));
  for (const w of omega)
    for (let i = 0; i < CLUSTER_POINTS; i++) {
      const delta = CLUSTER_NEAREST * ratio ** i;
      points.push(w * (1 - delta), w * (1 + delta));
    }
  return [...new Set(points.filter((value) => value >= from && value <= to))].sort((a, b) => a - b);
}

function responseCurves(driven: DrivenSystem): ResponseCurves {
  const { omega } = naturalModes(driven.system.M, driven.system.K);
  const response = new FrequencyResponse(driven.system);
  const Omega = responseGrid(driven.range, omega);
  const finite = (value: number) => (Number.isFinite(value) ? value : null);
  const amplitudes = driven.outputs.map(({ index }) =>
    Omega.map((value) => finite(response.amplitude(value, driven.force, index))),
  );
  const dots = driven.outputs.map(({ index }) =>
    driven.Omega === null ? null : finite(response.amplitude(driven.Omega, driven.force, index)),
  );
  const values = [...amplitudes, dots].map((curve) => curve.map((value) => value ?? Number.NaN));
  const [lo, hi] = axisRange(values, { log: true, pad: 0.04 });
  return { omega, Omega, amplitudes, dots, yRange: [Math.max(lo, hi - DECADES_SHOWN), hi] };
}

/**
 * |X_j/F|(Ω) on a log axis over `driven(params).range`, one curve an output, each natural frequency
 * a dotted vertical line, and the drive of these parameters a dot on each curve. It depends on the
 * parameters only, so it is computed once a parameter set and redrawn only when they change.
 */
export function frequencyResponsePlot<P>(
  theme: Theme,
  spec: {
    readonly id: string;
    readonly title: string;
    readonly yLabel: string;
    readonly driven: (params: P) => DrivenSystem;
  },
): PlotSpec<P> {
  let cached: { params: P; curves: ResponseCurves } | null = null;
  const curvesOf = (params: P) => {
    if (cached?.params !== params) cached = { params, curves: responseCurves(spec.driven(params)) };
    return cached.curves;
  };
  return {
    kind: 'custom',
    id: spec.id,
    title: spec.title,
    xLabel: strings.plots.driveFrequency,
    yLabel: spec.yLabel,
    legend: true,
    revision: ({ params }) => params,
    layout(params) {
      const { omega, yRange } = curvesOf(params);
      const [from, to] = spec.driven(params).range;
      const shown = omega.map((w, k) => ({ w, k })).filter(({ w }) => w >= from && w <= to);
      return {
        xaxis: { range: [from, to] },
        yaxis: { type: 'log', range: yRange, dtick: 1 },
        // Inside the plot's top right, where a response curve is low: above it, it covers the title on a phone.
        legend: {
          orientation: 'v',
          x: 0.99,
          xanchor: 'right',
          y: 0.98,
          yanchor: 'top',
          bgcolor: translucent(theme.background, 0.85),
        },
        shapes: shown.map(({ w }) => ({
          type: 'line',
          xref: 'x',
          yref: 'paper',
          x0: w,
          x1: w,
          y0: 0,
          y1: 1,
          line: { color: theme.muted, width: 1.5, dash: 'dot' },
          layer: 'below',
        })),
        annotations: shown.map(({ w, k }) => ({
          xref: 'x',
          yref: 'paper',
          x: w,
          y: 1,
          yanchor: 'top',
          xanchor: 'left',
          showarrow: false,
          text: `ω${subscript(k + 1)}`,
          font: { size: 13, color: theme.muted },
        })),
      };
    },
    traces({ params }) {
      const driven = spec.driven(params);
      const { Omega, amplitudes, dots } = curvesOf(params);
      return driven.outputs.flatMap(({ label }, i) => {
        const colour = theme.series[i % theme.series.length];
        const curve = {
          type: 'scatter',
          mode: 'lines',
          name: label,
          x: Omega,
          y: amplitudes[i],
          line: { color: colour, width: 2.5 },
        };
        const dot = dots[i];
        if (driven.Omega === null || dot === null || dot === undefined) return [curve];
        return [
          curve,
          {
            type: 'scatter',
            mode: 'markers',
            name: `Ω = ${formatNumber(driven.Omega, 3)} rad/s`,
            showlegend: i === 0,
            x: [driven.Omega],
            y: [dot],
            marker: { color: theme.contrast, size: 11, line: { color: theme.ink, width: 1.5 } },
          },
        ];
      });
    },
  };
}

const SUBSCRIPTS = '₀₁₂₃₄₅₆₇₈₉';
function subscript(value: number): string {
  return [...String(value)].map((digit) => SUBSCRIPTS[Number(digit)]).join('');
}

/** The modes of a structure as a mode-shape plot shows them. */
export interface ModeShapes {
  readonly omega: readonly number[];
  /** modes[k][i]: mode k's displacement of degree of freedom i. */
  readonly modes: readonly (readonly number[])[];
  /** Where each degree of freedom sits along the structure (a floor's height, a cart's place). */
  readonly stations: readonly number[];
  /** Fixed points along the structure, at zero displacement (the ground, the walls). */
  readonly supports: readonly number[];
  /**
   * 'vertical': the structure stands up, displacement across (a building, one panel a mode side by
   * side); 'horizontal': it lies along x, displacement up (carts, one panel a mode stacked).
   */
  readonly orientation: 'vertical' | 'horizontal';
}

/** Panels are this far apart on the displacement axis, each mode scaled to a largest |entry| of 1. */
const PANEL_SPACING = 2.6;

/**
 * Each mode's shape, scaled to a largest displacement of 1, swinging as cos(ω_k t) at the newest
 * sample's time, inside its envelope (±shape, dotted), with the masses as dots and the supports at
 * rest. The plot redraws a few times a second, slower than a fast mode swings: the envelope shows
 * the shape whatever phase the redraw catches.
 */
export function modeShapePlot<P>(
  theme: Theme,
  spec: {
    readonly id: string;
    readonly title: string;
    readonly xLabel: string;
    readonly yLabel: string;
    readonly shapes: (params: P) => ModeShapes;
  },
): PlotSpec<P> {
  let cached: { params: P; shapes: ModeShapes } | null = null;
  const shapesOf = (params: P) => {
    if (cached?.params !== params) cached = { params, shapes: spec.shapes(params) };
    return cached.shapes;
  };
  /** Points along the structure (supports and stations, in order) with their displacements. */
  const along = (shapes: ModeShapes, shape: readonly number[], factor: number) => {
    const points = [
      ...shapes.supports.map((station) => ({ station, displacement: 0 })),
      ...shapes.stations.map((station, i) => ({ station, displacement: factor * shape[i]! })),
    ].sort((a, b) => a.station - b.station);
    return { stations: points.map((p) => p.station), displacements: points.map((p) => p.displacement) };
  };
  const placed = (shapes: ModeShapes, k: number, stations: number[], displacements: number[]) => {
    const offset = PANEL_SPACING * k;
    return shapes.orientation === 'vertical'
      ? { x: displacements.map((d) => d + offset), y: stations }
      : { x: stations, y: displacements.map((d) => d - offset) };
  };
  return {
    kind: 'custom',
    id: spec.id,
    title: spec.title,
    xLabel: spec.xLabel,
    yLabel: spec.yLabel,
    layout(params) {
      const shapes = shapesOf(params);
      const count = shapes.modes.length;
      const vertical = shapes.orientation === 'vertical';
      const ends = [...shapes.stations, ...shapes.supports];
      // Room above a standing structure for its two-line labels.
      const lengthRange = [
        Math.min(...ends),
        Math.max(...ends) + (vertical ? 0.5 * (Math.max(...ends) - Math.min(...ends)) : 0),
      ];
      const panelRange = vertical
        ? [-1.3, PANEL_SPACING * (count - 1) + 1.3]
        : [-PANEL_SPACING * (count - 1) - 1.3, 1.3 + 0.9];
      const hidden = { showticklabels: false, showgrid: false, zeroline: false };
      // Ticks at the structure's stations only: no floor 5 in the labels' room.
      const along = { range: lengthRange, tickvals: [...ends].sort((a, b) => a - b) };
      return {
        xaxis: vertical ? { range: panelRange, ...hidden } : along,
        yaxis: vertical ? along : { range: panelRange, ...hidden },
        annotations: shapes.omega.map((w, k) => ({
          xref: 'x',
          yref: 'y',
          x: vertical ? PANEL_SPACING * k : lengthRange[0],
          y: vertical ? lengthRange[1] : -PANEL_SPACING * k + 1.25,
          xanchor: vertical ? 'center' : 'left',
          yanchor: vertical ? 'top' : 'bottom',
          showarrow: false,
          text: vertical
            ? `ω${subscript(k + 1)} =<br>${formatNumber(w, 4)}`
            : strings.plots.modeFrequency(k + 1, `ω${subscript(k + 1)}`, formatNumber(w, 4)),
          font: { size: 13, color: theme.ink },
        })),
      };
    },
    traces({ params, history }: PlotData<P>) {
      const shapes = shapesOf(params);
      const t = history.length > 0 ? history.at(history.length - 1, history.index('t')) : 0;
      return shapes.modes.flatMap((shape, k) => {
        const largest = Math.max(...shape.map(Math.abs));
        const scale = largest > 0 ? 1 / largest : 0;
        const colour = theme.series[k % theme.series.length]!;
        const envelope = [scale, -scale].map((factor) => {
          const { stations, displacements } = along(shapes, shape, factor);
          return {
            type: 'scatter',
            mode: 'lines',
            showlegend: false,
            hoverinfo: 'skip',
            ...placed(shapes, k, stations, displacements),
            line: { color: translucent(colour, 0.45), width: 1.5, dash: 'dot' },
          };
        });
        const { stations, displacements } = along(shapes, shape, scale * Math.cos(shapes.omega[k]! * t));
        const swinging = {
          type: 'scatter',
          mode: 'lines+markers',
          name: `mode ${k + 1}`,
          ...placed(shapes, k, stations, displacements),
          line: { color: colour, width: 2.5 },
          marker: { color: colour, size: 9 },
        };
        return [...envelope, swinging];
      });
    },
  };
}
