import type { Page } from '@playwright/test';
import type { Model, ParamSpec } from '../../src/core/model';
import { parseParam } from '../../src/core/params';
import { solverSpecs } from '../../src/core/solverSettings';
import { findModel, loadAllModels, models } from '../../src/models/registry';
import { parseQuery } from '../../src/store/urlState';
import { expect, test, waitForData } from './fixtures';

/**
 * Fuzzing, as PhET does: each model page of the registry is driven for FUZZ_SECONDS (4 in
 * `npm test`, 60 in `npm run fuzz`) with random valid and invalid input (fields, sliders, menus,
 * presets, solver settings, transport, keys, the pointer on the canvas, links), while the page must
 * stay free of errors, responsive and honest. Every step is drawn from a PRNG seeded by FUZZ_SEED
 * and the model's id: a failure prints the seed and the steps that led to it, and
 * `FUZZ_SEED=<seed> npx playwright test tests/e2e/fuzz.spec.ts -g <model>` replays them.
 * `npm test` uses a fixed seed, so CI meets the same inputs every time; `FUZZ_SEED=random` (what
 * `npm run fuzz` sets) explores new ones.
 */
const SECONDS = Number(process.env.FUZZ_SECONDS ?? 4);
const SEED =
  process.env.FUZZ_SEED === 'random' ? Math.floor(Math.random() * 2 ** 32) : Number(process.env.FUZZ_SEED ?? 20261214);
/** The longest garbage value in a link: servers refuse request lines past 8–16 kB. */
const LINK_LONGEST = 2000;
/** How long the page's main thread may take to answer a round trip. */
const RESPONSIVE_MS = 5000;

/** mulberry32: a small, fast PRNG whose whole state is one 32-bit number. */
function prng(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 2 ** 32;
  };
}

function hash(text: string): number {
  let h = 2166136261;
  for (const char of text) h = Math.imul(h ^ char.charCodeAt(0), 16777619);
  return h >>> 0;
}

/** Typed values no number field may accept. */
const NONSENSE = [
  '',
  ' ',
  '1e400',
  '-1e400',
  '1e-400',
  '0x10',
  '0b11',
  '0o7',
  'NaN',
  'Infinity',
  '-Infinity',
  '1,5',
  '1..2',
  '--1',
  '½',
  '١٢',
  'null',
  'undefined',
  '&amp;',
  '%3Cscript%3E',
  '\u202e1',
];
/** Injections none may run: each calls alert(), which the fixtures catch, or is refused by the CSP, which they catch too. */
const INJECTIONS = [
  '<img src=x onerror=alert(1)>',
  '<svg onload=alert(1)>',
  '<details open ontoggle=alert(1)>',
  '<iframe src="javascript:alert(1)">',
  '"><script>alert(1)</script>',
  "'; alert(1); //",
  '${alert(1)}',
  'javascript:alert(1)',
];

class Fuzzer {
  readonly random: () => number;
  readonly log: string[] = [];

  constructor(
    readonly page: Page,
    readonly model: Model,
    seed: number,
  ) {
    this.random = prng(seed);
  }

  pick<T>(items: readonly T[]): T {
    return items[Math.floor(this.random() * items.length)]!;
  }

  chance(p: number): boolean {
    return this.random() < p;
  }

  /** A value for a parameter: in its range (often at an end), out of it, or garbage. */
  value(spec: ParamSpec, longest?: number): string {
    if (spec.kind === 'choice' || spec.kind === 'text')
      return this.chance(0.7) ? this.pick(spec.choices ?? [String(spec.default)]) : this.garbage(longest);
    const min = spec.min ?? -1e6;
    const max = spec.max ?? 1e6;
    const roll = this.random();
    let value: number;
    if (roll < 0.15) value = this.pick([min, max, Number(spec.default)]);
    else if (roll < 0.45)
      value = spec.scale === 'log' && min > 0 ? min * (max / min) ** this.random() : min + (max - min) * this.random();
    else if (roll < 0.65)
      value = this.chance(0.5) ? min - (max - min) * this.random() - 1e-9 : max * (1 + this.random()) + 1;
    else return this.garbage(longest);
    if (spec.kind === 'integer' && this.chance(0.8)) value = Math.round(value);
    return this.pick([String(value), value.toExponential(), ` ${Number(value.toPrecision(4))} `]);
  }

