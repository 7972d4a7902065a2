import { fromStraightDown } from '../../ui/stageDescription';
import { formatNumber } from '../../ui/dom';
import type { ViewFactory } from '../../ui/modelView';
import { fillCircle, strokeTrail } from '../../ui/stage';
import { canvasFont, translucent, canvasLine } from '../../ui/theme';
import { hertzForce, hertzStiffness } from '../../core/hertz';
import {
  type BouncingPendulumAnalysis,
  type BouncingPendulumParams,
  bouncingPendulumAnalysis,
  bouncingPendulumState,
} from './model';

/** Bob positions drawn as a trail: this many newest samples. */
const TRAIL = 45;
/** The bob is drawn at least this big (px). */
const MIN_RADIUS_PX = 6;
/** The deepest compression of the first impact is drawn as this share of R (when it is smaller). */
const SHOWN_SQUASH = 0.3;
/** A pointer this close to the bob (px) grabs it. */
const GRAB_PIXELS = 24;
/** Spacing of the wall's hatching (px). */
const HATCH = 12;

/** How much the drawing magnifies the overlap with the wall: Hertz's deepest compression shown as SHOWN_SQUASH of R. */
export function overlapMagnification(p: BouncingPendulumParams): number {
  const deepest = bouncingPendulumAnalysis(p).max_deformation;
  return deepest !== undefined && deepest > 0 ? Math.max(1, (SHOWN_SQUASH * p.R) / deepest) : 1;
}

