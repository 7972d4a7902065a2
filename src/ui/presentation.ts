import { shortValue } from '../core/params';
import { h } from './dom';
import { strings } from './strings';
import { THEME_NAMES, type Theme, type ThemeName, applyTheme, replaceTheme, themeOf } from './theme';

const DARK_QUERY = '(prefers-color-scheme: dark)';
const CONTRAST_QUERY = '(prefers-contrast: more)';

/** The theme the reader's system asks for: high contrast, dark, or else light. */
function systemTheme(): ThemeName {
  if (typeof matchMedia !== 'function') return 'light';
  if (matchMedia(CONTRAST_QUERY).matches) return 'contrast';
  return matchMedia(DARK_QUERY).matches ? 'dark' : 'light';
}

/** The value of `key` given once in the query, or null (a key given twice is refused by parseQuery). */
function single(query: URLSearchParams, key: string): string | null {
  const values = query.getAll(key);
  return values.length === 1 ? values[0]! : null;
}

/**
 * A page's theme and presentation mode. It holds the one theme object the page's parts draw with
 * and changes it in place, then tells its listeners so canvases and plots redraw in it.
 *
 * - With no `theme=` and no choice made, the theme follows the system (`prefers-color-scheme`,
 *   `prefers-contrast`), live; presentation mode then takes the high-contrast theme.
 * - `theme=light|dark|contrast` in the link, or the theme button, chooses one for this page.
 * - `present=1`, or the present button, turns on large type and strokes for a projector.
 */
export class Presentation {
  readonly theme: Theme;
  /** Messages about the link's `theme=` and `present=`, for the page's alert. */
  readonly errors: string[] = [];
  private chosen: ThemeName | null = null;
  private presenting = false;
  private readonly listeners = new Set<() => void>();
  /** The keys the link gave, kept in the page's own link. */
  private readonly given: Record<string, string> = {};

  constructor(
    private readonly root: HTMLElement,
    query: URLSearchParams,
  ) {
    const theme = single(query, 'theme');
    if (theme !== null) {
      if ((THEME_NAMES as readonly string[]).includes(theme)) {
        this.chosen = theme as ThemeName;
        this.given.theme = theme;
      } else this.errors.push(strings.presentation.badTheme(shortValue(theme), THEME_NAMES));
    }
    const present = single(query, 'present');
    if (present !== null) {
      if (present === '1' || present === '0') {
        this.presenting = present === '1';
        this.given.present = present;
      } else this.errors.push(strings.presentation.badPresent(shortValue(present)));
    }
    this.theme = { ...themeOf(this.themeName, this.presenting) };
    this.apply();
    if (typeof matchMedia === 'function')
      for (const media of [DARK_QUERY, CONTRAST_QUERY])
        matchMedia(media).addEventListener('change', () => {
          if (this.chosen === null) this.update();
        });
  }

  /** The theme in use: the one chosen, else the system's (high contrast when presenting). */
  get themeName(): ThemeName {
    if (this.chosen !== null) return this.chosen;
    const system = systemTheme();
    return this.presenting && system === 'light' ? 'contrast' : system;
  }

  get present(): boolean {
    return this.presenting;
  }

  /** `theme=` and `present=` as the link gave them, for the page's own link. */
  get linkKeys(): Readonly<Record<string, string>> {
    return this.given;
  }

  /** Calls `listener` after every change of theme or mode; returns its removal. */
  onChange(listener: () => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** Chooses the next theme after the one in use (light → dark → high contrast → light). */
  cycleTheme(): void {
    this.chosen = THEME_NAMES[(THEME_NAMES.indexOf(this.themeName) + 1) % THEME_NAMES.length]!;
    this.update();
  }

  setPresent(present: boolean): void {
    this.presenting = present;
    this.update();
  }

  private update(): void {
    replaceTheme(this.theme, themeOf(this.themeName, this.presenting));
    this.apply();
    for (const listener of this.listeners) listener();
  }

  private apply(): void {
    applyTheme(this.root, this.theme);
    this.root.classList.toggle('present', this.presenting);
  }
}

/** Registers a teardown (a lab's `own`, or nothing on the gallery, which lives as long as the page). */
type Owner = (teardown: () => void) => void;

/** The theme button: shows the theme in use, and changes to the next on a click. */
export function themeButton(presentation: Presentation, own: Owner): HTMLButtonElement {
  const button = h('button', { 'data-testid': 'theme', class: 'page-button', title: strings.presentation.themeTitle });
  const show = () => {
    button.textContent = strings.presentation.themeLabel(strings.presentation.themeNames[presentation.themeName]!);
  };
  show();
  const click = () => presentation.cycleTheme();
  button.addEventListener('click', click);
  own(() => button.removeEventListener('click', click));
  own(presentation.onChange(show));
  return button;
}

/** The present button: presentation mode on and off, its state in `aria-pressed`. */
export function presentButton(presentation: Presentation, own: Owner): HTMLButtonElement {
  const button = h('button', {
    'data-testid': 'present',
    class: 'page-button',
    title: strings.presentation.presentTitle,
  });
  const show = () => {
    button.textContent = presentation.present ? strings.presentation.leavePresent : strings.presentation.present;
    button.setAttribute('aria-pressed', String(presentation.present));
  };
  show();
  const click = () => presentation.setPresent(!presentation.present);
  button.addEventListener('click', click);
  own(() => button.removeEventListener('click', click));
  own(presentation.onChange(show));
  return button;
}

/**
 * The fullscreen button: puts `target` (the stage and the plots) on the whole screen through the
 * Fullscreen API, and back. Hidden where the browser has no such API or forbids it (an iframe
 * without `allow="fullscreen"`). A refusal is reported, never swallowed.
 */
export function fullscreenButton(
  target: HTMLElement,
  own: Owner,
  report: (message: string) => void,
): HTMLButtonElement {
  const button = h('button', {
    'data-testid': 'fullscreen',
    class: 'page-button',
    title: strings.presentation.fullscreenTitle,
    hidden: !(document.fullscreenEnabled && typeof target.requestFullscreen === 'function'),
  });
  const show = () => {
    const on = document.fullscreenElement === target;
    button.textContent = on ? strings.presentation.leaveFullscreen : strings.presentation.fullscreen;
    button.setAttribute('aria-pressed', String(on));
  };
  show();
  const click = () => {
    const request = document.fullscreenElement === target ? document.exitFullscreen() : target.requestFullscreen();
    request.catch((error: unknown) =>
      report(strings.presentation.fullscreenRefused(error instanceof Error ? error.message : String(error))),
    );
  };
  button.addEventListener('click', click);
  document.addEventListener('fullscreenchange', show);
  own(() => {
    button.removeEventListener('click', click);
    document.removeEventListener('fullscreenchange', show);
  });
  return button;
}
