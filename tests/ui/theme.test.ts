import { describe, expect, it } from 'vitest';
import { THEME_NAMES, type Theme, replaceTheme, themeOf } from '../../src/ui/theme';

/** WCAG 2 relative luminance of a #rrggbb colour. */
function luminance(colour: string): number {
  const value = Number.parseInt(colour.slice(1), 16);
  const channel = (shift: number) => {
    const c = ((value >> shift) & 255) / 255;
    return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  };
  return 0.2126 * channel(16) + 0.7152 * channel(8) + 0.0722 * channel(0);
}

/** WCAG 2 contrast ratio of two colours. */
function contrast(a: string, b: string): number {
  const [light, dark] = [luminance(a), luminance(b)].sort((x, y) => y - x) as [number, number];
  return (light + 0.05) / (dark + 0.05);
}

describe('themes', () => {
  for (const name of THEME_NAMES) {
    const theme = themeOf(name, false);
    it(`${name}: the focus ring is at least 3:1 against the background and the panels`, () => {
      expect(contrast(theme.focus, theme.background)).toBeGreaterThanOrEqual(3);
      expect(contrast(theme.focus, theme.panel)).toBeGreaterThanOrEqual(3);
    });
    it(`${name}: text, muted text and warnings are at least 4.5:1 where they are written`, () => {
      for (const surface of [theme.background, theme.panel, theme.plotBackground]) {
        expect(contrast(theme.ink, surface)).toBeGreaterThanOrEqual(4.5);
        expect(contrast(theme.muted, surface)).toBeGreaterThanOrEqual(4.5);
        expect(contrast(theme.accent, surface)).toBeGreaterThanOrEqual(4.5);
      }
      expect(contrast(theme.warnInk, theme.warnBackground)).toBeGreaterThanOrEqual(4.5);
      // A primary button writes the background's colour on the accent.
      expect(contrast(theme.background, theme.accent)).toBeGreaterThanOrEqual(4.5);
    });
    it(`${name}: every plot series shows at least 3:1 on the plot's background`, () => {
      for (const colour of theme.series) expect(contrast(colour, theme.plotBackground)).toBeGreaterThanOrEqual(3);
    });
  }

  it('presentation mode enlarges text and strokes, and leaves the colours alone', () => {
    for (const name of THEME_NAMES) {
      const plain = themeOf(name, false);
      const present = themeOf(name, true);
      expect(present.textScale).toBeGreaterThan(1);
      expect(present.strokeScale).toBeGreaterThan(1);
      expect({ ...present, textScale: 1, strokeScale: 1 }).toEqual(plain);
    }
  });

  it('is replaced in place, so whoever holds the page theme draws with the new one', () => {
    const held: Theme = { ...themeOf('light', false) };
    replaceTheme(held, themeOf('dark', true));
    expect(held).toEqual(themeOf('dark', true));
  });
});