export const createView: ViewFactory<BouncingPendulumParams, BouncingPendulumAnalysis> = ({ theme }) => {
  const trail = translucent(theme.accent, 0.3);
  let magnified: { params: BouncingPendulumParams; factor: number } | null = null;
  const magnificationOf = (p: BouncingPendulumParams) => {
    if (magnified?.params !== p) magnified = { params: p, factor: overlapMagnification(p) };
    return magnified.factor;
  };
  return {
    // The pivot at the origin with room for the bob all the way round, and the wall wherever it stands.
    world: (p) => {
      const reach = p.L + p.R;
      return {
        xMin: Math.min(-1.15 * reach, p.xw - 0.15 * reach),
        xMax: 1.15 * reach,
        yMin: -1.15 * reach,
        yMax: 0.45 * reach,
      };
    },
    draw({ stage, t, state, params, history }) {
      const { L, R, Estar, xw } = params;
      const context = stage.begin(theme.background);
      const theta = state[bouncingPendulumState.theta]!;
      const px = stage.screenX(0);
      const py = stage.screenY(0);
      const wallX = stage.screenX(xw);

      // The wall: the plane x = xw, solid to its left.
      context.fillStyle = theme.fill;
      context.fillRect(0, 0, wallX, stage.height);
      context.strokeStyle = theme.faint;
      context.lineWidth = canvasLine(theme, 1);
      context.beginPath();
      for (let y = -wallX; y < stage.height; y += HATCH) {
        context.moveTo(wallX, y);
        context.lineTo(wallX - HATCH * 2, y + HATCH * 2);
      }
      context.stroke();
      context.strokeStyle = theme.dark;
      context.lineWidth = canvasLine(theme, 3);
      context.beginPath();
      context.moveTo(wallX, 0);
      context.lineTo(wallX, stage.height);
      context.stroke();

      // The circle the bob keeps to.
      context.strokeStyle = theme.line;
      context.lineWidth = canvasLine(theme, 1.5);
      context.setLineDash([6, 6]);
      context.beginPath();
      context.arc(px, py, L * stage.pixelsPerUnit, 0, 2 * Math.PI);
      context.stroke();
      context.setLineDash([]);

      const thetaColumn = history.index('theta');
      context.strokeStyle = trail;
      context.lineWidth = canvasLine(theme, 3);
      strokeTrail(stage, history, t, TRAIL, (row, point) => {
        const angle = history.at(row, thetaColumn);
        point.x = L * Math.sin(angle);
        point.y = -L * Math.cos(angle);
      });

      // The bob: its centre where θ puts it, except that in contact the overlap with the wall is
      // drawn magnified (the circle cut by the wall, Hertz's picture of the contact).
      const bobY = -L * Math.cos(theta);
      const trueX = L * Math.sin(theta);
      const w = Math.max(0, R - (trueX - xw));
      const factor = magnificationOf(params);
      const shownOverlap = Math.min(0.6 * R, factor * w);
      const bobX = w > 0 ? xw + R - shownOverlap : trueX;
      context.strokeStyle = theme.dark;
      context.lineCap = 'round';
      context.lineWidth = canvasLine(theme, 4);
      context.beginPath();
      context.moveTo(px, py);
      context.lineTo(stage.screenX(bobX), stage.screenY(bobY));
      context.stroke();
      fillCircle(stage, 0, 0, 6, theme.dark);
      const radius = Math.max(MIN_RADIUS_PX, R * stage.pixelsPerUnit);
      context.save();
      context.beginPath();
      context.rect(wallX, 0, stage.width - wallX, stage.height);
      context.clip();
      fillCircle(stage, bobX, bobY, radius, theme.accent, { colour: theme.accentDeep, width: canvasLine(theme, 2) });
      context.restore();
      if (w > 0) {
        const cut = shownOverlap * stage.pixelsPerUnit;
        const half = Math.sqrt(Math.max(0, radius * radius - (radius - cut) ** 2));
        context.strokeStyle = theme.contrast;
        context.lineWidth = canvasLine(theme, 4);
        context.beginPath();
        context.moveTo(wallX, stage.screenY(bobY) - half);
        context.lineTo(wallX, stage.screenY(bobY) + half);
        context.stroke();
      }

      context.font = canvasFont(theme, 600, 15);
      context.textAlign = 'right';
      context.textBaseline = 'top';
      context.fillStyle = theme.ink;
      const right = stage.width - 12;
      context.fillText(
        w > 0
          ? `in contact: w = ${formatNumber(w, 3)} m, P = ${formatNumber(hertzForce(hertzStiffness(Estar, R), w), 3)} N`
          : `gap to the wall ${formatNumber(trueX - xw - R, 3)} m`,
        right,
        10,
      );
      context.font = canvasFont(theme, 400, 13);
      context.fillStyle = theme.muted;
      context.fillText(factor > 1 ? `overlap drawn ×${formatNumber(factor, 2)}` : 'overlap drawn to scale', right, 32);
      if (params.A > 0) {
        const on = t >= params.t_ext;
        context.fillText(
          on
            ? `drive A cos(Ωt) = ${(params.A * Math.cos(params.Omega * t)).toFixed(2)} rad/s²`
            : `drive starts at t = ${params.t_ext} s`,
          right,
          52,
        );
      }
    },
    handles({ state, params }) {
      const theta = state[bouncingPendulumState.theta]!;
      return [{ label: 'the bob', x: params.L * Math.sin(theta), y: -params.L * Math.cos(theta) }];
    },
    grab({ x, y, unitsPerPixel, state, params }) {
      const theta = state[bouncingPendulumState.theta]!;
      const reach = Math.max(params.R, GRAB_PIXELS * unitsPerPixel);
      if (Math.hypot(x - params.L * Math.sin(theta), y + params.L * Math.cos(theta)) > reach) return null;
      // The bob follows the pointer round the pivot and is let go from rest there; the page keeps
      // the last angle outside the wall, which checkParams refuses to cross.
      return { move: (px, py) => ({ theta0: Math.atan2(px, -py), omega0: 0 }) };
    },
    describe({ state, observable }) {
      const contact = observable('w') > 0 ? ', pressed into the wall' : '';
      return `The bob is ${fromStraightDown(state[bouncingPendulumState.theta]!)}${contact}, turning at ${formatNumber(state[bouncingPendulumState.omega]!, 3)} rad/s`;
    },
    plots: [
      {
        kind: 'series',
        id: 'angle',
        title: 'Angle θ(t)',
        columns: ['theta'],
        labels: ['θ'],
        yLabel: 'θ (rad)',
        window: 20,
      },
      {
        kind: 'series',
        id: 'rate',
        title: 'Angular velocity ω(t)',
        columns: ['omega'],
        labels: ['ω'],
        yLabel: 'ω (rad/s)',
        window: 20,
      },
      {
        kind: 'path',
        id: 'phase',
        title: 'Phase path (θ, ω)',
        x: 'theta',
        y: 'omega',
        xLabel: 'θ (rad)',
        yLabel: 'ω (rad/s)',
        points: 3000,
      },
      {
        kind: 'events',
        id: 'impacts',
        title: 'Normal speed at each contact',
        event: 'contact',
        x: 't',
        y: 'v',
        xLabel: 't (s)',
        yLabel: 'normal velocity (m/s)',
      },
      {
        // 3 s at the 5 ms samples is 600 rows, which the plot draws without thinning: every
        // sample in a collapse shows (a thinned plot could step over the few milliseconds of it).
        kind: 'series',
        id: 'step-size',
        title: 'Solver step size h(t)',
        columns: ['h_step'],
        labels: ['h'],
        yLabel: 'h (s)',
        logY: true,
        window: 3,
      },
      { kind: 'drift', id: 'drift', title: 'Energy drift', columns: ['E'] },
    ],
    equations: [
      String.raw`\ddot\theta = -\frac{g}{L}\sin\theta - \alpha\dot\theta + A\cos(\Omega t)\,[t \ge t_{\mathrm{ext}}] + \frac{P\cos\theta}{m L}`,
      String.raw`w = \max\bigl(0,\ R - (L\sin\theta - x_w)\bigr),\qquad P = \tfrac43 E^*\sqrt R\; w^{3/2}`,
      String.raw`E = \tfrac12 m L^2\omega^2 + m g L\,(1 - \cos\theta) + \tfrac{8}{15}E^*\sqrt R\; w^{5/2}`,
    ],
    notes(p, analysis) {
      const f = (value: number) => formatNumber(value, 4);
      const impact =
        analysis.max_deformation !== undefined && analysis.contact_time !== undefined
          ? `<li><b>First impact.</b> The free swing reaches the wall at ${f(analysis.wall_speed)} m/s. Taken as a free mass m at that speed, Hertz's theory
          gives a compression of ${f(analysis.max_deformation)} m (${Math.round((100 * analysis.max_deformation) / p.R)} % of R) lasting about ${f(analysis.contact_time)} s,
          against a swing period of about ${f((2 * Math.PI) / analysis.omega_n)} s.${analysis.max_deformation > 0.1 * p.R ? ' That is not small against R, where Hertz’s law holds: read it as the model’s contact.' : ''}</li>`
          : `<li><b>No impact.</b> The free swing from these initial values does not reach the wall${p.A > 0 ? '; the drive may still push it there' : ''}.</li>`;
      return `<p>The bob (radius R) swings on a rod of length L from a pivot at the origin; the wall is the plane
      x = x<sub>w</sub>, with the bob on its right. The wall's force is horizontal, so its torque about the pivot is
      P·L·cos θ: the reader leaves out the cos θ, and its overlap w = L sin θ − R has the wrong sign.
      Drag the bob to release it from another angle.</p>
      <h3>Think before you compute</h3>
      <ul>
        ${impact}
        <li><b>The step size.</b> Contact and release are located events: the step shrinks to the contact and grows again in the free swing.</li>
        <li><b>Energy.</b> ${p.alpha === 0 && p.A === 0 ? 'Without damping or drive E, with the wall’s elastic energy, is conserved through every impact: its drift measures the solver.' : 'Damping or the drive change E, so its drift is physics here, not error.'}</li>
      </ul>`;
    },
  };
};