  /** Garbage up to `longest` characters (a link stays short enough for a server to take it). */
  garbage(longest = 100_000): string {
    if (this.chance(0.1)) return '9'.repeat(1 + Math.floor(this.random() * longest));
    if (this.chance(0.1)) return 'x'.repeat(1 + Math.floor(this.random() * longest));
    return this.pick(this.chance(0.5) ? INJECTIONS : NONSENSE);
  }

  note(step: string): void {
    this.log.push(step);
  }

  /**
   * The model's controls the reader can see and use now, by test id. The top bar's own buttons (fullscreen,
   * present, export, copy) are left out: fullscreen hides every control behind it, and each has a
   * spec of its own.
   */
  async visibleControls(): Promise<string[]> {
    return this.page.evaluate(() =>
      [...document.querySelectorAll<HTMLElement>('[data-testid]')]
        .filter(
          (element) =>
            /^(INPUT|SELECT|BUTTON)$/.test(element.tagName) &&
            element.checkVisibility() &&
            !(element as HTMLInputElement).disabled &&
            element.closest('.topbar') === null,
        )
        .map((element) => element.dataset.testid!),
    );
  }

  async onModelPage(): Promise<boolean> {
    return (await this.page.getByTestId('stage').count()) > 0;
  }

  specFor(testId: string): { spec: ParamSpec; field: string } | null {
    const [prefix, ...rest] = testId.split('-');
    const name = rest.join('-');
    const param = this.model.params.find((p) => p.name === name);
    const setting = solverSpecs.find((p) => p.name === name);
    if (param && (prefix === 'param' || prefix === 'slider')) return { spec: param, field: `param-${name}` };
    if (setting && (prefix === 'solver' || prefix === 'slider')) return { spec: setting, field: `solver-${name}` };
    return null;
  }

  /** Types a value into a field and checks the page took it, or refused it by name and kept the last good one. */
  async typeInto(testId: string, spec: ParamSpec): Promise<void> {
    const raw = this.value(spec);
    this.note(`type ${testId} = ${JSON.stringify(raw.length > 40 ? `${raw.slice(0, 40)}…(${raw.length})` : raw)}`);
    const field = this.page.getByTestId(testId);
    const before = await field.inputValue();
    let accepted: string | null;
    try {
      accepted = String(parseParam(spec, raw));
    } catch {
      accepted = null;
    }
    if (spec.kind === 'choice') {
      if (accepted === null) return; // A menu offers only its choices; bad ones come through links.
      await field.selectOption(accepted);
    } else {
      await field.fill(raw);
      await field.press('Enter');
    }
    const alert = this.page.getByTestId('error');
    if (accepted === null) {
      await expect(alert, `a refused ${spec.name} is named`).toBeVisible();
      await expect(alert).toContainText(`${spec.name}=`);
      await expect(field, `a refused ${spec.name} keeps its last good value`).toHaveValue(before);
    } else if (!(await alert.isVisible())) {
      // Taken, unless the model refused the combination (it says so in the alert).
      await expect(field).toHaveValue(accepted);
      const key = testId.startsWith('solver-') ? `ode.${spec.name}` : spec.name;
      await expect.poll(() => new URL(this.page.url()).searchParams.get(key)).toBe(accepted);
    }
  }

