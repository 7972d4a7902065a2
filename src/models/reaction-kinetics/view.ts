import { escapeHtml, formatNumber } from '../../ui/dom';
import type { ViewFactory } from '../../ui/modelView';
import { canvasFont, canvasLine } from '../../ui/theme';
import type { ReactionAnalysis } from './kinetics';
import { type ReactionParams, loaded } from './model';

const networkOf = (text: string) => loaded().networkOf(text);

/** The stoichiometric matrix as a table: a row a species, a column a reaction. */
function matrixTable(analysis: ReactionAnalysis): string {
  const head = analysis.reactions.map(
    (reaction, j) => `<th scope="col" title="${escapeHtml(reaction)}">r${j + 1}</th>`,
  );
  const rows = analysis.species.map(
    (name, i) =>
      `<tr><th scope="row">${escapeHtml(name)}</th>${analysis.stoichiometry[i]!.map((nu) => `<td>${nu}</td>`).join('')}</tr>`,
  );
  return `<table class="matrix" data-testid="stoichiometry"><caption>Stoichiometric matrix N (rank ${analysis.rank})</caption>
    <thead><tr><th scope="col">species</th>${head.join('')}</tr></thead><tbody>${rows.join('')}</tbody></table>`;
}

/**
 * Each species as a bar of its concentration, on a scale that holds the largest seen in the run,
 * with its value; under them the conserved totals. The curves are in the plots.
 */
export const createView: ViewFactory<ReactionParams, ReactionAnalysis> = ({ theme }) => {
  let largest = 0;
  return {
    world: (p) => ({ xMin: 0, xMax: 10, yMin: 0, yMax: Math.max(4, networkOf(p.network).species.length + 1) }),
    draw({ stage, state, params, t, observables }) {
      const context = stage.begin(theme.background);
      const species = networkOf(params.network).species;
      if (t === 0) largest = 0;
      for (const value of state) largest = Math.max(largest, value);
      const full = largest > 0 ? largest : 1;
      const rows = Math.max(4, species.length + 1);
      // The bars, then each value beside its bar's track (not on the fill, where ink would not read).
      const left = 1.6;
      const right = 6.6;
      context.font = canvasFont(theme, 600, 15);
      context.textBaseline = 'middle';
      species.forEach((name, i) => {
        const y = rows - 1 - i;
        const value = state[i] ?? 0;
        const length = (Math.max(0, value) / full) * (right - left);
        context.fillStyle = theme.series[i % theme.series.length]!;
        context.fillRect(
          stage.screenX(left),
          stage.screenY(y + 0.3),
          stage.screenX(left + length) - stage.screenX(left),
          stage.screenY(y - 0.3) - stage.screenY(y + 0.3),
        );
        context.strokeStyle = theme.muted;
        context.lineWidth = canvasLine(theme, 1);
        context.strokeRect(
          stage.screenX(left),
          stage.screenY(y + 0.3),
          stage.screenX(right) - stage.screenX(left),
          stage.screenY(y - 0.3) - stage.screenY(y + 0.3),
        );
        context.fillStyle = theme.ink;
        context.textAlign = 'right';
        context.fillText(name, stage.screenX(left - 0.2), stage.screenY(y));
        context.textAlign = 'left';
        context.fillText(`${formatNumber(value, 4)} mol/m³`, stage.screenX(right + 0.2), stage.screenY(y));
      });
      context.textAlign = 'left';
      context.fillStyle = theme.ink;
      context.fillText(
        `conservation drift ${formatNumber(observables[0] ?? 0, 2)}`,
        stage.screenX(left),
        stage.screenY(0.4),
      );
    },
    plots: [
      {
        kind: 'series',
        id: 'concentrations',
        title: 'Concentrations c(t)',
        columns: [],
        columnsFor: (p) => networkOf(p.network).species,
        yLabel: 'c (mol/m³)',
      },
      {
        kind: 'series',
        id: 'concentrations-log',
        title: 'Concentrations against log t',
        columns: [],
        columnsFor: (p) => networkOf(p.network).species,
        yLabel: 'c (mol/m³)',
        logT: true,
      },
      {
        kind: 'series',
        id: 'conservation',
        title: 'Drift of the conservation laws',
        columns: ['conservation_drift'],
        labels: ['largest |Δ(mᵀc)| / mᵀc₀'],
        yLabel: 'relative drift',
      },
    ],
    equations: [
      String.raw`\frac{dc}{dt} = N\,r(c, T),\qquad r_j = k_j \prod_i c_i^{\nu_{ij}}\ \text{(mass action)}`,
      String.raw`k_j = A_j\,e^{-E_{a,j}/(R T)},\qquad m^\mathsf{T} N = 0 \Rightarrow m^\mathsf{T} c = \text{const}`,
    ],
    notes(_p, analysis) {
      const laws =
        analysis.conservation_laws.length === 0
          ? '<li>No conservation law: every combination of the species changes.</li>'
          : analysis.conservation_laws.map((law) => `<li><b>${escapeHtml(law)}</b> stays constant.</li>`).join('');
      return `<h3>The network</h3>
        ${matrixTable(analysis)}
        <p>${analysis.species.length} species, ${analysis.reactions.length} reactions, rank ${analysis.rank}:
          ${analysis.species.length - analysis.rank} conservation law${analysis.species.length - analysis.rank === 1 ? '' : 's'}
          (a basis of the left null space of N).</p>
        <ul>${laws}</ul>
        <p>${
          analysis.first_order
            ? 'Every reaction is of first order: dc/dt = K c, and the exact c(t) = e<sup>Kt</sup>c₀ is dashed beside each curve.'
            : 'Not every reaction is of first order, so there is no matrix exponential to compare with.'
        }</p>`;
    },
    describe({ state, params }) {
      const species = networkOf(params.network).species;
      return `Concentrations: ${species.map((name, i) => `${name} ${formatNumber(state[i] ?? 0, 3)}`).join(', ')} mol/m³.`;
    },
  };
};
