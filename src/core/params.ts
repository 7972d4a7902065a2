import type { ModelInfo, ParamSpec, ParamValue, ParamValues, Preset } from './model';

/**
 * A rejected input value. The message names the parameter, the value and what is allowed, or,
 * for text that does not read, why (`because`: the line, the column and what was expected).
 */
export class ParamError extends Error {
  constructor(
    readonly param: string,
    readonly rawValue: string,
    allowed: string,
    because?: string,
  ) {
    super(
      `${shortValue(param)}=${shortValue(rawValue)} is not allowed: ${because ?? `${shortValue(param)} must be ${allowed}`}`,
    );
    this.name = 'ParamError';
  }
}

/** The longest text a message echoes whole; a longer one is cut, so a pasted megabyte stays one readable line. */
const SHOWN_LENGTH = 40;

/** A value as a message shows it: whole when short, else its start, an ellipsis and its length. */
export function shortValue(raw: string): string {
  return raw.length <= SHOWN_LENGTH ? raw : `${raw.slice(0, SHOWN_LENGTH)}… (${raw.length} characters)`;
}

/** Decimal and scientific notation only: no hex, binary or octal, no Infinity, no empty string. */
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/;

/**
 * The number written in `text` (surrounding blanks allowed), or NaN when it is not a finite
 * decimal: the one reading of a number typed anywhere (command line, URL, text field).
 */
export function parseNumber(text: string): number {
  const trimmed = text.trim();
  if (!DECIMAL.test(trimmed)) return Number.NaN;
  const value = Number(trimmed);
  return Number.isFinite(value) ? value : Number.NaN;
}

export function describeAllowed(spec: ParamSpec): string {
  switch (spec.kind) {
    case 'number':
      return `a number from ${formatBound(spec.min)} to ${formatBound(spec.max)}${spec.unit ? ` ${spec.unit}` : ''}`;
    case 'integer':
      return `a whole number from ${formatBound(spec.min)} to ${formatBound(spec.max)}`;
    case 'choice':
      return `one of ${(spec.choices ?? []).join(', ')}`;
    case 'text':
      return 'text';
  }
}

function formatBound(value: number | undefined): string {
  return value === undefined ? '?' : String(value);
}

/** A number JavaScript would read but a person may not mean (0x2, 0b11, 0o7): refused with a word on notation. */
function otherNotation(text: string): boolean {
  const trimmed = text.trim();
  return trimmed !== '' && Number.isFinite(Number(trimmed)) && !DECIMAL.test(trimmed);
}

/**
 * The number written with a decimal comma ("2,5", "-0,01", "1,5e3") as it reads with a point, or
 * null. Refused, never read: "1,000" is a thousand to some readers and one to others.
 */
export function decimalCommaAsPoint(text: string): string | null {
  const withPoint = text.trim().replace(',', '.');
  return withPoint !== text.trim() && DECIMAL.test(withPoint) ? withPoint : null;
}

/** What a refusal adds on how to write a number: nothing, a word on notation, or the same number with a point. */
export function notationHint(text: string): string {
  const withPoint = decimalCommaAsPoint(text);
  if (withPoint !== null) return `, written with a decimal point (use ${shortValue(withPoint)})`;
  return otherNotation(text) ? ', written in decimal or scientific notation' : '';
}

/**
 * The one place where a parameter value from any boundary (URL, slider, text field, command line)
 * is checked. Strings are parsed; numbers are range-checked. Throws ParamError.
 */
export function parseParam(spec: ParamSpec, raw: string | number): ParamValue {
  const shown = String(raw);
  switch (spec.kind) {
    case 'number':
    case 'integer': {
      const value = typeof raw === 'number' ? raw : parseNumber(raw);
      const min = spec.min ?? -Infinity;
      const max = spec.max ?? Infinity;
      const hint = typeof raw === 'string' ? notationHint(raw) : '';
      if (hint) throw new ParamError(spec.name, shown, `${describeAllowed(spec)}${hint}`);
      if (!Number.isFinite(value) || value < min || value > max)
        throw new ParamError(spec.name, shown, describeAllowed(spec));
      if (spec.kind === 'integer' && !Number.isInteger(value))
        throw new ParamError(spec.name, shown, describeAllowed(spec));
      return value;
    }
    case 'choice': {
      const value = String(raw).trim();
      if (!(spec.choices ?? []).includes(value)) throw new ParamError(spec.name, shown, describeAllowed(spec));
      return value;
    }
    case 'text': {
      const text = String(raw);
      const problem = spec.check?.(text);
      if (problem) throw new ParamError(spec.name, shown, describeAllowed(spec), problem);
      return text;
    }
  }
}

