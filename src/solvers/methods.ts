import type { MethodName } from '../core/model';
import { dop853 } from './dop853';
import { dormandPrince54 } from './dormandPrince54';
import { rk4 } from './rk4';
import type { Tableau } from './tableau';
import { vern7 } from './vern7';
import { vern9 } from './vern9';

export const methods: Record<MethodName, Tableau> = { rk4, dopri5: dormandPrince54, dop853, vern7, vern9 };
export const methodNames = Object.keys(methods) as MethodName[];
