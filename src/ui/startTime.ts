import { formatDuration } from '../cli/progress';
import type { Model, ModelInfo, ParamSpec } from '../core/model';
import { ParamError, parseParam, shortValue } from '../core/params';
import type { Lab } from './lab';
import { strings } from './strings';

/** A start time may be up to this many times the model's standard run (its command line's default --t-end). */
export const START_TIME_SPAN = 10;
/** The wall time a page may spend running to its start time before it pauses short of it. */
export const SEEK_LIMIT_MS = 10_000;
/**
 * The pace between these two moments of the seek tells whether the start time can be reached
 * within the limit: past the start-up work (the plots loading, the first compilations), so that a
 * busy first second does not refuse a start time a calm machine reaches.
 */
const SEEK_PROBE_FROM_MS = 1_000;
const SEEK_PROBE_TO_MS = 2_000;

/** The `t=` key as a parameter: read and refused exactly as every other number of the link. */
export function startTimeSpec(model: ModelInfo): ParamSpec {
  return {
    name: 't',
    label: strings.slides.startTime,
    unit: 's',
    kind: 'number',
    default: 0,
    min: 0,
    max: START_TIME_SPAN * model.defaults.tEnd,
  };
}

/**
 * The start time `t=` of the query, or null when it has none; a bad one is a message naming t,
 * the value and the allowed range (and the run starts at 0). A key given twice is reported by
 * `parseQuery` already, and left alone here.
 */
export function parseStartTime(query: URLSearchParams, model: Model): { t: number | null; error: string | null } {
  const values = query.getAll('t');
  if (values.length !== 1) return { t: null, error: null };
  if (model.kind === 'table')
    return { t: null, error: strings.slides.noTime(shortValue(values[0]!), model.id, model.variable) };
  try {
    return { t: parseParam(startTimeSpec(model), values[0]!) as number, error: null };
  } catch (error) {
    if (error instanceof ParamError) return { t: null, error: error.message };
    throw error;
  }
}

/**
 * `t=`: the page runs to the start time as fast as the worker can and pauses there. A start time
 * the run cannot reach (it stops first) or that would take longer than SEEK_LIMIT_MS to reach is
 * named in a message, and the page pauses where it got to. Returns whether the page seeks.
 */
export function startTime(lab: Lab, query: URLSearchParams): boolean {
  const { t, error } = parseStartTime(query, lab.model);
  if (error) lab.addMessages([error]);
  if (t === null) return false;
  const raw = query.get('t')!;
  lab.setPlaying(false);
  let started = 0;
  /** The seek's time and wall time when the probe began, once it has. */
  let probe: { t: number; elapsed: number } | null = null;
  const off = lab.on('loaded', () => {
    off();
    started = performance.now();
    lab.seek(t);
  });
  const stopWatching = lab.on('frame', (frame) => {
    const elapsed = performance.now() - started;
    if (!lab.seeking || elapsed < SEEK_PROBE_FROM_MS) return;
    probe ??= { t: frame.t, elapsed };
    const span = elapsed - probe.elapsed;
    if (span < SEEK_PROBE_TO_MS - SEEK_PROBE_FROM_MS && elapsed <= SEEK_LIMIT_MS) return;
    const pace = span > 0 ? (frame.t - probe.t) / span : 0;
    const estimateMs = pace > 0 ? elapsed + (t - frame.t) / pace : Number.POSITIVE_INFINITY;
    if (estimateMs <= SEEK_LIMIT_MS && elapsed <= SEEK_LIMIT_MS) return;
    lab.endSeek();
    const fits = Math.max(0, frame.t + pace * (SEEK_LIMIT_MS - elapsed));
    lab.addMessages([
      strings.slides.startTooFar(raw, SEEK_LIMIT_MS / 1000, fits, formatDuration(estimateMs / 1000), frame.t),
    ]);
  });
  const offSeeked = lab.on('seeked', (reached) => {
    offSeeked();
    stopWatching();
    const stopped = lab.stopReason;
    if (stopped !== null && reached < t) lab.addMessages([strings.slides.startBeyondRun(raw, reached, stopped)]);
  });
  return true;
}
