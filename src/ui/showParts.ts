import { shortValue } from '../core/params';
import { strings } from './strings';

/**
 * The parts of a model's page that `show=` chooses between, for slides that want the canvas and
 * one plot, say, and nothing else (`show=canvas,plot:poincare,control:omega`).
 *
 * - `canvas`: the stage, with its tools (painting) and the model's warnings.
 * - `transport`: play, step, reset, speed and the simulated time.
 * - `controls`: the preset menu and every parameter's control; `control:<parameter>` one of them.
 * - `presets`: the preset menu alone.
 * - `solver`: the method and tolerances (models solved by the shared steppers).
 * - `readouts`: the "Now" block: observables, invariants' drift, solver counters.
 * - `plots`: every plot; `plot:<plot id>` one of them.
 * - `sweep`: the sweep tool and its result plot (models that have one).
 * - `explain`: the equations and notes.
 */
export const PART_NAMES = [
  'canvas',
  'transport',
  'controls',
  'presets',
  'solver',
  'readouts',
  'plots',
  'sweep',
  'explain',
] as const;
export type PartName = (typeof PART_NAMES)[number];

/** The parts a page shows with no `show=`: all of them, or the canvas and transport in an embed. */
export const EMBED_PARTS: readonly PartName[] = ['canvas', 'transport'];
/** An embed of a table, which has no clock: the canvas and its plots (the first of them: see `parseShowParts`). */
const EMBED_TABLE_PARTS: readonly PartName[] = ['canvas', 'plots'];
/** The parts that belong to a run in time: a table (no clock, no state) has neither. */
const TIMED_PARTS: readonly PartName[] = ['transport', 'readouts'];

/** What a model's page has to choose from. */
export interface PartCatalogue {
  readonly model: string;
  readonly params: readonly string[];
  /** Every plot's id but the sweep's (which comes with the `sweep` part). */
  readonly plots: readonly string[];
  readonly sweep: boolean;
  readonly solver: boolean;
  /** Whether the model runs in time (false: a table, with no transport and no readouts of a moment). */
  readonly timed: boolean;
}

/** Whether the page has this part at all. */
function exists(part: PartName, catalogue: PartCatalogue): boolean {
  if (part === 'sweep') return catalogue.sweep;
  if (part === 'solver') return catalogue.solver;
  return catalogue.timed || !TIMED_PARTS.includes(part);
}

/** The parts a page shows. */
export interface PartSelection {
  readonly canvas: boolean;
  readonly transport: boolean;
  readonly presets: boolean;
  readonly solver: boolean;
  readonly readouts: boolean;
  readonly sweep: boolean;
  readonly explain: boolean;
  /** Parameters whose controls show. */
  readonly controls: ReadonlySet<string>;
  /** Whether every control shows, those of parameters that come with later values (a species typed in) included. */
  readonly allControls: boolean;
  /** Plots that are drawn (the others are not even created); the sweep's shows with `sweep`. */
  readonly plots: ReadonlySet<string>;
}

/** Every part of a page, as `show=` lists them, for messages. */
function allowedParts(catalogue: PartCatalogue): string {
  return [...PART_NAMES.filter((part) => exists(part, catalogue)), 'control:<parameter>', 'plot:<plot id>'].join(', ');
}

/** The selection of a list of whole parts (the defaults), with nothing refused. */
function selectionOf(parts: ReadonlySet<PartName>, catalogue: PartCatalogue): PartSelection {
  return {
    canvas: parts.has('canvas'),
    transport: parts.has('transport') && exists('transport', catalogue),
    presets: parts.has('presets') || parts.has('controls'),
    solver: parts.has('solver') && exists('solver', catalogue),
    readouts: parts.has('readouts') && exists('readouts', catalogue),
    sweep: parts.has('sweep') && exists('sweep', catalogue),
    explain: parts.has('explain'),
    controls: new Set(parts.has('controls') ? catalogue.params : []),
    allControls: parts.has('controls'),
    plots: new Set(parts.has('plots') ? catalogue.plots : []),
  };
}

/** The default parts: a table's embed takes its first plot only, which a slide has room for beside the canvas. */
function defaultSelection(defaults: ReadonlySet<PartName>, embed: boolean, catalogue: PartCatalogue): PartSelection {
  const selection = selectionOf(defaults, catalogue);
  return embed && !catalogue.timed ? { ...selection, plots: new Set(catalogue.plots.slice(0, 1)) } : selection;
}

/**
 * The parts a page shows, from its `show=` value (null: not given) and whether it is embedded. A
 * part that does not exist is left out with one message naming it and listing the allowed ones;
 * when no part is left, the defaults show, and a message says so. Nothing here throws.
 */
