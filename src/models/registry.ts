import type { Analysis, Model, ParamValues } from '../core/model';
import { checkParamNames } from '../store/urlState';
import type { ViewFactory } from '../ui/modelView';
import { bouncingBall } from './bouncing-ball/model';
import { bouncingPendulum } from './bouncing-pendulum/model';
import { building } from './building/model';
import { dcMotor } from './dc-motor/model';
import { doublePendulum } from './double-pendulum/model';
import { finiteDifference } from './finite-difference/model';
import { heatPlate } from './heat-plate/model';
import { kuramoto } from './kuramoto/model';
import { lennardJones } from './lennard-jones/model';
import { msd } from './msd/model';
import { powerGrid } from './power-grid/model';
import { parabolaBall } from './parabola-ball/model';
import { pendulum } from './pendulum/model';
import { pulleyChaos } from './pulley-chaos/model';
import { reactionKinetics } from './reaction-kinetics/model';
import { tank } from './tank/model';
import { twoCarts } from './two-carts/model';
import { viscoelastic } from './viscoelastic/model';

export interface ModelEntry {
  readonly model: Model;
  /** The view's factory loads only on the page (the worker and the command line never call this). */
  readonly loadView: () => Promise<ViewFactory>;
}

/**
 * A model with its view factory, which must be typed for the model's parameter record and analysis.
 * The page holds them erased: it calls the factory with a context whose params() are this model's.
 */
function entry<P extends ParamValues, A extends Analysis>(
  model: Model<P, A>,
  loadView: () => Promise<ViewFactory<P, A>>,
): ModelEntry {
  return { model, loadView: loadView as unknown as () => Promise<ViewFactory> };
}

/** Every model of the lab, in catalogue order. Adding a model is a folder and one line here. */
export const entries: readonly ModelEntry[] = [
  entry(parabolaBall, () => import('./parabola-ball/view').then((m) => m.createView)),
  entry(pulleyChaos, () => import('./pulley-chaos/view').then((m) => m.createView)),
  entry(msd, () => import('./msd/view').then((m) => m.createView)),
  entry(pendulum, () => import('./pendulum/view').then((m) => m.createView)),
  entry(doublePendulum, () => import('./double-pendulum/view').then((m) => m.createView)),
  entry(bouncingBall, () => import('./bouncing-ball/view').then((m) => m.createView)),
  entry(bouncingPendulum, () => import('./bouncing-pendulum/view').then((m) => m.createView)),
  entry(twoCarts, () => import('./two-carts/view').then((m) => m.createView)),
  entry(building, () => import('./building/view').then((m) => m.createView)),
  entry(dcMotor, () => import('./dc-motor/view').then((m) => m.createView)),
  entry(kuramoto, () => import('./kuramoto/view').then((m) => m.createView)),
  entry(powerGrid, () => import('./power-grid/view').then((m) => m.createView)),
  entry(tank, () => import('./tank/view').then((m) => m.createView)),
  entry(lennardJones, () => import('./lennard-jones/view').then((m) => m.createView)),
  entry(viscoelastic, () => import('./viscoelastic/view').then((m) => m.createView)),
  entry(heatPlate, () => import('./heat-plate/view').then((m) => m.createView)),
  entry(reactionKinetics, () => import('./reaction-kinetics/view').then((m) => m.createView)),
  entry(finiteDifference, () => import('./finite-difference/view').then((m) => m.createView)),
];

export const models: readonly Model[] = entries.map((entry) => entry.model);
models.forEach(checkParamNames);

export function findModel(id: string): Model | undefined {
  return models.find((model) => model.id === id);
}

/** The model by id with its code loaded (see ModelInfo.load): how every runner gets hold of one. */
export async function loadedModel(id: string): Promise<Model | undefined> {
  const model = findModel(id);
  await model?.load?.();
  return model;
}

/** Every model's code loaded: the command line and the tests, which may run any of them. */
export async function loadAllModels(): Promise<void> {
  await Promise.all(models.flatMap((model) => (model.load ? [model.load()] : [])));
}

export function findEntry(id: string): ModelEntry | undefined {
  return entries.find((entry) => entry.model.id === id);
}
