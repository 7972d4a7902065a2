import { escapeHtml, formatNumber } from '../../ui/dom';
import type { ViewFactory } from '../../ui/modelView';
import type { PlotData } from '../../ui/plots';
import { log10 } from '../../core/libm';
import { canvasFont, canvasLine } from '../../ui/theme';
import { type DifferenceAnalysis, SCHEMES, type Scheme } from './differences';
import { type DifferenceParams, loaded } from './model';

/** The step the stage draws the secants at: large enough for each to stand apart from the tangent. */
const STAGE_H = 0.5;
/** The stage's world: a unit-high box, wider than high; f is scaled into it. */
const WORLD = { xMin: 0, xMax: 1.6, yMin: 0, yMax: 1 } as const;
/** Room around the curve inside the world (fractions of its height and width). */
const MARGIN_Y = 0.12;
const MARGIN_X = 0.06;
/** Samples of f across the stage. */
const CURVE_POINTS = 240;

const SCHEME_LABEL: Readonly<Record<Scheme, string>> = {
  forward: 'forward',
  backward: 'backward',
  central: 'central',
  central2: 'central, f″',
  richardson: 'Richardson',
};

/** The h and |error| columns of the table as plot coordinates: zero errors (a quotient exact here) stay off a log axis. */
function errorTrace(data: PlotData<DifferenceParams>, scheme: Scheme) {
  const h = data.history.column('h');
  const error = data.history.column(scheme);
  return { x: h, y: error.map((value) => (value > 0 ? value : null)) };
}

