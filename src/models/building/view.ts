import { FrequencyResponse } from '../../core/modal';
import { formatNumber } from '../../ui/dom';
import { frequencyResponsePlot, modeShapePlot } from '../../ui/modal';
import type { ViewFactory } from '../../ui/modelView';
import type { SweepHook } from '../../ui/sweepPanel';
import { canvasFont, canvasLine } from '../../ui/theme';
import {
  type BuildingAnalysis,
  type BuildingParams,
  FLOORS,
  buildingAnalysis,
  buildingState,
  buildingSystem,
  groundForce,
} from './model';

/** The drawing in world units (m): storeys 3 m high, slabs 8 m wide and 0.4 m thick, two walls a storey. */
const STOREY = 3;
const SLAB_WIDTH = 8;
const SLAB_THICKNESS = 0.4;
const WALL_X = 3.4;
const HEIGHT = FLOORS * STOREY;
/** A drawn displacement of about this much (m) for the largest motion expected. */
const DRAWN_SWAY = 2;
const GRAB_PIXELS = 20;
/** A damping ratio assumed when sizing the drawing of an undamped resonance, which has no steady amplitude. */
const SIZING_ZETA = 0.02;

/** Floor i (1 = roof) stands at this height. */
const floorHeight = (floor: number) => (FLOORS + 1 - floor) * STOREY;

/** The largest of 1, 2, 5 × 10ⁿ at most `value`: a magnification to print. */
function roundDown(value: number): number {
  const decade = 10 ** Math.floor(Math.log10(value));
  return [5, 2, 1].map((step) => step * decade).find((candidate) => candidate <= value) ?? decade;
}

/** The largest initial displacement a floor may be given (m): the drawing has room for it. */
const INITIAL_LIMIT = 0.1;

/**
 * How much the drawing magnifies the displacements (a few centimetres on a 12 m building): so that
 * the largest initial displacement allowed, or the steady response to the ground's shaking if
 * larger, sways about 2 m. It does not depend on the initial displacements themselves, so a floor
 * being dragged (which changes them) stays under the pointer.
 */
function magnification(p: BuildingParams): number {
  let expected = INITIAL_LIMIT;
  if (p.ground === 'sine' && p.ag > 0) {
    const response = new FrequencyResponse(buildingSystem({ ...p, zeta: Math.max(p.zeta, SIZING_ZETA) }));
    for (let floor = 0; floor < FLOORS; floor++)
      expected = Math.max(expected, p.ag * response.amplitude(p.Omega_g, groundForce(p), floor));
  }
  return roundDown(DRAWN_SWAY / expected);
}

/** Steady roof amplitude a_g·|X₁/a_g|(Ω_g) beside a sweep of Ω_g: the resonance curve in closed form. */
const resonanceSweep: SweepHook<BuildingParams> = {
  parameter: 'Omega_g',
  from: 5,
  to: 60,
  count: 111,
  tEnd: 40,
  observable: 'x1',
  stat: 'max',
  label: (p) => `ζ = ${p.zeta}, a_g = ${p.ag} m/s²${p.ground === 'sine' ? '' : ' (ground none: set ground = sine)'}`,
  traces({ parameter, observable, stat, values, params }, theme) {
    const resonanceCurve = parameter === 'Omega_g' && observable === 'x1' && stat === 'max';
    if (!resonanceCurve || params.ground !== 'sine' || values.length < 2) return [];
    const response = new FrequencyResponse(buildingSystem(params));
    const force = groundForce(params);
    const from = values[0]!;
    const to = values[values.length - 1]!;
    const Omega = Array.from({ length: 400 }, (_, i) => from + ((to - from) * i) / 399);
    return [
      {
        type: 'scatter',
        mode: 'lines',
        name: 'steady roof amplitude a_g|X₁/a_g|',
        x: Omega,
        y: Omega.map((value) => {
          const amplitude = params.ag * response.amplitude(value, force, 0);
          return Number.isFinite(amplitude) ? amplitude : null;
        }),
        line: { color: theme.contrast, width: 2, dash: 'dash' },
      },
    ];
  },
};

