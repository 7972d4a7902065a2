import { entries } from '../../src/models/registry';
import { plotSpecsOf } from '../contracts/plotSpecs';
import { expect, test, waitForData } from './fixtures';
import { axeViolations } from './pageChecks';

/** The slide sizes an embed must fill without a scrollbar. */
const SLIDES = [
  { width: 960, height: 540 },
  { width: 1280, height: 720 },
];

for (const entry of entries) {
  const { model } = entry;
  test(`${model.id}: embed=1 fills a 960×540 and a 1280×720 slide without a scrollbar, with the parts show= asks for, and axe finds nothing on it`, async ({
    page,
  }) => {
    const param = model.params[0]!.name;
    const plot = (await plotSpecsOf(entry))[0]!.id;
    // A slide's choice (one plot, one control) fits whole; every plot and control keeps the slide still, the column scrolling.
    // A table has no clock: no transport to ask for.
    const clock = model.kind === 'table' ? '' : 'transport,';
    const choices = [
      { show: null, controls: 0, fits: true },
      { show: `canvas,${clock}plot:${plot},control:${param}`, controls: 1, fits: true },
      { show: `canvas,${clock}plots,controls`, controls: -1, fits: false },
    ];
    // One load per choice at the first slide's size, then resized to each, as a deck's scaling does.
    // An iframe's document lays out in its own viewport, so a window of the slide's size is the same
    // layout (slides.spec.ts embeds the lab in real iframes of a reveal.js deck).
    for (const { show, controls, fits } of choices) {
      const first = SLIDES[0]!;
      await page.setViewportSize(first);
      await page.goto(`./?model=${model.id}&embed=1${show ? `&show=${show}` : ''}`);
      await expect(page.getByTestId('stage')).toBeVisible({ timeout: 20_000 });
      if (show) await expect(page.locator('.plot .main-svg').first()).toBeVisible({ timeout: 20_000 });
      await waitForData(page, model);
      // The slide as embedded by default (the stage and the transport): axe finds nothing.
      if (show === null) expect(await axeViolations(page)).toEqual([]);
      for (const { width, height } of SLIDES) {
        await page.setViewportSize({ width, height });
        const where = `${model.id} in a ${width}×${height} frame, show=${show ?? '(none)'}`;
        // The frame lays itself out again after the resize: what must hold, polled until it settles.
        await expect
          .poll(
            () =>
              page.evaluate(
                ({ height, fits, controls }) => {
                  const root = document.scrollingElement!;
                  const box = (selector: string) => document.querySelector(selector)?.getBoundingClientRect() ?? null;
                  const columnOverflow = (selector: string) => {
                    const element = document.querySelector<HTMLElement>(selector);
                    return element && element.offsetParent !== null ? element.scrollHeight - element.clientHeight : 0;
                  };
                  const shownControls = [...document.querySelectorAll('.controls .param')].filter(
                    (element) => (element as HTMLElement).offsetParent !== null,
                  ).length;
                  const problems: string[] = [];
                  if (window.innerHeight !== height) problems.push(`the frame is ${window.innerHeight} px high`);
                  if (root.scrollWidth > root.clientWidth) problems.push('it scrolls sideways');
                  if (root.scrollHeight > root.clientHeight) problems.push('it scrolls down');
                  const columns = Math.max(columnOverflow('.plots'), columnOverflow('.controls'));
                  if (fits && columns > 0) problems.push(`a column overflows by ${columns} px`);
                  // The stage is the slide's subject: at least half its height, and the transport within the frame.
                  const stage = box('[data-testid="stage"]')!;
                  if (stage.height < height / 2) problems.push(`the stage is only ${stage.height} px high`);
                  const transport = box('.transport')!;
                  if (transport.bottom > height) problems.push(`the transport ends at ${transport.bottom} px`);
                  if ((box('.topbar')?.height ?? 0) > 0) problems.push('the top bar shows');
                  if (controls >= 0 ? shownControls !== controls : shownControls === 0)
                    problems.push(`${shownControls} controls show`);
                  return problems;
                },
                { height, fits, controls },
              ),
            { message: where, timeout: 5_000 },
          )
          .toEqual([]);
      }
    }
  });
}
