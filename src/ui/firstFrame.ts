import { type ParamValues, observableNamesOf, stateNamesOf } from '../core/model';
import type { ModelEntry } from '../models/registry';
import type { DrawInput } from './modelView';
import { SampleHistory } from './sampleHistory';
import type { Stage } from './stage';

/**
 * A model's state at t = 0 from `params`, as its view draws a frame: what a run starts from, with no
 * trail. `columns` names the (empty) history's columns: a page's, where its companion's join in.
 */
export function firstFrame(
  model: ModelEntry['model'],
  stage: Stage,
  params: ParamValues,
  columns: readonly string[] = ['t', ...stateNamesOf(model, params), ...observableNamesOf(model, params)],
): DrawInput {
  const observables = new Float64Array(observableNamesOf(model, params).length);
  let state: Float64Array;
  if (model.kind === 'ode') {
    const system = model.create(params);
    state = system.initialState();
    system.observe(
      0,
      state,
      observables,
      Int32Array.from(system.modes ?? [], (mode) => mode.initial),
    );
  } else if (model.kind === 'field') {
    const system = model.create(params);
    state = system.state;
    system.observe(0, observables);
  } else {
    state = new Float64Array(0);
    const first = model.table(params)[0];
    if (first) observables.set(first.subarray(1));
  }
  const history = new SampleHistory(columns, 1);
  return { stage, t: 0, state, observables, companion: null, params, history };
}
