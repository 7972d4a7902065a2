import type { ParamGroup } from '../core/model';
import type { LabState } from '../store/urlState';
import { ParamControl } from './controls';
import { h } from './dom';
import type { Lab } from './lab';

const GROUP_TITLES: Record<ParamGroup, string> = {
  physical: 'Parameters',
  initial: 'Initial conditions',
  numerics: 'Numerics',
  boundary: 'Boundaries',
};

/** The preset menu and one control a parameter, in fieldsets by group; controls that do not apply are hidden. */
export function controlsPanel(lab: Lab): HTMLElement[] {
  const { model } = lab;
  const presetSelect = h(
    'select',
    { 'data-testid': 'preset', 'aria-label': 'Preset' },
    h('option', { value: '', text: 'Choose a preset…' }),
  );
  for (const preset of model.presets) presetSelect.append(h('option', { value: preset.name, text: preset.label }));
  lab.listen(presetSelect, 'change', () => lab.applyPreset(presetSelect.value));

  const controls = new Map<string, ParamControl>();
  const sink = {
    change: (name: string, value: number | string) => {
      if (lab.setParam(name, value)) presetSelect.value = '';
      else controls.get(name)?.show(lab.params[name]!);
    },
    reject: (message: string) => lab.report([message]),
  };
  const groups = new Map<ParamGroup, HTMLFieldSetElement>();
  for (const spec of model.params) {
    const control = new ParamControl(spec, lab.params[spec.name] ?? spec.default, sink);
    controls.set(spec.name, control);
    const group = spec.group ?? 'physical';
    if (!groups.has(group))
      groups.set(group, h('fieldset', { class: 'group' }, h('legend', { text: GROUP_TITLES[group] })));
    groups.get(group)!.append(control.element);
  }
  // A preset may change any value, a reset drops what was typed and not entered. Other restarts
  // leave the controls alone: one may be half typed in.
  const showAll = (state: LabState) => {
    for (const [name, control] of controls) control.show(state.params[name]!);
  };
  lab.on('reset', showAll);
  lab.listen(presetSelect, 'change', () => showAll(lab.store.get()));
  lab.watch((state) => {
    for (const spec of model.params)
      controls.get(spec.name)!.element.hidden = spec.relevantWhen ? !spec.relevantWhen(state.params) : false;
  });
  return [h('label', { class: 'preset' }, 'Preset ', presetSelect), ...groups.values()];
}
