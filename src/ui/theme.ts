/**
 * Every colour and font of the page, its canvases and its plots. Views and panels take one of these
 * and name colours by role, so a projector, high-contrast or dark theme is one more object.
 */
export interface Theme {
  readonly name: string;
  /** Text, axes and labels. */
  readonly ink: string;
  /** Bodies drawn on the canvas (outlines, arrows, isotherms). */
  readonly strong: string;
  /** Fixed structures drawn on the canvas (a track, a floor's edge). */
  readonly dark: string;
  /** Secondary text, reference lines. */
  readonly muted: string;
  /** Background strokes (a ring, a histogram's reference). */
  readonly faint: string;
  /** Borders, idle lines, hub fills. */
  readonly line: string;
  /** Shaded regions behind the motion (the floor under a parabola). */
  readonly fill: string;
  /** The controls' background. */
  readonly panel: string;
  readonly background: string;
  readonly plotBackground: string;
  /** The main colour: the run on screen, its first trace, buttons. */
  readonly accent: string;
  /** A darker accent for outlines around accent fills. */
  readonly accentDeep: string;
  /** A second family of the accent for a second body (the pulley's handle). */
  readonly secondary: string;
  readonly secondaryDeep: string;
  /** The thing compared with the run (the naive method, a generator, the probe's profile). */
  readonly contrast: string;
  /** Stable, good, available (a decelerating area, a line carrying power). */
  readonly good: string;
  /** A marked threshold (a critical angle). */
  readonly mark: string;
  /** Faults, failures, a taut rope. */
  readonly danger: string;
  readonly warn: string;
  readonly warnBackground: string;
  readonly warnInk: string;
  readonly focus: string;
  /** Plot traces in order. */
  readonly series: readonly string[];
  /** An ordered scale, low to high, of distinct colours each visible on the background (ranks of a frequency). */
  readonly ordered: readonly string[];
  /** A continuous scale for fields: stops of [fraction, r, g, b] with r, g, b in 0–255. */
  readonly fieldRamp: readonly (readonly [number, number, number, number])[];
  /** The lightness (0–255) of the cyclic hue scale's full channel: bright enough for colour, dark enough for the background. */
  readonly cyclicLevel: number;
  readonly font: {
    /** The page's text. */
    readonly page: string;
    /** Canvas and plot text. */
    readonly drawing: string;
  };
}

export const lightTheme: Theme = {
  name: 'light',
  ink: '#1a1a1a',
  strong: '#212529',
  dark: '#343a40',
  muted: '#495057',
  faint: '#adb5bd',
  line: '#ced4da',
  fill: '#e9ecef',
  panel: '#f8f9fa',
  background: '#ffffff',
  plotBackground: '#fbfbfd',
  accent: '#1f5fbf',
  accentDeep: '#0b2e66',
  secondary: '#5c7cfa',
  secondaryDeep: '#364fc7',
  contrast: '#d9480f',
  good: '#2b8a3e',
  mark: '#862e9c',
  danger: '#c92a2a',
  warn: '#b35c00',
  warnBackground: '#fff4e6',
  warnInk: '#5c2b00',
  focus: '#ffd43b',
  series: ['#1f5fbf', '#d9480f', '#2b8a3e', '#862e9c', '#c2255c', '#495057'],
  ordered: [
    '#30123b',
    '#4145ab',
    '#4675ed',
    '#39a2fc',
    '#1bcfd4',
    '#24b383',
    '#4aa83a',
    '#a3b21c',
    '#e0a021',
    '#f36315',
    '#d02f05',
    '#7a0403',
  ],
  fieldRamp: [
    [0, 12, 7, 100],
    [0.2, 30, 80, 200],
    [0.4, 40, 180, 210],
    [0.6, 150, 220, 90],
    [0.8, 250, 190, 30],
    [1, 200, 30, 20],
  ],
  cyclicLevel: 217,
  font: {
    page: "system-ui, -apple-system, 'Segoe UI', Roboto, sans-serif",
    drawing: 'system-ui, sans-serif',
  },
};

/** A theme's colour (#rrggbb) at an opacity, for fills over a plot or a canvas. */
export function translucent(colour: string, alpha: number): string {
  const value = Number.parseInt(colour.slice(1), 16);
  return `rgba(${(value >> 16) & 255},${(value >> 8) & 255},${value & 255},${alpha})`;
}

/** A canvas font string in the theme's drawing face. */
export function canvasFont(theme: Theme, weight: number, px: number): string {
  return `${weight} ${px}px ${theme.font.drawing}`;
}

/** The page's stylesheet reads its colours from these custom properties. */
export function applyTheme(element: HTMLElement, theme: Theme): void {
  const properties: Record<string, string> = {
    '--ink': theme.ink,
    '--muted': theme.muted,
    '--line': theme.line,
    '--panel': theme.panel,
    '--background': theme.background,
    '--accent': theme.accent,
    '--on-accent': theme.background,
    '--warn': theme.warn,
    '--warn-background': theme.warnBackground,
    '--warn-ink': theme.warnInk,
    '--danger': theme.danger,
    '--focus': theme.focus,
    '--font': theme.font.page,
  };
  for (const [name, value] of Object.entries(properties)) element.style.setProperty(name, value);
  element.dataset.theme = theme.name;
}
