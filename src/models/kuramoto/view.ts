import { defineParams, int, num } from '../../core/paramBuilders';
import type { SweepJob, SweepOutcome } from '../../engine/sweep';
import { SweepPool, browserSweepWorker } from '../../engine/sweepPool';
import { ParamControl } from '../../ui/controls';
import { formatNumber, h } from '../../ui/dom';
import type { ModelView } from '../../ui/modelView';
import { type KuramotoAnalysis, type KuramotoParams, criticalCouplingOf, kuramoto, kuramotoState, meanFieldTheoryHolds, oscillatorsOf, phaseVelocities } from './model';

/** Colours from the slowest (violet) to the fastest (dark red) natural frequency, by rank: every one dark enough to see on white. */
const PALETTE = ['#30123b', '#4145ab', '#4675ed', '#39a2fc', '#1bcfd4', '#24b383', '#4aa83a', '#a3b21c', '#e0a021', '#f36315', '#d02f05', '#7a0403'];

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

let setup: Setup | null = null;

function setupFor(params: KuramotoParams): Setup {
  if (setup && setup.params === params) return setup;
  const n = params.N;
  const { omega } = oscillatorsOf(params);
  const order = Array.from({ length: n }, (_, i) => i).sort((a, b) => omega[a]! - omega[b]!);
  const rank = new Float64Array(n);
  order.forEach((index, position) => (rank[index] = n > 1 ? position / (n - 1) : 0.5));
  const colours = PALETTE.length;
  const starts = new Int32Array(colours + 1);
  for (let c = 0; c <= colours; c++) starts[c] = Math.round((c * n) / colours);
  // Sorted by ω, the colour groups are consecutive runs of the order.
  const members = Int32Array.from(order);
  setup = { params, n, omega, members, starts, rank, velocities: phaseVelocities(params, omega), theta: kuramotoState(params).offset.theta };
  return setup;
}

// --- the r∞(K) sweep ---------------------------------------------------------------------------

interface SweepResult {
  readonly K: number[];
  /** The pool's outcomes so far, by K (undefined: still running). */
  outcomes: readonly (SweepOutcome | undefined)[];
  readonly Kc: number;
  readonly lorentzian: boolean;
  readonly label: string;
}

let sweepResult: SweepResult | null = null;
/** Counts sweeps started, so the plot redraws for a new sweep even at the same progress. */
let sweepRevision = 0;
let pool: SweepPool | null = null;

const cores = typeof navigator !== 'undefined' ? Math.max(1, navigator.hardwareConcurrency || 1) : 1;
const sweepParams = defineParams({
  K_max: num({ label: 'K up to', unit: 'rad/s', min: 0.01, max: 10, default: 3 }),
  count: int({ label: 'values of K', min: 2, max: 200, default: 20 }),
  t_end: num({ label: 'run length', unit: 's', min: 1, max: 10000, default: 200 }),
  workers: int({ label: 'workers', min: 1, max: cores, default: cores }),
});
const sweepSpecs = sweepParams.specs;
type SweepName = keyof typeof sweepParams.defaults;
const sweepSettings: Record<SweepName, number> = { ...sweepParams.defaults };

