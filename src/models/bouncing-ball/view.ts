import { formatNumber } from '../../ui/dom';
import type { ViewFactory } from '../../ui/modelView';
import type { Stage } from '../../ui/stage';
import { type Theme, canvasFont, canvasLine } from '../../ui/theme';
import { hertzForce, hertzStiffness } from '../../core/hertz';
import { type BouncingBallAnalysis, type BouncingBallParams, bouncingBallAnalysis, bouncingBallState } from './model';

/** The ball is drawn at least this big (px), however small R is against the height it falls. */
const MIN_RADIUS_PX = 14;
/** A pointer this close to the ball (px) grabs it. */
const GRAB_PIXELS = 24;
/** The deepest compression of the first impact is drawn as this share of the drawn radius. */
const SHOWN_SQUASH = 0.35;

/** How much the drawing magnifies the deformation: Hertz's deepest compression shown as SHOWN_SQUASH of the radius. */
export function squashMagnification(p: BouncingBallParams): number {
  const deepest = bouncingBallAnalysis(p).max_deformation;
  return deepest !== undefined && deepest > 0 ? Math.max(1, (SHOWN_SQUASH * p.R) / deepest) : 1;
}

/**
 * Where the ball is drawn (world units): its centre's height and its radius, at least
 * MIN_RADIUS_PX; in flight its lowest point is at its true height z − R, in contact it is cut by
 * the floor by the magnified overlap `squash`.
 */
function drawnBall(p: BouncingBallParams, z: number, factor: number, pixelsPerUnit: number) {
  const radius = Math.max(MIN_RADIUS_PX / pixelsPerUnit, p.R);
  const w = Math.max(0, p.R - z);
  const squash = Math.min(0.6, (factor * w) / p.R) * radius;
  return { centre: (w > 0 ? -squash : z - p.R) + radius, radius, squash };
}

/** The highest the ball gets: z0 + v0²/(2g) with gravity; without it, what the start shows. */
function ceiling(p: BouncingBallParams): number {
  return p.g > 0 ? p.z0 + (p.v0 * p.v0) / (2 * p.g) : Math.max(p.z0, 1);
}

/**
 * A "nice" tick spacing (1, 2 or 5 times a power of ten) giving about `count` ticks over `span`.
 */
function tickStep(span: number, count: number): number {
  const raw = span / count;
  const power = 10 ** Math.floor(Math.log10(raw));
  const scaled = raw / power;
  return (scaled < 1.5 ? 1 : scaled < 3.5 ? 2 : scaled < 7.5 ? 5 : 10) * power;
}

/** A height ruler along the left edge, in metres. */
function drawRuler(stage: Stage, theme: Theme, top: number): void {
  const context = stage.context;
  const step = tickStep(top, 5);
  const x = 64;
  context.strokeStyle = theme.faint;
  context.fillStyle = theme.muted;
  context.lineWidth = canvasLine(theme, 1);
  context.font = canvasFont(theme, 400, 13);
  context.textAlign = 'right';
  context.textBaseline = 'middle';
  context.beginPath();
  context.moveTo(x, stage.screenY(0));
  context.lineTo(x, stage.screenY(top));
  for (let z = 0; z <= top + 1e-9 * top; z += step) {
    context.moveTo(x - 5, stage.screenY(z));
    context.lineTo(x, stage.screenY(z));
    context.fillText(`${formatNumber(z, 3)} m`, x - 8, stage.screenY(z));
  }
  context.stroke();
}

