/**
 * Every string the page's own parts show (buttons, labels, hints, messages), in one catalogue: a
 * translation of the lab is a copy of this file. A string with values in it is a function of them.
 * What belongs to a model (its title, parameter labels, equations, notes) is in the model's folder.
 */
export const strings = {
  brand: 'SimLab',
  shareLink: 'Link to this run',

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
