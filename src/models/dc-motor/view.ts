import { formatNumber } from '../../ui/dom';
import type { ViewFactory } from '../../ui/modelView';
import { canvasFont, canvasLine } from '../../ui/theme';
import { inductor, resistor, wire } from '../../ui/circuit';
import { type MotorAnalysis, type MotorParams, motorObservables, motorState } from './model';

/** The drawing's fixed world: the circuit on the left, the rotor seen end-on on the right. */
const WORLD = { xMin: 0, xMax: 10, yMin: 0, yMax: 5 };
const LOOP = { left: 0.8, right: 5, bottom: 0.8, top: 4.2 };
const MOTOR = { x: 5, y: 2.5, radius: 0.55 };
const ROTOR = { x: 7.8, y: 2.5, radius: 1.25 };

export const createView: ViewFactory<MotorParams, MotorAnalysis> = ({ theme }) => ({
  world: () => WORLD,
  draw({ stage, state, observables, params }) {
    const context = stage.begin(theme.background);
    const ppu = stage.pixelsPerUnit;
    const omega = state[motorState.omega]!;
    const current = state[motorState.i]!;
    const angle = observables[motorObservables.angle]!;
    const emf = observables[motorObservables.back_emf]!;
    const { left, right, bottom, top } = LOOP;

    // The armature loop: source on the left, R and L along the top, the motor on the right.
    context.strokeStyle = theme.dark;
    context.lineWidth = canvasLine(theme, 2.5);
    context.lineJoin = 'round';
    context.beginPath();
    wire(stage, left, bottom, left, 2.2);
    wire(stage, left, 2.8, left, top);
    wire(stage, left, top, 1.6, top);
    resistor(stage, 1.6, top, 2.6, top, 0.18);
    wire(stage, 2.6, top, 3.2, top);
    inductor(stage, 3.2, top, 4.4, top);
    wire(stage, 4.4, top, right, top);
    wire(stage, right, top, right, MOTOR.y + MOTOR.radius);
    wire(stage, right, MOTOR.y - MOTOR.radius, right, bottom);
    wire(stage, right, bottom, left, bottom);
    context.stroke();
    // The source: a long (+) and a short plate.
    context.lineWidth = canvasLine(theme, 3);
    context.beginPath();
    wire(stage, left - 0.35, 2.8, left + 0.35, 2.8);
    wire(stage, left - 0.18, 2.2, left + 0.18, 2.2);
    context.stroke();

    context.beginPath();
    context.arc(stage.screenX(MOTOR.x), stage.screenY(MOTOR.y), MOTOR.radius * ppu, 0, 2 * Math.PI);
    context.fillStyle = theme.fill;
    context.fill();
    context.stroke();
    // The shaft, to the rotor.
    context.strokeStyle = theme.muted;
    context.lineWidth = canvasLine(theme, 5);
    context.beginPath();
    wire(stage, MOTOR.x + MOTOR.radius, MOTOR.y, ROTOR.x - ROTOR.radius, ROTOR.y);
    context.stroke();

    // Text shrinks with the drawing on a phone, so the labels keep clear of the wires.
    context.font = canvasFont(theme, 600, Math.max(11, Math.min(16, 0.4 * ppu)));
    context.fillStyle = theme.ink;
    context.textAlign = 'center';
    context.textBaseline = 'middle';
    context.fillText('M', stage.screenX(MOTOR.x), stage.screenY(MOTOR.y));
    context.textBaseline = 'bottom';
    context.fillText('R', stage.screenX(2.1), stage.screenY(top + 0.25));
    context.fillText('L', stage.screenX(3.8), stage.screenY(top + 0.35));
    context.textAlign = 'left';
    context.textBaseline = 'middle';
    context.fillText(`V = ${formatNumber(params.V, 3)} V`, stage.screenX(left + 0.5), stage.screenY(2.5));
    context.textAlign = 'right';
    // The back-emf inside the loop, left of the motor, clear of the shaft and the rotor.
    context.fillText(`back-emf ${formatNumber(emf, 3)} V`, stage.screenX(MOTOR.x - 0.2), stage.screenY(1.5));

    // The current: an arrow along the bottom wire, pointing the way it flows (clockwise when positive).
    const direction = current >= 0 ? -1 : 1;
    const mid = 0.5 * (left + right);
    const tip = mid + direction * 0.5;
    const sy = stage.screenY(bottom);
    context.strokeStyle = theme.contrast;
    context.fillStyle = theme.contrast;
    context.lineWidth = canvasLine(theme, 3);
    context.beginPath();
    context.moveTo(stage.screenX(mid - direction * 0.5), sy);
    context.lineTo(stage.screenX(tip), sy);
    context.moveTo(stage.screenX(tip) - direction * 10, sy - 6);
    context.lineTo(stage.screenX(tip), sy);
    context.lineTo(stage.screenX(tip) - direction * 10, sy + 6);
    context.stroke();
    context.textAlign = 'center';
    context.textBaseline = 'top';
    context.fillText(`i = ${formatNumber(current, 4)} A`, stage.screenX(mid), sy + 8);

    // The rotor seen end-on, with a mark turned through the angle ∫ω dt (counter-clockwise for ω > 0).
    const cx = stage.screenX(ROTOR.x);
    const cy = stage.screenY(ROTOR.y);
    const radius = ROTOR.radius * ppu;
    context.beginPath();
    context.arc(cx, cy, radius, 0, 2 * Math.PI);
    context.fillStyle = theme.accent;
    context.fill();
    context.strokeStyle = theme.accentDeep;
    context.lineWidth = canvasLine(theme, 2);
    context.stroke();
    context.strokeStyle = theme.background;
    context.lineWidth = canvasLine(theme, 5);
    context.lineCap = 'round';
    context.beginPath();
    context.moveTo(cx, cy);
    context.lineTo(cx + 0.85 * radius * Math.cos(angle), cy - 0.85 * radius * Math.sin(angle));
    context.stroke();
    context.lineCap = 'butt';
    context.fillStyle = theme.ink;
    context.textAlign = 'center';
    context.textBaseline = 'top';
    context.fillText(`ω = ${formatNumber(omega, 4)} rad/s`, cx, cy + radius + 8);
    context.textBaseline = 'bottom';
    context.fillText(`${formatNumber(angle / (2 * Math.PI), 3)} turns`, cx, cy - radius - 8);
  },
  describe({ state }) {
    return `The rotor turns at ${formatNumber(state[motorState.omega]!, 4)} rad/s, the armature carries ${formatNumber(state[motorState.i]!, 3)} A`;
  },
  plots: [
    {
      kind: 'series',
      id: 'speed',
      title: 'Speed ω(t)',
      columns: ['omega'],
      labels: ['ω'],
      yLabel: 'ω (rad/s)',
      window: 10,
    },
    {
      kind: 'series',
      id: 'current',
      title: 'Armature current i(t)',
      columns: ['i'],
      labels: ['i'],
      yLabel: 'i (A)',
      window: 10,
    },
    {
      kind: 'series',
      id: 'torque',
      title: 'Motor torque kt·i',
      columns: ['torque'],
      labels: ['T'],
      yLabel: 'T (N·m)',
      window: 10,
    },
    {
      kind: 'series',
      id: 'back-emf',
      title: 'Back-emf kv·ω',
      columns: ['back_emf'],
      labels: ['e'],
      yLabel: 'e (V)',
      window: 10,
    },
    {
      kind: 'path',
      id: 'phase',
      title: 'State path (ω, i)',
      x: 'omega',
      y: 'i',
      xLabel: 'ω (rad/s)',
      yLabel: 'i (A)',
      points: 3000,
    },
  ],
  equations: [
    String.raw`\frac{d}{dt}\begin{bmatrix}\omega\\ i\end{bmatrix} = \underbrace{\begin{bmatrix}-B/I & k_t/I\\ -k_v/L & -R/L\end{bmatrix}}_{A}\begin{bmatrix}\omega\\ i\end{bmatrix} + \begin{bmatrix}0\\ 1/L\end{bmatrix} V`,
    String.raw`x(t) = x_{ss} + e^{At}\,(x_0 - x_{ss}),\qquad \omega_{ss} = \frac{k_t V}{BR + k_t k_v},\quad i_{ss} = \frac{B V}{BR + k_t k_v}`,
    String.raw`e^{At} = \tfrac12\left(e^{\lambda_1 t} + e^{\lambda_2 t}\right) I + \frac{e^{\lambda_1 t} - e^{\lambda_2 t}}{\lambda_1 - \lambda_2}\,\left(A - \tfrac{\lambda_1 + \lambda_2}{2} I\right)`,
  ],
  notes(_params, analysis) {
    const f = (value: number) => formatNumber(value, 4);
    const [first, second] = analysis.eigenvalues;
    const eigen = analysis.oscillates
      ? `λ = ${f(first!.re)} ± ${f(first!.im)}i 1/s: complex, so the speed overshoots and rings as it settles, with period ${f((2 * Math.PI) / first!.im)} s`
      : `λ₁ = ${f(first!.re)} and λ₂ = ${f(second!.re)} 1/s: real, so the motor settles without overshoot, the slow mode (τ = ${f(analysis.time_constants[0]!)} s) last`;
    return `<p>The supply V drives the armature current through R and L against the back-emf e = k<sub>v</sub>ω; the
    current's torque k<sub>t</sub>i turns the rotor against the friction Bω. The dashed curves are the exact solution
    x<sub>ss</sub> + e<sup>At</sup>(x₀ − x<sub>ss</sub>).</p>
    <h3>Think before you compute</h3>
    <ul>
      <li><b>Steady state.</b> When nothing changes, Bω = k<sub>t</sub>i and V = Ri + k<sub>v</sub>ω:
      ω<sub>ss</sub> = k<sub>t</sub>V/(BR + k<sub>t</sub>k<sub>v</sub>) = ${f(analysis.omega_ss)} rad/s at
      i<sub>ss</sub> = ${f(analysis.i_ss)} A.</li>
      <li><b>Two time scales.</b> Uncoupled, the circuit relaxes in L/R = ${f(analysis.tau_electrical)} s
      ${analysis.tau_mechanical !== undefined ? `and the rotor in I/B = ${f(analysis.tau_mechanical)} s` : 'and the rotor, without friction, not at all'};
      coupled, the eigenvalues of A are ${eigen}.</li>
      <li><b>Starting.</b> At the first instant the rotor is still, so there is no back-emf: the current heads for the
      stall current V/R = ${f(analysis.stall_current)} A (torque ${f(analysis.stall_torque)} N·m), held back only by L.</li>
    </ul>`;
  },
});