  async slide(testId: string, spec: ParamSpec, field: string): Promise<void> {
    const slider = this.page.getByTestId(testId);
    if (this.chance(0.5)) {
      const keys = ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'PageUp', 'PageDown', 'Home', 'End'];
      const presses = Array.from({ length: 1 + Math.floor(this.random() * 4) }, () => this.pick(keys));
      this.note(`keys on ${testId}: ${presses.join(' ')}`);
      await slider.focus();
      for (const key of presses) await this.page.keyboard.press(key);
    } else {
      const box = await slider.boundingBox();
      if (!box) return;
      const from = this.random();
      const to = this.random() * 1.4 - 0.2;
      this.note(`drag ${testId} from ${from.toFixed(3)} to ${to.toFixed(3)}`);
      const y = box.y + box.height / 2;
      await this.page.mouse.move(box.x + from * box.width, y);
      await this.page.mouse.down();
      await this.page.mouse.move(box.x + to * box.width, y, { steps: 4 });
      await this.page.mouse.up();
    }
    // A slider only ever produces allowed values.
    const shown = await this.page.getByTestId(field).inputValue();
    expect(() => parseParam(spec, shown), `${spec.name} from its slider`).not.toThrow();
  }

  async pickOption(testId: string): Promise<void> {
    // An embed shows the stage and the transport alone: a menu it hides is not the reader's to use.
    if (!(await this.page.getByTestId(testId).isVisible())) return this.note(`${testId} is hidden`);
    const options = await this.page
      .getByTestId(testId)
      .evaluate((select: HTMLSelectElement) => [...select.options].map((option) => option.value));
    const option = this.pick(options);
    this.note(`select ${testId} = ${option}`);
    await this.page.getByTestId(testId).selectOption(option);
  }

  /** A tool of the view or the sweep panel: a field without a spec here gets any value. */
  async other(testId: string, tag: string): Promise<void> {
    if (tag === 'SELECT') return this.pickOption(testId);
    if (tag === 'BUTTON') {
      this.note(`click ${testId}`);
      return this.page.getByTestId(testId).click();
    }
    const raw = this.chance(0.5)
      ? String((this.random() - 0.3) * 10 ** Math.floor(this.random() * 8 - 3))
      : this.garbage();
    this.note(`type ${testId} = ${JSON.stringify(raw.slice(0, 40))}`);
    // Typed over the old value: a number input keeps only what it can read.
    const input = this.page.getByTestId(testId);
    await input.selectText();
    await this.page.keyboard.insertText(raw);
    await input.press('Enter');
    await input.blur();
  }

  async shortcut(): Promise<void> {
    const key = this.pick([' ', 'ArrowRight', 'r', 'R', 'Escape', 'Tab', 'Enter', 'ArrowLeft', 'Home']);
    this.note(`key ${JSON.stringify(key)}`);
    await this.page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await this.page.keyboard.press(key);
  }

  async pointer(): Promise<void> {
    const box = await this.page.getByTestId('stage').boundingBox();
    if (!box) return;
    const point = () => ({
      x: box.x + (this.random() * 1.2 - 0.1) * box.width,
      y: box.y + (this.random() * 1.2 - 0.1) * box.height,
    });
    const start = point();
    this.note(`pointer on the canvas at ${start.x.toFixed(0)},${start.y.toFixed(0)}`);
    await this.page.mouse.move(start.x, start.y);
    await this.page.mouse.down();
    for (let i = Math.floor(this.random() * 6); i > 0; i--) {
      const next = point();
      await this.page.mouse.move(next.x, next.y, { steps: 3 });
    }
    await this.page.mouse.up();
  }

  /** A link with random keys and values, good and bad; the page must name each bad one, as parseQuery does. */
  async load(): Promise<void> {
    const query: [string, string][] = [['model', this.chance(0.05) ? this.garbage(LINK_LONGEST) : this.model.id]];
    for (const spec of this.model.params) if (this.chance(0.3)) query.push([spec.name, this.value(spec, LINK_LONGEST)]);
    if (this.model.kind === 'ode')
      for (const spec of solverSpecs)
        if (this.chance(0.2)) query.push([`ode.${spec.name}`, this.value(spec, LINK_LONGEST)]);
    if (this.chance(0.3))
      query.push(['speed', this.pick(['max', '0', '-1', '1e400', '5', '1000', this.garbage(LINK_LONGEST)])]);
    if (this.chance(0.2)) query.push(['play', this.pick(['0', '1', '2', ''])]);
    if (this.chance(0.1)) query.push(['embed', '1']);
    if (this.chance(0.1)) query.push([this.garbage(LINK_LONGEST), this.garbage(LINK_LONGEST)]);
    if (this.chance(0.1) && query.length > 1) query.push(this.pick(query));
    const search = `?${new URLSearchParams(query).toString()}`;
    this.note(`load ${search.length > 300 ? `${search.slice(0, 300)}…` : search}`);
    await this.page.goto(`./${search}`);
    const { state, errors } = parseQuery(search, findModel);
    const alert = this.page.getByTestId('error');
    if (errors.length > 0) {
      await expect(alert).toBeVisible();
      for (const message of errors) await expect(alert).toContainText(message.slice(0, 60));
    }
    if (state) await expect(this.page.getByTestId('stage')).toBeVisible();
  }

  /** One random step. */
  async act(): Promise<void> {
    if (!(await this.onModelPage()) || this.chance(0.05)) return this.load();
    const roll = this.random();
    if (roll < 0.08) return this.shortcut();
    if (roll < 0.16) return this.pointer();
    // A table has no clock: no transport to press.
    const timed = this.model.kind !== 'table';
    if (roll < 0.26 && timed) {
      const button = this.pick(['play', 'step', 'reset']);
      // A run that stopped disables Play: a reader cannot press it, and the status must say why.
      if (!(await this.page.getByTestId(button).isEnabled())) {
        this.note(`${button} is disabled`);
        return expect(this.page.getByTestId('status'), `a disabled ${button} is explained`).not.toBeEmpty();
      }
      this.note(`click ${button}`);
      return this.page.getByTestId(button).click();
    }
    if (roll < 0.3 && timed) return this.pickOption('speed');
    if (roll < 0.36) return this.pickOption('preset');
    const controls = (await this.visibleControls()).filter(
      (id) => !['play', 'step', 'reset', 'speed', 'preset'].includes(id),
    );
    if (controls.length === 0) return;
    const testId = this.pick(controls);
    const known = this.specFor(testId);
    if (!known) {
      const tag = await this.page.getByTestId(testId).evaluate((element) => element.tagName);
      return this.other(testId, tag);
    }
    if (testId.startsWith('slider-')) return this.slide(testId, known.spec, known.field);
    return this.typeInto(testId, known.spec);
  }

  /** What must hold after every step. */
  async check(problems: string[]): Promise<void> {
    expect(problems, 'no console error, page error, failed request, CSP violation or dialog').toEqual([]);
    const answer = await Promise.race([
      this.page.evaluate(() => {
        const text = (id: string) => document.querySelector(`[data-testid="${id}"]`)?.textContent ?? null;
        return {
          time: text('sim-time'),
          status: text('status'),
          readouts: ['observables', 'drift', 'stats', 'notes'].map((id) => text(id) ?? '').join(' '),
        };
      }),
      new Promise<null>((resolve) => setTimeout(() => resolve(null), RESPONSIVE_MS)),
    ]);
    expect(answer, `the page answers within ${RESPONSIVE_MS} ms`).not.toBeNull();
    if (!answer || answer.time === null) return; // The gallery, after a link to an unknown model.
    expect(answer.time, 'the time readout').toMatch(/^-?\d+\.\d{3}$/);
    // A run that stopped says why (its status); one that runs on shows only finite numbers.
    if (!answer.status) expect(answer.readouts, 'readouts of a running run').not.toMatch(/NaN|undefined/);
  }
}

