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
  scripts: {
    title: 'Code: this run in Python or MATLAB/Octave',
    languages: { python: 'Python (SciPy)', octave: 'MATLAB / Octave' },
    languageLabel: 'Language',
    scriptLabel: 'Script',
    copy: 'Copy script',
    copied: 'Copied.',
    copyFailed: 'The browser refused to copy: select the text and copy it.',
    none: (title: string) =>
      `${title} advances with its own stepper on a grid, not with an ODE solver, so there is no short script for it.`,
    howToRun: (language: 'python' | 'octave', id: string, tEnd: number, every: number) =>
      `The current parameters and solver settings, from t = 0 to ${tEnd} s every ${every} s (as simlab run). Save it as ${language === 'python' ? `${id}.py and run python3 ${id}.py > ${id}.csv` : `${id.replaceAll('-', '_')}.m and run octave ${id.replaceAll('-', '_')}.m > ${id}.csv`}; simlab script ${id} --lang ${language} prints the same.`,
    failed: (message: string) => `No script for these values: ${message}`,
  },

  /** Accessibility: descriptions, keyboard help, slider values. */
  access: {},
} as const;
