import { describe, expect, it } from 'vitest';
import { defaultParams, parseParam } from '../../src/core/params';
import { entries, findModel } from '../../src/models/registry';
import { embedSnippet } from '../../src/ui/embedCode';
import { COMMAND_TYPES, originAllowed, parseMessage, parseOrigins } from '../../src/ui/slideApi';
import { START_TIME_SPAN, parseStartTime } from '../../src/ui/startTime';

const pulley = findModel('pulley-chaos')!;
const ball = findModel('bouncing-ball')!;
const pulleyDefaults = defaultParams(pulley.params);

describe('slide-deck messages', () => {
  it('reads each command without a payload', () => {
    for (const type of ['simlab:play', 'simlab:pause', 'simlab:reset', 'simlab:step', 'simlab:get'] as const)
      expect(parseMessage({ type }, pulley, pulleyDefaults)).toEqual({ command: { type } });
    expect(COMMAND_TYPES).toHaveLength(7);
  });

  it('leaves alone what is not a simlab message (reveal.js posts slide:start to every iframe)', () => {
    for (const data of [
      'slide:start',
      'slide:stop',
      42,
      null,
      undefined,
      [],
      { type: 'slide:start' },
      { kind: 'x' },
      {},
    ])
      expect(parseMessage(data, pulley, pulleyDefaults)).toBeNull();
  });

  it("ignores the lab's own outgoing messages, so a page that is not embedded never answers itself", () => {
    for (const type of ['simlab:ready', 'simlab:state', 'simlab:event', 'simlab:error'])
      expect(parseMessage({ type, message: 'x' }, pulley, pulleyDefaults)).toBeNull();
  });

  it('answers an unknown simlab type, and a command sent as text, with an error naming it', () => {
    expect(parseMessage({ type: 'simlab:jump' }, pulley, pulleyDefaults)).toEqual({
      errors: [
        "unknown message type 'simlab:jump': the commands are simlab:play, simlab:pause, simlab:reset, simlab:step, simlab:set, simlab:preset, simlab:get",
      ],
    });
    expect(parseMessage('simlab:play', pulley, pulleyDefaults)).toEqual({
      errors: ["the message 'simlab:play' is text: a command is an object, such as { type: 'simlab:play' }"],
    });
  });

  it('validates each value of a set exactly as the URL and the sliders do, and refuses the whole set on one bad value', () => {
    expect(parseMessage({ type: 'simlab:set', params: { omega: 2, x1: '0.5' } }, pulley, pulleyDefaults)).toEqual({
      command: { type: 'simlab:set', params: { omega: 2, x1: 0.5 } },
    });
    const refused = parseMessage({ type: 'simlab:set', params: { omega: 12, x1: 0.5 } }, pulley, pulleyDefaults);
    const urlMessage = (() => {
      try {
        parseParam(
          pulley.params.find((spec) => spec.name === 'omega')!,
          '12',
        );
      } catch (error) {
        return (error as Error).message;
      }
      return null;
    })();
    expect(refused).toEqual({ errors: [urlMessage] });
    expect(urlMessage).toBe('omega=12 is not allowed: omega must be a number from 0.1 to 5 rad/s');
  });

  it('names every bad value: text that is not a decimal, other notations, wrong types, unknown names', () => {
    const parsed = parseMessage(
      { type: 'simlab:set', params: { omega: 'fast', x1: '0x2', x2: true, v1: { a: 1 }, v2: [1], spin: 3 } },
      pulley,
      pulleyDefaults,
    );
    expect(parsed).toEqual({
      errors: [
        'omega=fast is not allowed: omega must be a number from 0.1 to 5 rad/s',
        'x1=0x2 is not allowed: x1 must be a number from -4 to 4 c, written in decimal or scientific notation',
        'x2=true is not allowed: x2 must be a number from -4 to 4 c',
        'v1=an object is not allowed: v1 must be a number from -10 to 10 c/s',
        'v2=an array is not allowed: v2 must be a number from -10 to 10 c/s',
        "unknown parameter 'spin' for pulley-chaos: parameters are omega, x1, x2, v1, v2",
      ],
    });
  });

  it("refuses a set that breaks the model's conditions between parameters, with the model's reason", () => {
    const defaults = defaultParams(ball.params);
    const parsed = parseMessage({ type: 'simlab:set', params: { R: 0.2, z0: 0.1 } }, ball, defaults);
    expect(parsed).toEqual({ errors: [expect.stringContaining('z0=0.1 m is below the radius R=0.2 m')] });
    // Against the current values: R alone above the current z0 is refused too.
    expect(parseMessage({ type: 'simlab:set', params: { R: 0.3 } }, ball, { ...defaults, z0: 0.25 })).toEqual({
      errors: [expect.stringContaining('is below the radius R=0.3 m')],
    });
  });

  it('refuses a set without parameters', () => {
    for (const params of [undefined, {}, [], 'omega=2', 2])
      expect(parseMessage({ type: 'simlab:set', params }, pulley, pulleyDefaults)).toEqual({
        errors: [
          "simlab:set needs params, an object of parameter values, such as { type: 'simlab:set', params: { omega: 1 } }",
        ],
      });
  });

  it("accepts every model's own presets and defaults, and names the presets when one is unknown", () => {
    for (const { model } of entries) {
      const defaults = defaultParams(model.params);
      for (const preset of model.presets)
        expect(parseMessage({ type: 'simlab:preset', name: preset.name }, model, defaults)).toEqual({
          command: { type: 'simlab:preset', name: preset.name },
        });
      expect(parseMessage({ type: 'simlab:set', params: defaults }, model, defaults)).toEqual({
        command: { type: 'simlab:set', params: defaults },
      });
      const unknown = parseMessage({ type: 'simlab:preset', name: 'no-such-preset' }, model, defaults);
      expect(unknown).toEqual({
        errors: [
          `unknown preset 'no-such-preset' for ${model.id}: presets are ${model.presets.map((p) => p.name).join(', ') || 'none'}`,
        ],
      });
    }
    expect(parseMessage({ type: 'simlab:preset' }, ball, defaultParams(ball.params))).toEqual({
      errors: [expect.stringContaining('unknown preset undefined for bouncing-ball: presets are rubber, steel')],
    });
  });
});

