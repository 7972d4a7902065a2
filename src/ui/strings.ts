import { shortValue } from '../core/params';
import { formatNumber } from './dom';

/**
 * Every string the page's own parts show (buttons, labels, hints, messages), in one catalogue: a
 * translation of the lab is a copy of this file. A string with values in it is a function of them.
 * What belongs to a model (its title, parameter labels, equations, notes) is in the model's folder.
 */
/** A chapter as the page names it: 'Chapter 7', 'Chapter A', and an appendix by its own name ('Appendix A'). */
function chapterName(chapter: string): string {
  return chapter.startsWith('Appendix') ? chapter : `Chapter ${chapter}`;
}

export const strings = {
  brand: 'SimLab',
  shareLink: 'Link to this run',
  dismissMessage: 'Dismiss message',
  equations: 'Equations',
  solver: 'Solver',
  plotsUnavailable: 'the plots could not load; the simulation runs without them',
  equationsUnavailable: 'the equations could not load; the simulation runs without them',
  pageUnavailable: (title: string, reason: string) =>
    `The ${title} page could not load its code (${reason}). Check the connection and reload the page.`,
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
    tryThis: 'What to try',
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
    chapter: (chapter: string, title: string) => `${chapterName(chapter)}: ${title}`,
    thumbnail: (title: string) => `${title}: its first frame`,
  },

  /** The slide-deck API and embedding. */
  slides: {
    startTime: 'start time',
    noTime: (raw: string, model: string, variable: string) =>
      `t=${raw} does not apply to ${model}: it is a table over ${variable}, with no time to start at`,
    startTooFar: (raw: string, limitSeconds: number, fits: number, takes: string, pausedAt: number) =>
      `t=${shortValue(raw)} is not allowed: t must be a start time this machine reaches within ${limitSeconds} s, ` +
      `about ${formatNumber(fits, 3)} s here (t = ${shortValue(raw)} s would take about ${takes}); ` +
      `the run is paused at t = ${formatNumber(pausedAt, 4)} s`,
    startBeyondRun: (raw: string, reached: number, reason: string) =>
      `t=${shortValue(raw)} is beyond this run: it stopped at t = ${formatNumber(reached, 6)} s (${reason})`,
    badOrigin: (entry: string, meant: string | null) =>
      `origin=${shortValue(entry)} is not allowed: origin must be a comma-separated list of origins, each http or https, ` +
      `a host and an optional port, with no path, such as https://slides.example.org` +
      (meant !== null ? ` (this one is written ${shortValue(meant)})` : ''),
    apiNotAnObject: (text: string) =>
      `the message '${shortValue(text)}' is text: a command is an object, such as { type: 'simlab:play' }`,
    apiUnknownType: (type: string, types: readonly string[]) =>
      `unknown message type '${shortValue(type)}': the commands are ${types.join(', ')}`,
    /** How a message names a value that is not a number or a text. */
    anArray: 'an array',
    anObject: 'an object',
    apiSetNeedsParams: (example: string) =>
      `simlab:set needs params, an object of parameter values, such as { type: 'simlab:set', params: { ${example}: 1 } }`,
    apiUnknownParam: (name: string, model: string, names: readonly string[]) =>
      `unknown parameter '${name}' for ${model}: parameters are ${names.join(', ')}`,
    apiUnknownPreset: (shown: string, model: string, names: readonly string[]) =>
      `unknown preset ${shortValue(shown)} for ${model}: presets are ${names.length > 0 ? names.join(', ') : 'none'}`,
    copyEmbed: 'Copy embed code',
    copyEmbedTitle: (width: number, height: number) =>
      `Copy the HTML of an iframe (${width}×${height}) that shows this run in a slide, as it is now`,
    embedCopied: 'Embed code copied: paste it into your slide',
    embedCopiedFromStart: (limit: number) =>
      `Embed code copied; it starts at t = 0, since a start time (t=) may be at most ${limit} s for this model`,
    embedCodeLabel: 'Embed code',
    copyRefused: 'The browser did not allow copying: the code is selected here, press Ctrl+C (⌘C on a Mac)',
    apiNoClock: (model: string, variable: string) =>
      `simlab:play does not apply to ${model}: it is a table over ${variable}, with no clock to play`,
    apiStopped: (reason: string) =>
      `simlab:play is refused: the run has stopped (${reason}); send simlab:reset or set a parameter`,
  },

  /** Export of the run: files, images, links, command lines. */
  exporting: {
    menu: 'Export and share',
    data: 'Data of the run from t = 0 to now',
    csv: 'CSV',
    json: 'JSON',
    copyCommand: 'Copy command line',
    images: 'Images',
    canvasPng: 'Canvas PNG',
    plot: 'Plot',
    plotPng: 'PNG',
    plotSvg: 'SVG',
    share: 'Share',
    copyLink: 'Copy link',
    qr: 'QR code',
    qrTitle: 'Scan to open this run',
    close: 'Close',
    noRun: 'There is no run to export yet: wait for its first frame.',
    preparing: (format: string, t: string, tEnd: string) => `Preparing the ${format}: t = ${t} of ${tEnd} s…`,
    saved: (file: string) => `Saved ${file}.`,
    failed: (what: string, why: string) => `Could not export the ${what}: ${why}`,
    copied: (what: string) => `${what} copied to the clipboard.`,
    clipboardRefused: (what: string) =>
      `The browser refused the clipboard: the ${what} is selected below; copy it with Ctrl+C (⌘C).`,
    reproducible: 'The link and the command line reproduce this run, and the files are what they print.',
    painted: (count: number) =>
      `Changed by hand ${count} time${count === 1 ? '' : 's'} (painted, pulled, heated…): the link and the command line start this run without those changes, so they do not reproduce it. The files replay them and say so.`,
    commandWithoutPainting:
      'Command line copied: it runs the link’s settings without the changes made by hand, so it does not reproduce this run.',
    imageFailed: (why: string) => `Could not make the image: ${why}`,
    noCanvas: 'the page has no canvas',
    noImage: 'the canvas gave no image',
    choosePlot: 'choose a plot',
    cancel: 'Cancel',
    cancelled: (format: string) => `The ${format} was cancelled.`,
    tooLong: (rows: number, tEnd: string, every: number, most: number) =>
      `The run to t = ${tEnd} s has ${rows.toLocaleString('en')} rows at one every ${every} s, more than the ${most.toLocaleString('en')} a page can export: copy the command line and run it in a terminal, or reset and export a shorter run.`,
  },

  /** Scripts that reproduce a run in Python and MATLAB/Octave. */
  scripts: {
    title: 'Code: this run in Python or MATLAB/Octave',
    languages: { python: 'Python (SciPy)', octave: 'MATLAB / Octave' },
    languageLabel: 'Language',
    scriptLabel: 'Script',
    copy: 'Copy script',
    copied: 'Copied.',
    copyFailed: 'The browser refused to copy: select the text and copy it.',
    none: (title: string, id: string, table: boolean) =>
      table
        ? `${title} is a table computed from its formula, not a run of an ODE solver, so there is no script to give: npx simlab run ${id} --format csv prints the table.`
        : `${title} advances with its own stepper on a grid, not with an ODE solver, so there is no short script for it.`,
    howToRun: (language: 'python' | 'octave', id: string, tEnd: number, every: number) =>
      `The current parameters and solver settings, from t = 0 to ${tEnd} s every ${every} s (as simlab run). Save it as ${language === 'python' ? `${id}.py and run python3 ${id}.py > ${id}.csv` : `${id.replaceAll('-', '_')}.m and run octave ${id.replaceAll('-', '_')}.m > ${id}.csv`}; simlab script ${id} --lang ${language} prints the same.`,
    failed: (message: string) => `No script for these values: ${message}`,
  },

  /** Accessibility: descriptions, keyboard help, slider values. */
  access: {
    /** The stage's spoken text: the time, the view's sentence, and the events so far by name. */
    description: (t: string | null, unit: string, body: string, events: readonly (readonly [string, number])[]) =>
      `${t === null ? '' : `t = ${t} ${unit}. `}${body}.${events.length > 0 ? ` Events so far: ${events.map(([name, count]) => `${name} ${count}`).join(', ')}.` : ''}`,
    stageName: (title: string) => `${title}: animation`,
    fromStraightDown: (degrees: string, left: boolean) => `${degrees}° ${left ? 'left' : 'right'} of straight down`,
    /** How the stage is used from the keyboard, said when it takes the focus. */
    stageKeysGrab:
      'Enter or Space picks up a body; then the arrow keys move it (Shift: finer steps), Tab takes the next body, Enter or Space sets it and Escape puts it back.',
    stageKeysCursor:
      'The arrow keys move the cursor (Shift: finer steps). Space or Enter presses there and holds, as a finger would (paints, takes the probe line or a particle); the arrow keys then paint or drag, and Space, Enter or Escape lets go.',
    holding: (body: string, values: string) =>
      `Holding ${body}${values ? `: ${values}` : ''}. Arrow keys move it, Tab takes the next body, Enter sets it, Escape puts it back.`,
    putBack: 'Put back where it was.',
    cursorAt: (x: string, y: string) => `Cursor at x = ${x}, y = ${y}.`,
    /** The keyboard's cursor pressed on the stage and held, or pressed where nothing takes it. */
    pressedAt: (x: string, y: string) =>
      `Pressed at x = ${x}, y = ${y}. The arrow keys paint or drag; Space, Enter or Escape lets go.`,
    draggedTo: (x: string, y: string) => `Held at x = ${x}, y = ${y}.`,
    letGo: 'Let go.',
    nothingAt: (x: string, y: string) => `Nothing to take at x = ${x}, y = ${y}.`,
    /** A page opened with prefers-reduced-motion: reduce waits for the reader to start it. */
    reducedMotion: 'Paused because your system asks for reduced motion: Play (or Space) starts the run.',
    keysTitle: 'Keys',
    /** The keys of a run in time (a table has none), of every page, and of a stage worked from the keyboard. */
    keys: {
      run: [
        ['Space', 'play or pause (on a focused button: press the button)'],
        ['→', 'advance one frame'],
        ['r', 'start again from t = 0'],
      ],
      page: [['?', 'open this list']],
      /** A stage whose bodies the keyboard picks up and sets. */
      grab: [
        ['Tab', 'to the stage: then Enter picks up a body'],
        [
          'Arrow keys',
          'on the stage, move the body held (Shift: finer steps); Tab takes the next, Enter sets it, Escape puts it back',
        ],
      ],
      /** A stage the keyboard presses on with a cursor (painting, pulling). */
      cursor: [
        ['Tab', 'to the stage: then the arrow keys move a cursor, and Space or Enter presses there until the next'],
        [
          'Arrow keys',
          'on the stage, move the cursor (Shift: finer steps); while pressed they paint or drag, and Escape lets go',
        ],
      ],
    } as Readonly<Record<'run' | 'page' | 'grab' | 'cursor', readonly (readonly [string, string])[]>>,
  },

  /** The page's frame: its regions, the crumb over a model's title, the window's title. */
  page: {
    toolbar: 'Page',
    controls: 'Controls',
    plots: 'Plots',
    crumb: (chapter: string, title: string) => `${chapterName(chapter)} · ${title}`,
    windowTitle: (title: string) => `${title} · SimLab`,
  },

  /** Play, step, reset, speed and the clock (src/ui/transport.ts). */
  transport: {
    play: '▶ Play',
    pause: '❚❚ Pause',
    playTitle: 'Play or pause (space)',
    stoppedTitle: 'The run has stopped: Reset or change a setting',
    step: 'Step ▸',
    stepTitle: 'Advance one frame (→)',
    reset: 'Reset',
    resetTitle: 'Start again from t = 0 (r)',
    speed: 'Speed',
    speedLabel: 'Speed (simulated seconds per second)',
    /** The speed at which the worker runs as fast as it can. */
    fastest: 'max',
    speedOption: (speed: number) => `${speed}×`,
    /** Around the clock's number: "t = 1.234 s". */
    timeBefore: 't = ',
    timeAfter: (unit: string) => ` ${unit}`,
    stopped: (reason: string) => `Stopped: ${reason}`,
    slowed: (percent: number) => `slowed: the physics keeps up with ${percent}% of the chosen speed`,
  },

  /** Why a run cannot go on (src/ui/lab.ts). */
  run: {
    stoppedAt: (t: string, message: string) => `the run stopped at t = ${t} s: ${message}`,
    couldNotStart: (message: string) => `the run could not start: ${message}`,
    ended: (status: string) => `the run ${status}`,
    /** A run that goes on slowly for a reason the reader can fix. */
    advice: (advice: string) => `The run cannot keep up: ${advice}.`,
  },

  /** The plots' own texts; a model's plots bring their titles and labels. */
  plots: {
    closedForm: 'Difference from the closed form',
    time: (unit: string) => `t (${unit})`,
    /** A drift plot's axis: relative, unless an invariant started at 0 (then its drift is absolute). */
    driftTitle: {
      none: 'relative drift',
      some: 'relative drift (absolute from 0)',
      all: 'drift (absolute: it started at 0)',
    },
    driftFromZero: (name: string) => `Δ${name} (from 0)`,
    absoluteDifference: 'absolute difference',
    exact: (label: string) => `${label} exact`,
    /** A mode's frequency beside its drawing (the shear building, the two carts). */
    modeFrequency: (mode: number, symbol: string, value: string) => `mode ${mode}: ${symbol} = ${value}`,
    driveFrequency: 'drive frequency Ω (rad/s)',
  },

  /** The link's values the page refuses (src/store/urlState.ts), each named with what is allowed. */
  link: {
    unknownModel: (model: string) => `unknown model '${model}': pick one from the gallery`,
    noPresets: (preset: string, model: string) => `preset=${preset} does not apply: ${model} has no presets`,
    unknownPreset: (preset: string, model: string, presets: readonly string[]) =>
      `unknown preset '${preset}' for ${model} (ignored): presets are ${presets.join(', ')}`,
    ownStepper: (key: string, model: string) => `${key} does not apply to ${model} (ignored): it has its own stepper`,
    unknownSolverSetting: (key: string, settings: readonly string[]) =>
      `unknown solver setting '${key}' (ignored): settings are ${settings.join(', ')}`,
    unknownParameter: (key: string, model: string, params: readonly string[]) =>
      `unknown parameter '${key}' for ${model} (ignored): parameters are ${params.join(', ')}`,
    badPlay: (value: string) => `play=${value} is not allowed: play must be 1 or 0`,
    conflict: (conflict: string) => `${conflict}; the defaults are used instead`,
  },

  /** The service worker that keeps the lab working offline (src/ui/offline.ts). */
  offline: {
    noticeLabel: 'New version',
    updateReady:
      'A new version of SimLab is ready: reload to use it (the link keeps this run), or it starts next time.',
    reload: 'Reload',
    dismiss: 'Not now',
  },

  /** Parameter controls, presets and the readouts of the run. */
  controls: {
    preset: 'Preset',
    choosePreset: 'Choose a preset…',
    groups: {
      physical: 'Parameters',
      initial: 'Initial conditions',
      numerics: 'Numerics',
      boundary: 'Boundaries',
    },
    now: 'Now',
    invariants: 'Invariants',
    /** An observable's readout label: its words and symbol, and its unit unless dimensionless. */
    observableLabel: (label: string, unit: string) => (unit ? `${label} (${unit})` : label),
    sliderLabel: (label: string) => `${label} slider`,
    /** Under a text parameter's box: how its text takes effect. */
    textHint: 'Ctrl+Enter, or leaving the box, applies it.',
    relativeDrift: (symbol: string) => `Δ${symbol}/|${symbol}₀| (relative)`,
    /** The drift of an invariant that started at (or near) 0, where a relative drift means nothing. */
    absoluteDrift: (symbol: string, unit: string, initial: string) =>
      `Δ${symbol}${unit ? ` (${unit})` : ''}, absolute: ${symbol}₀ = ${initial}`,
    largestDrift: (largest: string) => ` (max ${largest})`,
    notConserved: ' (not conserved here)',
  },
} as const;
