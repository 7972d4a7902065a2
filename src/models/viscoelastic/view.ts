import { formatNumber } from '../../ui/dom';
import type { ViewFactory } from '../../ui/modelView';
import type { Stage } from '../../ui/stage';
import { canvasFont, canvasLine } from '../../ui/theme';
import { type ViscoelasticAnalysis, type ViscoelasticParams, relaxationTime } from './model';

/**
 * Tick labels of three digits: a quantity the test holds constant (J under relaxation, ε in creep's
 * loop) is drawn flat, and its ticks would otherwise print round-off's ten digits.
 */
const THREE_DIGITS = { yaxis: { tickformat: '.3~g' } };

/** Observables by index, in the model's order. */
const SIGMA = 0;
const EPS = 1;

/** A zig-zag spring from (x0, y) to (x1, y), in world units. */
function spring(stage: Stage, x0: number, x1: number, y: number, amplitude: number): void {
  const context = stage.context;
  const turns = 6;
  context.beginPath();
  context.moveTo(stage.screenX(x0), stage.screenY(y));
  const lead = 0.1 * (x1 - x0);
  context.lineTo(stage.screenX(x0 + lead), stage.screenY(y));
  for (let i = 0; i < 2 * turns; i++) {
    const x = x0 + lead + ((i + 0.5) / (2 * turns)) * (x1 - x0 - 2 * lead);
    context.lineTo(stage.screenX(x), stage.screenY(y + (i % 2 === 0 ? amplitude : -amplitude)));
  }
  context.lineTo(stage.screenX(x1 - lead), stage.screenY(y));
  context.lineTo(stage.screenX(x1), stage.screenY(y));
  context.stroke();
}

/** A dashpot from (x0, y) to (x1, y): a cylinder whose piston sits at `piston` (0…1 of the length). */
function dashpot(stage: Stage, x0: number, x1: number, y: number, half: number, piston: number): void {
  const context = stage.context;
  const length = x1 - x0;
  const open = x0 + 0.25 * length;
  const close = x0 + 0.75 * length;
  const rod = open + piston * (close - open);
  const sx = (x: number) => stage.screenX(x);
  const sy = (v: number) => stage.screenY(v);
  context.beginPath();
  context.moveTo(sx(x0), sy(y));
  context.lineTo(sx(open), sy(y));
  context.moveTo(sx(open), sy(y + half));
  context.lineTo(sx(open), sy(y - half));
  context.moveTo(sx(open), sy(y + half));
  context.lineTo(sx(close), sy(y + half));
  context.moveTo(sx(open), sy(y - half));
  context.lineTo(sx(close), sy(y - half));
  context.moveTo(sx(rod), sy(y + 0.7 * half));
  context.lineTo(sx(rod), sy(y - 0.7 * half));
  context.moveTo(sx(rod), sy(y));
  context.lineTo(sx(x1), sy(y));
  context.stroke();
}

/**
 * The solid as its springs and dashpots between a wall and a loaded plate. The plate moves with
 * the strain (scaled to the largest the test reaches), so creep, relaxation and the cycle show.
 */
