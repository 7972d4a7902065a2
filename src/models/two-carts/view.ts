import { formatNumber } from '../../ui/dom';
import { frequencyResponsePlot, modeShapePlot } from '../../ui/modal';
import type { ViewFactory } from '../../ui/modelView';
import type { Stage } from '../../ui/stage';
import { type Theme, canvasFont, canvasLine } from '../../ui/theme';
import { type TwoCartsAnalysis, type TwoCartsParams, twoCartsAnalysis, twoCartsState, twoCartsSystem } from './model';

/** The track in world units (m): walls at 0 and 12, the carts at rest at 4 and 8. */
const WALL_RIGHT = 12;
const REST = [4, 8] as const;
const CART_WIDTH = 1.4;
const CART_HEIGHT = 1;
const WHEEL = 0.14;
/** Heights of a link's spring and damper, drawn one above the other when both are there. */
const SPRING_HEIGHT = 0.72;
const DAMPER_HEIGHT = 0.34;
/** A finger needs about this many pixels around a cart to take hold of it. */
const GRAB_PIXELS = 20;

/** A zigzag spring from x0 to x1 at height y, `coils` turns, drawn in world coordinates. */
function drawSpring(stage: Stage, x0: number, x1: number, y: number, coils: number): void {
  const context = stage.context;
  const amplitude = 0.13;
  const lead = 0.25;
  const start = Math.min(x0 + lead, x1);
  const end = Math.max(x1 - lead, start);
  context.beginPath();
  context.moveTo(stage.screenX(x0), stage.screenY(y));
  context.lineTo(stage.screenX(start), stage.screenY(y));
  const corners = 2 * coils;
  for (let i = 1; i <= corners; i++) {
    const x = start + ((end - start) * (i - 0.5)) / corners;
    context.lineTo(stage.screenX(x), stage.screenY(y + (i % 2 === 0 ? -amplitude : amplitude)));
  }
  context.lineTo(stage.screenX(end), stage.screenY(y));
  context.lineTo(stage.screenX(x1), stage.screenY(y));
  context.stroke();
}

/** A dashpot from x0 to x1 at height y: a rod into an open cylinder. */
function drawDamper(stage: Stage, x0: number, x1: number, y: number): void {
  const context = stage.context;
  const half = 0.11;
  const middle = 0.5 * (x0 + x1);
  const cylinderLength = Math.min(0.7, Math.max(0.2, 0.45 * (x1 - x0)));
  const cylinderStart = middle - 0.5 * cylinderLength;
  context.beginPath();
  context.moveTo(stage.screenX(x0), stage.screenY(y));
  context.lineTo(stage.screenX(cylinderStart), stage.screenY(y));
  // The cylinder, open towards x1, and the piston inside it on its rod.
  context.moveTo(stage.screenX(cylinderStart + cylinderLength), stage.screenY(y + half));
  context.lineTo(stage.screenX(cylinderStart), stage.screenY(y + half));
  context.lineTo(stage.screenX(cylinderStart), stage.screenY(y - half));
  context.lineTo(stage.screenX(cylinderStart + cylinderLength), stage.screenY(y - half));
  const piston = cylinderStart + 0.6 * cylinderLength;
  context.moveTo(stage.screenX(piston), stage.screenY(y + 0.75 * half));
  context.lineTo(stage.screenX(piston), stage.screenY(y - 0.75 * half));
  context.moveTo(stage.screenX(piston), stage.screenY(y));
  context.lineTo(stage.screenX(x1), stage.screenY(y));
  context.stroke();
}

/** One link between x0 and x1 (a wall's face or a cart's side): its spring and damper, where they are not zero. */
function drawLink(stage: Stage, theme: Theme, x0: number, x1: number, k: number, b: number): void {
  const context = stage.context;
  context.strokeStyle = theme.strong;
  context.lineWidth = canvasLine(theme, 2);
  if (k > 0) drawSpring(stage, x0, x1, b > 0 ? SPRING_HEIGHT : 0.5 * CART_HEIGHT + WHEEL, 7);
  if (b > 0) drawDamper(stage, x0, x1, k > 0 ? DAMPER_HEIGHT : 0.5 * CART_HEIGHT + WHEEL);
}

function drawWall(stage: Stage, theme: Theme, x: number, side: -1 | 1): void {
  const context = stage.context;
  const top = stage.screenY(1.5);
  const bottom = stage.screenY(0);
  const sx = stage.screenX(x);
  context.fillStyle = theme.fill;
  context.fillRect(side < 0 ? sx - 14 : sx, top, 14, bottom - top);
  context.strokeStyle = theme.dark;
  context.lineWidth = canvasLine(theme, 3);
  context.beginPath();
  context.moveTo(sx, top);
  context.lineTo(sx, bottom);
  context.stroke();
}

