import type { ScriptSpec } from '../../scripts/spec';
import { GAS_CONSTANT, type ReactionParams, loaded } from './model';

/**
 * dc/dt = N r(c): one let a reaction (its net rate, as the model compiles it), one state c_X a
 * species X, the conservation laws' totals and their drift, and for first-order networks the exact
 * e^{Kt}c0 with K computed here.
 */
export const reactionScript: ScriptSpec<ReactionParams> = (p) => {
  const { networkFacts, firstOrderMatrix, scriptFormula } = loaded();
  const { network, stoichiometry, laws } = networkFacts(p);
  const concentrations = network.species.map((name) => `c_${name}`);
  const initial = network.species.map((name) => p[`c0_${name}`] ?? 0);
  const sum = (terms: string[]) => (terms.length === 0 ? '0' : terms.join(' + ').replaceAll('+ -', '- '));
  const weighted = (coefficients: readonly number[], names: readonly string[]) =>
    sum(coefficients.flatMap((m, i) => (m === 0 ? [] : [m === 1 ? names[i]! : `${m} * ${names[i]!}`])));
  const totals = laws.map((law) => weighted(law, concentrations));
  const initialTotals = laws.map((law) => law.reduce((total, m, i) => total + m * initial[i]!, 0));
  const scales = laws.map((law) => law.reduce((total, m, i) => total + Math.abs(m) * initial[i]!, 0));
  const drifts = totals.map((total, l) => `abs(${total} - ${initialTotals[l]}) / ${scales[l]! > 0 ? scales[l] : 1}`);
  const drift = drifts.length === 0 ? '0' : drifts.reduce((a, b) => `max(${a}, ${b})`);
  const K = firstOrderMatrix(p);
  const exactNames = network.species.map((name) => `exact_${name}`);
  return {
    constants: [
      { name: 'T', value: p.T, note: 'the temperature (K)' },
      { name: 'R', value: GAS_CONSTANT, note: 'the gas constant (J/(mol K))' },
      ...network.constants.map((constant) => ({
        name: `k_${constant.name}`,
        value: scriptFormula(network, constant.expression.node),
      })),
      ...network.species.map((name, i) => ({ name: `c0_${name}`, value: initial[i]! })),
    ],
    state: network.species.map((name, i) => ({
      name: concentrations[i]!,
      initial: `c0_${name}`,
      rate: weighted(
        stoichiometry[i]!,
        network.reactions.map((_, j) => `r_${j + 1}`),
      ),
    })),
    let: network.reactions.map((reaction, j) => ({ name: `r_${j + 1}`, expr: scriptFormula(network, reaction.rate) })),
    observables: [drift, ...totals, ...(K ? exactNames : [])],
    ...(K
      ? {
          exact: {
            names: exactNames,
            matrix: K.map((row) => row.map(String)),
            initial: network.species.map((name) => `c0_${name}`),
          },
        }
      : {}),
  };
};
