import type { ParamSpec, ParamValue, ParamValues, Preset } from './model';

/** A rejected input value. The message names the parameter, the value and what is allowed. */
export class ParamError extends Error {
  constructor(
    readonly param: string,
    readonly rawValue: string,
    readonly allowed: string,
  ) {
    super(`${shortValue(param)}=${shortValue(rawValue)} is not allowed: ${shortValue(param)} must be ${allowed}`);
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
    case 'text':
      return String(raw);
  }
}

export function defaultParams(specs: readonly ParamSpec[]): ParamValues {
  const values: ParamValues = {};
  for (const spec of specs) values[spec.name] = spec.default;
  return values;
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