function sweepTool(context: Parameters<NonNullable<KuramotoView['tools']>>[0]): HTMLElement {
  const status = h('p', { class: 'sweep-status', 'data-testid': 'sweep-status', role: 'status' });
  const error = h('p', { class: 'sweep-error', role: 'alert', 'data-testid': 'sweep-error', hidden: true });
  const progress = h('progress', { 'data-testid': 'sweep-progress', max: 1, value: 0, 'aria-label': 'Sweep progress' });
  const start = h('button', { 'data-testid': 'sweep-run', class: 'primary', text: 'Run sweep' });
  const controls = sweepSpecs.map(
    (spec) =>
      new ParamControl(
        spec,
        sweepSettings[spec.name as SweepName],
        {
          // The control has parsed the value against its spec: a number in range.
          change: (name, value) => {
            sweepSettings[name as SweepName] = value as number;
            error.hidden = true;
          },
          reject: (message) => {
            error.textContent = message;
            error.hidden = false;
          },
        },
        'sweep',
      ),
  );

  const finish = (text: string) => {
    pool?.cancel();
    pool = null;
    start.textContent = 'Run sweep';
    status.textContent = text;
  };
  start.addEventListener('click', () => {
    if (pool) return finish('Sweep cancelled.');
    const params = context.params();
    const { count, K_max: kMax, t_end: tEnd, workers } = sweepSettings;
    const K = Array.from({ length: count }, (_, i) => (kMax * i) / (count - 1));
    const jobs: SweepJob[] = K.map((value) => ({
      modelId: kuramoto.id,
      params: { ...params, K: value },
      solver: context.solver(),
      tEnd,
      from: tEnd / 2,
      every: kuramoto.defaults.every,
      observable: 'r',
    }));
    sweepRevision++;
    const result: SweepResult = {
      K,
      outcomes: [],
      Kc: criticalCouplingOf(params),
      lorentzian: meanFieldTheoryHolds(params),
      label: `N = ${params.N}, ${params.dist} γ = ${params.gamma}, ${params.coupling}${params.M > 0 ? `, M = ${params.M}` : ''}`,
    };
    sweepResult = result;
    const started = performance.now();
    pool = new SweepPool(workers, browserSweepWorker);
    start.textContent = 'Cancel sweep';
    progress.value = 0;
    status.textContent = `0 of ${count} runs…`;
    context.invalidatePlots();
    const running = pool;
    running
      .run(jobs, ({ done, total, outcomes }) => {
        result.outcomes = outcomes;
        progress.value = done / total;
        status.textContent = `${done} of ${total} runs…`;
        context.invalidatePlots();
      })
      .then((outcomes) => {
        if (pool !== running) return;
        const seconds = (performance.now() - started) / 1000;
        finish(`${count} runs of t = ${tEnd} s on ${workers} worker${workers > 1 ? 's' : ''}: ${seconds.toFixed(2)} s.`);
        status.dataset.seconds = String(seconds);
        // A run that broke down has no r∞ to plot: say which and why instead of leaving a gap.
        const failed = outcomes.findIndex((outcome) => outcome.message !== null);
        if (failed >= 0) {
          const failures = outcomes.filter((outcome) => outcome.message !== null).length;
          error.textContent = `${failures} of ${count} runs failed; the first, K = ${formatNumber(K[failed]!, 4)}: ${outcomes[failed]!.message}`;
          error.hidden = false;
        }
      })
      .catch((failure: unknown) => {
        if (pool !== running) return;
        finish('');
        error.textContent = `The sweep failed: ${failure instanceof Error ? failure.message : String(failure)}`;
        error.hidden = false;
      });
  });

  return h(
    'details',
    { class: 'tools sweep', 'data-testid': 'sweep' },
    h('summary', { text: 'Sweep: r∞ against K, in parallel' }),
    h('p', { class: 'hint', text: 'Runs the current settings at evenly spaced K from 0, spread over the workers, and averages r over the second half of each run.' }),
    h('div', { class: 'sweep-controls' }, ...controls.map((control) => control.element)),
    h('div', { class: 'sweep-actions' }, start, progress, status),
    error,
  );
}

// --- drawing -----------------------------------------------------------------------------------

/** The strip's pixels, one column an oscillator range, kept between frames. */
let strip: { canvas: HTMLCanvasElement; context: CanvasRenderingContext2D; image: ImageData } | null = null;

/**
 * The phase along the ring as a strip under it, oscillator 1 at the left, each column coloured by
 * θ mod 2π on a cyclic hue scale: travelling waves show as repeating rainbows, a locked cluster as
 * one colour, incoherence as noise. (A Plotly scatter of that many points costs several times a frame.)
 */