export function defaultParams(specs: readonly ParamSpec[]): ParamValues {
  const values: ParamValues = {};
  for (const spec of specs) values[spec.name] = spec.default;
  return values;
}

/** Every parameter of the model for these values: `params`, and those that exist for these values only. */
export function specsFor(model: Pick<ModelInfo, 'params' | 'paramsFor'>, values: ParamValues): readonly ParamSpec[] {
  return model.paramsFor?.(values) ?? model.params;
}

/**
 * The values for exactly the parameters these values call for: each kept where its parameter
 * still exists, its default where it is new (a species just typed into a network), and dropped
 * where it is gone.
 */
export function conformParams(model: Pick<ModelInfo, 'params' | 'paramsFor'>, values: ParamValues): ParamValues {
  if (!model.paramsFor) return values;
  const conformed: ParamValues = {};
  for (const spec of specsFor(model, values)) conformed[spec.name] = values[spec.name] ?? spec.default;
  return conformed;
}

/** The model's default values, every parameter of them included. */
export function modelDefaults(model: Pick<ModelInfo, 'params' | 'paramsFor'>): ParamValues {
  return conformParams(model, defaultParams(model.params));
}

/** The preset's values over the defaults, every parameter of them included. */
export function presetParams<P>(model: Pick<ModelInfo, 'params' | 'paramsFor'>, preset: Preset<P>): ParamValues {
  return conformParams(model, applyPreset(model.params, preset) as ParamValues);
}

/** A value refused by parseParam, or a name the model has no parameter by (with the names it has). */
export type ParamProblem = { readonly at: number } & (
  | { readonly kind: 'refused'; readonly error: ParamError }
  | { readonly kind: 'unknown'; readonly name: string; readonly known: readonly string[] }
);

/**
 * Values given by name (a link, `--set`, a deck's message) over `base`, each checked by parseParam
 * (numbers and text only: anything else is refused as a slider would refuse it). A parameter that
 * exists only for some values of others is looked up once those are set, so a link may give a
 * network and its species' concentrations in any order. Returns the values conformed to the
 * parameters they call for, and every problem, `at` the index of its value in `given`.
 */
export function assignParams(
  model: Pick<ModelInfo, 'params' | 'paramsFor'>,
  base: ParamValues,
  given: readonly (readonly [string, unknown])[],
  shown: (raw: unknown) => string = String,
): { params: ParamValues; problems: ParamProblem[] } {
  const problems: ParamProblem[] = [];
  const params: ParamValues = { ...base };
  const assign = (spec: ParamSpec, raw: unknown, at: number) => {
    try {
      if (typeof raw !== 'number' && typeof raw !== 'string')
        throw new ParamError(spec.name, shown(raw), describeAllowed(spec));
      params[spec.name] = parseParam(spec, raw);
    } catch (error) {
      if (!(error instanceof ParamError)) throw error;
      problems.push({ at, kind: 'refused', error });
    }
  };
  const later: number[] = [];
  given.forEach(([name, raw], at) => {
    const spec = findSpec(model.params, name);
    if (spec) assign(spec, raw, at);
    else later.push(at);
  });
  const specs = specsFor(model, conformParams(model, params));
  for (const at of later) {
    const [name, raw] = given[at]!;
    const spec = findSpec(specs, name);
    if (spec) assign(spec, raw, at);
    else problems.push({ at, kind: 'unknown', name, known: specs.map((candidate) => candidate.name) });
  }
  return { params: conformParams(model, params), problems: problems.sort((a, b) => a.at - b.at) };
}

export function findSpec(specs: readonly ParamSpec[], name: string): ParamSpec | undefined {
  return specs.find((spec) => spec.name === name);
}

/** The defaults with the preset's values over them: the model's record, when specs and preset are one model's. */
export function applyPreset<P = ParamValues>(specs: readonly ParamSpec[], preset: Preset<P>): P {
  const values = defaultParams(specs);
  for (const [name, value] of Object.entries(preset.values))
    if (value !== undefined) values[name] = value as ParamValue;
  return values as P;
}

/** Whether `a` and `b` give every parameter the same value. */
export function sameParams(a: ParamValues, b: ParamValues): boolean {
  const keys = new Set([...Object.keys(a), ...Object.keys(b)]);
  for (const key of keys) if (a[key] !== b[key]) return false;
  return true;
}
