/**
 * Every string the page's own parts show (buttons, labels, hints, messages), in one catalogue: a
 * translation of the lab is a copy of this file. A string with values in it is a function of them.
 * What belongs to a model (its title, parameter labels, equations, notes) is in the model's folder.
 */
export const strings = {
  brand: 'SimLab',
  shareLink: 'Link to this run',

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
