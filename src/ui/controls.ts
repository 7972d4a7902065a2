import type { ParamSpec, ParamValue } from '../core/model';
import { ParamError, parseParam } from '../core/params';
import { h } from './dom';
import { type SliderScale, sliderScale } from './sliderScale';
import { strings } from './strings';

/** Where a control sends a value that passed validation, and where it reports one that did not. */
export interface ControlSink {
  change(name: string, value: ParamValue): void;
  reject(message: string): void;
}

/**
 * One row per parameter: a slider and a numeric field for numbers (log-spaced where the spec says
 * so), a menu for choices. Every value goes through parseParam, the same check as the URL and the
 * command line; a rejected value restores the last good one.
 */
export class ParamControl {
  readonly element: HTMLElement;
  private readonly field: HTMLInputElement | HTMLSelectElement | HTMLTextAreaElement;
  /** Under a text box: why the text typed there was refused (it stays in the box, to be mended). */
  private readonly problem: HTMLElement | null = null;
  private readonly slider: HTMLInputElement | null = null;
  /** How the slider's positions map to values (log, log with zero, linear); null for a field alone. */
  private readonly scale: SliderScale | null;
  private value: ParamValue;
  private readonly labelText = document.createTextNode('');
  private readonly unitText = h('span', { class: 'unit' });
  private unit = '';

  constructor(
    private readonly spec: ParamSpec,
    initial: ParamValue,
    private readonly sink: ControlSink,
    testPrefix = 'param',
  ) {
    this.value = initial;
    this.scale = sliderScale(spec);
    const id = `${testPrefix}-${spec.name}`;
    const label = h('label', { for: id, class: 'param-label' }, this.labelText, this.unitText);
    this.relabel(spec.label, spec.unit);
    if (spec.kind === 'choice') {
      const select = h('select', { id, 'data-testid': id, name: spec.name });
      for (const choice of spec.choices ?? []) select.append(h('option', { value: choice, text: choice }));
      select.value = String(initial);
      select.addEventListener('change', () => this.commit(select.value));
      this.field = select;
      this.element = h('div', { class: 'param choice' }, label, select);
      return;
    }
    if (spec.kind === 'text') {
      const box = h('textarea', {
        id,
        'data-testid': id,
        name: spec.name,
        class: 'param-field param-text',
        // As tall as the text, up to a point (it resizes): a slide's column holds it whole.
        rows: Math.min(8, Math.max(2, String(initial).split('\n').length)),
        'aria-describedby': `${id}-hint ${id}-problem`,
        autocomplete: 'off',
        spellcheck: 'false',
      });
      box.value = String(initial);
      box.addEventListener('change', () => this.commit(box.value));
      box.addEventListener('keydown', (event) => {
        if (event.key === 'Enter' && (event.ctrlKey || event.metaKey)) this.commit(box.value);
      });
      this.field = box;
      // Its test id is not `param-…`: that prefix names a parameter's field (see applyShowParts).
      this.problem = h('p', {
        id: `${id}-problem`,
        class: 'param-problem',
        'data-testid': `problem-${spec.name}`,
        hidden: true,
      });
      const hint = h('span', { id: `${id}-hint`, class: 'range', text: strings.controls.textHint });
      this.element = h('div', { class: 'param text' }, label, box, hint, this.problem);
      return;
    }
    const field = h('input', {
      id,
      'data-testid': id,
      name: spec.name,
      type: 'text',
      inputmode: 'decimal',
      class: 'param-field',
      'aria-describedby': `${id}-range`,
      autocomplete: 'off',
      spellcheck: 'false',
    });
    field.value = String(initial);
    field.addEventListener('change', () => this.commit(field.value));
    field.addEventListener('keydown', (event) => {
      if (event.key === 'Enter') this.commit(field.value);
    });
    this.field = field;
    const range = h('span', {
      id: `${id}-range`,
      class: 'range',
      text: `${shownBound(spec.min)} … ${shownBound(spec.max)}`,
    });
    if (!this.scale) {
      this.element = h('div', { class: 'param' }, label, field, range);
      return;
    }
    const scale = this.scale;
    const slider = h('input', {
      type: 'range',
      min: 0,
      max: scale.positions,
      step: 1,
      'data-testid': `slider-${spec.name}`,
      'aria-label': strings.controls.sliderLabel(spec.label),
      class: 'param-slider',
    });
    slider.value = String(scale.toPosition(Number(initial)));
    slider.addEventListener('input', () => {
      const value = scale.fromPosition(Number(slider.value));
      field.value = String(value);
      this.commit(String(value));
    });
    this.slider = slider;
    this.speakValue();
    this.element = h('div', { class: 'param' }, label, h('div', { class: 'param-inputs' }, slider, field), range);
  }

  /** Names the parameter as the reader should read it now (an analogy's symbol and unit). */
  relabel(label: string, unit: string): void {
    this.labelText.data = label;
    this.unitText.textContent = unit ? ` (${unit})` : '';
    this.unit = unit;
    this.slider?.setAttribute('aria-label', strings.controls.sliderLabel(label));
    this.speakValue();
  }

  /** Shows a value set from elsewhere (a preset, a reset) without reporting it back. */
  show(value: ParamValue): void {
    this.value = value;
    this.field.value = String(value);
    this.explain(null);
    if (this.slider && this.scale) this.slider.value = String(this.scale.toPosition(Number(value)));
    this.speakValue();
  }

  /**
   * The value passed its own check but the model refused it with the others (a rate constant
   * negative at this temperature): a number goes back to `current`, typed text stays with the reason.
   */
  refused(current: ParamValue, reason: string): void {
    if (!this.problem) return this.show(current);
    this.value = current;
    this.explain(reason);
  }

  /** A screen reader says the slider's value and unit ("2.5 rad/s"), not its position out of 1000. */
  private speakValue(): void {
    this.slider?.setAttribute('aria-valuetext', this.unit ? `${this.value} ${this.unit}` : String(this.value));
  }

  private commit(raw: string): void {
    try {
      const value = parseParam(this.spec, raw);
      if (value === this.value) {
        this.show(value);
        return;
      }
      this.show(value);
      this.sink.change(this.spec.name, value);
    } catch (error) {
      if (!(error instanceof ParamError)) throw error;
      // A number goes back to the last good one; typed text stays, with what is wrong under it.
      if (this.problem) this.explain(error.message);
      else this.show(this.value);
      this.sink.reject(error.message);
    }
  }

  /** Shows under a text box why its text was refused, or clears that. */
  private explain(message: string | null): void {
    if (!this.problem) return;
    this.problem.textContent = message ?? '';
    this.problem.hidden = message === null;
    this.field.toggleAttribute('aria-invalid', message !== null);
  }
}

/**
 * A value set by hand (a slider, a dragged body) rounded to a few significant digits of its range,
 * so the link stays readable, and kept inside the range.
 */
export function tidyValue(spec: ParamSpec, value: number): number {
  const { min = 0, max = 1 } = spec;
  const clamp = (x: number) => Math.min(max, Math.max(min, x));
  if (spec.kind === 'integer') return clamp(Math.round(value));
  const step =
    spec.scale === 'log' && value > 0
      ? 10 ** (Math.floor(Math.log10(value)) - 2)
      : 10 ** (Math.floor(Math.log10(max - min)) - 3);
  return clamp(Number((Math.round(value / step) * step).toPrecision(12)));
}

/** A range's end as a reader wants it: six significant digits (π as 3.14159, not 3.141592653589793). */
function shownBound(value: number | undefined): string {
  return value === undefined ? '?' : String(Number(value.toPrecision(6)));
}
