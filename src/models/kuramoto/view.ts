import { formatNumber } from '../../ui/dom';
import type { ModelView, ViewFactory } from '../../ui/modelView';
import type { Stage } from '../../ui/stage';
import type { SweepHook } from '../../ui/sweepPanel';
import { type Theme, canvasFont, translucent, canvasLine } from '../../ui/theme';
import {
  type KuramotoAnalysis,
  type KuramotoParams,
  criticalCouplingOf,
  kuramotoState,
  meanFieldTheoryHolds,
  oscillatorsOf,
  phaseVelocities,
} from './model';

/**
 * What the view derives once per parameter set: the natural frequencies, the oscillators grouped
 * by colour (one canvas path a colour), each one's rank, and the model's θ̇ of a state.
 */
interface Setup {
  readonly params: KuramotoParams;
  readonly n: number;
  readonly omega: Float64Array;
  /** Oscillator indices sorted by colour; colour c owns members[starts[c]..starts[c + 1]). */
  readonly members: Int32Array;
  readonly starts: Int32Array;
  /** Rank of ωi among all, in [0, 1]. */
  readonly rank: Float64Array;
  readonly velocities: (state: Float64Array) => Float64Array;
  /** Where the phases start in the state. */
  readonly theta: number;
}

/** The setup of `params` with oscillators in `colours` groups: `previous` if it was made for them. */
function setupFor(params: KuramotoParams, colours: number, previous: Setup | null): Setup {
  if (previous && previous.params === params) return previous;
  const n = params.N;
  const { omega } = oscillatorsOf(params);
  const order = Array.from({ length: n }, (_, i) => i).sort((a, b) => omega[a]! - omega[b]!);
  const rank = new Float64Array(n);
  order.forEach((index, position) => (rank[index] = n > 1 ? position / (n - 1) : 0.5));
  const starts = new Int32Array(colours + 1);
  for (let c = 0; c <= colours; c++) starts[c] = Math.round((c * n) / colours);
  // Sorted by ω, the colour groups are consecutive runs of the order.
  const members = Int32Array.from(order);
  return {
    params,
    n,
    omega,
    members,
    starts,
    rank,
    velocities: phaseVelocities(params, omega),
    theta: kuramotoState(params).offset.theta,
  };
}

// --- drawing -----------------------------------------------------------------------------------

/** The strip's pixels, one column an oscillator range, kept between frames. */
type Strip = { canvas: HTMLCanvasElement; context: CanvasRenderingContext2D; image: ImageData };

/**
 * The phase along the ring as a strip under it, oscillator 1 at the left, each column coloured by
 * θ mod 2π on a cyclic hue scale: travelling waves show as repeating rainbows, a locked cluster as
 * one colour, incoherence as noise. (A Plotly scatter of that many points costs several times a frame.)
 */
function drawPhaseStrip(stage: Stage, theme: Theme, state: Float64Array, n: number, kept: Strip | null): Strip {
  const context = stage.context;
  const left = 12;
  const width = Math.max(1, Math.floor(stage.width - 2 * left));
  const height = 18;
  const top = stage.height - height - 30;
  let strip = kept;
  if (!strip || strip.image.width !== width) {
    const canvas = document.createElement('canvas');
    canvas.width = width;
    canvas.height = 1;
    const stripContext = canvas.getContext('2d')!;
    strip = { canvas, context: stripContext, image: stripContext.createImageData(width, 1) };
  }
  const pixels = strip.image.data;
  for (let x = 0; x < width; x++) {
    const theta = state[Math.min(n - 1, Math.floor((x * n) / width))]!;
    const turn = theta / (2 * Math.PI) - Math.floor(theta / (2 * Math.PI));
    hueToRgb(turn, theme.cyclicLevel, pixels, 4 * x);
  }
  strip.context.putImageData(strip.image, 0, 0);
  context.imageSmoothingEnabled = false;
  context.drawImage(strip.canvas, left, top, width, height);
  context.strokeStyle = theme.muted;
  context.lineWidth = canvasLine(theme, 1);
  context.strokeRect(left - 0.5, top - 0.5, width + 1, height + 1);
  context.fillStyle = theme.ink;
  context.font = canvasFont(theme, 500, 14);
  context.textBaseline = 'top';
  context.fillText(`phase along the ring, oscillator 1 … ${n} (colour: θ mod 2π)`, left, top + height + 6);
  return strip;
}

