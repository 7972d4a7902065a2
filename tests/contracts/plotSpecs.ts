import type { ModelEntry } from '../../src/models/registry';
import type { PlotSpec } from '../../src/ui/plots';

/** The plots a model's page draws: the one step that depends on how a view is made. */
export async function plotSpecsOf(entry: ModelEntry): Promise<readonly PlotSpec[]> {
  return (await entry.loadView()).plots;
}