function drawPhaseStrip(stage: Parameters<ModelView['draw']>[0]['stage'], state: Float64Array, n: number): void {
  const context = stage.context;
  const left = 12;
  const width = Math.max(1, Math.floor(stage.width - 2 * left));
  const height = 18;
  const top = stage.height - height - 30;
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
    hueToRgb(turn, pixels, 4 * x);
  }
  strip.context.putImageData(strip.image, 0, 0);
  context.imageSmoothingEnabled = false;
  context.drawImage(strip.canvas, left, top, width, height);
  context.strokeStyle = '#495057';
  context.lineWidth = 1;
  context.strokeRect(left - 0.5, top - 0.5, width + 1, height + 1);
  context.fillStyle = '#1a1a1a';
  context.font = '500 14px system-ui, sans-serif';
  context.textBaseline = 'top';
  context.fillText(`phase along the ring, oscillator 1 … ${n} (colour: θ mod 2π)`, left, top + height + 6);
}

/** A saturated hue at `turn` ∈ [0, 1) of the colour wheel, written as RGBA at `offset` (no allocation: it runs per pixel). */
function hueToRgb(turn: number, out: Uint8ClampedArray, offset: number): void {
  const h = turn * 6;
  const sector = Math.floor(h) % 6;
  const up = 217 * (h - Math.floor(h));
  const down = 217 - up;
  const full = 217;
  out[offset] = sector === 0 || sector === 5 ? full : sector === 1 ? down : sector === 4 ? up : 0;
  out[offset + 1] = sector === 1 || sector === 2 ? full : sector === 0 ? up : sector === 3 ? down : 0;
  out[offset + 2] = sector === 3 || sector === 4 ? full : sector === 2 ? up : sector === 5 ? down : 0;
  out[offset + 3] = 255;
}

const RADIUS = 1;
/** The most dots drawn a frame. */
const MAX_DOTS = 10000;

type KuramotoView = ModelView<KuramotoParams, KuramotoAnalysis>;

