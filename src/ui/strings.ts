/**
 * Every string the page's own parts show (buttons, labels, hints, messages), in one catalogue: a
 * translation of the lab is a copy of this file. A string with values in it is a function of them.
 * What belongs to a model (its title, parameter labels, equations, notes) is in the model's folder.
 */
export const strings = {
  brand: 'SimLab',
  shareLink: 'Link to this run',
  dismissMessage: 'Dismiss message',
  equations: 'Equations',
  solver: 'Solver',
  plotsUnavailable: 'the plots could not load; the simulation runs without them',
  resetAll: {
    label: 'Reset all',
    title: 'Every parameter, the solver and the speed back to the defaults, and start again from t = 0',
  },

  /** The sweep panel: a statistic of an observable against a parameter, over a pool of workers. */
  sweep: {
    run: 'Run sweep',
    cancel: 'Cancel sweep',
    cancelled: 'Sweep cancelled.',
    hint: 'Runs the current settings at evenly spaced values of the parameter, spread over the workers, and takes the statistic of the observable over every sample of the second half of each run: the mean, the root mean square, the largest or the smallest value.',
    vary: 'vary',
    statistic: 'statistic',
    of: 'of',
    values: 'values',
    runLength: 'run length',
    workers: 'workers',
    from: (name: string) => `${name} from`,
    upTo: (name: string) => `${name} up to`,
    summary: (quantity: string, parameter: string) => `Sweep: ${quantity} against ${parameter}, in parallel`,
    title: (quantity: string, parameter: string) => `Sweep: ${quantity} against ${parameter}`,
    emptyRange: (name: string) => `${name} up to must be above ${name} from`,
    tooFewSamples: (stat: string, tEnd: number, every: number, samples: number) =>
      `The ${stat} over the second half of a ${tEnd} s run, sampled every ${every} s, holds ${samples} sample${samples === 1 ? '' : 's'}: it needs at least 2. Make the run length at least ${4 * every} s.`,
    progress: (done: number, total: number) => `${done} of ${total} runs…`,
    finished: (count: number, tEnd: number, workers: number, seconds: number) =>
      `${count} runs of t = ${tEnd} s on ${workers} worker${workers > 1 ? 's' : ''}: ${seconds.toFixed(2)} s.`,
    failed: (reason: string) => `The sweep failed: ${reason}`,
    trouble: (runs: number, of: number, kind: string, parameter: string, value: string, message: string | null) =>
      `${runs} of ${of} runs ${kind}; the first, ${parameter} = ${value}: ${message}`,
    noSample: 'no sample in the window',
    emptyPlot: 'Open “Sweep” above the plots<br>and run it',
    haltedEarly: 'halted early (part of the window)',
  },

  /** Layout, presentation mode, themes, fullscreen. */
  presentation: {
    present: 'Present',
    presentTitle: 'Presentation mode: large type and strokes, high contrast, for a projector',
    leavePresent: 'Leave presentation',
    fullscreen: 'Fullscreen',
    fullscreenTitle: 'Show the stage and the plots on the whole screen',
    leaveFullscreen: 'Leave fullscreen',
    fullscreenRefused: (reason: string) => `fullscreen was refused by the browser: ${reason}`,
    themeLabel: (name: string) => `Theme: ${name}`,
    themeTitle: 'Change the colours: light, dark or high contrast',
    themeNames: { light: 'light', dark: 'dark', contrast: 'high contrast' } as Record<string, string>,
    badTheme: (value: string, allowed: readonly string[]) =>
      `theme=${value} is not allowed: theme must be one of ${allowed.join(', ')} (the reader's system setting is used)`,
    badPresent: (value: string) => `present=${value} is not allowed: present must be 1 or 0 (presentation mode is off)`,
    unknownPart: (part: string, allowed: string) =>
      `show=: unknown part '${part}' (left out); the parts are ${allowed}`,
    unknownControl: (name: string, model: string, params: readonly string[]) =>
      `show=: ${model} has no parameter '${name}' (left out); control:<parameter> takes one of ${params.join(', ')}`,
    unknownPlot: (id: string, model: string, plots: readonly string[]) =>
      `show=: ${model} has no plot '${id}' (left out); plot:<plot> takes one of ${plots.join(', ')}`,
    noSweep: (model: string) => `show=: ${model} has no sweep (left out)`,
    emptyShow: 'show= names no part: it lists parts separated by commas, such as show=canvas,transport,plots',
    nothingShown: (defaults: string) => `show= names no part that exists, so the default parts are shown: ${defaults}`,
    galleryLede:
      'Pick a model, drag the sliders, watch. Every model is held to closed-form solutions and conserved quantities.',
    galleryTitle: 'Dynamics of engineering systems, live',
    chapter: (chapter: string, title: string) => `Chapter ${chapter}: ${title}`,
    thumbnail: (title: string) => `${title}: its first frame`,
  },

  /** The slide-deck API and embedding. */
  slides: {},

  /** Export of the run: files, images, links, command lines. */
  exporting: {},

  /** Scripts that reproduce a run in Python and MATLAB/Octave. */
  scripts: {},

  /** Accessibility: descriptions, keyboard help, slider values. */
  access: {},
} as const;
