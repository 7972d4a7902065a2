import type { ViewFactory } from '../../ui/modelView';
import { fillCircle, strokeCurve } from '../../ui/stage';
import { canvasFont, canvasLine } from '../../ui/theme';
import { type PulleyAnalysis, type PulleyParams, pulleyReach, pulleyState } from './model';

export const createView: ViewFactory<PulleyParams, PulleyAnalysis> = ({ theme }) => ({
  world(p) {
    // However they move, the pulleys stay within the reach their energy allows.
    const half = Math.min(4, Math.max(Math.sqrt(0.3), pulleyReach(p)) * 1.1 + 0.25);
    const top = (half * half + 1) * 1.05;
    return { xMin: -half, xMax: half, yMin: -top, yMax: top };
  },
  draw({ stage, state }) {
    const context = stage.begin(theme.background);
    const x1 = state[pulleyState.x1]!;
    const x2 = state[pulleyState.x2]!;
    const y1 = x1 * x1 + 1;
    const y2 = -x2 * x2 - 1;
    context.lineCap = 'round';
    context.lineWidth = canvasLine(theme, 5);
    context.strokeStyle = theme.dark;
    strokeCurve(stage, (x) => x * x + 1, -5, 5);
    context.strokeStyle = theme.secondary;
    strokeCurve(stage, (x) => -x * x - 1, -5, 5);
    context.strokeStyle = theme.danger;
    context.lineWidth = canvasLine(theme, 3.5);
    context.beginPath();
    context.moveTo(stage.screenX(x1), stage.screenY(y1));
    context.lineTo(stage.screenX(x2), stage.screenY(y2));
    context.stroke();
    fillCircle(stage, x1, y1, 12, theme.line, { colour: theme.strong, width: canvasLine(theme, 2) });
    fillCircle(stage, x2, y2, 12, theme.line, { colour: theme.strong, width: canvasLine(theme, 2) });
    context.font = canvasFont(theme, 600, 17);
    context.fillStyle = theme.ink;
    context.textBaseline = 'top';
    context.fillText('cable  y = x² + 1', 12, 10);
    context.fillStyle = theme.secondaryDeep;
    context.textBaseline = 'bottom';
    context.fillText('handle  y = −x² − 1', 12, stage.height - 10);
  },
  plots: [
    {
      kind: 'events',
      id: 'poincare',
      title: 'Poincaré map (v₂ = 0, upward)',
      event: 'poincare',
      x: 'x1',
      y: 'v1',
      xLabel: 'x₁',
      yLabel: 'v₁',
    },
    { kind: 'path', id: 'path', title: 'Path (x₁, x₂)', x: 'x1', y: 'x2', xLabel: 'x₁', yLabel: 'x₂', points: 2000 },
    {
      kind: 'series',
      id: 'positions',
      title: 'Positions',
      columns: ['x1', 'x2'],
      labels: ['x₁', 'x₂'],
      yLabel: 'x (units of c)',
      window: 40,
    },
    { kind: 'drift', id: 'drift', title: 'Energy drift', columns: ['H'] },
  ],
  equations: [
    String.raw`\dot x_1 = v_1,\qquad \dot x_2 = v_2`,
    String.raw`\left(1 + 4x_1^2\right)\dot v_1 = -4x_1v_1^2 - \omega^2\left[x_1 - x_2 + 2x_1\left(x_1^2 + x_2^2 + 2\right)\right]`,
    String.raw`\left(1 + 4x_2^2\right)\dot v_2 = -4x_2v_2^2 - \omega^2\left[x_2 - x_1 + 2x_2\left(x_1^2 + x_2^2 + 2\right)\right]`,
    String.raw`H = \tfrac12\left[\left(1+4x_1^2\right)v_1^2 + \left(1+4x_2^2\right)v_2^2\right] + \tfrac12\omega^2\left[(x_1 - x_2)^2 + \left(x_1^2 + x_2^2 + 2\right)^2\right]`,
  ],
  notes(p, analysis) {
    const { omega } = p;
    const frequencies = analysis.linearFrequencies;
    const f = (value: number) => value.toPrecision(4);
    return `<h3>Think before you compute</h3>
      <ul>
        <li><b>Dimensional analysis.</b> k and m appear only as ω = √(k/m) = ${f(omega)} rad/s: the one time scale.
          Lengths are in units of c, so c drops out.</li>
        <li><b>Linear analysis.</b> For small x: v̇₁ = −ω²(5x₁ − x₂), v̇₂ = −ω²(5x₂ − x₁). Two modes:
          symmetric (x₁ = x₂) at 2ω = ${f(frequencies.symmetric)} rad/s and antisymmetric (x₁ = −x₂)
          at √6 ω = ${f(frequencies.antisymmetric)} rad/s. Try the “linear” presets.</li>
        <li><b>Symmetry.</b> Start with (x₁, v₁) = (x₂, v₂) or = −(x₂, v₂) and the motion keeps that
          symmetry at any amplitude: it stays on a line of the path plot.</li>
        <li><b>Conservation.</b> No friction: H is constant. Its drift, plotted above, measures the solver.</li>
      </ul>
      <p>The Poincaré map marks (x₁, v₁) each time v₂ crosses zero upward: closed curves for
      regular motion, a scattered cloud for chaos (the “complex” preset).</p>`;
  },
});
