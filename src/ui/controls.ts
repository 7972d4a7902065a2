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
  private readonly field: HTMLInputElement | HTMLSelectElement;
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
      this.element = h('div', { class: 'param' }, label, field, spec.kind === 'text' ? null : range);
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
    if (this.slider && this.scale) this.slider.value = String(this.scale.toPosition(Number(value)));
    this.speakValue();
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
      this.show(this.value);
      this.sink.reject(error.message);
    }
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
