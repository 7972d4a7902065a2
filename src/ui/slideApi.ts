import type { EventRecord, ModelInfo, ParamValues } from '../core/model';
import { assignParams, shortValue } from '../core/params';
import type { Lab } from './lab';
import { strings } from './strings';

/**
 * The slide-deck API: a deck that embeds the lab in an iframe drives it with `postMessage`, and the
 * lab answers the same way. Messages are plain data, read field by field and never evaluated; only
 * the page's own origin and those the link's `origin=` lists are answered. docs/embedding.md is
 * the reference.
 */

/** What a deck may send. */
export type SlideCommand =
  | { readonly type: 'simlab:play' }
  | { readonly type: 'simlab:pause' }
  | { readonly type: 'simlab:reset' }
  | { readonly type: 'simlab:step' }
  | { readonly type: 'simlab:get' }
  | { readonly type: 'simlab:set'; readonly params: ParamValues }
  | { readonly type: 'simlab:preset'; readonly name: string };

/** What the lab sends: `ready` once it has started, `state` for each `get`, `event` for each event of the run. */
export type SlideMessage =
  | { readonly type: 'simlab:ready'; readonly model: string }
  | {
      readonly type: 'simlab:state';
      readonly t: number;
      readonly params: ParamValues;
      readonly playing: boolean;
      /** The state and observables at t by column name, as a row of `simlab run` has them. */
      readonly values: Record<string, number>;
    }
  | { readonly type: 'simlab:event'; readonly name: string; readonly t: number; readonly values: EventRecord['values'] }
  | { readonly type: 'simlab:error'; readonly message: string };

const PREFIX = 'simlab:';
export const COMMAND_TYPES: readonly SlideCommand['type'][] = [
  'simlab:play',
  'simlab:pause',
  'simlab:reset',
  'simlab:step',
  'simlab:set',
  'simlab:preset',
  'simlab:get',
];
/** The lab's own messages: a page that is not embedded receives what it posts, and must not answer itself. */
const MESSAGE_TYPES: readonly SlideMessage['type'][] = ['simlab:ready', 'simlab:state', 'simlab:event', 'simlab:error'];

/** A command read from a message, the reasons it was refused, or null: the message is not for the lab. */
export type ParsedMessage = { readonly command: SlideCommand } | { readonly errors: readonly string[] } | null;

/**
 * Reads one message. Only objects whose `type` starts with `simlab:` are the lab's: anything else
 * (reveal.js tells each iframe `slide:start` and `slide:stop`) is left alone. An unknown `simlab:`
 * type, a missing field, or a parameter value the URL or a slider would refuse is an error. `set`
 * is checked whole, against the current parameters too (the model's conditions between them), so a
 * refused set changes nothing.
 */
export function parseMessage(data: unknown, model: ModelInfo, current: ParamValues): ParsedMessage {
  if (typeof data === 'string' && data.startsWith(PREFIX)) return { errors: [strings.slides.apiNotAnObject(data)] };
  if (typeof data !== 'object' || data === null || Array.isArray(data)) return null;
  const record = data as Record<string, unknown>;
  const type = record.type;
  if (typeof type !== 'string' || !type.startsWith(PREFIX)) return null;
  if ((MESSAGE_TYPES as readonly string[]).includes(type)) return null;
  switch (type) {
    case 'simlab:play':
    case 'simlab:pause':
    case 'simlab:reset':
    case 'simlab:step':
    case 'simlab:get':
      return { command: { type } };
    case 'simlab:set':
      return parseSet(record.params, model, current);
    case 'simlab:preset': {
      const name = record.name;
      const names = model.presets.map((preset) => preset.name);
      if (typeof name === 'string' && names.includes(name)) return { command: { type, name } };
      return { errors: [strings.slides.apiUnknownPreset(shownValue(name), model.id, names)] };
    }
    default:
      return { errors: [strings.slides.apiUnknownType(type, COMMAND_TYPES)] };
  }
}

function parseSet(params: unknown, model: ModelInfo, current: ParamValues): ParsedMessage {
  if (typeof params !== 'object' || params === null || Array.isArray(params) || Object.keys(params).length === 0)
    return { errors: [strings.slides.apiSetNeedsParams(model.params[0]?.name ?? 'name')] };
  // Numbers and text are what a slider and the URL give; anything else is refused as they would refuse it.
  const given = Object.entries(params as Record<string, unknown>);
  const assigned = assignParams(model, current, given, shownValue);
  const errors = assigned.problems.map((problem) =>
    problem.kind === 'refused'
      ? problem.error.message
      : strings.slides.apiUnknownParam(shortValue(problem.name), model.id, problem.known),
  );
  if (errors.length > 0) return { errors };
  const conflict = model.checkParams?.(assigned.params);
  if (conflict) return { errors: [conflict] };
  const values = Object.fromEntries(given.map(([name]) => [name, assigned.params[name]!]));
  return { command: { type: 'simlab:set', params: values } };
}