/** A saturated hue at `turn` ∈ [0, 1) of the colour wheel, its full channel at `full`, written as RGBA at `offset` (no allocation: it runs per pixel). */
function hueToRgb(turn: number, full: number, out: Uint8ClampedArray, offset: number): void {
  const h = turn * 6;
  const sector = Math.floor(h) % 6;
  const up = full * (h - Math.floor(h));
  const down = full - up;
  out[offset] = sector === 0 || sector === 5 ? full : sector === 1 ? down : sector === 4 ? up : 0;
  out[offset + 1] = sector === 1 || sector === 2 ? full : sector === 0 ? up : sector === 3 ? down : 0;
  out[offset + 2] = sector === 3 || sector === 4 ? full : sector === 2 ? up : sector === 5 ? down : 0;
  out[offset + 3] = 255;
}

const RADIUS = 1;
/** The most dots drawn a frame. */
const MAX_DOTS = 10000;

/** r∞ against K, the sweep this page opens with: Kc marked, and Kuramoto's curve where it holds. */
const rSweep: SweepHook<KuramotoParams> = {
  parameter: 'K',
  from: 0,
  to: 3,
  count: 20,
  tEnd: 200,
  observable: 'r',
  label: (p) => `N = ${p.N}, ${p.dist} γ = ${p.gamma}, ${p.coupling}${p.M > 0 ? `, M = ${p.M}` : ''}`,
  traces({ parameter, observable, stat, values, params }, theme) {
    if (parameter !== 'K' || observable !== 'r') return [];
    const Kc = criticalCouplingOf(params);
    const traces: object[] = [
      {
        type: 'scatter',
        mode: 'lines',
        name: `Kc = ${formatNumber(Kc, 3)}`,
        x: [Kc, Kc],
        y: [0, 1],
        line: { color: theme.muted, width: 2, dash: 'dot' },
      },
    ];
    // The theory is of the long-time average r∞, not of its rms or extremes.
    if (stat === 'mean' && meanFieldTheoryHolds(params)) {
      const kMax = values[values.length - 1]!;
      const x = Array.from({ length: 200 }, (_, i) => (kMax * i) / 199);
      traces.push({
        type: 'scatter',
        mode: 'lines',
        name: 'theory √(1 − Kc/K)',
        x,
        y: x.map((k) => (k > Kc ? Math.sqrt(1 - Kc / k) : 0)),
        line: { color: theme.contrast, width: 2 },
      });
    }
    return traces;
  },
  // r lives in [0, 1]; the legend goes top left, which stays empty since r∞ is small below Kc.
  layout: (sweep, theme) => ({
    ...(sweep === null || sweep.observable === 'r' ? { yaxis: { range: [0, 1.05] } } : {}),
    legend: {
      orientation: 'v',
      x: 0.02,
      xanchor: 'left',
      y: 0.98,
      yanchor: 'top',
      bgcolor: translucent(theme.background, 0.85),
    },
  }),
};

