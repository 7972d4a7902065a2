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
  access: {},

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
    relativeDrift: (symbol: string) => `Δ${symbol}/|${symbol}₀| (relative)`,
    /** The drift of an invariant that started at (or near) 0, where a relative drift means nothing. */
    absoluteDrift: (symbol: string, unit: string, initial: string) =>
      `Δ${symbol}${unit ? ` (${unit})` : ''}, absolute: ${symbol}₀ = ${initial}`,
    largestDrift: (largest: string) => ` (max ${largest})`,
    notConserved: ' (not conserved here)',
  },
} as const;
