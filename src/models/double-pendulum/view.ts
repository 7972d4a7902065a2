import { fromStraightDown } from '../../ui/stageDescription';
import { formatNumber } from '../../ui/dom';
import type { ViewFactory } from '../../ui/modelView';
import type { SampleHistory } from '../../ui/sampleHistory';
import { type Stage, strokeTrail } from '../../ui/stage';
import { fillCircle } from '../../ui/stage';
import { canvasFont, translucent, canvasLine } from '../../ui/theme';
import { wrapAngle } from '../../core/angles';
import {
  type DoublePendulumAnalysis,
  type DoublePendulumParams,
  type LyapunovFit,
  TWIN,
  doublePendulumState,
  lyapunovFit,
} from './model';

/** Positions of the lower bob drawn as a trail: this many newest samples. */
const TRAIL = 90;
/** How near a bob's centre (CSS pixels) a pointer or a finger picks it up. */
const GRAB_PIXELS = 24;
/** The twin is drawn over the pendulum at this opacity, so that where they agree both show. */
const TWIN_ALPHA = 0.55;
const TWIN_SIZE = 0.7;

const { theta1: THETA1, theta2: THETA2 } = doublePendulumState;

/** The two bobs' positions for angles θ₁, θ₂ (pivot at the origin, y up). */
function bobs(p: DoublePendulumParams, theta1: number, theta2: number) {
  const x1 = p.l1 * Math.sin(theta1);
  const y1 = -p.l1 * Math.cos(theta1);
  return { x1, y1, x2: x1 + p.l2 * Math.sin(theta2), y2: y1 - p.l2 * Math.cos(theta2) };
}

/** A bob's radius on screen (CSS pixels): the area grows with the mass, within what stays legible. */
function bobRadius(stage: Stage, mass: number, reach: number): number {
  const base = Math.max(9, Math.min(20, reach * stage.pixelsPerUnit * 0.06));
  return base * Math.max(0.7, Math.min(1.8, Math.sqrt(mass)));
}

