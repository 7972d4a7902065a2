import type { Model, ModelInfo, ParamValues, SolverSettings } from '../core/model';
import {
  ParamError,
  assignParams,
  findSpec,
  modelDefaults,
  parseParam,
  presetParams,
  shortValue,
  specsFor,
} from '../core/params';
import { solverSpecs, speedSpec } from '../core/solverSettings';
import { strings } from '../ui/strings';

/** The page's slow state; the query string holds all of it, so a link reproduces a run exactly. */
export interface LabState {
  readonly modelId: string | null;
  readonly params: ParamValues;
  /** ODE models only; null for models with their own stepper. */
  readonly solver: SolverSettings | null;
  readonly speed: number;
  readonly playing: boolean;
}

export const SOLVER_PREFIX = 'ode.';
/**
 * The keys the link itself writes: the page's own and every solver setting. A parameter by one of
 * these names would be overwritten in the link, so no model may have one (checked at registration).
 */
export const RESERVED_KEYS: readonly string[] = [
  'model',
  'speed',
  'play',
  'embed',
  // The page's presentation, for slides and projectors: which parts show, where the run starts,
  // which origins may drive it, the theme, and a preset applied over the defaults.
  'show',
  't',
  'origin',
  'present',
  'theme',
  'preset',
  ...solverSpecs.map((spec) => SOLVER_PREFIX + spec.name),
];

/** Refuses a model whose parameter names the link cannot hold apart: a reserved key, the solver prefix, or a name used twice. */
export function checkParamNames(model: ModelInfo): void {
  const seen = new Set<string>();
  for (const { name } of model.params) {
    if (RESERVED_KEYS.includes(name) || name.startsWith(SOLVER_PREFIX))
      throw new Error(
        `${model.id}: a parameter may not be named '${name}': the link keeps ${RESERVED_KEYS.join(', ')} and every ${SOLVER_PREFIX}* key for itself`,
      );
    if (seen.has(name)) throw new Error(`${model.id}: two parameters are named '${name}'`);
    seen.add(name);
  }
}

export function initialLabState(model: Model): LabState {
  return {
    modelId: model.id,
    params: modelDefaults(model),
    solver: model.kind === 'ode' ? { ...model.solverDefaults } : null,
    speed: model.defaults.speed ?? 1,
    // A table has no clock to play.
    playing: model.kind !== 'table',
  };
}

/**
 * Reads the state from a query string. Every bad value is reported (naming the parameter, the
 * value and the allowed range) and replaced by its default; nothing here throws.
 */