/** One view per lab: the derived setup and the strip's pixels are its own. */
export const createView: ViewFactory<KuramotoParams, KuramotoAnalysis> = ({
  theme,
}): ModelView<KuramotoParams, KuramotoAnalysis> => {
  /** Colours from the slowest (violet) to the fastest (dark red) natural frequency, by rank. */
  const PALETTE = theme.ordered;
  let setup: Setup | null = null;
  const setupOf = (params: KuramotoParams) => (setup = setupFor(params, PALETTE.length, setup));
  let strip: Strip | null = null;

  return {
    world: () => ({ xMin: -1.35, xMax: 1.35, yMin: -1.55, yMax: 1.3 }),
    draw({ stage, state, observables, params }) {
      const s = setupOf(params);
      const context = stage.begin(theme.background);
      const cx = stage.screenX(0);
      const cy = stage.screenY(0);
      const radius = RADIUS * stage.pixelsPerUnit;
      context.strokeStyle = theme.faint;
      context.lineWidth = canvasLine(theme, 2);
      context.beginPath();
      context.arc(cx, cy, radius, 0, 2 * Math.PI);
      context.stroke();

      // Many dots would sit on top of each other: past a few hundred, spread them over a band,
      // slowest frequencies inside, so the locked cluster and the drifting ones both show.
      const band = s.n > 300 ? 0.16 * radius : 0;
      const size = s.n <= 300 ? 9 : s.n <= 3000 ? 4 : 2.5;
      context.globalAlpha = s.n > 3000 ? 0.65 : 1;
      // Past MAX_DOTS, every k-th oscillator in frequency order stands for its neighbours: the
      // picture is the same and the frame stays short. r and ψ always come from all of them.
      const stride = Math.ceil(s.n / MAX_DOTS);
      for (let c = 0; c < PALETTE.length; c++) {
        context.fillStyle = PALETTE[c]!;
        context.beginPath();
        for (let m = s.starts[c]!; m < s.starts[c + 1]!; m += stride) {
          const i = s.members[m]!;
          const rho = radius + band * (s.rank[i]! - 0.5);
          const theta = state[s.theta + i]!;
          context.rect(cx + rho * Math.cos(theta) - size / 2, cy - rho * Math.sin(theta) - size / 2, size, size);
        }
        context.fill();
      }
      context.globalAlpha = 1;

      // The centroid r e^{iψ}.
      const r = observables[0]!;
      const psi = observables[1]!;
      const tipX = cx + r * radius * Math.cos(psi);
      const tipY = cy - r * radius * Math.sin(psi);
      context.strokeStyle = theme.strong;
      context.fillStyle = theme.strong;
      context.lineWidth = canvasLine(theme, 4);
      context.beginPath();
      context.moveTo(cx, cy);
      context.lineTo(tipX, tipY);
      context.stroke();
      const head = Math.min(16, 4 + r * radius * 0.2);
      context.beginPath();
      context.moveTo(tipX, tipY);
      context.lineTo(tipX - head * Math.cos(psi - 0.4), tipY + head * Math.sin(psi - 0.4));
      context.lineTo(tipX - head * Math.cos(psi + 0.4), tipY + head * Math.sin(psi + 0.4));
      context.closePath();
      context.fill();

      context.font = canvasFont(theme, 600, 18);
      context.textBaseline = 'top';
      context.fillStyle = theme.ink;
      context.fillText(`r = ${r.toFixed(3)}`, 12, 10);
      context.font = canvasFont(theme, 500, 16);
      context.fillText(`K = ${params.K},  Kc = ${formatNumber(criticalCouplingOf(params), 4)}`, 12, 34);
      context.fillText(stride > 1 ? `N = ${s.n} (every ${stride}th drawn)` : `N = ${s.n}`, 12, 56);
      // Colour key.
      const keyWidth = 150;
      const keyX = stage.width - keyWidth - 14;
      PALETTE.forEach((colour, c) => {
        context.fillStyle = colour;
        context.fillRect(keyX + (c * keyWidth) / PALETTE.length, 14, keyWidth / PALETTE.length + 0.5, 12);
      });
      context.fillStyle = theme.ink;
      context.font = canvasFont(theme, 500, 14);
      context.fillText('slow   natural ω   fast', keyX + 2, 30);
      strip = drawPhaseStrip(stage, theme, state.subarray(s.theta, s.theta + s.n), s.n, strip);
    },
    describe({ observable }) {
      return `Order parameter r = ${formatNumber(observable('r'), 3)} (0: phases scattered, 1: all in step)`;
    },
    plots: [
      {
        kind: 'custom',
        id: 'order',
        title: 'Order parameter r(t)',
        xLabel: 't (s)',
        yLabel: 'r',
        legend: true,
        // r lives in [0, 1]: a fixed axis does not jump as it grows; the legend sits above the plot.
        layout: (p) => {
          const { K } = p;
          const Kc = criticalCouplingOf(p);
          const verdict = K > Kc ? 'above Kc: locking' : K < Kc ? 'below Kc: incoherent' : 'at Kc';
          return {
            yaxis: { range: [0, 1.05] },
            annotations: [
              {
                xref: 'paper',
                yref: 'paper',
                x: 0.02,
                y: 0.97,
                xanchor: 'left',
                yanchor: 'top',
                showarrow: false,
                text: `K = ${formatNumber(K, 3)}, Kc = ${formatNumber(Kc, 3)}: ${verdict}`,
                font: { size: 14, color: theme.ink },
                bgcolor: translucent(theme.background, 0.8),
              },
            ],
          };
        },
        traces({ history, params }) {
          const t = history.column('t', history.length, 600);
          const r = history.column('r', history.length, 600);
          const Kc = criticalCouplingOf(params);
          const { K } = params;
          const span = t.length > 0 ? [t[0]!, t[t.length - 1]!] : [0, 1];
          const traces: object[] = [
            { type: 'scatter', mode: 'lines', name: 'r', x: t, y: r, line: { color: theme.accent, width: 2.5 } },
          ];
          const level = (value: number, name: string, colour: string) => ({
            type: 'scatter',
            mode: 'lines',
            name,
            x: span,
            y: [value, value],
            line: { color: colour, width: 2, dash: 'dash' },
          });
          if (meanFieldTheoryHolds(params) && K > Kc)
            traces.push(level(Math.sqrt(1 - Kc / K), `√(1 − Kc/K), Kc = ${formatNumber(Kc, 3)}`, theme.contrast));
          else if (K < Kc)
            traces.push(level(1 / Math.sqrt(params.N), `1/√N (K < Kc = ${formatNumber(Kc, 3)})`, theme.muted));
          return traces;
        },
      },
      {
        kind: 'custom',
        id: 'frequencies',
        title: 'Instantaneous frequencies θ̇ (natural ω in grey)',
        xLabel: 'frequency (rad/s)',
        yLabel: 'oscillators',
        legend: true,
        layout: () => ({
          legend: {
            orientation: 'v',
            x: 0.99,
            xanchor: 'right',
            y: 0.98,
            yanchor: 'top',
            bgcolor: translucent(theme.background, 0.85),
          },
        }),
        traces({ state, params }) {
          const s = setupOf(params);
          if (!state) return [];
          const rates = s.velocities(state);
          const { gamma, K } = params;
          // The distribution's body: the Lorentzian's tails run far out and would flatten the spike.
          const half = Math.max(gamma * (params.dist === 'uniform' ? 1.25 : 4), 0.2 + 0.1 * K);
          const bins = 61;
          const width = (2 * half) / bins;
          const count = (values: Float64Array) => {
            const counts = new Array<number>(bins).fill(0);
            for (let i = 0; i < s.n; i++) {
              const bin = Math.floor((values[i]! + half) / width);
              if (bin >= 0 && bin < bins) counts[bin]!++;
            }
            return counts;
          };
          // Step outlines, one SVG path a trace: bars would be a path a bin, several times the redraw.
          const edges = Array.from({ length: bins + 1 }, (_, b) => -half + b * width);
          const steps = (counts: number[]) => [...counts, counts[bins - 1]!];
          return [
            {
              type: 'scatter',
              mode: 'lines',
              name: 'natural ω',
              x: edges,
              y: steps(count(s.omega)),
              line: { shape: 'hv', color: theme.faint, width: 1.5 },
              fill: 'tozeroy',
              fillcolor: translucent(theme.faint, 0.45),
            },
            {
              type: 'scatter',
              mode: 'lines',
              name: 'θ̇ now',
              x: edges,
              y: steps(count(rates)),
              line: { shape: 'hv', color: theme.accent, width: 2 },
              fill: 'tozeroy',
              fillcolor: translucent(theme.accent, 0.35),
            },
          ];
        },
      },
    ],
    equations: [
      String.raw`\dot\theta_i = \omega_i + \frac{K}{N}\sum_{j=1}^{N}\sin(\theta_j - \theta_i) = \omega_i + K r \sin(\psi - \theta_i),\qquad r e^{i\psi} = \frac1N\sum_{j=1}^{N} e^{i\theta_j}`,
      String.raw`\text{ring: } \dot\theta_i = \omega_i + \frac{K}{2k}\sum_{0<|j-i|\le k}\sin(\theta_j - \theta_i),\qquad \text{inertia: } M\ddot\theta_i + \dot\theta_i = \omega_i + \text{coupling}`,
      String.raw`K_c = \frac{2}{\pi g(0)}:\quad \text{uniform } \tfrac{4\gamma}{\pi},\quad \text{normal } \gamma\sqrt{8/\pi},\quad \text{Lorentzian } 2\gamma;\qquad r_\infty = \sqrt{1 - K_c/K}\ \text{(Lorentzian)}`,
    ],
    notes(p, analysis) {
      const { Kc } = analysis;
      const { K } = p;
      const f = (v: number) => formatNumber(v, 4);
      return `<h3>What to look for</h3>
        <p data-testid="kc">For this distribution the critical coupling is <b>Kc = ${f(Kc)}</b> rad/s; here K = ${f(K)}
        (${K > Kc ? 'above' : K < Kc ? 'below' : 'right at'} it). Below Kc the phases stay spread and r only fluctuates, at about 1/√N = ${f(1 / Math.sqrt(p.N))}.
        Above it, the oscillators whose natural frequency is within K·r of the centre lock into one cluster (the spike in the
        frequency histogram) and r grows${meanFieldTheoryHolds(p) && K > Kc ? ` towards √(1 − Kc/K) = ${f(Math.sqrt(1 - Kc / K))} for the Lorentzian` : ''}.</p>
        <p>Dots are coloured by natural frequency; past 300 oscillators they are spread over a band, slowest inside.
        The arrow is r e<sup>iψ</sup>. The uniform distribution locks abruptly, all at once near 4γ/π; the Lorentzian's
        r grows continuously from Kc. On the ring, identical oscillators settle into twisted travelling waves that
        all-to-all coupling cannot show: see the strip under the ring, the phase of each oscillator in ring order.</p>
        <p>All-to-all coupling costs O(N) through r e<sup>iψ</sup>; the ring's sum over 2k neighbours is a sliding window of
        Σ cos θ and Σ sin θ, also O(N). RK4 with a fixed step: the Lorentzian's far tails turn faster than the step resolves,
        which leaves their phases wrong but r right, since drifting oscillators average out of it.</p>`;
    },
    sweep: rSweep,
  };
};