export const createView: ViewFactory<ViscoelasticParams, ViscoelasticAnalysis> = ({ theme }) => {
  let largest = 1e-300;
  return {
    world: () => ({ xMin: -0.3, xMax: 3.3, yMin: -1.1, yMax: 1.1 }),
    draw({ stage, observables, params, state, t }) {
      const context = stage.begin(theme.background);
      if (t === 0) largest = 1e-300;
      const eps = observables[EPS]!;
      const sigma = observables[SIGMA]!;
      largest = Math.max(largest, Math.abs(eps));
      const stretch = 0.6 * (eps / largest);
      const end = 2.2 + stretch;
      context.lineWidth = canvasLine(theme, 2.5);
      context.strokeStyle = theme.strong;
      // The wall.
      context.beginPath();
      context.moveTo(stage.screenX(0), stage.screenY(-0.9));
      context.lineTo(stage.screenX(0), stage.screenY(0.9));
      context.stroke();
      context.strokeStyle = theme.accent;
      const viscous = Math.max(0, Math.min(1, 0.5 + state[0]! / (2 * largest)));
      if (params.solid === 'maxwell') {
        spring(stage, 0, 0.5 * end, 0, 0.12);
        dashpot(stage, 0.5 * end, end, 0, 0.15, viscous);
      } else if (params.solid === 'kelvin-voigt') {
        context.beginPath();
        context.moveTo(stage.screenX(0), stage.screenY(0.4));
        context.lineTo(stage.screenX(0), stage.screenY(-0.4));
        context.stroke();
        spring(stage, 0, end, 0.4, 0.12);
        dashpot(stage, 0, end, -0.4, 0.15, viscous);
      } else {
        spring(stage, 0, end, 0.45, 0.12);
        spring(stage, 0, 0.5 * end, -0.45, 0.12);
        dashpot(stage, 0.5 * end, end, -0.45, 0.15, viscous);
      }
      // The loaded plate, and the stress on it as an arrow.
      context.strokeStyle = theme.strong;
      context.lineWidth = canvasLine(theme, 5);
      context.beginPath();
      context.moveTo(stage.screenX(end), stage.screenY(-0.75));
      context.lineTo(stage.screenX(end), stage.screenY(0.75));
      context.stroke();
      context.font = canvasFont(theme, 600, 16);
      context.fillStyle = theme.ink;
      context.textBaseline = 'top';
      context.fillText(`σ = ${formatNumber(sigma)} Pa   ε = ${formatNumber(eps)}`, 12, 10);
      context.fillText(`τ = ${formatNumber(relaxationTime(params))} s`, 12, 34);
    },
    plots: [
      {
        kind: 'series',
        id: 'stress',
        title: 'Stress σ(t)',
        columns: ['sigma'],
        labels: ['σ'],
        yLabel: 'σ (Pa)',
      },
      { kind: 'series', id: 'strain', title: 'Strain ε(t)', columns: ['eps'], labels: ['ε'], yLabel: 'ε' },
      {
        kind: 'series',
        id: 'relaxation-log',
        title: 'Relaxation modulus against log t',
        columns: ['Erel'],
        labels: ['E_rel = σ/ε₀'],
        yLabel: 'E_rel (Pa)',
        logT: true,
        layout: () => THREE_DIGITS,
      },
      {
        kind: 'series',
        id: 'compliance-log',
        title: 'Creep compliance against log t',
        columns: ['J'],
        labels: ['J = ε/σ₀'],
        yLabel: 'J (1/Pa)',
        logT: true,
        layout: () => THREE_DIGITS,
      },
      {
        kind: 'path',
        id: 'loop',
        title: 'Stress against strain (the hysteresis loop of the dynamic test)',
        x: 'eps',
        y: 'sigma',
        xLabel: 'ε',
        yLabel: 'σ (Pa)',
        points: 1500,
        layout: () => ({ xaxis: THREE_DIGITS.yaxis, ...THREE_DIGITS }),
      },
    ],
    equations: (p) => [
      p.solid === 'maxwell'
        ? String.raw`\dot\varepsilon = \frac{\dot\sigma}{E_1} + \frac{\sigma}{\eta},\qquad \tau = \frac{\eta}{E_1}`
        : p.solid === 'kelvin-voigt'
          ? String.raw`\sigma = E_1\varepsilon + \eta\dot\varepsilon,\qquad \tau = \frac{\eta}{E_1}`
          : String.raw`\sigma = E_1\varepsilon + \sigma_2,\qquad \dot\sigma_2 = E_2\dot\varepsilon - \frac{\sigma_2}{\tau},\qquad \tau = \frac{\eta}{E_2}`,
      p.test === 'creep'
        ? String.raw`\sigma(t) = \sigma_0 \text{ (creep)},\qquad J(t) = \varepsilon(t)/\sigma_0`
        : p.test === 'relaxation'
          ? String.raw`\varepsilon(t) = \varepsilon_0 \text{ (relaxation)},\qquad E_\text{rel}(t) = \sigma(t)/\varepsilon_0`
          : String.raw`\varepsilon(t) = \varepsilon_0\sin\omega t,\qquad \tan\delta = E''/E'`,
    ],
    notes(p, analysis) {
      const f = (value: number) => formatNumber(value);
      return `<h3>Think before you compute</h3>
        <ul>
          <li><b>One time scale.</b> τ = ${f(analysis.tau)} s: the run shows its decades on the log-t plot.</li>
          <li><b>Closed forms.</b> Maxwell relaxes as σ₀ e<sup>−t/τ</sup> (σ(τ)/σ₀ = e<sup>−1</sup> = 0.368); Kelvin–Voigt
            creeps as (σ₀/E₁)(1 − e<sup>−t/τ</sup>); the SLS relaxes to E₁ + E₂ e<sup>−t/τ</sup>. Each is dashed beside the run.</li>
          <li><b>At ω = ${f(p.omega)} rad/s.</b> E′ = ${f(analysis.E_storage)} Pa, E″ = ${f(analysis.E_loss)} Pa,
            tan δ = ${f(analysis.tan_delta)}: the loop's area is π E″ ε₀², the energy lost a cycle.</li>
        </ul>`;
    },
    describe({ observables, params }) {
      return `A ${params.solid} solid under ${params.test}: stress ${formatNumber(observables[SIGMA]!)} Pa, strain ${formatNumber(observables[EPS]!)}.`;
    },
  };
};