describe('the origin rule', () => {
  it('reads a comma-separated list of origins', () => {
    expect(parseOrigins('https://slides.example.org, http://localhost:8000')).toEqual({
      origins: ['https://slides.example.org', 'http://localhost:8000'],
      errors: [],
    });
  });

  it('refuses each malformed origin with a message, and keeps the good ones', () => {
    const { origins, errors } = parseOrigins(
      'https://ok.example.org,https://slides.example.org/deck/,ftp://files.example.org,*,,javascript:alert(1),HTTPS://UPPER.example.org',
    );
    expect(origins).toEqual(['https://ok.example.org']);
    expect(errors).toHaveLength(6);
    expect(errors[0]).toBe(
      'origin=https://slides.example.org/deck/ is not allowed: origin must be a comma-separated list of origins, each http or https, a host and an optional port, with no path, such as https://slides.example.org (this one is written https://slides.example.org)',
    );
    expect(errors[1]).toMatch(/^origin=ftp:\/\/files.example.org is not allowed: .*slides.example.org$/);
    expect(errors[2]).toMatch(/^origin=\* is not allowed/);
    expect(errors[3]).toMatch(/^origin= is not allowed/);
    expect(errors[4]).toMatch(/^origin=javascript:alert\(1\) is not allowed/);
    expect(errors[5]).toMatch(/\(this one is written https:\/\/upper.example.org\)$/);
  });

  it("answers the page's own origin and the listed ones, nothing else", () => {
    const own = 'http://127.0.0.1:4173';
    const allowed = ['https://slides.example.org'];
    expect(originAllowed(own, allowed, own)).toBe(true);
    expect(originAllowed('https://slides.example.org', allowed, own)).toBe(true);
    expect(originAllowed('https://slides.example.org.evil.test', allowed, own)).toBe(false);
    expect(originAllowed('http://slides.example.org', allowed, own)).toBe(false);
    expect(originAllowed('http://localhost:4173', allowed, own)).toBe(false);
    expect(originAllowed('https://other.example.org', [], own)).toBe(false);
    // A sandboxed or file: page has the opaque origin "null": never answered, even when the page's own is opaque too.
    expect(originAllowed('null', allowed, 'null')).toBe(false);
  });
});

describe('the start time t=', () => {
  it('reads a start time from 0 to ten times the standard run of each model', () => {
    for (const { model } of entries) {
      if (model.kind === 'table') {
        expect(parseStartTime(new URLSearchParams('t=1'), model).error).toBe(
          `t=1 does not apply to ${model.id}: it is a table over ${model.variable}, with no time to start at`,
        );
        continue;
      }
      const limit = START_TIME_SPAN * model.defaults.tEnd;
      expect(parseStartTime(new URLSearchParams('t=0'), model)).toEqual({ t: 0, error: null });
      expect(parseStartTime(new URLSearchParams(`t=${limit}`), model)).toEqual({ t: limit, error: null });
      expect(parseStartTime(new URLSearchParams(`t=${2 * limit}`), model).error).toBe(
        `t=${2 * limit} is not allowed: t must be a number from 0 to ${limit} s`,
      );
    }
    expect(parseStartTime(new URLSearchParams(''), pulley)).toEqual({ t: null, error: null });
  });

  it('names a bad one: negative, not a number, another notation', () => {
    expect(parseStartTime(new URLSearchParams('t=-1'), pulley).error).toBe(
      't=-1 is not allowed: t must be a number from 0 to 1000 s',
    );
    expect(parseStartTime(new URLSearchParams('t=soon'), pulley).error).toBe(
      't=soon is not allowed: t must be a number from 0 to 1000 s',
    );
    expect(parseStartTime(new URLSearchParams('t=Infinity'), pulley).t).toBeNull();
    expect(parseStartTime(new URLSearchParams('t=0x10'), pulley).error).toContain('decimal or scientific notation');
  });

  it('leaves a t given twice to the query parser, which names both values', () => {
    expect(parseStartTime(new URLSearchParams('t=1&t=2'), pulley)).toEqual({ t: null, error: null });
  });
});

describe('the embed code', () => {
  it('is an iframe of 960×540 whose attributes cannot be broken out of', () => {
    const snippet = embedSnippet('https://lab.example.org/?model=msd&a=1&embed=1', 'SimLab: "x" <y>');
    expect(snippet).toBe(
      '<iframe src="https://lab.example.org/?model=msd&amp;a=1&amp;embed=1" width="960" height="540" title="SimLab: &quot;x&quot; &lt;y&gt;" style="border: 0" allow="fullscreen" allowfullscreen></iframe>',
    );
  });
});
