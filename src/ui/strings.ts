import { shortValue } from '../core/params';
import { formatNumber } from './dom';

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
  slides: {
    startTime: 'start time',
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
    apiStopped: (reason: string) =>
      `simlab:play is refused: the run has stopped (${reason}); send simlab:reset or set a parameter`,
  },

  /** Export of the run: files, images, links, command lines. */
  exporting: {},

  /** Scripts that reproduce a run in Python and MATLAB/Octave. */
  scripts: {},

  /** Accessibility: descriptions, keyboard help, slider values. */
  access: {},
} as const;
