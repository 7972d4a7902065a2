import type { ModelInfo, ParamValues } from '../core/model';
import { log10, pow } from '../core/libm';

/**
 * When a run samples: every `every` seconds (perDecade 0), or, for a run over decades (Robertson's
 * network, from microseconds to 1e11 s), log-spaced: at 0, then at `every`·10^(k/perDecade) for
 * k = 0, 1, 2, …, perDecade samples a decade from `every` on. Both drivers and the headless runner
 * take sample times from here, so the page, the command line and the export sample alike.
 */
export interface Sampling {
  readonly every: number;
  /** 0: linear; otherwise the samples a decade of a log-spaced run. */
  readonly perDecade: number;
}

/** The time of sample `index` (sample 0 is at t = 0). */
export function sampleTime(index: number, { every, perDecade }: Sampling): number {
  if (perDecade === 0) return index * every;
  return index === 0 ? 0 : every * pow(10, (index - 1) / perDecade);
}

/** The number of samples from t = 0 to tEnd, both ends included where they fall on a sample. */
export function samplesTo(tEnd: number, sampling: Sampling): number {
  const { every, perDecade } = sampling;
  if (!(every > 0)) return 1;
  if (perDecade > 0 && tEnd < every) return 1;
  let count = perDecade === 0 ? Math.floor(tEnd / every) + 1 : 2 + Math.floor(perDecade * log10(tEnd / every));
  if (!Number.isFinite(count)) return count;
  // A quotient, pow and log10 round in their last bits: count what sampleTime gives.
  while (count > 1 && sampleTime(count - 1, sampling) > tEnd) count--;
  while (sampleTime(count, sampling) <= tEnd) count++;
  return count;
}

/** The sampling in words, for messages: "every 0.05 s", "40 a decade from 1e-6 s". */
export function samplingText({ every, perDecade }: Sampling): string {
  const first = String(Number(every.toPrecision(6)));
  return perDecade === 0 ? `every ${first} s` : `${perDecade} a decade from ${first} s`;
}

/** How the page samples a model's run: every `displayEvery` (or its default interval), log-spaced where it says so. */
export function pageSampling(
  model: Pick<ModelInfo, 'defaults' | 'displayEvery' | 'displayPerDecade'>,
  params: ParamValues,
): Sampling {
  return { every: model.displayEvery?.(params) ?? model.defaults.every, perDecade: model.displayPerDecade ?? 0 };
}
