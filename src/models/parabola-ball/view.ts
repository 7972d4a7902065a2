import { formatNumber } from '../../ui/dom';
import type { ViewFactory } from '../../ui/modelView';
import { fillCircle, strokeCurve, strokeTrail } from '../../ui/stage';
import { canvasFont, translucent, canvasLine } from '../../ui/theme';
import { type BallAnalysis, type BallParams, ballState, ceilingHeight, naiveColumns } from './model';

const TRAIL = 90;

export const createView: ViewFactory<BallParams, BallAnalysis> = ({ theme }) => ({
  world(p) {
    const { a } = p;
    // The ball never rises above E/g; show that height and the floor up to it.
    const top = Math.min(8, ceilingHeight(p) ?? p.y0 + 2) * 1.08 + 0.1;
    const half = Math.min(8, Math.max(Math.abs(p.x0) + 0.3, Math.sqrt(top / a)));
    return { xMin: -half, xMax: half, yMin: -0.15 * top, yMax: top };
  },
  draw({ stage, t, state, companion, params, history }) {
    const { a } = params;
    const context = stage.begin(theme.background);
    const left = -20;
    const right = 20;
    // Floor: shade below y = a x².
    context.beginPath();
    context.moveTo(stage.screenX(left), stage.height);
    for (let i = 0; i <= 400; i++) {
      const x = left + ((right - left) * i) / 400;
      context.lineTo(stage.screenX(x), stage.screenY(a * x * x));
    }
    context.lineTo(stage.screenX(right), stage.height);
    context.closePath();
    context.fillStyle = theme.fill;
    context.fill();
    context.strokeStyle = theme.dark;
    context.lineWidth = canvasLine(theme, 3);
    strokeCurve(stage, (x) => a * x * x, left, right, 400);

    // Trail of the located ball.
    const xi = history.index('x');
    const yi = history.index('y');
    context.strokeStyle = translucent(theme.accent, 0.35);
    context.lineWidth = canvasLine(theme, 2);
    strokeTrail(stage, history, t, TRAIL, (row, point) => {
      point.x = history.at(row, xi);
      point.y = history.at(row, yi);
    });

    if (companion) {
      context.beginPath();
      context.arc(
        stage.screenX(companion[naiveColumns.naive_x]!),
        stage.screenY(companion[naiveColumns.naive_y]!),
        10,
        0,
        2 * Math.PI,
      );
      context.strokeStyle = theme.contrast;
      context.lineWidth = canvasLine(theme, 3);
      context.stroke();
    }
    fillCircle(stage, state[ballState.x]!, state[ballState.y]!, 10, theme.accent, {
      colour: theme.accentDeep,
      width: canvasLine(theme, 2),
    });

    context.font = canvasFont(theme, 600, 17);
    context.textBaseline = 'middle';
    context.fillStyle = theme.accent;
    context.beginPath();
    context.arc(22, 22, 8, 0, 2 * Math.PI);
    context.fill();
    context.fillStyle = theme.ink;
    context.fillText('impacts located on the dense output', 38, 22);
    context.beginPath();
    context.arc(22, 50, 8, 0, 2 * Math.PI);
    context.strokeStyle = theme.contrast;
    context.lineWidth = canvasLine(theme, 3);
    context.stroke();
    context.fillText('naive: step, detect penetration, reflect', 38, 50);
  },
  describe({ state }) {
    const speed = Math.hypot(state[ballState.vx]!, state[ballState.vy]!);
    return `The ball is at x = ${formatNumber(state[ballState.x]!, 3)} m, y = ${formatNumber(state[ballState.y]!, 3)} m, moving at ${formatNumber(speed, 3)} m/s`;
  },
  plots: [
    {
      kind: 'series',
      id: 'energy',
      title: 'Energy per unit mass',
      columns: ['E', 'naive_E'],
      labels: ['E, located impacts', 'E, naive method'],
      yLabel: 'E (J/kg)',
      window: 30,
    },
    {
      kind: 'series',
      id: 'second-integral',
      title: 'Second integral K',
      columns: ['K', 'naive_K'],
      labels: ['K, located impacts', 'K, naive method'],
      yLabel: 'K (m³/s²)',
      window: 30,
    },
    { kind: 'drift', id: 'drift', title: 'Invariant drift (located)', columns: ['E', 'K'] },
    { kind: 'series', id: 'position', title: 'Height and position', columns: ['y', 'x'], yLabel: 'm', window: 15 },
  ],
  equations: [
    String.raw`\ddot x = 0,\qquad \ddot y = -g \qquad \text{(flight, above } y = a x^2\text{)}`,
    String.raw`y(t_*) - a\,x(t_*)^2 = 0:\quad \mathbf v \leftarrow \mathbf v - (1+e)\,(\mathbf v\cdot\mathbf n)\,\mathbf n,\qquad \mathbf n = \frac{(-2a x,\ 1)}{\sqrt{1 + 4a^2x^2}}`,
    String.raw`E = \tfrac12\left(v_x^2 + v_y^2\right) + g y,\qquad K = v_x L + \tfrac12 g x^2,\quad L = x v_y - (y - f)\,v_x,\quad f = \frac{1}{4a}`,
  ],
  notes(p, analysis) {
    const focus = analysis.focusHeight.toPrecision(3);
    return `<h3>Collision detection is the key</h3>
      <p>The blue ball's impacts are located: the solver finds the root of <i>y − a x²</i> on the
      step's continuous extension, to about 10<sup>−13</sup> s, and reflects the velocity there. The
      orange ring is the slides' naive method: a fixed step of 5 ms; wherever a step ends below the
      floor, the velocity is reflected there and the ball put back on the floor. Its flight is exact,
      so all its error comes from handling each collision up to a step late: watch its E and K jump
      at every bounce while the located ones hold.</p>
      <p>With <i>e</i> = 1 the gravitational billiard in a parabola is integrable: besides the energy
      <i>E</i>, the quantity <i>K</i> (built on the focus height <i>f</i> = ${focus} m) is conserved, and
      it only stays constant if every reflection happens at the true impact point.
      ${p.e < 1 ? '<br><b>Here e &lt; 1, so neither E nor K is conserved.</b>' : ''}</p>`;
  },
});
