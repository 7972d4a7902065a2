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
      `Painted ${count} time${count === 1 ? '' : 's'}: the link and the command line start this run without the painting, so they do not reproduce it. The files replay it and say so.`,
    commandWithoutPainting:
      'Command line copied: it runs the link’s settings without the painting, so it does not reproduce this run.',
    imageFailed: (why: string) => `Could not make the image: ${why}`,
  },

  /** Scripts that reproduce a run in Python and MATLAB/Octave. */
  scripts: {},

  /** Accessibility: descriptions, keyboard help, slider values. */
  access: {},
} as const;
