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
  presentation: {},

  /** The slide-deck API and embedding. */
  slides: {},

  /** Export of the run: files, images, links, command lines. */
  exporting: {},

  /** Scripts that reproduce a run in Python and MATLAB/Octave. */
  scripts: {},

  /** Accessibility: descriptions, keyboard help, slider values. */
  access: {
    /** The stage's spoken text: the time, the view's sentence, and the events so far by name. */
    description: (t: string, body: string, events: readonly (readonly [string, number])[]) =>
      `t = ${t} s. ${body}.${events.length > 0 ? ` Events so far: ${events.map(([name, count]) => `${name} ${count}`).join(', ')}.` : ''}`,
    stageName: (title: string) => `${title}: animation`,
    fromStraightDown: (degrees: string, left: boolean) => `${degrees}° ${left ? 'left' : 'right'} of straight down`,
    /** How the stage is used from the keyboard, said when it takes the focus. */
    stageKeysGrab:
      'Enter or Space picks up a body; then the arrow keys move it (Shift: finer steps), Tab takes the next body, Enter or Space sets it and Escape puts it back.',
    stageKeysCursor:
      'The arrow keys move the cursor (Shift: finer steps); Space or Enter acts there as a click or a tap would (paints, or places the probe line).',
    holding: (body: string, values: string) =>
      `Holding ${body}${values ? `: ${values}` : ''}. Arrow keys move it, Tab takes the next body, Enter sets it, Escape puts it back.`,
    putBack: 'Put back where it was.',
    cursorAt: (x: string, y: string) => `Cursor at x = ${x}, y = ${y}.`,
    /** A page opened with prefers-reduced-motion: reduce waits for the reader to start it. */
    reducedMotion: 'Paused because your system asks for reduced motion: Play (or Space) starts the run.',
    keysTitle: 'Keys',
    keys: [
      ['Space', 'play or pause (on a focused button: press the button)'],
      ['→', 'advance one frame'],
      ['r', 'start again from t = 0'],
      ['?', 'open this list'],
      [
        'Tab',
        'to the stage: then Enter picks up a body (or, on the heat plate, the arrow keys move a cursor and Space paints)',
      ],
      ['Arrow keys', 'on the stage, move what it holds (Shift: finer steps); Enter sets it, Escape puts it back'],
    ] as readonly (readonly [string, string])[],
  },
} as const;