export const createView: ViewFactory<DoublePendulumParams, DoublePendulumAnalysis> = ({ theme }) => {
  const pendulumColour = theme.accent;
  const twinColour = theme.contrast;

  // The sep plot's fit is the analysis' own run: made once per parameter record, not per redraw.
  let fitted: { params: DoublePendulumParams; layout: Record<string, unknown> } | null = null;
  const sepLayout = (p: DoublePendulumParams) => {
    if (fitted?.params !== p) fitted = { params: p, layout: fitLayout(lyapunovFit(p)) };
    return fitted.layout;
  };

  /** The fitting window, the fitted line and the saturation level over the sep plot, and λ in its title. */
  function fitLayout(fit: LyapunovFit): Record<string, unknown> {
    if (fit.lyapunov === undefined || fit.t_start === undefined || fit.t_end === undefined) return {};
    const line = (t: number) => Math.exp(fit.intercept! + fit.lyapunov! * t);
    const exponential = fit.growth === 'exponential';
    const fitColour = exponential ? theme.good : theme.muted;
    // The fitting window, shaded behind the curve.
    const band = {
      type: 'rect',
      xref: 'x',
      yref: 'paper',
      x0: fit.t_start,
      x1: fit.t_end,
      y0: 0,
      y1: 1,
      fillcolor: translucent(fitColour, 0.12),
      line: { width: 0 },
      layer: 'below',
    };
    // The fitted exponential: a straight line on the log axis (shapes take data values).
    const fittedLine = {
      type: 'line',
      xref: 'x',
      yref: 'y',
      x0: fit.t_start,
      x1: fit.t_end,
      y0: line(fit.t_start),
      y1: line(fit.t_end),
      line: { color: fitColour, width: 3, dash: 'dash' },
    };
    // Where the fit stops: 1 % of the motion's size.
    const saturationLine = {
      type: 'line',
      xref: 'paper',
      yref: 'y',
      x0: 0,
      x1: 1,
      y0: fit.saturation,
      y1: fit.saturation,
      line: { color: theme.muted, width: 1.5, dash: 'dot' },
    };
    return {
      title: {
        text: exponential
          ? `Separation: fitted λ = ${formatNumber(fit.lyapunov, 3)} 1/s`
          : 'Separation: no exponential growth',
      },
      // Without exponential growth only the fitted line, nearly flat: a band over the whole
      // run and a saturation level far above the data would only squash it.
      shapes: exponential ? [band, fittedLine, saturationLine] : [fittedLine],
    };
  }

  /** The trail of one pendulum's lower bob, from the history's angle columns. */
  function trail(
    stage: Stage,
    history: SampleHistory,
    t: number,
    p: DoublePendulumParams,
    prefix: string,
    colour: string,
  ) {
    const c1 = history.index(`${prefix}theta1`);
    const c2 = history.index(`${prefix}theta2`);
    stage.context.strokeStyle = colour;
    stage.context.lineWidth = canvasLine(theme, 2.5);
    strokeTrail(stage, history, t, TRAIL, (row, point) => {
      const { x2, y2 } = bobs(p, history.at(row, c1), history.at(row, c2));
      point.x = x2;
      point.y = y2;
    });
  }

  /** Rods and bobs of one pendulum, `size` times the full width and radius. */
  function pendulum(
    stage: Stage,
    p: DoublePendulumParams,
    theta1: number,
    theta2: number,
    colours: { fill: string; edge: string },
    size: number,
  ) {
    const context = stage.context;
    const { fill, edge } = colours;
    const { x1, y1, x2, y2 } = bobs(p, theta1, theta2);
    const reach = p.l1 + p.l2;
    context.strokeStyle = edge;
    context.lineCap = 'round';
    context.lineWidth = canvasLine(theme, 4 * size);
    context.beginPath();
    context.moveTo(stage.screenX(0), stage.screenY(0));
    context.lineTo(stage.screenX(x1), stage.screenY(y1));
    context.lineTo(stage.screenX(x2), stage.screenY(y2));
    context.stroke();
    fillCircle(stage, x1, y1, size * bobRadius(stage, p.m1, reach), fill, {
      colour: edge,
      width: canvasLine(theme, 2),
    });
    fillCircle(stage, x2, y2, size * bobRadius(stage, p.m2, reach), fill, {
      colour: edge,
      width: canvasLine(theme, 2),
    });
  }

  return {
    // The pivot at the origin, room for both rods all the way round and a line of text above.
    world: (p) => {
      const reach = p.l1 + p.l2;
      return { xMin: -1.12 * reach, xMax: 1.12 * reach, yMin: -1.12 * reach, yMax: 1.3 * reach };
    },
    draw({ stage, t, state, observables, params, history }) {
      const context = stage.begin(theme.background);
      // The circle the upper bob keeps to and the farthest the lower one can go.
      context.strokeStyle = theme.line;
      context.lineWidth = canvasLine(theme, 1.5);
      context.setLineDash([6, 6]);
      context.beginPath();
      context.arc(stage.screenX(0), stage.screenY(0), params.l1 * stage.pixelsPerUnit, 0, 2 * Math.PI);
      context.stroke();
      context.setLineDash([]);

      // The lower bobs' trails, under the rods.
      trail(stage, history, t, params, '', translucent(pendulumColour, 0.35));
      trail(stage, history, t, params, 'twin_', translucent(twinColour, 0.35));
      pendulum(stage, params, state[THETA1]!, state[THETA2]!, { fill: pendulumColour, edge: theme.accentDeep }, 1);
      // The twin over it, translucent and a little slimmer, so that while they agree the pendulum's outline shows.
      context.globalAlpha = TWIN_ALPHA;
      const twin = { fill: twinColour, edge: twinColour };
      pendulum(stage, params, state[TWIN + THETA1]!, state[TWIN + THETA2]!, twin, TWIN_SIZE);
      context.globalAlpha = 1;
      fillCircle(stage, 0, 0, 6, theme.dark);

      context.font = canvasFont(theme, 600, 16);
      context.textBaseline = 'top';
      context.textAlign = 'left';
      context.fillStyle = pendulumColour;
      context.fillText('pendulum', 12, 10);
      context.fillStyle = twinColour;
      context.fillText(`twin, δ = ${formatNumber(params.delta, 2)} rad away`, 12, 32);
      context.textAlign = 'right';
      context.fillStyle = theme.ink;
      // observables: E, twin_E, sep.
      context.fillText(`sep = ${observables[2]!.toExponential(2)}`, stage.width - 12, 10);
    },
    handles({ state, params }) {
      const { x1, y1, x2, y2 } = bobs(params, state[THETA1]!, state[THETA2]!);
      return [
        { label: 'the upper bob', x: x1, y: y1 },
        { label: 'the lower bob', x: x2, y: y2 },
      ];
    },
    grab({ x, y, unitsPerPixel, state, params }) {
      const theta1 = state[THETA1]!;
      const theta2 = state[THETA2]!;
      const { x1, y1, x2, y2 } = bobs(params, theta1, theta2);
      const reach = GRAB_PIXELS * unitsPerPixel;
      const lower = Math.hypot(x - x2, y - y2);
      const upper = Math.hypot(x - x1, y - y1);
      if (Math.min(lower, upper) > reach) return null;
      // Each bob follows the pointer round its own pivot; the other rod keeps its angle, and the
      // pendulum (with its twin δ away) is let go from rest there.
      const rest = { omega1: 0, omega2: 0 };
      if (lower <= upper)
        return {
          move: (px, py) => ({
            theta1: wrapAngle(theta1),
            theta2: Math.atan2(px - x1, -(py - y1)),
            ...rest,
          }),
        };
      return {
        move: (px, py) => ({ theta1: Math.atan2(px, -py), theta2: wrapAngle(theta2), ...rest }),
      };
    },
    describe({ state }) {
      return `The upper rod is ${fromStraightDown(state[THETA1]!)}, the lower rod ${fromStraightDown(state[THETA2]!)}`;
    },
    plots: [
      {
        kind: 'series',
        id: 'angles',
        title: 'Angles θ₁(t), θ₂(t)',
        columns: ['theta1', 'theta2'],
        labels: ['θ₁', 'θ₂'],
        yLabel: 'angle (rad)',
        window: 30,
      },
      {
        kind: 'series',
        id: 'twins',
        title: 'θ₂(t)',
        columns: ['theta2', 'twin_theta2'],
        labels: ['pendulum', 'twin'],
        yLabel: 'θ₂ (rad)',
        window: 30,
      },
      {
        kind: 'series',
        id: 'sep',
        title: 'Separation of the twins',
        columns: ['sep'],
        labels: ['sep'],
        yLabel: 'sep',
        logY: true,
        layout: sepLayout,
      },
      { kind: 'drift', id: 'drift', title: 'Energy drift', columns: ['E', 'twin_E'], labels: ['E', 'E of the twin'] },
      {
        kind: 'path',
        id: 'phase',
        title: 'Phase path of the lower rod (θ₂, ω₂)',
        x: 'theta2',
        y: 'omega2',
        xLabel: 'θ₂ wrapped to (−π, π] (rad)',
        yLabel: 'ω₂ (rad/s)',
        points: 3000,
        angleX: true,
      },
    ],
    equations: [
      String.raw`(m_1 + m_2)\,l_1\ddot\theta_1 + m_2 l_2\,\ddot\theta_2\cos(\theta_1 - \theta_2) + m_2 l_2\,\dot\theta_2^2\sin(\theta_1 - \theta_2) + (m_1 + m_2)\,g\sin\theta_1 = 0`,
      String.raw`m_2 l_2\,\ddot\theta_2 + m_2 l_1\,\ddot\theta_1\cos(\theta_1 - \theta_2) - m_2 l_1\,\dot\theta_1^2\sin(\theta_1 - \theta_2) + m_2\,g\sin\theta_2 = 0`,
      String.raw`E = \tfrac12(m_1 + m_2)\,l_1^2\omega_1^2 + \tfrac12 m_2 l_2^2\omega_2^2 + m_2 l_1 l_2\,\omega_1\omega_2\cos(\theta_1 - \theta_2) + (m_1 + m_2)\,g\,l_1(1 - \cos\theta_1) + m_2\,g\,l_2(1 - \cos\theta_2)`,
      String.raw`\mathrm{sep}(t) = \left\lVert (\theta_1, \theta_2, \omega_1, \omega_2)_{\text{twin}} - (\theta_1, \theta_2, \omega_1, \omega_2) \right\rVert_2 \approx \delta\, e^{\lambda t}`,
      String.raw`\omega^2 = \frac{g}{l}\left(2 \mp \sqrt2\right)\quad\text{(small swings, } m_1 = m_2,\ l_1 = l_2\text{)}`,
    ],
    notes(p, analysis) {
      const f = (value: number) => formatNumber(value, 4);
      const fit =
        analysis.growth === 'exponential'
          ? `<li><b>Lyapunov exponent.</b> A least-squares line through ln(sep) from t = ${f(analysis.t_start!)} s to
            ${f(analysis.t_end!)} s (the shaded window on the log plot) has the slope λ = ${f(analysis.lyapunov!)} 1/s:
            the twins' distance grows by a factor e every ${f(1 / analysis.lyapunov!)} s, tenfold every
            ${f(Math.LN10 / analysis.lyapunov!)} s. ${analysis.note} Halving δ buys only ${f(Math.LN2 / analysis.lyapunov!)} s
            more of agreement: that is why a chaotic motion cannot be predicted far ahead, however good the solver.</li>`
          : `<li><b>Lyapunov exponent.</b> ${analysis.note}${analysis.lyapunov !== undefined ? ` The fitted slope is ${f(analysis.lyapunov)} 1/s.` : ''}</li>`;
      return `<p>θ₁ and θ₂ are measured from the downward vertical; the upper rod hangs from the fixed pivot, the
      lower from the upper bob. The translucent twin starts δ further in θ₂ and is integrated in the same system,
      with the same steps, so that their distance sep is computed accurately even at 1e-9. Drag either bob to
      start from another position.</p>
      <h3>Think before you compute</h3>
      <ul>
        <li><b>Small swings.</b> Linearised, the two normal modes have ω = ${f(analysis.omega_slow)} rad/s
          (in phase) and ${f(analysis.omega_fast)} rad/s (in opposition)${p.m1 === p.m2 && p.l1 === p.l2 ? `: for equal masses and rods ω² = (g/l)(2 ∓ √2)` : ''}.
          Try the “normal mode” presets: each one swings as a pure sine.</li>
        <li><b>Energy.</b> E₀ = ${f(analysis.E0)} J (zero hanging at rest). Nothing dissipates, so E is constant and
          its drift measures the solver.</li>
        ${fit}
      </ul>`;
    },
  };
};
