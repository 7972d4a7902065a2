import { fromStraightDown } from '../../ui/stageDescription';
import { wrapAngle } from '../../core/angles';
import { formatNumber } from '../../ui/dom';
import type { ViewFactory } from '../../ui/modelView';
import { fillCircle, strokeTrail } from '../../ui/stage';
import { canvasFont, translucent, canvasLine } from '../../ui/theme';
import { type PendulumAnalysis, type PendulumParams, pendulumEnergy, pendulumState, separatrixRate } from './model';

/** Bob positions drawn as a trail: this many newest samples. */
const TRAIL = 45;
const degrees = (radians: number) => (radians * 180) / Math.PI;
/** Whole degrees with a true minus sign, and no "−0". */
function signedDegrees(radians: number): string {
  const whole = Math.round(degrees(radians));
  return `${whole < 0 ? '−' : ''}${Math.abs(whole)}°`;
}
/** How near the bob's centre (CSS pixels) a pointer or a finger picks it up. */
const GRAB_PIXELS = 24;
/** Points along each branch of the separatrix. */
const SEPARATRIX_POINTS = 120;

/** The separatrix over θ in [−π, π], both branches, as an SVG path in data coordinates (Plotly's path shape). */
function separatrixPath(p: PendulumParams): string {
  const branch = (sign: number) =>
    Array.from({ length: SEPARATRIX_POINTS + 1 }, (_, i) => {
      const theta = -Math.PI + (2 * Math.PI * i) / SEPARATRIX_POINTS;
      return `${i === 0 ? 'M' : 'L'}${theta},${sign * separatrixRate(p.g, p.L, theta)}`;
    }).join(' ');
  return `${branch(1)} ${branch(-1)}`;
}

/**
 * Whether the phase path is drawn with the separatrix: when the motion may come near it (a swing
 * above a fifth of its energy, or a drive). A small swing would shrink to a dot beside it.
 */
function nearSeparatrix(p: PendulumParams): boolean {
  return p.A > 0 || pendulumEnergy(p.g, p.L, p.theta0, p.omega0) >= 0.2 * 2 * p.g * p.L;
}