/** A value as a message shows it: cloned data may be anything from a number to a nested object. */
function shownValue(value: unknown): string {
  if (typeof value === 'string') return `'${value}'`;
  if (Array.isArray(value)) return strings.slides.anArray;
  if (typeof value === 'object' && value !== null) return strings.slides.anObject;
  return String(value);
}

/**
 * The origins `origin=` allows: a comma-separated list of http(s) origins, each written as the
 * browser writes `event.origin` (scheme, host, optional port; no path, no trailing slash). A
 * malformed one is refused with a message (saying the origin meant, where there is one) and the others stand.
 */
export function parseOrigins(raw: string): { origins: string[]; errors: string[] } {
  const origins: string[] = [];
  const errors: string[] = [];
  for (const entry of raw.split(',').map((part) => part.trim())) {
    let meant: string | null = null;
    try {
      const url = new URL(entry);
      if (url.protocol === 'http:' || url.protocol === 'https:') meant = url.origin;
    } catch {
      meant = null;
    }
    if (meant !== null && meant === entry) origins.push(entry);
    else errors.push(strings.slides.badOrigin(entry, meant));
  }
  return { origins, errors };
}

/** Whether a message from `origin` is answered: the page's own origin and those `origin=` lists. */
export function originAllowed(origin: string, allowed: readonly string[], own: string): boolean {
  return origin !== 'null' && (origin === own || allowed.includes(origin));
}

/** The origin of the page that embeds this one, where the browser tells it; null when it does not (or none does). */
function parentOrigin(): string | null {
  if (window.parent === window) return null;
  const ancestors = window.location.ancestorOrigins;
  if (ancestors && ancestors.length > 0) return ancestors[0]!;
  try {
    return document.referrer ? new URL(document.referrer).origin : null;
  } catch {
    return null;
  }
}

/**
 * Mounts the API on the page: reads `origin=` (and keeps it in the link), answers allowed
 * messages, and tells the embedding page (when its origin is allowed) and every window that has
 * sent a command that the lab is ready, and each event of the run after that.
 */
export function slideApi(lab: Lab, query: URLSearchParams): void {
  const own = window.location.origin;
  const given = query.getAll('origin');
  // A key given twice is reported by parseQuery; then only the page's own origin is answered.
  const { origins, errors } = given.length === 1 ? parseOrigins(given[0]!) : { origins: [], errors: [] };
  lab.addMessages(errors);
  if (origins.length > 0) lab.keepInLink('origin', origins.join(','));

  /** Where `ready` and the events go: the embedding page, and each window a command came from. */
  const listeners = new Map<MessageEventSource, string>();
  const parent = parentOrigin();
  if (parent !== null && originAllowed(parent, origins, own)) listeners.set(window.parent, parent);
  const send = (target: MessageEventSource, origin: string, message: SlideMessage) =>
    target.postMessage(message, { targetOrigin: origin });
  const broadcast = (message: SlideMessage) => {
    for (const [target, origin] of listeners) send(target, origin, message);
  };

  let ready = false;
  const announce = () => {
    if (ready) return;
    ready = true;
    broadcast({ type: 'simlab:ready', model: lab.model.id });
  };
  // Ready once the start has settled: the first frame, or the start time (t=) reached.
  lab.on('frame', (frame) => {
    if (!ready && !lab.seeking) announce();
    else if (ready)
      for (const { name, t, values } of frame.events) broadcast({ type: 'simlab:event', name, t, values });
  });
  lab.on('seeked', announce);
  lab.on('stopped', announce);

  lab.listen(window, 'message', (incoming) => {
    const event = incoming as MessageEvent<unknown>;
    const source = event.source;
    if (!source || !originAllowed(event.origin, origins, own)) return;
    const parsed = parseMessage(event.data, lab.model, lab.params);
    if (parsed === null) return;
    listeners.set(source, event.origin);
    const refuse = (messages: readonly string[]) => {
      lab.addMessages(messages);
      for (const message of messages) send(source, event.origin, { type: 'simlab:error', message });
    };
    if ('errors' in parsed) {
      refuse(parsed.errors);
      return;
    }
    const { command } = parsed;
    switch (command.type) {
      case 'simlab:play':
        if (lab.model.kind === 'table') refuse([strings.slides.apiNoClock(lab.model.id, lab.model.variable)]);
        else if (lab.stopReason !== null) refuse([strings.slides.apiStopped(lab.stopReason)]);
        else lab.setPlaying(true);
        return;
      case 'simlab:pause':
        lab.setPlaying(false);
        return;
      case 'simlab:reset':
        lab.reset();
        return;
      case 'simlab:step':
        lab.step();
        return;
      case 'simlab:set':
        lab.setParams(command.params);
        return;
      case 'simlab:preset':
        lab.applyPreset(command.name);
        return;
      case 'simlab:get':
        send(source, event.origin, {
          type: 'simlab:state',
          t: lab.latest?.t ?? 0,
          params: { ...lab.params },
          playing: lab.playing,
          values: lab.currentValues(),
        });
        return;
    }
  });
}
