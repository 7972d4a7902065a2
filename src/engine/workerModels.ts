import type { Model } from '../core/model';

/**
 * The simulation worker's models, each fetched when first named. A worker runs one model, so its
 * script holds the engine alone and loads the named model's folder (its model.ts and what that
 * imports) by itself: with every model in it, the worker's script was 215 kB to fetch and compile
 * before the page's first frame, which waited on nothing else. A model's folder is its id, which
 * the registry's contract test holds for each model. The page, the command line and the other
 * workers take their models from the registry.
 */
const modelCode = import.meta.glob<Record<string, unknown>>('../models/*/model.ts');
const loaded = new Map<string, Model>();

const isModelNamed = (value: unknown, id: string): value is Model =>
  typeof value === 'object' && value !== null && 'kind' in value && (value as { id?: unknown }).id === id;

/** The model by id with its code loaded (ModelInfo.load too), once; rejects for an id with no folder. */
export async function loadWorkerModel(id: string): Promise<Model> {
  const known = loaded.get(id);
  if (known) return known;
  const code = modelCode[`../models/${id}/model.ts`];
  if (!code) throw new Error(`unknown model ${id}`);
  const model = Object.values(await code()).find((value) => isModelNamed(value, id));
  if (!model) throw new Error(`src/models/${id}/model.ts exports no model with the id ${id}`);
  await model.load?.();
  loaded.set(id, model);
  return model;
}

/** A model that loadWorkerModel has loaded, or undefined. */
export const workerModel = (id: string): Model | undefined => loaded.get(id);
