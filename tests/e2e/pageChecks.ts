import AxeBuilder from '@axe-core/playwright';
import type { Page } from '@playwright/test';
import type { Model } from '../../src/core/model';
import { expect, waitForData } from './fixtures';

/** A window's height for its width: a phone's 844 px below 900 px wide, a 16:9 screen above. */
export const heightFor = (width: number) => (width < 900 ? 844 : Math.round((width * 9) / 16));

/** Waits until the page is fully built: equations typeset, a plot drawn, the run going (a table's rows come). */
export async function pageBuilt(page: Page, model: Pick<Model, 'kind'> = { kind: 'ode' }): Promise<void> {
  await expect(page.locator('.katex').first()).toBeVisible({ timeout: 20_000 });
  await expect(page.locator('.plot .main-svg').first()).toBeVisible({ timeout: 20_000 });
  await waitForData(page, model);
}

/** Resolves after the page's next two animation frames: a change made now has been laid out and drawn. */
export function twoFrames(page: Page): Promise<unknown> {
  return page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
}

/** Each axe-core violation as one line a reader can act on: the rule, what it says, and where. */
export async function axeViolations(page: Page): Promise<string[]> {
  // Legacy mode runs axe in the page itself, where the default opens a blank page of its own per
  // analysis to gather frames' results: twice as slow, and the lab's pages have no frames.
  const results = await new AxeBuilder({ page }).setLegacyMode(true).analyze();
  return results.violations.flatMap((violation) =>
    violation.nodes.map((node) => `${violation.id}: ${violation.help} at ${node.target.join(' ')}`),
  );
}

/**
 * Where each plot's text went wrong: a legend over the title or over the data, a title outside its
 * figure, a tick label over its axis title. Runs in the page.
 */
export function plotTextProblems(): string[] {
  interface Box {
    left: number;
    right: number;
    top: number;
    bottom: number;
  }
  const overlap = (a: Box, b: Box) =>
    Math.min(a.right, b.right) - Math.max(a.left, b.left) > 1 &&
    Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) > 1;
  return [...document.querySelectorAll('.plot')].flatMap((figure) => {
    const id = (figure.querySelector('.plot-area') as HTMLElement).dataset.testid;
    const frame = figure.getBoundingClientRect();
    const title = figure.querySelector('.gtitle')?.getBoundingClientRect();
    const legend = figure.querySelector('.legend')?.getBoundingClientRect();
    const data = figure.querySelector('.bglayer .bg')?.getBoundingClientRect();
    const problems: string[] = [];
    if (title && (title.left < frame.left - 1 || title.right > frame.right + 1 || title.top < frame.top - 1))
      problems.push(
        `${id}: the title (${Math.round(title.left)}–${Math.round(title.right)}, top ${Math.round(title.top)}) runs past its figure (${Math.round(frame.left)}–${Math.round(frame.right)}, top ${Math.round(frame.top)})`,
      );
    if (title && legend && legend.width > 0 && overlap(title, legend))
      problems.push(`${id}: the legend covers the title`);
    // A legend above the data area must end before it; one the view placed inside is its own choice.
    if (legend && data && legend.width > 0 && legend.top < data.top && legend.bottom > data.top + 1)
      problems.push(`${id}: the legend above the plot runs into its data area`);
    // Tick labels wider than the margin run into the axis title beside them (−0.4e−12 over "relative drift").
    for (const axis of ['x', 'y'] as const) {
      const axisTitle = figure.querySelector(`.${axis}title`)?.getBoundingClientRect();
      if (!axisTitle || axisTitle.width === 0) continue;
      const covered = [...figure.querySelectorAll(`.${axis}tick text`)].find((tick) =>
        overlap(tick.getBoundingClientRect(), axisTitle),
      );
      if (covered) problems.push(`${id}: the ${axis} tick label "${covered.textContent}" covers the axis title`);
    }
    return problems;
  });
}

/** The readouts ("Now", drift) whose number is broken over lines: a number is read whole. Runs in the page. */
export function brokenReadouts(): string[] {
  return [...document.querySelectorAll<HTMLElement>('.readouts .drift dd')].flatMap((cell) => {
    const number = cell.firstChild?.nodeType === Node.TEXT_NODE ? cell.firstChild : cell.firstElementChild?.firstChild;
    if (!number?.textContent) return [];
    const range = document.createRange();
    range.selectNodeContents(number);
    const lines = new Set([...range.getClientRects()].map((rect) => Math.round(rect.top)));
    return lines.size > 1 ? [`${cell.dataset.testid}: "${number.textContent}" on ${lines.size} lines`] : [];
  });
}
