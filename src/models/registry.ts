import type { OdeModel } from '../core/model';
import { parabolaBall } from './parabola-ball/model';
import { pulleyChaos } from './pulley-chaos/model';

/** Every model of the lab, in catalogue order. Adding a model is a folder and one line here. */
export const models: readonly OdeModel[] = [parabolaBall, pulleyChaos];

export function findModel(id: string): OdeModel | undefined {
  return models.find((model) => model.id === id);
}