export const createView: ViewFactory<TwoCartsParams, TwoCartsAnalysis> = ({ theme }) => {
  const centre = (i: 0 | 1, state: Float64Array) => REST[i] + state[i === 0 ? twoCartsState.x1 : twoCartsState.x2]!;
  return {
    world: () => ({ xMin: -0.6, xMax: WALL_RIGHT + 0.6, yMin: -0.9, yMax: 2.3 }),
    draw({ stage, state, params }) {
      const context = stage.begin(theme.background);
      const floor = stage.screenY(0);
      context.fillStyle = theme.fill;
      context.fillRect(stage.screenX(-0.6), floor, stage.screenX(WALL_RIGHT + 0.6) - stage.screenX(-0.6), 8);
      context.strokeStyle = theme.dark;
      context.lineWidth = canvasLine(theme, 2);
      context.beginPath();
      context.moveTo(stage.screenX(0), floor);
      context.lineTo(stage.screenX(WALL_RIGHT), floor);
      context.stroke();
      drawWall(stage, theme, 0, -1);
      drawWall(stage, theme, WALL_RIGHT, 1);

      const c1 = centre(0, state);
      const c2 = centre(1, state);
      const half = 0.5 * CART_WIDTH;
      drawLink(stage, theme, 0, c1 - half, params.k1, params.b1);
      drawLink(stage, theme, c1 + half, c2 - half, params.k2, params.b2);
      drawLink(stage, theme, c2 + half, WALL_RIGHT, params.k3, params.b3);

      // Rest positions, so a displacement reads as the distance from its tick.
      context.strokeStyle = theme.muted;
      context.lineWidth = canvasLine(theme, 1.5);
      context.setLineDash([4, 4]);
      context.beginPath();
      for (const rest of REST) {
        context.moveTo(stage.screenX(rest), stage.screenY(-0.1));
        context.lineTo(stage.screenX(rest), stage.screenY(-0.45));
      }
      context.stroke();
      context.setLineDash([]);

      context.font = canvasFont(theme, 600, 15);
      context.textBaseline = 'top';
      context.textAlign = 'center';
      const carts = [
        {
          x: c1,
          mass: params.m1,
          fill: theme.accent,
          edge: theme.accentDeep,
          name: 'x₁',
          value: state[twoCartsState.x1]!,
        },
        {
          x: c2,
          mass: params.m2,
          fill: theme.secondary,
          edge: theme.secondaryDeep,
          name: 'x₂',
          value: state[twoCartsState.x2]!,
        },
      ];
      for (const cart of carts) {
        const left = stage.screenX(cart.x - half);
        const top = stage.screenY(WHEEL + CART_HEIGHT);
        const width = CART_WIDTH * stage.pixelsPerUnit;
        const height = CART_HEIGHT * stage.pixelsPerUnit;
        context.fillStyle = cart.fill;
        context.strokeStyle = cart.edge;
        context.lineWidth = canvasLine(theme, 2);
        context.fillRect(left, top, width, height);
        context.strokeRect(left, top, width, height);
        context.fillStyle = theme.dark;
        for (const wheel of [-0.3, 0.3]) {
          context.beginPath();
          context.arc(
            stage.screenX(cart.x + wheel * CART_WIDTH),
            stage.screenY(WHEEL),
            WHEEL * stage.pixelsPerUnit,
            0,
            2 * Math.PI,
          );
          context.fill();
        }
        context.fillStyle = theme.background;
        context.fillText(
          `${formatNumber(cart.mass, 3)} kg`,
          stage.screenX(cart.x),
          stage.screenY(WHEEL + 0.8 * CART_HEIGHT),
        );
        context.fillStyle = theme.ink;
        context.fillText(
          `${cart.name} = ${cart.value < 0 ? '−' : ''}${Math.abs(cart.value).toFixed(2)} m`,
          stage.screenX(cart.x),
          stage.screenY(-0.5),
        );
      }
    },
    handles({ state }) {
      const y = WHEEL + 0.5 * CART_HEIGHT;
      return [
        { label: 'cart 1', x: centre(0, state), y },
        { label: 'cart 2', x: centre(1, state), y },
      ];
    },
    grab({ x, y, unitsPerPixel, state }) {
      const reach = GRAB_PIXELS * unitsPerPixel;
      const inside = (c: number) =>
        Math.abs(x - c) <= 0.5 * CART_WIDTH + reach && y >= -reach && y <= WHEEL + CART_HEIGHT + reach;
      const hit = ([0, 1] as const).find((i) => inside(centre(i, state)));
      if (hit === undefined) return null;
      // The cart keeps the offset at which it was taken hold of, and is let go from rest.
      const offset = x - centre(hit, state);
      return {
        move: (px) => (hit === 0 ? { x1: px - offset - REST[0], v1: 0 } : { x2: px - offset - REST[1], v2: 0 }),
      };
    },
    describe({ state }) {
      return `Cart 1 is ${formatNumber(state[twoCartsState.x1]!, 3)} m and cart 2 ${formatNumber(state[twoCartsState.x2]!, 3)} m from rest (positive: to the right)`;
    },
    plots: [
      {
        kind: 'series',
        id: 'positions',
        title: 'Displacements x₁, x₂',
        columns: ['x1', 'x2'],
        labels: ['x₁', 'x₂'],
        yLabel: 'x (m)',
        window: 30,
      },
      {
        kind: 'series',
        id: 'energy',
        title: 'Energy E(t)',
        columns: ['E'],
        labels: ['E'],
        yLabel: 'E (J)',
        window: 30,
      },
      modeShapePlot<TwoCartsParams>(theme, {
        id: 'modes',
        title: 'Mode shapes, ω in rad/s',
        xLabel: 'along the track: wall, cart 1, cart 2, wall',
        yLabel: 'displacement',
        shapes: (p) => ({ ...twoCartsAnalysis(p), stations: [1, 2], supports: [0, 3], orientation: 'horizontal' }),
      }),
      frequencyResponsePlot<TwoCartsParams>(theme, {
        id: 'response',
        title: '|X/F|, force F cos Ωt on cart 1',
        yLabel: '|X/F| (m/N)',
        driven: (p) => {
          const top = Math.max(...twoCartsAnalysis(p).omega);
          return {
            system: twoCartsSystem(p),
            force: [1, 0],
            outputs: [
              { index: 0, label: '|X₁/F|' },
              { index: 1, label: '|X₂/F|' },
            ],
            Omega: null,
            range: [0, top > 0 ? 1.6 * top : 1],
          };
        },
      }),
      { kind: 'drift', id: 'drift', title: 'Energy drift', columns: ['E'] },
    ],
    equations: [
      String.raw`M\ddot{\mathbf x} + B\dot{\mathbf x} + K\mathbf x = \mathbf 0`,
      String.raw`M = \begin{bmatrix} m_1 & 0 \\ 0 & m_2 \end{bmatrix},\; B = \begin{bmatrix} b_1 + b_2 & -b_2 \\ -b_2 & b_2 + b_3 \end{bmatrix},\; K = \begin{bmatrix} k_1 + k_2 & -k_2 \\ -k_2 & k_2 + k_3 \end{bmatrix}`,
      String.raw`(K - \omega_k^2 M)\,\boldsymbol\phi_k = \mathbf 0,\qquad \boldsymbol\phi_k^{\mathsf T} M \boldsymbol\phi_k = 1`,
      String.raw`\mathbf x(t) = \sum_k \boldsymbol\phi_k \left(\boldsymbol\phi_k^{\mathsf T} M \mathbf x_0 \cos\omega_k t + \boldsymbol\phi_k^{\mathsf T} M \mathbf v_0 \,\frac{\sin\omega_k t}{\omega_k}\right)\quad (B = 0)`,
      String.raw`E = \tfrac12 m_1 v_1^2 + \tfrac12 m_2 v_2^2 + \tfrac12 k_1 x_1^2 + \tfrac12 k_2 (x_2 - x_1)^2 + \tfrac12 k_3 x_2^2`,
    ],
    notes(p, analysis) {
      const f = (value: number) => formatNumber(value, 4);
      const [w1, w2] = analysis.omega as [number, number];
      const [phi1, phi2] = analysis.modes as [number[], number[]];
      const shape = (phi: number[]) => `(${f(phi[0]!)}, ${f(phi[1]!)})`;
      const damped = p.b1 > 0 || p.b2 > 0 || p.b3 > 0;
      return `<p>x₁ and x₂ are the carts' displacements from rest (positive to the right). Drag a cart to
      start it from there, at rest. The dashed curves are the exact solution:
      ${damped ? 'with damping, the exponential of the 4×4 state matrix, which holds for any damping' : 'the superposition of the two modes'}.</p>
      <h3>Think before you compute</h3>
      <ul>
        <li><b>Two frequencies.</b> ω₁ = ${f(w1)} rad/s (period ${f((2 * Math.PI) / w1)} s) with shape ${shape(phi1)},
        ω₂ = ${f(w2)} rad/s (period ${f((2 * Math.PI) / w2)} s) with shape ${shape(phi2)}; each shape is scaled so that φᵀMφ = 1.</li>
        <li><b>Pure modes.</b> Started along one shape (the presets “mode 1” and “mode 2”), the carts move as one sine
        and x₁/x₂ stays constant. Any other start mixes both, and the motion is not periodic unless ω₂/ω₁ is rational.</li>
        <li><b>Resonance.</b> A force F cos Ωt on cart 1 drives both carts hardest near ω₁ and ω₂; between them cart 1 stands
        still where Ω² = (k₂ + k₃)/m₂ (the antiresonance: cart 2 absorbs the force), a tuned-mass damper's trick.</li>
        <li><b>Conservation.</b> ${damped ? 'The dampers take energy out: E falls, and its drift is physics.' : `No damping: E = ${f(analysis.E0)} J stays constant, and its drift measures the solver.`}</li>
      </ul>
      <p>The course reader's scalar form of these equations has sign and subscript slips; the matrix form above is right.</p>`;
    },
  };
};
