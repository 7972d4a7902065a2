/**
 * Every string the page's own parts show (buttons, labels, hints, messages), in one catalogue: a
 * translation of the lab is a copy of this file. A string with values in it is a function of them.
 * What belongs to a model (its title, parameter labels, equations, notes) is in the model's folder.
 */
export const strings = {
  brand: 'SimLab',
  shareLink: 'Link to this run',
  resetAll: {
    label: 'Reset all',
    title: 'Every parameter, the solver and the speed back to the defaults, and start again from t = 0',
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
  access: {},
} as const;