export function parseShowParts(
  raw: string | null,
  embed: boolean,
  catalogue: PartCatalogue,
): { selection: PartSelection; errors: string[] } {
  const defaults = new Set<PartName>(
    (embed ? (catalogue.timed ? EMBED_PARTS : EMBED_TABLE_PARTS) : PART_NAMES).filter((part) =>
      exists(part, catalogue),
    ),
  );
  if (raw === null) return { selection: defaultSelection(defaults, embed, catalogue), errors: [] };
  const errors: string[] = [];
  const whole = new Set<PartName>();
  const controls = new Set<string>();
  const plots = new Set<string>();
  const items = raw
    .split(',')
    .map((item) => item.trim())
    .filter((item) => item !== '');
  if (items.length === 0) errors.push(strings.presentation.emptyShow);
  for (const item of items) {
    const [kind, name] = item.includes(':')
      ? [item.slice(0, item.indexOf(':')), item.slice(item.indexOf(':') + 1)]
      : [item, null];
    if (name !== null && kind === 'control') {
      if (catalogue.params.includes(name)) controls.add(name);
      else errors.push(strings.presentation.unknownControl(shortValue(name), catalogue.model, catalogue.params));
    } else if (name !== null && kind === 'plot') {
      if (catalogue.plots.includes(name)) plots.add(name);
      else errors.push(strings.presentation.unknownPlot(shortValue(name), catalogue.model, catalogue.plots));
    } else if (name === null && (PART_NAMES as readonly string[]).includes(kind)) {
      const part = kind as PartName;
      if (!exists(part, catalogue))
        errors.push(
          part === 'sweep'
            ? strings.presentation.noSweep(catalogue.model)
            : strings.presentation.unknownPart(part, allowedParts(catalogue)),
        );
      else whole.add(part);
    } else errors.push(strings.presentation.unknownPart(shortValue(item), allowedParts(catalogue)));
  }
  if (whole.size === 0 && controls.size === 0 && plots.size === 0) {
    if (items.length > 0) errors.push(strings.presentation.nothingShown([...defaults].join(', ')));
    return { selection: defaultSelection(defaults, embed, catalogue), errors };
  }
  const chosen = selectionOf(whole, catalogue);
  return {
    selection: {
      ...chosen,
      controls: new Set([...chosen.controls, ...controls]),
      plots: new Set(catalogue.plots.filter((id) => chosen.plots.has(id) || plots.has(id))),
    },
    errors,
  };
}

/** Whether anything besides the canvas and transport shows: an embed then gives it a column beside the stage. */
export function hasSidePanel(selection: PartSelection): boolean {
  return (
    selection.presets ||
    selection.solver ||
    selection.readouts ||
    selection.explain ||
    selection.sweep ||
    selection.controls.size > 0 ||
    selection.plots.size > 0
  );
}

/** The class that takes a part off the page (it outranks the `hidden` that controls toggle for relevance). */
export const PART_OFF = 'part-off';

/** The elements of a page's parts, for `applyShowParts`. */
export interface PageParts {
  readonly page: HTMLElement;
  readonly stage: readonly HTMLElement[];
  readonly transport: HTMLElement;
  readonly controls: HTMLElement;
  readonly presets: HTMLElement;
  readonly solver: HTMLElement | null;
  readonly readouts: HTMLElement;
  readonly explain: HTMLElement;
}

/**
 * Takes the parts not chosen off the page. Each parameter's control is found by its field's test
 * id; a fieldset left with no control goes too, and so does the controls column when empty.
 */
export function applyShowParts(parts: PageParts, selection: PartSelection): void {
  const off = (element: Element | null, shown: boolean) => element?.classList.toggle(PART_OFF, !shown);
  for (const element of parts.stage) off(element, selection.canvas);
  off(parts.transport, selection.transport);
  off(parts.presets, selection.presets);
  off(parts.solver, selection.solver);
  off(parts.readouts, selection.readouts);
  off(parts.explain, selection.explain);
  for (const group of parts.controls.querySelectorAll('fieldset.group:not(.solver)')) {
    let any = false;
    for (const field of group.querySelectorAll('[data-testid^="param-"]')) {
      const name = field.getAttribute('data-testid')!.slice('param-'.length);
      const shown = selection.allControls || selection.controls.has(name);
      off(field.closest('.param'), shown);
      any ||= shown;
    }
    off(group, any);
  }
  off(parts.controls, selection.presets || selection.solver || selection.readouts || selection.controls.size > 0);
  parts.page.classList.toggle('with-side', hasSidePanel(selection));
}
