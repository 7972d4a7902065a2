import type { Analysis, Interaction, ParamValues, SolverSettings } from '../core/model';
import type { PlotSpec } from './plots';
import type { SampleHistory } from './sampleHistory';
import type { Stage, WorldRect } from './stage';
import type { SweepHook } from './sweepPanel';
import type { Theme } from './theme';

export interface DrawInput<P = ParamValues> {
  readonly stage: Stage;
  readonly t: number;
  readonly state: Float64Array;
  readonly observables: Float64Array;
  /** The companion's values at the newest sample, if the model has one. */
  readonly companion: Float64Array | null;
  readonly params: P;
  readonly history: SampleHistory;
}

/**
 * How a model looks: its canvas drawing, its plots and its explanations. Knows nothing of the solver.
 * P and A are the model's parameter record and analysis (`ModelView<PulleyParams, PulleyAnalysis>`),
 * so a view reads `params.omega` and `analysis.linearFrequencies` typed; the page holds views erased.
 * One is created per lab (`ViewFactory`), so whatever it keeps between frames is its own.
 */
export interface ModelView<P = ParamValues, A = Analysis> {
  world(params: P): WorldRect;
  draw(input: DrawInput<P>): void;
  readonly plots: readonly PlotSpec<P>[];
  /** Display-mode TeX, one equation an entry; a function when they change with the parameters (an analogy's symbols). */
  readonly equations: readonly string[] | ((params: P) => readonly string[]);
  /**
   * Labels and units of parameters that change with the parameters (an analogy renames m, c and
   * k); a parameter left out keeps its spec's label and unit.
   */
  paramLabels?(params: P): Partial<Record<string, ParamLabel>>;
  /** Extra explanation (HTML) built from the parameters and the model's analysis. */
  notes?(params: P, analysis: A): string;
  /** Extra controls under the transport bar (painting tools); built once per view. */
  tools?(): HTMLElement;
  /** A pointer on the canvas, in world coordinates. Returns whether the view used it. */
  pointer?(event: PointerInput): boolean;
  /**
   * A body under the pointer that the reader may drag to set the initial state (a bob, a cart),
   * or null. While it is dragged the run pauses and the page draws the state it would start from;
   * on release the run starts there, with the new values in the controls and the link.
   */
  grab?(input: GrabInput<P>): Grab<P> | null;
  /**
   * Where each body that `grab` takes can be taken hold of, in world coordinates, for the
   * keyboard: the stage picks one up there and moves it as a pointer would. A view with `grab`
   * has these too, so that every drag has a keyboard alternative.
   */
  handles?(input: Omit<GrabInput<P>, 'x' | 'y'>): readonly GrabHandle[];
  /**
   * The stage in a sentence for a screen reader (where the bodies are, how they move), from the
   * frame on screen; the page adds the time and the counts of events. Without it the page names
   * the state's values.
   */
  describe?(input: DescribeInput<P>): string;
  /** The model's settings for the page's sweep panel; without it the page has none. */
  readonly sweep?: SweepHook<P>;
}

/** What a view may use of its lab. */
export interface ViewContext<P = ParamValues> {
  readonly theme: Theme;
  params(): P;
  /** The solver settings of the run on screen (null for models with their own stepper). */
  solver(): SolverSettings | null;
  /** Sends an action to the running simulation. */
  interact(action: Interaction): void;
  /** Asks for the plots to be redrawn (a probe moved). */
  invalidatePlots(): void;
  /** Work for when the lab is disposed (a pool to cancel, a listener to remove). */
  onDispose(teardown: () => void): void;
}

/** A model's view module exports one of these; the registry loads it and the page calls it once per lab. */
export type ViewFactory<P = ParamValues, A = Analysis> = (context: ViewContext<P>) => ModelView<P, A>;

export interface ParamLabel {
  readonly label?: string;
  readonly unit?: string;
}

export interface GrabInput<P = ParamValues> {
  /** The pointer in world coordinates. */
  readonly x: number;
  readonly y: number;
  /** World units per CSS pixel, to size hit areas (a finger needs about 20 px). */
  readonly unitsPerPixel: number;
  /** The state on screen, and the parameters of its run. */
  readonly state: Float64Array;
  readonly params: P;
}

/** A body the keyboard can take hold of: its name for a screen reader, and a point on it (world coordinates). */
export interface GrabHandle {
  readonly label: string;
  readonly x: number;
  readonly y: number;
}

/** The frame a description is made of. */
export interface DescribeInput<P = ParamValues> {
  readonly t: number;
  readonly state: Float64Array;
  /** In the model's `observableNames` order. */
  readonly observables: Float64Array;
  readonly params: P;
  /** An observable's value by name (NaN if the model has none of that name). */
  readonly observable: (name: string) => number;
}

/** A body being dragged. */
export interface Grab<P = ParamValues> {
  /**
   * The parameters that put the body under the pointer at (x, y), world coordinates (the bob's
   * angle, a cart's position). The page clamps them to their ranges and keeps the last values the
   * model's `checkParams` accepts.
   */
  move(x: number, y: number): Partial<P>;
}

export interface PointerInput {
  readonly phase: 'down' | 'move' | 'up';
  readonly x: number;
  readonly y: number;
  /** World units per CSS pixel, to size hit areas. */
  readonly unitsPerPixel: number;
}
