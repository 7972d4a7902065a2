import { formatNumber } from '../../ui/dom';
import type { ViewFactory } from '../../ui/modelView';
import { canvasFont, translucent, canvasLine } from '../../ui/theme';
import type { EqualArea } from './equalArea';
import { type GridAnalysis, type GridParams, equalAreaOf, gridState } from './model';

const degrees = (radians: number) => (radians * 180) / Math.PI;

/** One view per lab, with its own cache of the equal-area figures. */
export const createView: ViewFactory<GridParams, GridAnalysis> = ({ theme }) => {
  const GENERATOR = theme.contrast;
  const LOAD = theme.accent;

  /** The equal-area figures of the parameters on screen, kept: the power–angle plot redraws often. */
  let cached: { params: GridParams; criterion: EqualArea | null } | null = null;
  function criterion(params: GridParams): EqualArea | null {
    if (!cached || cached.params !== params) cached = { params, criterion: equalAreaOf(params) };
    return cached.criterion;
  }

  /** The fault's interval, shaded behind a plot against time. */
  function faultBand(params: GridParams): Record<string, unknown> {
    const { t_fault: from, t_clear: to } = params;
    if (!(to > from)) return {};
    return {
      shapes: [
        {
          type: 'rect',
          xref: 'x',
          yref: 'paper',
          x0: from,
          x1: to,
          y0: 0,
          y1: 1,
          fillcolor: translucent(theme.danger, 0.14),
          line: { width: 0 },
          layer: 'below',
        },
      ],
    };
  }

  return {
    world: () => ({ xMin: -1.45, xMax: 1.45, yMin: -1.3, yMax: 1.3 }),
    draw({ stage, t, state, params }) {
      const { n } = params;
      const { delta: DELTA } = gridState(params).offset;
      const context = stage.begin(theme.background);
      const cx = stage.screenX(0);
      const cy = stage.screenY(0);
      const radius = stage.pixelsPerUnit;
      context.strokeStyle = theme.line;
      context.lineWidth = canvasLine(theme, 2);
      context.beginPath();
      context.arc(cx, cy, radius, 0, 2 * Math.PI);
      context.stroke();
      context.beginPath();
      context.moveTo(cx - radius * 1.1, cy);
      context.lineTo(cx + radius * 1.1, cy);
      context.stroke();

      if (n === 2) {
        // The angle between the two phasors: δ12.
        const a1 = state[DELTA]!;
        const a2 = state[DELTA + 1]!;
        context.strokeStyle = theme.good;
        context.lineWidth = canvasLine(theme, 3);
        context.beginPath();
        const span = a1 - a2;
        context.arc(cx, cy, radius * 0.35, -a1, -a1 + (((span % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI)), false);
        context.stroke();
      }
      context.lineCap = 'round';
      for (let i = n - 1; i >= 0; i--) {
        const angle = state[DELTA + i]!;
        const generator = i % 2 === 0;
        const length = radius * (generator ? 1 : 0.82);
        const x = cx + length * Math.cos(angle);
        const y = cy - length * Math.sin(angle);
        context.strokeStyle = generator ? GENERATOR : LOAD;
        context.lineWidth = canvasLine(theme, n > 10 ? 2.5 : 5);
        context.beginPath();
        context.moveTo(cx, cy);
        context.lineTo(x, y);
        context.stroke();
        context.fillStyle = context.strokeStyle;
        context.beginPath();
        context.arc(x, y, n > 10 ? 4 : 8, 0, 2 * Math.PI);
        context.fill();
        if (n <= 10) {
          context.font = canvasFont(theme, 600, 16);
          context.fillText(
            String(i + 1),
            cx + (length + 16) * Math.cos(angle) - 5,
            cy - (length + 16) * Math.sin(angle) + 5,
          );
        }
      }

      const { t_fault: tFault, t_clear: tClear } = params;
      const faulted = tClear > tFault && t >= tFault && t < tClear;
      const cleared = tClear > tFault && t >= tClear;
      context.textBaseline = 'top';
      context.font = canvasFont(theme, 600, 18);
      context.fillStyle = faulted ? theme.danger : theme.ink;
      context.fillText(
        faulted
          ? `FAULT: lines × ${params.fault_factor}`
          : cleared
            ? 'fault cleared'
            : tClear > tFault
              ? `fault at t = ${tFault} s`
              : 'no fault',
        12,
        10,
      );
      context.fillStyle = theme.ink;
      context.font = canvasFont(theme, 500, 16);
      if (n === 2)
        context.fillText(
          `δ₁₂ = ${formatNumber(state[DELTA]! - state[DELTA + 1]!, 4)} rad = ${degrees(state[DELTA]! - state[DELTA + 1]!).toFixed(1)}°`,
          12,
          34,
        );
      context.fillStyle = GENERATOR;
      context.fillText('● generators (odd)', stage.width - 170, 10);
      context.fillStyle = LOAD;
      context.fillText('● loads (even)', stage.width - 170, 32);
      context.fillStyle = theme.muted;
      context.fillText('phasors rotate with δᵢ: the frame turns at the nominal frequency', 12, stage.height - 26);
    },
    describe({ observable }) {
      return `Machines 1 and 2 are δ12 = ${formatNumber(observable('delta12'), 4)} rad apart`;
    },
    plots: [
      {
        kind: 'series',
        id: 'delta12',
        title: 'Angle difference δ₁₂ = δ₁ − δ₂',
        columns: ['delta12'],
        labels: ['δ₁₂'],
        yLabel: 'δ₁₂ (rad)',
        layout: faultBand,
      },
      {
        kind: 'custom',
        id: 'frequencies',
        title: 'Frequency deviations Δωᵢ',
        xLabel: 't (s)',
        yLabel: 'Δω (rad/s)',
        legend: true,
        layout: faultBand,
        traces({ history, params }) {
          const { n } = params;
          const t = history.column('t', history.length, 600);
          const colours = [GENERATOR, LOAD];
          return Array.from({ length: n }, (_, i) => ({
            type: 'scatter',
            mode: 'lines',
            name: `Δω${i + 1}`,
            x: t,
            y: history.column(`domega_${i + 1}`, history.length, 600),
            line: { color: colours[i % 2], width: n > 6 ? 1.2 : 2.5, dash: i < 2 ? 'solid' : 'dot' },
            showlegend: i < 8,
          }));
        },
      },
      {
        kind: 'custom',
        id: 'equal-area',
        title: 'Power–angle curve and equal areas',
        xLabel: 'δ₁₂ (rad)',
        yLabel: 'power (p.u.)',
        legend: true,
        // Room above the curve for a one-row legend inside the plot; the curves are labelled where they run.
        layout: (p) => {
          const a = Math.max(p.a12, 0.1);
          const f = p.fault_factor;
          const label = (x: number, y: number, text: string, color: string) => ({
            x,
            y,
            text,
            showarrow: false,
            font: { size: 13, color },
            xanchor: 'left',
            yanchor: 'bottom',
          });
          return {
            yaxis: { range: [-0.05 * a, 1.9 * a] },
            xaxis: { range: [0, Math.PI] },
            legend: {
              orientation: 'v',
              x: 0.99,
              xanchor: 'right',
              y: 0.99,
              yanchor: 'top',
              bgcolor: translucent(theme.background, 0.85),
              font: { size: 12 },
            },
            annotations: [
              label(0.15, 0.62 * a, 'a₁₂ sin δ', theme.ink),
              label(2.75, Math.abs(criterion(p)?.peq ?? 0), 'P', theme.accent),
              label(Math.PI / 2 - 0.3, f * a, `fault: ${f}·a₁₂ sin δ`, theme.danger),
            ],
          };
        },
        traces({ history, events, params }) {
          if (params.n !== 2)
            return [
              {
                type: 'scatter',
                mode: 'text',
                x: [1.5],
                y: [0.5],
                text: ['The equal-area criterion is for two machines'],
                textfont: { size: 15, color: theme.muted },
              },
            ];
          const { a12: a, fault_factor: f } = params;
          const c = criterion(params);
          if (!c)
            return [
              {
                type: 'scatter',
                mode: 'text',
                x: [1.5],
                y: [0.5],
                text: ['No equilibrium: P exceeds what the line carries'],
                textfont: { size: 15, color: theme.muted },
              },
            ];
          const sign = c.peq < 0 ? -1 : 1;
          const p = Math.abs(c.peq);
          const d0 = Math.abs(c.delta0);
          const dMax = Math.abs(c.deltaMax);
          const grid = (from: number, to: number, count = 80) =>
            Array.from({ length: count + 1 }, (_, i) => from + ((to - from) * i) / count);
          const x = grid(0, Math.PI, 180);
          const traces: object[] = [];
          // The clearing angle: recorded at the clear event, or where the machine is now while faulted.
          const clear = events.find((event) => event.name === 'clear');
          const now = history.length > 0 ? sign * history.at(history.length - 1, history.index('delta12')) : d0;
          const fault = events.find((event) => event.name === 'fault');
          const clearing = clear ? sign * clear.values.delta12! : fault ? now : null;
          if (clearing !== null && clearing > d0) {
            const gained = grid(d0, Math.min(clearing, Math.PI));
            traces.push(
              {
                type: 'scatter',
                mode: 'lines',
                x: gained,
                y: gained.map(() => p),
                line: { width: 0 },
                showlegend: false,
                hoverinfo: 'skip',
              },
              {
                type: 'scatter',
                mode: 'lines',
                name: 'gained (accelerating area)',
                x: gained,
                y: gained.map((d) => f * a * Math.sin(d)),
                fill: 'tonexty',
                fillcolor: translucent(theme.danger, 0.35),
                line: { width: 0 },
              },
            );
          }
          const from = clearing !== null && clearing > d0 ? Math.min(clearing, dMax) : d0;
          const available = grid(from, dMax);
          traces.push(
            {
              type: 'scatter',
              mode: 'lines',
              x: available,
              y: available.map(() => p),
              line: { width: 0 },
              showlegend: false,
              hoverinfo: 'skip',
            },
            {
              type: 'scatter',
              mode: 'lines',
              name: 'available (decelerating area)',
              x: available,
              y: available.map((d) => a * Math.sin(d)),
              fill: 'tonexty',
              fillcolor: translucent(theme.good, 0.3),
              line: { width: 0 },
            },
            {
              type: 'scatter',
              mode: 'lines',
              name: 'a₁₂ sin δ',
              x,
              y: x.map((d) => a * Math.sin(d)),
              line: { color: theme.ink, width: 2.5 },
              showlegend: false,
            },
            {
              type: 'scatter',
              mode: 'lines',
              name: `fault: ${f} a₁₂ sin δ`,
              x,
              y: x.map((d) => f * a * Math.sin(d)),
              line: { color: theme.danger, width: 2, dash: 'dash' },
              showlegend: false,
            },
            {
              type: 'scatter',
              mode: 'lines',
              name: `P = ${formatNumber(p, 3)}`,
              x: [0, Math.PI],
              y: [p, p],
              line: { color: theme.accent, width: 2 },
              showlegend: false,
            },
          );
          if (c.criticalAngle !== null) {
            const critical = Math.abs(c.criticalAngle);
            traces.push({
              type: 'scatter',
              mode: 'lines',
              name: `δc ${degrees(critical).toFixed(1)}°`,
              x: [critical, critical],
              y: [0, a * 1.05],
              line: { color: theme.mark, width: 2, dash: 'dot' },
            });
          }
          const wrapped = now - 2 * Math.PI * Math.floor(now / (2 * Math.PI));
          traces.push({
            type: 'scatter',
            mode: 'markers',
            name: 'now',
            showlegend: false,
            x: [wrapped],
            y: [a * Math.sin(wrapped) * (fault && !clear ? f : 1)],
            marker: { color: theme.ink, size: 11 },
          });
          return traces;
        },
      },
      { kind: 'drift', id: 'energy', title: 'Energy drift (conserved only without damping or fault)', columns: ['E'] },
    ],
    equations: [
      String.raw`M_i\,\ddot\delta_i + D_i\,\dot\delta_i = P_i - \sum_j a_{ij}\sin(\delta_i - \delta_j),\qquad a_{ij} \to f\,a_{ij}\ \text{for } t_\text{fault} \le t < t_\text{clear}`,
      String.raw`M_\text{eq}\,\ddot\delta_{12} = P_\text{eq} - a_{12}\sin\delta_{12},\quad M_\text{eq} = \frac{M_1M_2}{M_1+M_2},\quad P_\text{eq} = \frac{M_2P_1 - M_1P_2}{M_1+M_2}\quad (D = 0)`,
      String.raw`\cos\delta_c = (\pi - 2\delta_0)\sin\delta_0 - \cos\delta_0,\qquad t_c = \sqrt{\frac{2M_\text{eq}(\delta_c - \delta_0)}{P_\text{eq}}}\qquad (f = 0)`,
      String.raw`E = \sum_i \tfrac12 M_i\,\Delta\omega_i^2 - \sum_i P_i\,\delta_i + \sum_{i<j} a_{ij}\left(1 - \cos(\delta_i - \delta_j)\right)`,
    ],
    notes(p, analysis) {
      const f = (v: number) => formatNumber(v, 4);
      const c = analysis.equalArea;
      const duration = p.t_clear - p.t_fault;
      const { synchronous } = analysis;
      let criterionText: string;
      if (p.n !== 2)
        criterionText =
          '<p>With more than two machines there is no single power–angle curve: watch the frequency deviations.</p>';
      else if (!c)
        criterionText =
          '<p data-testid="cct">No equilibrium: |P<sub>eq</sub>| ≥ a₁₂, so there is no operating point to lose.</p>';
      else if (c.criticalTime === null)
        criterionText = `<p data-testid="cct">δ₀ = ${f(c.delta0)} rad. The faulted lines still hold the machine before π − δ₀: it stays synchronous however long the fault lasts (for D = 0).</p>`;
      else {
        const verdict =
          duration <= 0
            ? 'There is no fault in this run.'
            : duration < c.criticalTime
              ? `This fault lasts ${f(duration)} s, less than t<sub>c</sub>: the machines should stay in step.`
              : `This fault lasts ${f(duration)} s, longer than t<sub>c</sub>: without damping they slip.`;
        criterionText = `<p data-testid="cct">Equal-area criterion (D = 0): δ₀ = ${f(c.delta0)} rad, <b>critical clearing angle δc = ${f(c.criticalAngle!)} rad (${degrees(c.criticalAngle!).toFixed(1)}°)</b>,
          <b>critical clearing time t<sub>c</sub> = ${f(c.criticalTime)} s</b> after the fault starts. ${verdict}</p>`;
      }
      return `<h3>Transient stability</h3>
        ${synchronous ? '' : '<p><b>No synchronous state exists for these powers: the run starts at δ = 0.</b></p>'}
        ${criterionText}
        <p>The run starts in the synchronous steady state (the power flow solved by Newton's method). During the fault
        the lines carry f times their capacity; the machine accelerates and gains the red area, and after clearing
        the line takes it back while δ₁₂ stays below π − δ₀ (the green area). Damping helps, so a run with D &gt; 0
        survives a little beyond t<sub>c</sub>. The engine stops its step at t_fault and t_clear and restarts there.</p>`;
    },
  };
};
