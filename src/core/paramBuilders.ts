import type { ParamGroup, ParamSpec, ParamValue, ParamValues } from './model';

/**
 * A parameter declared by its kind, without its name: the name is the key it is declared under in
 * `defineParams`, so it is written once and the typed record takes it from there. `default` carries
 * the value type (number, or the union of a choice's options).
 */
export interface ParamBuilder<V extends ParamValue> extends Omit<ParamSpec, 'name' | 'default' | 'relevantWhen'> {
  readonly default: V;
}

interface Described {
  readonly label: string;
  /** Unit as printed next to the control; omitted for dimensionless. */
  readonly unit?: string;
  readonly group?: ParamGroup;
}

interface Ranged extends Described {
  readonly min: number;
  readonly max: number;
  readonly default: number;
  readonly scale?: 'linear' | 'log';
  readonly logFloor?: number;
  readonly slider?: boolean;
}

export function num(spec: Ranged): ParamBuilder<number> {
  return { kind: 'number', unit: '', ...spec };
}

export function int(spec: Ranged): ParamBuilder<number> {
  return { kind: 'integer', unit: '', ...spec };
}

/** One of a fixed list of options; `choices` as const gives the record the union of them. */
export function choice<const C extends readonly string[]>(
  choices: C,
  spec: Described & { readonly default: NoInfer<C[number]> },
): ParamBuilder<C[number]> {
  return { kind: 'choice', unit: '', choices, ...spec };
}

/** Free text, with `check` naming what does not read (a line and a column) or null. */
export function text(
  spec: Described & { readonly default: string; readonly check?: (text: string) => string | null },
): ParamBuilder<string> {
  return { kind: 'text', unit: '', ...spec };
}

export type ParamShape = Readonly<Record<string, ParamBuilder<ParamValue>>>;

/** The typed record of a shape: one property a parameter, of its value type. */
export type ValuesOf<S extends ParamShape> = { readonly [K in keyof S]: S[K]['default'] };

/** When a control matters, by parameter name; a parameter without an entry always does. */
export type Relevance<P> = { readonly [K in keyof P]?: (params: P) => boolean };

/**
 * A model's parameters, declared once: `specs` is the public list (validation, URL, command line and
 * controls read it, in declaration order) and `defaults` the typed record of the default values.
 * The model's functions then take `ParamsOf<typeof params>`, so a misspelt name does not compile.
 */
export interface ParamSet<P> {
  readonly specs: readonly ParamSpec[];
  readonly defaults: P;
}

export type ParamsOf<T> = T extends ParamSet<infer P> ? P : never;

export function defineParams<S extends ParamShape>(
  shape: S,
  relevance: Relevance<ValuesOf<S>> = {},
): ParamSet<ValuesOf<S>> {
  const specs = Object.entries(shape).map(([name, builder]): ParamSpec => {
    // Values reach relevantWhen validated against these very specs, so they have the record's types.
    const relevantWhen = relevance[name] as ((params: ParamValues) => boolean) | undefined;
    return relevantWhen ? { name, ...builder, relevantWhen } : { name, ...builder };
  });
  const defaults = Object.fromEntries(specs.map((spec) => [spec.name, spec.default]));
  return { specs, defaults: defaults as ValuesOf<S> };
}