export const createView: ViewFactory<BouncingBallParams, BouncingBallAnalysis> = ({ theme }) => {
  // The magnification depends on the parameters only; the drawing asks every frame.
  let magnified: { params: BouncingBallParams; factor: number } | null = null;
  const magnificationOf = (p: BouncingBallParams) => {
    if (magnified?.params !== p) magnified = { params: p, factor: squashMagnification(p) };
    return magnified.factor;
  };
  return {
    world(p) {
      // Room above the highest point for the readouts in the top-left corner.
      const top = Math.min(8, ceiling(p)) * 1.35 + 2 * p.R;
      return { xMin: -0.5 * top, xMax: 0.5 * top, yMin: -0.1 * top, yMax: top };
    },
    draw({ stage, state, params }) {
      const { R, Estar } = params;
      const context = stage.begin(theme.background);
      const floorY = stage.screenY(0);
      const z = state[bouncingBallState.z]!;
      const w = Math.max(0, R - z);

      // The floor: a hatched block below y = 0.
      context.fillStyle = theme.fill;
      context.fillRect(0, floorY, stage.width, stage.height - floorY);
      context.strokeStyle = theme.dark;
      context.lineWidth = canvasLine(theme, 3);
      context.beginPath();
      context.moveTo(0, floorY);
      context.lineTo(stage.width, floorY);
      context.stroke();

      const top = ceiling(params);
      drawRuler(stage, theme, Math.min(8, top));
      if (params.g > 0) {
        // The height the energy allows, E/(mg) in flight: without damping every bounce returns to it.
        context.setLineDash([6, 6]);
        context.strokeStyle = theme.line;
        context.lineWidth = canvasLine(theme, 1.5);
        context.beginPath();
        context.moveTo(stage.screenX(-0.4 * top), stage.screenY(top));
        context.lineTo(stage.screenX(0.4 * top), stage.screenY(top));
        context.stroke();
        context.setLineDash([]);
      }

      // The ball: its true height above the floor, drawn at least MIN_RADIUS_PX across, pressed
      // flat by the magnified overlap (the circle cut by the floor, Hertz's picture of the contact).
      const factor = magnificationOf(params);
      const drawn = drawnBall(params, z, factor, stage.pixelsPerUnit);
      const radius = drawn.radius * stage.pixelsPerUnit;
      const squash = drawn.squash * stage.pixelsPerUnit;
      const cx = stage.screenX(0);
      const cy = stage.screenY(drawn.centre);
      context.save();
      context.beginPath();
      context.rect(0, 0, stage.width, floorY);
      context.clip();
      context.beginPath();
      context.arc(cx, cy, radius, 0, 2 * Math.PI);
      context.fillStyle = theme.accent;
      context.fill();
      context.strokeStyle = theme.accentDeep;
      context.lineWidth = canvasLine(theme, 2);
      context.stroke();
      context.restore();
      if (w > 0) {
        // The contact patch: the chord the floor cuts from the drawn ball (Hertz's 2√(R w), magnified).
        const half = Math.sqrt(Math.max(0, radius * radius - (radius - squash) ** 2));
        context.strokeStyle = theme.contrast;
        context.lineWidth = canvasLine(theme, 4);
        context.beginPath();
        context.moveTo(cx - half, floorY);
        context.lineTo(cx + half, floorY);
        context.stroke();
      }

      context.font = canvasFont(theme, 600, 15);
      context.textAlign = 'left';
      context.textBaseline = 'top';
      context.fillStyle = theme.ink;
      context.fillText(
        w > 0
          ? `in contact: w = ${formatNumber(w, 3)} m, P = ${formatNumber(hertzForce(hertzStiffness(Estar, R), w), 3)} N`
          : `flight: ${formatNumber(z - R, 3)} m above the floor`,
        12,
        10,
      );
      context.font = canvasFont(theme, 400, 13);
      context.fillStyle = theme.muted;
      context.fillText(
        factor > 1 ? `deformation drawn ×${formatNumber(factor, 2)}` : 'deformation drawn to scale',
        12,
        32,
      );
    },
    handles({ unitsPerPixel, state, params }) {
      const drawn = drawnBall(params, state[bouncingBallState.z]!, magnificationOf(params), 1 / unitsPerPixel);
      return [{ label: 'the ball', x: 0, y: drawn.centre }];
    },
    grab({ x, y, unitsPerPixel, state, params }) {
      const drawn = drawnBall(params, state[bouncingBallState.z]!, magnificationOf(params), 1 / unitsPerPixel);
      const offset = y - drawn.centre;
      if (Math.hypot(x, offset) > Math.max(drawn.radius, GRAB_PIXELS * unitsPerPixel)) return null;
      // The ball follows the pointer up and down, and is let go from rest there: its centre is
      // drawn `radius` above its lowest point, which is z0 − R above the floor.
      return { move: (_px, py) => ({ z0: py - offset - drawn.radius + params.R, v0: 0 }) };
    },
    describe({ state, params, observable }) {
      const w = observable('w');
      const v = state[bouncingBallState.v]!;
      const where =
        w > 0
          ? `on the floor, compressed by ${formatNumber(w, 3)} m`
          : `${formatNumber(state[bouncingBallState.z]! - params.R, 3)} m above the floor`;
      return `The ball is ${where}, moving ${v > 0 ? 'up' : 'down'} at ${formatNumber(Math.abs(v), 3)} m/s`;
    },
    plots: [
      {
        kind: 'series',
        id: 'height',
        title: 'Height z(t)',
        columns: ['z'],
        labels: ['z'],
        yLabel: 'z (m)',
        window: 10,
      },
      {
        kind: 'series',
        id: 'velocity',
        title: 'Velocity v(t)',
        columns: ['v'],
        labels: ['v'],
        yLabel: 'v (m/s)',
        window: 10,
      },
      {
        kind: 'events',
        id: 'rebound',
        title: 'Rebound speed at each release',
        event: 'release',
        x: 't',
        y: 'v',
        xLabel: 't (s)',
        yLabel: 'v at release (m/s)',
      },
      {
        // 1.2 s at the 2 ms samples is 600 rows, which the plot draws without thinning: every
        // sample in a collapse shows (a thinned plot could step over the few milliseconds of it).
        kind: 'series',
        id: 'step-size',
        title: 'Solver step size h(t)',
        columns: ['h_step'],
        labels: ['h'],
        yLabel: 'h (s)',
        logY: true,
        window: 1.2,
      },
      { kind: 'drift', id: 'drift', title: 'Energy drift', columns: ['E'] },
    ],
    equations: [
      String.raw`m\ddot z = -m g + P(w)\,\bigl(1 + 1.5\,c\,(-\dot z)\bigr),\qquad w = \max(0,\ R - z)`,
      String.raw`P(w) = \tfrac43 E^*\sqrt R\; w^{3/2}`,
      String.raw`E = \tfrac12 m v^2 + m g z + \tfrac{8}{15} E^*\sqrt R\; w^{5/2}`,
      String.raw`\delta_{\max} = \left(\frac{15\, m v^2}{16\, E^*\sqrt R}\right)^{2/5},\qquad t_c = 2.9433\,\frac{\delta_{\max}}{v}`,
      String.raw`e \approx 1 - c\,v\quad\text{(Hunt–Crossley, small } c v\text{)}`,
    ],
    notes(p, analysis) {
      const f = (value: number) => formatNumber(value, 4);
      if (analysis.max_deformation === undefined || analysis.contact_time === undefined)
        return `<p>With these values the ball never reaches the floor: there is no contact to show.</p>`;
      const deepest = analysis.max_deformation;
      const ratio = deepest / p.R;
      return `<p>The floor is rigid; the ball is an elastic sphere of radius R. While it overlaps the floor by
      <i>w</i> it is pushed back by Hertz's force, which grows as <i>w</i><sup>3/2</sup>: a spring that
      stiffens as it is pressed. Contact and release are located events (z = R), so each step integrates
      either a free parabola or Hertz's spring, never across the onset of contact. Drag the ball to
      drop it from another height.</p>
      <h3>Think before you compute</h3>
      <ul>
        <li><b>First impact.</b> At v = ${f(analysis.impact_speed)} m/s Hertz's theory gives the deepest
        compression δ = ${f(deepest)} m and a contact time of ${f(analysis.contact_time)} s, with a peak force of
        ${f(analysis.peak_force!)} N. Gravity's share of the energy in the contact, 2gδ/v² = ${f(analysis.gravity_share!)},
        is the size of its correction to these figures.</li>
        <li><b>The step size.</b> The contact is ${f(analysis.contact_time)} s of a bounce lasting about
        ${p.g > 0 ? f((2 * analysis.impact_speed) / p.g) : '∞'} s: the adaptive step shrinks by orders of
        magnitude at each contact and grows again in flight (capped at 0.01 s to keep the plots honest).</li>
        <li><b>Energy.</b> ${p.damping === 0 ? 'Without damping E is conserved through every contact: its drift measures the solver, and every rebound leaves at the speed it arrived with.' : `Hunt–Crossley damping dissipates in each contact: for this impact e = ${f(analysis.restitution!)} (first order 1 − c v = ${f(analysis.restitution_linear!)}); slower impacts bounce back more elastically.`}</li>
        ${ratio > 0.1 ? `<li><b>Outside Hertz's theory.</b> δ is ${Math.round(100 * ratio)} % of R: the law assumes compressions small against the radius, so read these contacts as the model's, not a real ball's.</li>` : ''}
      </ul>`;
    },
  };
};
