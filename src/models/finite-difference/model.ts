import type { TableModel } from '../../core/model';
import { type ParamsOf, defineParams, int, num, text } from '../../core/paramBuilders';
import type { DifferenceAnalysis } from './differences';

/**
 * The truncation and round-off error of difference quotients: |error| against the step h, from 1
 * down to 1e-12, of the forward, backward and central quotients of f′(x0), the central quotient of
 * f″(x0), and Richardson's extrapolation of the central one. A table over h, not a run in time.
 * The exact derivatives come from differentiating the typed f symbolically, which takes mathjs:
 * the computing half is differences.ts, which `load` brings in before anything reads values.
 */

let differences: typeof import('./differences') | null = null;

/** The computing half; every runner has awaited `load` before it reads a value. */
export function loaded(): typeof import('./differences') {
  if (!differences) throw new Error('finite-difference is used before its load() finished');
  return differences;
}

export const differenceParams = defineParams({
  f: text({
    label: 'Function f(x)',
    default: 'sin(x)',
    group: 'physical',
    check: (formula) => loaded().checkFunction(formula),
  }),
  x0: num({ label: 'Point x₀', min: -10, max: 10, default: 1, group: 'physical' }),
  per_decade: int({ label: 'Steps h per decade', min: 1, max: 50, default: 20, group: 'numerics' }),
});
export type DifferenceParams = ParamsOf<typeof differenceParams>;

const SCHEME_INFO = {
  forward: { label: '|error| of the forward difference (f(x₀+h) − f(x₀))/h', symbol: '|e_forward|', unit: '1' },
  backward: { label: '|error| of the backward difference (f(x₀) − f(x₀−h))/h', symbol: '|e_backward|', unit: '1' },
  central: { label: '|error| of the central difference (f(x₀+h) − f(x₀−h))/2h', symbol: '|e_central|', unit: '1' },
  central2: {
    label: '|error| of the central second difference (f(x₀+h) − 2f(x₀) + f(x₀−h))/h² of f″',
    symbol: '|e_central2|',
    unit: '1',
  },
  richardson: {
    label: '|error| of Richardson’s extrapolation (4D(h/2) − D(h))/3 of the central difference D',
    symbol: '|e_richardson|',
    unit: '1',
  },
} as const;

export const finiteDifference: TableModel<DifferenceParams, DifferenceAnalysis> = {
  kind: 'table',
  id: 'finite-difference',
  title: 'Finite differences: truncation against round-off',
  chapter: 'Appendix A',
  chapterTitle: 'Discretization',
  summary:
    'Type a function: the error of four difference quotients and Richardson’s extrapolation against the step h over twelve decades, their slopes 1, 1, 2, 2 and 4, and where round-off takes over.',
  tryThis: 'Type exp(x) or x^3 and watch where each curve turns: the round-off floor rises as h shrinks.',
  params: differenceParams.specs,
  presets: [
    { name: 'reader', label: 'The reader’s example: sin x at x₀ = 1', values: {} },
    { name: 'exponential', label: 'eˣ at x₀ = 0: every derivative is 1', values: { f: 'exp(x)', x0: 0 } },
    {
      name: 'inflection',
      label: 'sin x at an inflection point: f″(0) = 0, so forward and backward gain an order',
      values: { x0: 0 },
    },
    {
      name: 'quadratic',
      label: 'A parabola: the central difference is exact, only round-off is left',
      values: { f: '3x^2 - 2x + 1', x0: 2 },
    },
    { name: 'fast', label: 'A fast oscillation sin(20x): truncation lasts to smaller h', values: { f: 'sin(20x)' } },
  ],
  variable: 'h',
  stateNames: [],
  observableNames: ['forward', 'backward', 'central', 'central2', 'richardson'],
  observableInfo: SCHEME_INFO,
  invariants: [],
  eventNames: [],
  defaults: { tEnd: 0, every: 0 },
  async load() {
    differences ??= await import('./differences');
  },
  checkParams: (p) => loaded().problemOf(p.f, p.x0, p.per_decade),
  table: (p) => loaded().errorTable(p.f, p.x0, p.per_decade),
  analysis: (p) => loaded().differenceAnalysis(p.f, p.x0, p.per_decade),
};