export const createView: ViewFactory<DifferenceParams, DifferenceAnalysis> = ({ theme }) => {
  const colourOf = (scheme: Scheme) => theme.series[SCHEMES.indexOf(scheme) % theme.series.length]!;
  return {
    world: () => WORLD,
    draw({ stage, params }) {
      const context = stage.begin(theme.background);
      const { f, derivative } = loaded().differentiated(params.f);
      const x0 = params.x0;
      const slope = derivative(1)!(x0);
      const here = f(x0);
      // f over [x0 − 1, x0 + 1], every point the table reads, scaled into the world.
      const xs = Array.from({ length: CURVE_POINTS + 1 }, (_, i) => x0 - 1 + (2 * i) / CURVE_POINTS);
      // A pole between the stencils' points (1/(x − 1.3) at x₀ = 1) breaks the curve there.
      const ys = xs.map(f);
      const finite = ys.filter((y) => Number.isFinite(y));
      const low = Math.min(...finite);
      const high = Math.max(...finite);
      const span = high - low || 1;
      const sx = (x: number) =>
        stage.screenX(WORLD.xMin + MARGIN_X + ((x - (x0 - 1)) / 2) * (WORLD.xMax - 2 * MARGIN_X));
      const sy = (y: number) => stage.screenY(WORLD.yMin + MARGIN_Y + ((y - low) / span) * (WORLD.yMax - 2 * MARGIN_Y));
      const line = (xa: number, ya: number, xb: number, yb: number) => {
        context.beginPath();
        context.moveTo(sx(xa), sy(ya));
        context.lineTo(sx(xb), sy(yb));
        context.stroke();
      };

      // The tangent, the exact slope, dashed across the whole stage.
      context.save();
      context.setLineDash([8, 6]);
      context.strokeStyle = theme.muted;
      context.lineWidth = canvasLine(theme, 2);
      line(x0 - 1, here - slope, x0 + 1, here + slope);
      context.restore();
      // The curve.
      context.strokeStyle = theme.strong;
      context.lineWidth = canvasLine(theme, 3);
      context.beginPath();
      let drawing = false;
      xs.forEach((x, i) => {
        const y = ys[i]!;
        if (!Number.isFinite(y)) drawing = false;
        else if (drawing) context.lineTo(sx(x), sy(y));
        else {
          context.moveTo(sx(x), sy(y));
          drawing = true;
        }
      });
      context.stroke();
      // The secants of the three first-derivative quotients at h = STAGE_H.
      const right = f(x0 + STAGE_H);
      const left = f(x0 - STAGE_H);
      context.lineWidth = canvasLine(theme, 2.5);
      context.strokeStyle = colourOf('forward');
      line(x0, here, x0 + STAGE_H, right);
      context.strokeStyle = colourOf('backward');
      line(x0 - STAGE_H, left, x0, here);
      context.strokeStyle = colourOf('central');
      line(x0 - STAGE_H, left, x0 + STAGE_H, right);
      for (const [x, y] of [
        [x0 - STAGE_H, left],
        [x0, here],
        [x0 + STAGE_H, right],
      ] as const) {
        context.beginPath();
        context.arc(sx(x), sy(y), 5 * theme.strokeScale, 0, 2 * Math.PI);
        context.fillStyle = theme.ink;
        context.fill();
      }
      // What the lines are, with the slopes they stand for.
      const q = loaded().quotients(f, x0, STAGE_H);
      context.font = canvasFont(theme, 600, 14);
      context.textBaseline = 'top';
      const rows: [string, string][] = [
        [theme.muted, `tangent f′(x₀) = ${formatNumber(slope, 5)}`],
        [colourOf('forward'), `forward ${formatNumber(q.forward, 5)}`],
        [colourOf('backward'), `backward ${formatNumber(q.backward, 5)}`],
        [colourOf('central'), `central ${formatNumber(q.central, 5)}`],
      ];
      const rowHeight = 18 * theme.textScale;
      context.fillStyle = theme.ink;
      context.fillText(`secants at h = ${STAGE_H}, x₀ = ${formatNumber(x0, 4)}`, 10, 8);
      rows.forEach(([colour, label], i) => {
        context.fillStyle = colour;
        context.fillText(label, 10, 8 + (i + 1) * rowHeight);
      });
    },
    plots: [
      {
        kind: 'custom',
        id: 'errors',
        title: '|error| against the step h',
        xLabel: 'h',
        yLabel: '|error|',
        logX: true,
        logY: true,
        legend: true,
        traces(data) {
          const analysis = loaded().differenceAnalysis(data.params.f, data.params.x0, data.params.per_decade);
          return SCHEMES.flatMap((scheme) => {
            const colour = colourOf(scheme);
            const curve = {
              type: 'scatter',
              mode: 'lines',
              name: SCHEME_LABEL[scheme],
              legendgroup: scheme,
              ...errorTrace(data, scheme),
              line: { color: colour, width: 2.5 },
            };
            const best = analysis.h_opt[scheme];
            if (best === undefined) return [curve];
            // The theoretical optimum, at the height of the table's error at the nearest step.
            const { x, y } = errorTrace(data, scheme);
            let nearest = 0;
            x.forEach((h, i) => {
              if (Math.abs(log10(h / best)) < Math.abs(log10(x[nearest]! / best))) nearest = i;
            });
            const marker = {
              type: 'scatter',
              mode: 'markers',
              name: `${SCHEME_LABEL[scheme]}: h_opt = ${formatNumber(best, 2)}`,
              legendgroup: scheme,
              showlegend: false,
              x: [best],
              y: [y[nearest] ?? null],
              marker: { color: colour, size: 11, symbol: 'diamond', line: { color: theme.background, width: 1 } },
            };
            return [curve, marker];
          });
        },
      },
      {
        kind: 'custom',
        id: 'local-slopes',
        title: 'Slope of log|error| against log h, over a decade',
        xLabel: 'h',
        yLabel: 'slope',
        logX: true,
        legend: true,
        traces(data) {
          const h = data.history.column('h');
          return SCHEMES.map((scheme) => ({
            type: 'scatter',
            mode: 'lines',
            name: SCHEME_LABEL[scheme],
            x: h,
            y: loaded().windowSlopes(h, data.history.column(scheme), data.params.per_decade + 1),
            line: { color: colourOf(scheme), width: 2 },
          }));
        },
        // The orders 1, 2 and 4 on the right, round-off's −1 and −2 on the left.
        layout: () => ({ yaxis: { range: [-3, 5], dtick: 2 } }),
      },
    ],
    equations: [
      String.raw`D_+ = \frac{f(x_0+h) - f(x_0)}{h} = f'(x_0) + \tfrac{h}{2} f''(x_0) + O(h^2)`,
      String.raw`D_- = \frac{f(x_0) - f(x_0-h)}{h} = f'(x_0) - \tfrac{h}{2} f''(x_0) + O(h^2)`,
      String.raw`D_0 = \frac{f(x_0+h) - f(x_0-h)}{2h} = f'(x_0) + \tfrac{h^2}{6} f'''(x_0) + O(h^4)`,
      String.raw`D_2 = \frac{f(x_0+h) - 2f(x_0) + f(x_0-h)}{h^2} = f''(x_0) + \tfrac{h^2}{12} f^{(4)}(x_0) + O(h^4)`,
      String.raw`R = \frac{4 D_0(h/2) - D_0(h)}{3} = f'(x_0) - \tfrac{h^4}{480} f^{(5)}(x_0) + O(h^6)`,
      String.raw`|\text{error}| \lesssim c\,|f^{(k)}|\,h^{p} + r\,u\,|f|/h^{q},\qquad u = 2^{-53}`,
    ],
    notes(p, analysis) {
      const rows = SCHEMES.map((scheme) => {
        const fit = analysis.fits[scheme];
        const best = analysis.h_opt[scheme];
        const floor = analysis.floor[scheme];
        return `<tr><th scope="row">${SCHEME_LABEL[scheme]}</th><td>${analysis.orders[scheme]}</td>
          <td>${fit ? `${fit.slope.toFixed(3)} <small>(h ${formatNumber(fit.range[0], 2)} to ${formatNumber(fit.range[1], 2)})</small>` : '—'}</td>
          <td>${best === undefined ? '—' : formatNumber(best, 3)}</td>
          <td>${formatNumber(floor.error, 2)} <small>at h = ${formatNumber(floor.h, 2)}</small></td></tr>`;
      }).join('');
      return `<h3>The exact derivatives</h3>
        <p>f(x) = <code>${escapeHtml(p.f)}</code>, differentiated symbolically:
          f′(x) = <code>${escapeHtml(analysis.derivative)}</code>, f″(x) = <code>${escapeHtml(analysis.derivative2)}</code>.
          At x₀ = ${formatNumber(p.x0, 6)}: f′ = ${formatNumber(analysis.exact, 10)}, f″ = ${formatNumber(analysis.exact2, 10)}.</p>
        <h3>What the table shows</h3>
        <table class="matrix"><caption>Order, fitted slope, optimal h and the floor of each scheme</caption>
          <thead><tr><th scope="col">scheme</th><th scope="col">order</th><th scope="col">fitted slope</th><th scope="col">h<sub>opt</sub></th><th scope="col">smallest |error|</th></tr></thead>
          <tbody>${rows}</tbody></table>
        <p>A slope is fitted where h ≤ 0.1 and the error is at least a thousand times the round-off it could hold,
          so truncation alone makes it. h<sub>opt</sub> (the diamonds) balances the leading truncation term
          against the worst-case round-off u|f|; a dash means that term vanishes at x₀ (the scheme is
          better than its order there), or that f and x₀f′ both vanish, leaving round-off nothing to scale with. Below h<sub>opt</sub> the error grows again as h shrinks: each value of f
          is off by about u|f|, and the quotient divides that by h (by h² for f″).</p>`;
    },
    describe({ params }) {
      const analysis = loaded().differenceAnalysis(params.f, params.x0, params.per_decade);
      const slopes = SCHEMES.map(
        (scheme) => `${SCHEME_LABEL[scheme]} ${analysis.slopes[scheme]?.toFixed(2) ?? 'no truncation range'}`,
      );
      return `f(x) = ${params.f} near x₀ = ${formatNumber(params.x0, 4)} with its tangent and three secants at h = ${STAGE_H}. Fitted slopes: ${slopes.join(', ')}`;
    },
  };
};