export const createView: ViewFactory<PendulumParams, PendulumAnalysis> = ({ theme }) => {
  const trail = translucent(theme.accent, 0.3);
  // Plots ask for their layout on every redraw; the separatrix changes only with the parameters.
  let separatrix: { params: PendulumParams; shape: Record<string, unknown> } | null = null;
  const separatrixShape = (p: PendulumParams) => {
    if (separatrix?.params !== p) {
      const line = { color: theme.muted, width: 1.5, dash: 'dash' };
      separatrix = { params: p, shape: { type: 'path', path: separatrixPath(p), line, layer: 'below' } };
    }
    return separatrix.shape;
  };
  return {
    // The pivot at the origin, room for the bob all the way round and, above it, for the drive's readout.
    world: (p) => ({ xMin: -1.3 * p.L, xMax: 1.3 * p.L, yMin: -1.3 * p.L, yMax: 1.55 * p.L }),
    draw({ stage, t, state, params, history }) {
      const { L, A, Omega } = params;
      const context = stage.begin(theme.background);
      const theta = state[pendulumState.theta]!;
      const px = stage.screenX(0);
      const py = stage.screenY(0);
      const bobX = L * Math.sin(theta);
      const bobY = -L * Math.cos(theta);
      const rodPixels = L * stage.pixelsPerUnit;

      // The circle the bob keeps to, and the vertical the angle is measured from.
      context.strokeStyle = theme.line;
      context.lineWidth = canvasLine(theme, 1.5);
      context.setLineDash([6, 6]);
      context.beginPath();
      context.arc(px, py, rodPixels, 0, 2 * Math.PI);
      context.moveTo(px, py);
      context.lineTo(px, py + rodPixels * 1.15);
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

      // The angle from the downward vertical, wrapped so that a rotating pendulum shows where it is.
      const shown = wrapAngle(theta);
      const arcRadius = Math.min(rodPixels * 0.35, 70);
      context.strokeStyle = theme.contrast;
      context.lineWidth = canvasLine(theme, 3);
      context.beginPath();
      // Canvas angles run clockwise from +x; straight down is π/2, and θ > 0 swings the bob to +x.
      context.arc(px, py, arcRadius, Math.PI / 2, Math.PI / 2 - shown, shown > 0);
      context.stroke();
      context.fillStyle = theme.contrast;
      context.font = canvasFont(theme, 600, 17);
      // The label sits across the vertical from the rod, where neither the arc nor the rod can cover it.
      context.textAlign = shown >= 0 ? 'right' : 'left';
      context.textBaseline = 'middle';
      context.fillText(`θ = ${signedDegrees(shown)}`, px + (shown >= 0 ? -10 : 10), py + 0.8 * arcRadius);

      context.strokeStyle = theme.dark;
      context.lineCap = 'round';
      context.lineWidth = canvasLine(theme, 4);
      context.beginPath();
      context.moveTo(px, py);
      context.lineTo(stage.screenX(bobX), stage.screenY(bobY));
      context.stroke();
      fillCircle(stage, 0, 0, 6, theme.dark);
      fillCircle(stage, bobX, bobY, Math.max(10, Math.min(22, rodPixels * 0.09)), theme.accent, {
        colour: theme.accentDeep,
        width: canvasLine(theme, 2),
      });

      if (A > 0) {
        context.textAlign = 'left';
        context.textBaseline = 'top';
        context.fillStyle = theme.ink;
        context.fillText(`drive A cos(Ωt) = ${(A * Math.cos(Omega * t)).toFixed(2)} rad/s²`, 12, 10);
      }
    },
    handles({ state, params }) {
      const theta = state[pendulumState.theta]!;
      return [{ label: 'the bob', x: params.L * Math.sin(theta), y: -params.L * Math.cos(theta) }];
    },
    grab({ x, y, unitsPerPixel, state, params }) {
      const theta = state[pendulumState.theta]!;
      const reach = GRAB_PIXELS * unitsPerPixel;
      if (Math.hypot(x - params.L * Math.sin(theta), y + params.L * Math.cos(theta)) > reach) return null;
      // The bob follows the pointer round the pivot, and is let go from rest there.
      return { move: (px, py) => ({ theta0: Math.atan2(px, -py), omega0: 0 }) };
    },
    describe({ state }) {
      return `The bob is ${fromStraightDown(state[pendulumState.theta]!)}, turning at ${formatNumber(state[pendulumState.omega]!, 3)} rad/s`;
    },
    plots: [
      {
        kind: 'series',
        id: 'angle',
        title: 'Angle θ(t)',
        columns: ['theta'],
        labels: ['θ'],
        yLabel: 'θ (rad)',
        window: 30,
      },
      {
        kind: 'series',
        id: 'rate',
        title: 'Angular velocity ω(t)',
        columns: ['omega'],
        labels: ['ω'],
        yLabel: 'ω (rad/s)',
        window: 30,
      },
      {
        kind: 'path',
        id: 'phase',
        title: 'Phase path (θ, ω)',
        x: 'theta',
        y: 'omega',
        xLabel: 'θ wrapped to (−π, π] (rad)',
        yLabel: 'ω (rad/s)',
        points: 3000,
        angleX: true,
        layout: (p) => (nearSeparatrix(p) ? { shapes: [separatrixShape(p)] } : {}),
      },
      {
        kind: 'events',
        id: 'strobe',
        title: 'Stroboscope: (θ, ω) at t = 2πn/Ω',
        event: 'strobe',
        x: 'theta_wrapped',
        y: 'omega',
        xLabel: 'θ wrapped to (−π, π] (rad)',
        yLabel: 'ω (rad/s)',
        layout: (p) => ({ xaxis: { range: [-Math.PI, Math.PI] }, shapes: [separatrixShape(p)] }),
      },
      { kind: 'drift', id: 'drift', title: 'Energy drift', columns: ['E'] },
    ],
    equations: [
      String.raw`\ddot\theta + \alpha\,\dot\theta + \frac{g}{L}\sin\theta = A\cos(\Omega t)`,
      String.raw`E = \tfrac12 L^2\omega^2 + gL\,(1 - \cos\theta)`,
      String.raw`T = 4\sqrt{L/g}\;K\!\left(\sin^2\tfrac{\theta_0}{2}\right)`,
      String.raw`K(m) = \frac{\pi}{2\,\mathrm{AGM}\left(1, \sqrt{1 - m}\right)}`,
      String.raw`T_0 = 2\pi\sqrt{L/g}\quad\text{(small angles)}`,
    ],
    notes(p, analysis) {
      const f = (value: number) => formatNumber(value, 5);
      const period = (() => {
        switch (analysis.motion) {
          case 'libration':
            return `<li><b>Period.</b> From these initial values the free swing reaches θ<sub>max</sub> = ${f(analysis.theta_max)} rad
            (${degrees(analysis.theta_max).toFixed(1)}°) and its exact period is T = ${f(analysis.T_exact)} s,
            against the small-angle 2π√(L/g) = ${f(analysis.T_small)} s: ${((100 * analysis.T_exact) / analysis.T_small - 100).toFixed(2)} % longer.
            The elliptic integral grows without bound as θ<sub>max</sub> → π.</li>`;
          case 'rotation':
            return `<li><b>Over the top.</b> The initial energy E₀ = ${f(analysis.E0)} J/kg exceeds 2gL = ${f(2 * p.g * p.L)} J/kg:
            the free pendulum rotates, one revolution every ${f(analysis.T_exact)} s.</li>`;
          case 'separatrix':
            return `<li><b>On the separatrix.</b> E₀ = 2gL: the free pendulum takes infinitely long to reach the top. Nudge θ₀ or ω₀.</li>`;
          case 'rest':
            return `<li><b>At rest.</b> ${analysis.T_small !== undefined ? `At the bottom and still: small swings would have the period ${f(analysis.T_small)} s.` : 'Without gravity and without initial motion there is nothing to swing.'}</li>`;
        }
      })();
      const damping =
        analysis.damping === 'none'
          ? ''
          : `<li><b>Damping.</b> α = ${f(p.alpha)} 1/s${analysis.zeta !== undefined ? ` against 2ω<sub>n</sub> = ${f(2 * analysis.omega_n)} 1/s (ζ = ${f(analysis.zeta)})` : ''}:
          small swings are <b>${analysis.damping}</b>${analysis.damping === 'underdamped' ? ' and decay as e<sup>−αt/2</sup>' : ''}.
          (The course reader calls α &lt; 2ω<sub>n</sub> overdamped too; it is underdamped.)</li>`;
      const drive =
        analysis.steady_amplitude !== undefined
          ? `<li><b>Drive.</b> Linearised, the steady swing has amplitude A/√((ω<sub>n</sub>² − Ω²)² + (αΩ)²) = ${f(analysis.steady_amplitude)} rad;
          ${analysis.steady_amplitude > 0.3 ? 'that is no longer a small angle, so expect the nonlinear pendulum to differ.' : 'small enough for the linear answer to hold.'}
          The stroboscope samples (θ, ω) once per drive period: one dot for a periodic response, a fractal cloud for chaos
          (try the “chaotic drive” preset).</li>`
          : '';
      return `<p>θ is measured from the downward vertical; A = M<sub>ext</sub>/(mL²) is the driving torque per
      moment of inertia, and E is the energy per unit mass. The dashed curve on the phase plots is the
      separatrix E = 2gL, the border between swinging and going over the top.</p>
      <h3>Think before you compute</h3>
      <ul>
        <li><b>One time scale.</b> g and L enter only as ω<sub>n</sub> = √(g/L) = ${f(analysis.omega_n)} rad/s.</li>
        ${period}
        ${damping}
        ${drive}
        <li><b>Conservation.</b> ${p.alpha === 0 && p.A === 0 ? 'Neither damping nor drive: E is constant, and its drift above measures the solver.' : 'Damping or drive changes E, so its drift is physics here, not error.'}</li>
      </ul>`;
    },
  };
};
