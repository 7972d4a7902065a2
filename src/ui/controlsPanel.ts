import type { ParamGroup, ParamSpec, ParamValues } from '../core/model';
import { presetParams, sameParams, specsFor } from '../core/params';
import type { LabState } from '../store/urlState';
import { ParamControl } from './controls';
import { h } from './dom';
import { PART_OFF } from './showParts';
import type { Lab } from './lab';
import type { ModelView } from './modelView';
import { strings } from './strings';

/**
 * The preset menu and one control a parameter, in fieldsets by group; controls that do not apply
 * are hidden, and labels follow the view's `paramLabels`. Where the parameters depend on the
 * values (a species typed into a network brings its initial concentration), controls come and go
 * with them; `shows` says whether a new one is part of the page (`show=`).
 */
export function controlsPanel(lab: Lab, view: ModelView, shows: (name: string) => boolean = () => true): HTMLElement[] {
  const { model } = lab;
  const presetSelect = h(
    'select',
    { 'data-testid': 'preset', 'aria-label': strings.controls.preset },
    h('option', { value: '', text: strings.controls.choosePreset }),
  );
  for (const preset of model.presets) presetSelect.append(h('option', { value: preset.name, text: preset.label }));
  // The menu names the preset the parameters equal, however they got there (a link, a reset, a
  // slider moved back), and the placeholder once they differ from every preset.
  const presetValues = model.presets.map((preset) => ({
    name: preset.name,
    params: presetParams(model, preset),
  }));
  const matchingPreset = (params: ParamValues) =>
    presetValues.find((preset) => sameParams(preset.params, params))?.name ?? '';
  lab.listen(presetSelect, 'change', () => {
    lab.applyPreset(presetSelect.value);
    // Picking the placeholder changes nothing: the menu goes back to what the parameters are.
    presetSelect.value = matchingPreset(lab.params);
  });

  const controls = new Map<string, ParamControl>();
  const sink = {
    change: (name: string, value: number | string) => {
      if (!lab.setParam(name, value))
        controls.get(name)?.refused(lab.params[name]!, lab.conflict({ [name]: value }) ?? '');
    },
    reject: (message: string) => lab.report([message]),
  };
  const groups = new Map<ParamGroup, HTMLFieldSetElement>();
  const add = (spec: ParamSpec) => {
    const control = new ParamControl(spec, lab.params[spec.name] ?? spec.default, sink);
    controls.set(spec.name, control);
    const group = spec.group ?? 'physical';
    if (!groups.has(group)) {
      const fieldset = h('fieldset', { class: 'group' }, h('legend', { text: strings.controls.groups[group] }));
      // A group met after the page was built goes after the others.
      [...groups.values()].at(-1)?.after(fieldset);
      groups.set(group, fieldset);
    }
    groups.get(group)!.append(control.element);
    return control;
  };
  let specs = specsFor(model, lab.params);
  specs.forEach(add);
  /** The controls for the parameters these values have: new ones made, gone ones removed. */
  const follow = (params: ParamValues) => {
    const now = specsFor(model, params);
    if (now === specs) return;
    specs = now;
    const names = new Set(now.map((spec) => spec.name));
    for (const [name, control] of controls)
      if (!names.has(name)) {
        control.element.remove();
        controls.delete(name);
      }
    for (const spec of now)
      if (!controls.has(spec.name)) add(spec).element.classList.toggle(PART_OFF, !shows(spec.name));
  };
  // A preset may change any value, a reset drops what was typed and not entered. Other restarts
  // leave the controls alone: one may be half typed in.
  const showAll = (state: LabState) => {
    for (const [name, control] of controls) control.show(state.params[name]!);
  };
  lab.on('reset', showAll);
  lab.listen(presetSelect, 'change', () => showAll(lab.store.get()));
  lab.watch((state, previous) => {
    if (!previous || previous.params !== state.params) presetSelect.value = matchingPreset(state.params);
    follow(state.params);
    const labels = view.paramLabels?.(state.params) ?? {};
    for (const spec of specs) {
      const control = controls.get(spec.name)!;
      control.element.hidden = spec.relevantWhen ? !spec.relevantWhen(state.params) : false;
      const { label = spec.label, unit = spec.unit } = labels[spec.name] ?? {};
      control.relabel(label, unit);
      // A value set from outside the controls (a dragged body) shows at once.
      const value = state.params[spec.name]!;
      if (previous && previous.params[spec.name] !== value) control.show(value);
    }
  });
  return [h('label', { class: 'preset' }, `${strings.controls.preset} `, presetSelect), ...groups.values()];
}