export const view: KuramotoView = {
  world: () => ({ xMin: -1.35, xMax: 1.35, yMin: -1.55, yMax: 1.3 }),
  draw({ stage, state, observables, params }) {
    const s = setupFor(params);
    const context = stage.begin('#ffffff');
    const cx = stage.screenX(0);
    const cy = stage.screenY(0);
    const radius = RADIUS * stage.pixelsPerUnit;
    context.strokeStyle = '#adb5bd';
    context.lineWidth = 2;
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
    context.strokeStyle = '#212529';
    context.fillStyle = '#212529';
    context.lineWidth = 4;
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

    context.font = '600 18px system-ui, sans-serif';
    context.textBaseline = 'top';
    context.fillStyle = '#1a1a1a';
    context.fillText(`r = ${r.toFixed(3)}`, 12, 10);
    context.font = '500 16px system-ui, sans-serif';
    context.fillText(`K = ${params.K},  Kc = ${formatNumber(criticalCouplingOf(params), 4)}`, 12, 34);
    context.fillText(stride > 1 ? `N = ${s.n} (every ${stride}th drawn)` : `N = ${s.n}`, 12, 56);
    // Colour key.
    const keyWidth = 150;
    const keyX = stage.width - keyWidth - 14;
    PALETTE.forEach((colour, c) => {
      context.fillStyle = colour;
      context.fillRect(keyX + (c * keyWidth) / PALETTE.length, 14, keyWidth / PALETTE.length + 0.5, 12);
    });
    context.fillStyle = '#1a1a1a';
    context.font = '500 14px system-ui, sans-serif';
    context.fillText('slow   natural ω   fast', keyX + 2, 30);
    drawPhaseStrip(stage, state.subarray(s.theta, s.theta + s.n), s.n);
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
          annotations: [{ xref: 'paper', yref: 'paper', x: 0.02, y: 0.97, xanchor: 'left', yanchor: 'top', showarrow: false, text: `K = ${formatNumber(K, 3)}, Kc = ${formatNumber(Kc, 3)}: ${verdict}`, font: { size: 14, color: '#1a1a1a' }, bgcolor: 'rgba(255,255,255,0.8)' }],
        };
      },
      traces({ history, params }) {
        const t = history.column('t', history.length, 600);
        const r = history.column('r', history.length, 600);
        const Kc = criticalCouplingOf(params);
        const { K } = params;
        const span = t.length > 0 ? [t[0]!, t[t.length - 1]!] : [0, 1];
        const traces: object[] = [{ type: 'scatter', mode: 'lines', name: 'r', x: t, y: r, line: { color: '#1f5fbf', width: 2.5 } }];
        const level = (value: number, name: string, colour: string) => ({ type: 'scatter', mode: 'lines', name, x: span, y: [value, value], line: { color: colour, width: 2, dash: 'dash' } });
        if (meanFieldTheoryHolds(params) && K > Kc) traces.push(level(Math.sqrt(1 - Kc / K), `√(1 − Kc/K), Kc = ${formatNumber(Kc, 3)}`, '#d9480f'));
        else if (K < Kc) traces.push(level(1 / Math.sqrt(params.N), `1/√N (K < Kc = ${formatNumber(Kc, 3)})`, '#495057'));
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
      layout: () => ({ legend: { orientation: 'v', x: 0.99, xanchor: 'right', y: 0.98, yanchor: 'top', bgcolor: 'rgba(255,255,255,0.85)' } }),
      traces({ state, params }) {
        const s = setupFor(params);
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
          { type: 'scatter', mode: 'lines', name: 'natural ω', x: edges, y: steps(count(s.omega)), line: { shape: 'hv', color: '#adb5bd', width: 1.5 }, fill: 'tozeroy', fillcolor: 'rgba(173,181,189,0.45)' },
          { type: 'scatter', mode: 'lines', name: 'θ̇ now', x: edges, y: steps(count(rates)), line: { shape: 'hv', color: '#1f5fbf', width: 2 }, fill: 'tozeroy', fillcolor: 'rgba(31,95,191,0.35)' },
        ];
      },
    },
    {
      kind: 'custom',
      id: 'sweep',
      title: 'Sweep: r∞ against K',
      xLabel: 'K (rad/s)',
      yLabel: 'r∞',
      revision: () => (sweepResult ? `${sweepRevision}:${sweepResult.outcomes.filter((outcome) => outcome !== undefined).length}` : 'none'),
      legend: true,
      layout: () => ({
        xaxis: { range: [0, (sweepResult?.K.at(-1) ?? sweepSettings.K_max) * 1.03] },
        yaxis: { range: [0, 1.05] },
        // Top left stays empty: r∞ is small below Kc.
        legend: { orientation: 'v', x: 0.02, xanchor: 'left', y: 0.98, yanchor: 'top', bgcolor: 'rgba(255,255,255,0.85)' },
      }),
      traces() {
        if (!sweepResult)
          return [{ type: 'scatter', mode: 'text', x: [sweepSettings.K_max / 2], y: [0.5], text: ['Open “Sweep” under the ring and run it'], textfont: { size: 16, color: '#495057' }, hoverinfo: 'skip', showlegend: false }];
        const { K, outcomes, Kc, lorentzian, label } = sweepResult;
        const shown = K.map((k, i) => [k, outcomes[i]] as const).filter(([, outcome]) => outcome !== undefined);
        const traces: object[] = [
          {
            type: 'scatter',
            mode: 'markers',
            name: label,
            x: shown.map(([k]) => k),
            y: shown.map(([, outcome]) => outcome!.mean),
            error_y: { type: 'data', array: shown.map(([, outcome]) => outcome!.spread), visible: true, color: '#1f5fbf' },
            marker: { color: '#1f5fbf', size: 8 },
          },
          { type: 'scatter', mode: 'lines', name: `Kc = ${formatNumber(Kc, 3)}`, x: [Kc, Kc], y: [0, 1], line: { color: '#495057', width: 2, dash: 'dot' } },
        ];
        if (lorentzian) {
          const kMax = K[K.length - 1]!;
          const x = Array.from({ length: 200 }, (_, i) => (kMax * i) / 199);
          traces.push({ type: 'scatter', mode: 'lines', name: 'theory √(1 − Kc/K)', x, y: x.map((k) => (k > Kc ? Math.sqrt(1 - Kc / k) : 0)), line: { color: '#d9480f', width: 2 } });
        }
        return traces;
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
  tools: sweepTool,
};
