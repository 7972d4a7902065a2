import type { ViewFactory } from '../../ui/modelView';
import { formatNumber } from '../../ui/dom';
import { canvasFont, canvasLine, translucent } from '../../ui/theme';
import { G, type TankAnalysis, type TankParams, tankFlows, tankState } from './model';

/** Observables by index, in the model's order. */
const DHDT = 0;
const Q_OUT = 3;
const Q_SPILL = 4;
const V_JET = 5;

export const createView: ViewFactory<TankParams, TankAnalysis> = ({ theme }) => {
  const water = translucent(theme.accent, 0.35);
  return {
    world(p) {
      // The tank, the inlet above it and room on the right for the jets to fall.
      const width = p.D;
      const span = Math.max(width, p.H);
      return { xMin: -0.35 * span, xMax: width + 1.2 * span, yMin: -0.25 * p.H, yMax: 1.3 * p.H };
    },
    draw({ stage, state, observables, params }) {
      const context = stage.begin(theme.background);
      const { D, H } = params;
      const h = Math.min(H, Math.max(0, state[tankState.h]!));
      const x = (value: number) => stage.screenX(value);
      const y = (value: number) => stage.screenY(value);
      // A pipe's stroke grows with its diameter, in pixels rather than to scale: a 5 cm outlet is
      // invisible on a 10 m tank, and the width scales with the theme's strokes (a projector).
      const pipe = (d: number) => canvasLine(theme, Math.min(12, 3 + 40 * d));

      // The ground the jets land on, a quarter of the height below the tank's floor.
      context.strokeStyle = theme.dark;
      context.lineWidth = canvasLine(theme, 2);
      context.beginPath();
      context.moveTo(x(-0.3 * D), y(-0.25 * H));
      context.lineTo(stage.width, y(-0.25 * H));
      context.stroke();
      // Water, then the walls over it.
      context.fillStyle = water;
      context.fillRect(x(0), y(h), x(D) - x(0), y(0) - y(h));
      context.strokeStyle = theme.accentDeep;
      context.lineWidth = canvasLine(theme, 2);
      context.beginPath();
      context.moveTo(x(0), y(h));
      context.lineTo(x(D), y(h));
      context.stroke();
      context.strokeStyle = theme.strong;
      context.lineWidth = canvasLine(theme, 4);
      context.beginPath();
      context.moveTo(x(0), y(H));
      context.lineTo(x(0), y(0));
      context.lineTo(x(D), y(0));
      context.lineTo(x(D), y(H));
      context.stroke();

      // The inlet falls in from above, as wide as its pipe.
      context.strokeStyle = theme.accent;
      context.lineCap = 'butt';
      if (params.d1 > 0 && params.v1 > 0) {
        context.lineWidth = pipe(params.d1);
        context.beginPath();
        context.moveTo(x(0.3 * D), y(1.25 * H));
        context.lineTo(x(0.3 * D), y(h));
        context.stroke();
      }
      // Outlets 2 and 3 at the bottom of the right wall: jets leave horizontally at their speed and
      // fall under gravity, y = −g x² / (2 v²), drawn down to the floor below the tank.
      const jet = (d: number, speed: number, offset: number) => {
        if (d <= 0 || speed <= 0 || observables[Q_OUT]! <= 0) return;
        const x0 = D;
        const y0 = offset * H;
        context.lineWidth = pipe(d);
        context.beginPath();
        context.moveTo(x(x0), y(y0));
        const fall = y0 + 0.25 * H;
        const reach = speed * Math.sqrt((2 * fall) / G);
        for (let i = 1; i <= 40; i++) {
          const s = (reach * i) / 40;
          context.lineTo(x(x0 + s), y(y0 - (G * s * s) / (2 * speed * speed)));
        }
        context.stroke();
      };
      jet(params.d2, params.v2, 0.1);
      jet(params.d3, observables[V_JET]!, 0.03);
      // The spill runs down the outside of the right wall.
      if (observables[Q_SPILL]! > 0) {
        context.lineWidth = canvasLine(theme, 4);
        context.beginPath();
        context.moveTo(x(D), y(H));
        context.lineTo(x(D) + canvasLine(theme, 4), y(0));
        context.stroke();
      }

      context.font = canvasFont(theme, 600, 16);
      context.fillStyle = theme.ink;
      context.textBaseline = 'top';
      const rate = observables[DHDT]! * 1000;
      context.fillText(`h = ${formatNumber(h)} m   dh/dt = ${formatNumber(rate)} mm/s`, 12, 10);
      const torricelli = params.outflow === 'torricelli';
      context.fillText(
        torricelli
          ? `Bernoulli: v₃ = Cd √(2gh) = ${formatNumber(observables[V_JET]!)} m/s`
          : `v₃ = ${formatNumber(params.v3)} m/s (pumped)`,
        12,
        34,
      );
    },
    plots: [
      {
        kind: 'series',
        id: 'level',
        title: 'Level h',
        columns: ['h'],
        labels: ['h'],
        yLabel: 'h (m)',
      },
      {
        kind: 'series',
        id: 'flows',
        title: 'Flows',
        columns: ['Q_in', 'Q_out', 'Q_spill'],
        labels: ['Q_in', 'Q_out', 'Q_spill'],
        yLabel: 'Q (m³/s)',
      },
    ],
    equations: (p) => [
      String.raw`A\,\frac{dh}{dt} = Q_\text{in} - Q_\text{out},\qquad A = \frac{\pi D^2}{4},\qquad Q_i = a_i v_i`,
      p.outflow === 'torricelli'
        ? String.raw`v_3 = C_d\sqrt{2 g h}\quad\text{(Bernoulli from the free surface to the jet)}`
        : String.raw`v_3 \text{ prescribed (a pump)}`,
      String.raw`0 \le h \le H:\ \text{empty at } h = 0,\ \text{spilling over the rim at } h = H`,
    ],
    notes(p, analysis) {
      const { A } = tankFlows(p);
      const f = (value: number) => formatNumber(value);
      const when = (t: number | undefined) => (t === undefined ? 'never' : `at t = ${f(t)} s`);
      return `<h3>Think before you compute</h3>
        <ul>
          <li><b>Balance.</b> A = ${f(A)} m², Q_in = ${f(analysis.Q_in)} m³/s, Q_out = ${f(analysis.Q_out)} m³/s at the start:
            dh/dt = ${f(analysis.dhdt0 * 1000)} mm/s.</li>
          <li><b>Bounds.</b> Empty: ${when(analysis.t_empty)}. Overflow: ${when(analysis.t_overflow)}.
            (Closed forms; the run locates both as events.)</li>
          <li><b>Torricelli.</b> With outlet 3 by gravity, the outflow falls with √h: alone it drains the tank in
            (A/(Cd a₃))√(2h₀/g); against an inflow the level settles where they balance${
              analysis.h_equilibrium === undefined ? '' : `, here h* = ${f(analysis.h_equilibrium)} m`
            }.</li>
        </ul>`;
    },
    describe({ state, observables, params }) {
      const h = state[tankState.h]!;
      return `Tank ${formatNumber(params.H)} m tall, water at ${formatNumber(h)} m, rising at ${formatNumber(
        observables[DHDT]! * 1000,
      )} mm/s${observables[Q_SPILL]! > 0 ? ', spilling over the rim' : ''}.`;
    },
  };
};
