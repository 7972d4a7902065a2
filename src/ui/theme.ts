/**
 * Every colour and font of the page, its canvases and its plots. Views and panels take one of these
 * and name colours by role, so a projector, high-contrast or dark theme is one more object.
 */
export interface Theme {
  readonly name: ThemeName;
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
  /** Canvas and plot text sizes are multiplied by this (presentation mode: large type for a projector). */
  readonly textScale: number;
  /** Plot line widths are multiplied by this (presentation mode: strokes that show on a projector). */
  readonly strokeScale: number;
}

/** The themes a reader may choose, in the order the theme button cycles through them (`theme=` in the link). */
export const THEME_NAMES = ['light', 'dark', 'contrast'] as const;
export type ThemeName = (typeof THEME_NAMES)[number];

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
  // A deep violet: at least 3:1 against the background and the panels, and unlike any control's colour.
  focus: '#7b2cbf',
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
  textScale: 1,
  strokeScale: 1,
};

/** For a dark room or a reader who asks for it (`prefers-color-scheme: dark`): light ink on near black. */
export const darkTheme: Theme = {
  ...lightTheme,
  name: 'dark',
  ink: '#e9ecef',
  strong: '#f1f3f5',
  dark: '#ced4da',
  muted: '#b4bcc4',
  faint: '#6c757d',
  line: '#5c636a',
  fill: '#2b3036',
  panel: '#1c1f24',
  background: '#121417',
  plotBackground: '#171a1e',
  accent: '#74a9ff',
  accentDeep: '#d0e2ff',
  secondary: '#9fb1ff',
  secondaryDeep: '#dbe4ff',
  contrast: '#ff9a4d',
  good: '#69db7c',
  mark: '#e599f7',
  danger: '#ff7b7b',
  warn: '#ffa94d',
  warnBackground: '#2e1f0d',
  warnInk: '#ffe0b8',
  focus: '#ffd43b',
  series: ['#74a9ff', '#ff9a4d', '#69db7c', '#e599f7', '#f783ac', '#ced4da'],
  // The light theme's scale without its darkest stops, which vanish on a dark background, and with lighter reds at its top.
  ordered: [...lightTheme.ordered.slice(2, 10), '#ff4a1c', '#ff8a80'],
};

/** For a projector in a lit room: black on white, saturated colours, no light greys. */
export const contrastTheme: Theme = {
  ...lightTheme,
  name: 'contrast',
  ink: '#000000',
  strong: '#000000',
  dark: '#000000',
  muted: '#2b2b2b',
  faint: '#595959',
  line: '#3d3d3d',
  fill: '#d9d9d9',
  panel: '#ffffff',
  background: '#ffffff',
  plotBackground: '#ffffff',
  accent: '#0038b8',
  accentDeep: '#000000',
  secondary: '#3a2bd6',
  secondaryDeep: '#000000',
  contrast: '#c22a00',
  good: '#006e1a',
  mark: '#7a0099',
  danger: '#c00000',
  warn: '#8a4200',
  warnBackground: '#fff1dc',
  warnInk: '#000000',
  focus: '#c2006b',
  series: ['#0038b8', '#c22a00', '#006e1a', '#7a0099', '#b0005a', '#000000'],
};

const THEMES: Record<ThemeName, Theme> = { light: lightTheme, dark: darkTheme, contrast: contrastTheme };

/** Presentation mode's sizes: type and lines about half again as large, readable from the back of a lecture hall. */
const PRESENT_TEXT_SCALE = 1.35;
export const PRESENT_STROKE_SCALE = 1.6;

/** The named theme, with presentation mode's larger type and strokes when `present` is set. */
export function themeOf(name: ThemeName, present: boolean): Theme {
  return {
    ...THEMES[name],
    textScale: present ? PRESENT_TEXT_SCALE : 1,
    strokeScale: present ? PRESENT_STROKE_SCALE : 1,
  };
}

/**
 * Changes a page's theme in place. Views, plots and panels hold the one theme object they were
 * given and read its colours as they draw, so after this (and a redraw) everything shows the new one.
 */
export function replaceTheme(target: Theme, source: Theme): void {
  Object.assign(target, source);
}

/** A theme's colour (#rrggbb) at an opacity, for fills over a plot or a canvas. */
export function translucent(colour: string, alpha: number): string {
  const value = Number.parseInt(colour.slice(1), 16);
  return `rgba(${(value >> 16) & 255},${(value >> 8) & 255},${value & 255},${alpha})`;
}

/** A canvas font string in the theme's drawing face. */
export function canvasFont(theme: Theme, weight: number, px: number): string {
  return `${weight} ${Math.round(px * theme.textScale)}px ${theme.font.drawing}`;
}

/** A stroke `px` CSS pixels wide at the theme's scale: thicker on a projector, as the plots' lines are. */
export function canvasLine(theme: Theme, px: number): number {
  return px * theme.strokeScale;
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
  // Form controls, scrollbars and the canvas's default colours follow the theme's lightness.
  element.style.colorScheme = theme.name === 'dark' ? 'dark' : 'light';
}