export const createView: ViewFactory<BuildingParams, BuildingAnalysis> = ({ theme }) => {
  // Kept per parameter set: the drawing asks every frame.
  let sized: { params: BuildingParams; factor: number } | null = null;
  const factorOf = (p: BuildingParams) => {
    if (sized?.params !== p) sized = { params: p, factor: magnification(p) };
    return sized.factor;
  };
  const displacement = (state: Float64Array, floor: number) => state[buildingState.x1 + floor - 1]!;
  return {
    // Room to the right for the floors' readouts, and above the roof for the notes at the top left.
    world: () => ({ xMin: -7, xMax: 10.5, yMin: -1.2, yMax: HEIGHT + 2.6 }),
    draw({ stage, state, params, t }) {
      const context = stage.begin(theme.background);
      const factor = factorOf(params);
      const ground = stage.screenY(0);
      context.fillStyle = theme.fill;
      context.fillRect(0, ground, stage.width, stage.height - ground);
      context.strokeStyle = theme.dark;
      context.lineWidth = canvasLine(theme, 3);
      context.beginPath();
      context.moveTo(0, ground);
      context.lineTo(stage.width, ground);
      context.stroke();

      // Walls: each bends as a column fixed at both slabs, u(s) = u_b + (u_t − u_b)(3s² − 2s³).
      context.strokeStyle = theme.strong;
      context.lineWidth = canvasLine(theme, 4);
      context.lineCap = 'round';
      for (let floor = 1; floor <= FLOORS; floor++) {
        const top = factor * displacement(state, floor);
        const bottom = floor === FLOORS ? 0 : factor * displacement(state, floor + 1);
        const yTop = floorHeight(floor) - 0.5 * SLAB_THICKNESS;
        const yBottom = floorHeight(floor) - STOREY + (floor === FLOORS ? 0 : 0.5 * SLAB_THICKNESS);
        for (const side of [-WALL_X, WALL_X]) {
          context.beginPath();
          for (let i = 0; i <= 16; i++) {
            const s = i / 16;
            const x = side + bottom + (top - bottom) * s * s * (3 - 2 * s);
            const y = yBottom + (yTop - yBottom) * s;
            if (i === 0) context.moveTo(stage.screenX(x), stage.screenY(y));
            else context.lineTo(stage.screenX(x), stage.screenY(y));
          }
          context.stroke();
        }
      }
      context.lineCap = 'butt';

      // The rest position of the floors' centres, so a sway reads against it.
      context.strokeStyle = theme.muted;
      context.lineWidth = canvasLine(theme, 1.5);
      context.setLineDash([5, 5]);
      context.beginPath();
      context.moveTo(stage.screenX(0), ground);
      context.lineTo(stage.screenX(0), stage.screenY(HEIGHT + 0.8));
      context.stroke();
      context.setLineDash([]);

      context.font = canvasFont(theme, 600, 14);
      context.textBaseline = 'middle';
      for (let floor = 1; floor <= FLOORS; floor++) {
        const x = factor * displacement(state, floor);
        const left = stage.screenX(x - 0.5 * SLAB_WIDTH);
        const top = stage.screenY(floorHeight(floor) + 0.5 * SLAB_THICKNESS);
        const width = SLAB_WIDTH * stage.pixelsPerUnit;
        const height = SLAB_THICKNESS * stage.pixelsPerUnit;
        context.fillStyle = floor === 1 ? theme.accent : theme.secondary;
        context.strokeStyle = floor === 1 ? theme.accentDeep : theme.secondaryDeep;
        context.lineWidth = canvasLine(theme, 2);
        context.fillRect(left, top, width, height);
        context.strokeRect(left, top, width, height);
        const metres = displacement(state, floor);
        context.fillStyle = theme.ink;
        context.textAlign = 'left';
        context.fillText(
          `x${'₁₂₃₄'[floor - 1]} = ${metres < 0 ? '−' : ''}${(100 * Math.abs(metres)).toFixed(2)} cm`,
          left + width + 6,
          stage.screenY(floorHeight(floor)),
        );
      }

      context.textAlign = 'left';
      context.textBaseline = 'top';
      context.fillStyle = theme.muted;
      context.font = canvasFont(theme, 500, 14);
      const shaking = params.ground === 'sine' ? params.ag * Math.sin(params.Omega_g * t) : 0;
      context.fillText(`displacements relative to the ground, drawn ×${factor}`, 8, 8);
      if (params.ground === 'sine') {
        context.fillStyle = theme.ink;
        context.fillText(
          `ground a_g sin(Ω_g t) = ${shaking < 0 ? '−' : ''}${Math.abs(shaking).toFixed(2)} m/s²`,
          8,
          28,
        );
      }
    },
    handles({ state, params }) {
      const factor = factorOf(params);
      return Array.from({ length: FLOORS }, (_, i) => ({
        label: `floor ${i + 1}`,
        x: factor * displacement(state, i + 1),
        y: floorHeight(i + 1),
      }));
    },
    grab({ x, y, unitsPerPixel, state, params }) {
      const factor = factorOf(params);
      const reach = GRAB_PIXELS * unitsPerPixel;
      for (let floor = 1; floor <= FLOORS; floor++) {
        const centre = factor * displacement(state, floor);
        const onSlab =
          Math.abs(x - centre) <= 0.5 * SLAB_WIDTH + reach &&
          Math.abs(y - floorHeight(floor)) <= 0.5 * SLAB_THICKNESS + reach;
        if (!onSlab) continue;
        // The slab keeps the offset it was taken hold of at; the drawing's magnification is undone.
        const offset = x - centre;
        const name = (['x1_0', 'x2_0', 'x3_0', 'x4_0'] as const)[floor - 1]!;
        return { move: (px: number) => ({ [name]: (px - offset) / factor }) };
      }
      return null;
    },
    describe({ state }) {
      const storeys = Array.from({ length: FLOORS }, (_, i) => `${formatNumber(displacement(state, i + 1), 3)} m`);
      return `The floors sway by ${storeys.join(', ')}, from the roof down`;
    },
    plots: [
      {
        kind: 'series',
        id: 'floors',
        title: 'Floor displacements',
        columns: ['x1', 'x2', 'x3', 'x4'],
        labels: ['x₁', 'x₂', 'x₃', 'x₄'],
        yLabel: 'x (m)',
        window: 10,
      },
      {
        kind: 'series',
        id: 'drifts',
        title: 'Storey drifts',
        columns: ['drift_1', 'drift_2', 'drift_3', 'drift_4'],
        labels: ['x₁−x₂', 'x₂−x₃', 'x₃−x₄', 'x₄'],
        yLabel: 'drift (m)',
        window: 10,
      },
      {
        kind: 'series',
        id: 'base-shear',
        title: 'Base shear 2k₄x₄',
        columns: ['base_shear'],
        labels: ['V'],
        yLabel: 'V (N)',
        window: 10,
      },
      modeShapePlot<BuildingParams>(theme, {
        id: 'modes',
        title: 'Mode shapes, ω in rad/s',
        xLabel: 'displacement (each mode scaled to 1)',
        yLabel: 'floor (0 = ground, 4 = roof)',
        shapes: (p) => ({ ...buildingAnalysis(p), stations: [4, 3, 2, 1], supports: [0], orientation: 'vertical' }),
      }),
      frequencyResponsePlot<BuildingParams>(theme, {
        id: 'response',
        title: 'Response to ground acceleration',
        yLabel: '|X/a_g| (s²)',
        driven: (p) => ({
          system: buildingSystem(p),
          force: groundForce(p),
          outputs: [
            { index: 0, label: 'roof' },
            { index: 3, label: 'floor 4' },
          ],
          Omega: p.ground === 'sine' ? p.Omega_g : null,
          range: [0, 60],
        }),
      }),
      {
        kind: 'series',
        id: 'energy',
        title: 'Energy E (relative motion)',
        columns: ['E'],
        labels: ['E'],
        yLabel: 'E (J)',
        window: 10,
      },
      { kind: 'drift', id: 'drift', title: 'Energy drift', columns: ['E'] },
    ],
    equations: [
      String.raw`M\ddot{\mathbf x} + B\dot{\mathbf x} + K\mathbf x = -M\mathbf 1\, a_g(t),\qquad a_g(t) = a_g \sin\Omega_g t`,
      String.raw`M = \operatorname{diag}(m_1, m_2, m_3, m_4),\quad K = 2\begin{bmatrix} k_1 & -k_1 & 0 & 0 \\ -k_1 & k_1 + k_2 & -k_2 & 0 \\ 0 & -k_2 & k_2 + k_3 & -k_3 \\ 0 & 0 & -k_3 & k_3 + k_4 \end{bmatrix}`,
      String.raw`(K - \omega_k^2 M)\,\boldsymbol\phi_k = \mathbf 0,\qquad B = M\Phi\,\operatorname{diag}(2\zeta\omega_k)\,\Phi^{\mathsf T} M`,
      String.raw`\mathbf X(\Omega) = \left(K - \Omega^2 M + i\Omega B\right)^{-1}(-M\mathbf 1)\, a_g`,
      String.raw`E = \tfrac12\dot{\mathbf x}^{\mathsf T} M\dot{\mathbf x} + \tfrac12\mathbf x^{\mathsf T} K\mathbf x`,
    ],
    notes(p, analysis) {
      const f = (value: number) => formatNumber(value, 4);
      const list = analysis.omega
        .map((w, k) => `ω${'₁₂₃₄'[k]} = ${f(w)} rad/s (T = ${f(analysis.periods[k]!)} s)`)
        .join(', ');
      const shares = analysis.effective_mass_ratio.map((share) => `${(100 * share).toFixed(1)} %`).join(', ');
      const nearest = analysis.omega.reduce((best, w) =>
        Math.abs(w - p.Omega_g) < Math.abs(best - p.Omega_g) ? w : best,
      );
      return `<p>Floor 1 is the roof, floor 4 the one above the ground; each storey stands on two walls of
      stiffness k, hence the 2k's. The displacements x are <b>relative to the ground</b>: a ground
      acceleration a<sub>g</sub> acts on every floor as the inertial force −m a<sub>g</sub>. Drag a floor to start
      from a displaced building.</p>
      <h3>Think before you compute</h3>
      <ul>
        <li><b>Four frequencies.</b> ${list}.</li>
        <li><b>Which modes an earthquake excites.</b> The share of the mass each mode carries under ground motion,
        (φᵀM1)²/Σm: ${shares}. The first mode dominates; that is why codes start from it.</li>
        <li><b>Resonance.</b> ${p.ground === 'sine' ? `The ground shakes at Ω<sub>g</sub> = ${f(p.Omega_g)} rad/s, nearest ω = ${f(nearest)} rad/s.` : 'Set ground = sine and move Ω<sub>g</sub> across the marked frequencies.'}
        At resonance the steady amplitude grows as 1/(2ζ); with ζ = 0 it has none and grows without bound.
        Sweep Ω<sub>g</sub> (max of x₁) to draw the resonance curve; its dashed companion is the steady amplitude.</li>
        <li><b>Damping.</b> ζ gives every mode the same damping ratio (modal damping, B = MΦ diag(2ζω) ΦᵀM), so the modes stay uncoupled.</li>
        <li><b>Conservation.</b> ${p.zeta === 0 && (p.ground === 'none' || p.ag === 0) ? 'Undamped and unshaken: E is constant, and its drift measures the solver.' : 'Damping or ground motion changes E: its drift is physics here.'}</li>
      </ul>
      <p>The course reader's K matrix has −k₂ at row 2, column 3; it is −2k₂, as the equations of motion say (K is symmetric).</p>`;
    },
    sweep: resonanceSweep,
  };
};
