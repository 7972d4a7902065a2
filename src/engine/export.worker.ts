/// <reference lib="webworker" />
import { loadedModel } from '../models/registry';
import { type ExportFiles, type ExportRecipe, exportRun } from './exportRecipe';

/** One export a message: the run is made again from t = 0 here, off the page's thread. */
export interface ExportRequest {
  readonly request: number;
  readonly recipe: ExportRecipe;
}

export type ExportAnswer =
  | { readonly kind: 'progress'; readonly request: number; readonly t: number }
  | ({ readonly kind: 'done'; readonly request: number } & ExportFiles)
  | { readonly kind: 'error'; readonly request: number; readonly message: string };

/** Progress is posted at most this often (ms), so a long run does not flood the page. */
const PROGRESS_MS = 200;

const scope = self as unknown as DedicatedWorkerGlobalScope;
const post = (answer: ExportAnswer) => scope.postMessage(answer);

scope.onmessage = async (event: MessageEvent<ExportRequest>) => {
  const { request, recipe } = event.data;
  try {
    const model = await loadedModel(recipe.modelId);
    if (!model) throw new Error(`unknown model ${recipe.modelId}`);
    let posted = performance.now();
    const files = exportRun(model, recipe, (t) => {
      const now = performance.now();
      if (now - posted < PROGRESS_MS) return;
      posted = now;
      post({ kind: 'progress', request, t });
    });
    post({ kind: 'done', request, ...files });
  } catch (error) {
    post({ kind: 'error', request, message: error instanceof Error ? error.message : String(error) });
  }
};