export function parseQuery(
  search: string,
  findModel: (id: string) => Model | undefined,
): { state: LabState | null; errors: string[] } {
  const query = new URLSearchParams(search);
  const errors: string[] = [];
  const twice = repeatedKeys(query);
  const models = query.getAll('model');
  if (models.length === 0) return { state: null, errors };
  if (twice.has('model')) return { state: null, errors: [twice.get('model')!] };
  const modelId = models[0]!;
  const model = findModel(modelId);
  if (!model) return { state: null, errors: [strings.link.unknownModel(shortValue(modelId))] };
  // A key given twice is ambiguous: both values are refused, and the default stands.
  for (const message of twice.values()) errors.push(message);

  const base = initialLabState(model);
  // A preset is the starting point (the instructor's link `?model=pendulum&preset=damped`); the
  // link's own values go over it.
  const namesParameter = [...query.keys()].some((key) => !RESERVED_KEYS.includes(key));
  const presetName = twice.has('preset')
    ? null
    : (query.get('preset') ?? (namesParameter ? null : (model.defaults.opening ?? null)));
  const preset = presetName === null ? undefined : model.presets.find((p) => p.name === presetName);
  if (presetName !== null && !preset)
    errors.push(
      model.presets.length === 0
        ? strings.link.noPresets(shortValue(presetName), model.id)
        : strings.link.unknownPreset(
            shortValue(presetName),
            model.id,
            model.presets.map((p) => p.name),
          ),
    );
  const start: ParamValues = preset ? presetParams(model, preset) : base.params;
  const solver: SolverSettings | null = base.solver ? { ...base.solver } : null;
  let speed = base.speed;
  let playing = base.playing;
  const attempt = (action: () => void) => {
    try {
      action();
    } catch (error) {
      if (error instanceof ParamError) errors.push(error.message);
      else throw error;
    }
  };
  const isParam = (key: string) => !twice.has(key) && !key.startsWith(SOLVER_PREFIX) && !RESERVED_KEYS.includes(key);
  const given = [...query].filter(([key]) => isParam(key));
  const { params, problems } = assignParams(model, start, given);
  // Each message in the order of the link's keys, parameters and solver settings alike.
  const messages = new Map(
    problems.map((problem) => [
      problem.at,
      problem.kind === 'refused'
        ? problem.error.message
        : strings.link.unknownParameter(shortValue(problem.name), model.id, problem.known),
    ]),
  );
  let paramIndex = 0;
  for (const [key, raw] of query) {
    if (isParam(key)) {
      const message = messages.get(paramIndex++);
      if (message) errors.push(message);
      continue;
    }
    if (twice.has(key) || !key.startsWith(SOLVER_PREFIX)) continue;
    const name = key.slice(SOLVER_PREFIX.length);
    const spec = findSpec(solverSpecs, name);
    if (!solver) errors.push(strings.link.ownStepper(shortValue(key), model.id));
    else if (!spec)
      errors.push(
        strings.link.unknownSolverSetting(
          shortValue(key),
          solverSpecs.map((s) => SOLVER_PREFIX + s.name),
        ),
      );
    else attempt(() => setSolver(solver, spec.name, parseParam({ ...spec, name: key }, raw)));
  }
  const speedRaw = twice.has('speed') ? null : query.get('speed');
  if (speedRaw === 'max') speed = Number.POSITIVE_INFINITY;
  else if (speedRaw !== null) attempt(() => (speed = parseParam(speedSpec, speedRaw) as number));
  const playRaw = twice.has('play') ? null : query.get('play');
  if (playRaw !== null) {
    if (playRaw === '1' || playRaw === '0') playing = playRaw === '1' && model.kind !== 'table';
    else errors.push(strings.link.badPlay(shortValue(playRaw)));
  }
  const conflict = model.checkParams?.(params);
  if (conflict) {
    errors.push(strings.link.conflict(conflict));
    return { state: { ...base, solver, speed, playing }, errors };
  }
  return { state: { modelId: model.id, params, solver, speed, playing }, errors };
}

/** A message for each key the query gives more than once, naming its values. */
function repeatedKeys(query: URLSearchParams): Map<string, string> {
  const repeated = new Map<string, string>();
  for (const key of new Set(query.keys())) {
    const values = query.getAll(key);
    if (values.length > 1)
      repeated.set(
        key,
        `${shortValue(key)} is given ${values.length} times (${values.map((value) => `'${shortValue(value)}'`).join(', ')}): give it once${key === 'model' ? '' : '; the default is used'}`,
      );
  }
  return repeated;
}

/** Sets one solver setting; `parseParam` has checked the value against that setting's spec. */
function setSolver(solver: SolverSettings, name: string, value: number | string): void {
  (solver as unknown as Record<string, number | string>)[name] = value;
}

export function toQuery(state: LabState, model: Model, extra: Record<string, string> = {}): string {
  const query = new URLSearchParams();
  query.set('model', model.id);
  for (const spec of specsFor(model, state.params))
    query.set(spec.name, String(state.params[spec.name] ?? spec.default));
  const solver = state.solver;
  if (solver)
    for (const spec of solverSpecs)
      query.set(`${SOLVER_PREFIX}${spec.name}`, String(solver[spec.name as keyof SolverSettings]));
  if (model.kind !== 'table') {
    query.set('speed', state.speed === Number.POSITIVE_INFINITY ? 'max' : String(state.speed));
    query.set('play', state.playing ? '1' : '0');
  }
  for (const [key, value] of Object.entries(extra)) query.set(key, value);
  return `?${query.toString()}`;
}