test.describe('fuzzing', () => {
  test.describe.configure({ timeout: (SECONDS + 60) * 1000 });
  // The fuzzer reads links here as the page does: every model's code loaded first (ModelInfo.load).
  test.beforeAll(loadAllModels);
  // An action that cannot happen fails within seconds, with the replay and the steps, not at the test's timeout.
  test.use({ actionTimeout: 10_000 });
  for (const model of models) {
    test(`${model.id} survives random input`, async ({ page, problems }) => {
      const seed = (SEED ^ hash(model.id)) >>> 0;
      test.info().annotations.push({ type: 'seed', description: `FUZZ_SEED=${SEED}` });
      console.log(`fuzz ${model.id}: FUZZ_SEED=${SEED} FUZZ_SECONDS=${SECONDS}`);
      const fuzzer = new Fuzzer(page, model, seed);
      await page.goto(`./?model=${model.id}`);
      const end = Date.now() + SECONDS * 1000;
      try {
        while (Date.now() < end) {
          await fuzzer.act();
          await fuzzer.check(problems);
        }
        // The page still works: a fresh link to the model runs.
        fuzzer.note('load the defaults');
        await page.goto(`./?model=${model.id}`);
        await waitForData(page, model, 0.1);
        await fuzzer.check(problems);
      } catch (error) {
        const steps = fuzzer.log.slice(-20).map((step, i) => `  ${fuzzer.log.length - 20 + i + 1}. ${step}`);
        (error as Error).message =
          `fuzz ${model.id} failed (replay: FUZZ_SEED=${SEED} npx playwright test tests/e2e/fuzz.spec.ts -g ${model.id}) after ${fuzzer.log.length} steps; the last:\n${steps.join('\n')}\n\n${(error as Error).message}`;
        throw error;
      }
      console.log(`fuzz ${model.id}: ${fuzzer.log.length} steps`);
    });
  }
});
