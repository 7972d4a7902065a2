import { afterEach, describe, expect, test, vi } from 'vitest';
import type { Interaction } from '../../src/core/model';
import { defaultParams } from '../../src/core/params';
import type { Frame } from '../../src/engine/protocol';
import { COLD_WORKER_BUDGET_MS, SimClient } from '../../src/engine/simClient';
import { findModel } from '../../src/models/registry';

/**
 * The real worker module (sim.worker.ts), each instance imported afresh into a fake worker scope,
 * with a fake Web Lock manager: a worker that dies releases its life lock, as in the browser.
 */
class FakeLocks {
  private readonly held = new Set<string>();
  private readonly waiting = new Map<string, (() => void)[]>();

  request(name: string, ...rest: unknown[]): Promise<unknown> {
    const callback = rest[rest.length - 1] as () => unknown;
    const grant = () => {
      this.held.add(name);
      return Promise.resolve(callback()).finally(() => this.release(name));
    };
    if (!this.held.has(name)) return grant();
    return new Promise(
      (resolve) =>
        this.waiting.get(name)?.push(() => resolve(grant())) ?? this.waiting.set(name, [() => resolve(grant())]),
    );
  }

  release(name: string): void {
    this.held.delete(name);
    const next = this.waiting.get(name)?.shift();
    next?.();
  }
}

let imports: Promise<unknown> = Promise.resolve();

class FakeWorker {
  onmessage: ((event: { data: unknown }) => void) | null = null;
  onerror: ((event: unknown) => void) | null = null;
  /** No message is handled any more (closed, killed). */
  dead = false;
  /** Messages are taken but never answered, like a worker in a step that takes minutes. */
  stuck = false;
  private scope: { onmessage: ((event: { data: unknown }) => void) | null } | null = null;
  private readonly inbox: unknown[] = [];

  constructor(
    readonly name: string,
    private readonly locks: FakeLocks,
  ) {
    const scope = {
      name,
      navigator: { locks },
      onmessage: null as ((event: { data: unknown }) => void) | null,
      postMessage: (message: unknown) => {
        const copy = structuredClone(message);
        setTimeout(() => {
          if (!this.dead) this.onmessage?.({ data: copy });
        });
      },
    };
    imports = imports.then(async () => {
      vi.resetModules();
      (globalThis as { self?: unknown }).self = scope;
      await import('../../src/engine/sim.worker');
      this.scope = scope;
      this.drain();
    });
  }

  /** The budget of each advance past t = 0 the worker was sent, in order. */
  readonly budgets: number[] = [];

  postMessage(message: unknown): void {
    const advance = message as { kind: string; target?: number; budgetMs?: number };
    if (advance.kind === 'advance' && advance.target! > 0) this.budgets.push(advance.budgetMs!);
    this.inbox.push(structuredClone(message));
    setTimeout(() => this.drain());
  }

  terminate(): void {
    this.kill();
  }

  /** Ends the worker as `self.close()` or the browser's memory limit would: its lock is released. */
  kill(): void {
    if (this.dead) return;
    this.dead = true;
    this.locks.release(this.name);
  }

  private drain(): void {
    while (this.scope && !this.dead && !this.stuck && this.inbox.length > 0)
      this.scope.onmessage?.({ data: this.inbox.shift() });
  }
}

interface Recorder {
  readonly client: SimClient;
  readonly frames: Frame[];
  readonly errors: string[];
  readonly notices: string[];
  readonly workers: FakeWorker[];
}

const clients: SimClient[] = [];

function recorder(): Recorder {
  const locks = new FakeLocks();
  const frames: Frame[] = [];
  const errors: string[] = [];
  const notices: string[] = [];
  const workers: FakeWorker[] = [];
  const client = new SimClient(
    {
      loaded: () => undefined,
      frame: (frame) => frames.push(frame),
      error: (m) => errors.push(m),
      notice: (m) => notices.push(m),
    },
    {
      locks: locks as unknown as LockManager,
      createWorker: (name) => {
        const worker = new FakeWorker(name, locks);
        workers.push(worker);
        return worker as unknown as Worker;
      },
    },
  );
  clients.push(client);
  return { client, frames, errors, notices, workers };
}

async function until(condition: () => boolean, timeoutMs = 10_000): Promise<void> {
  const start = performance.now();
  while (!condition()) {
    if (performance.now() - start > timeoutMs) throw new Error('timed out');
    await new Promise((resolve) => setTimeout(resolve, 2));
  }
}

/** Asks for a frame at `target` and waits for it (the budget is ample: no frame is cut short). */
async function frameAt(r: Recorder, target: number): Promise<Frame> {
  const count = r.frames.length;
  await until(() => r.client.requestFrame(target, 60_000));
  await until(() => r.frames.length > count);
  return r.frames[r.frames.length - 1]!;
}

const plate = findModel('heat-plate')!;
const plateParams = { ...defaultParams(plate.params), nx: 17, ny: 17, T_bottom: 0 };
const paint = (x: number): Interaction => ({ kind: 'paint-temperature', x, y: 0.5, radius: 0.15, value: 800 });

/** Paints at t = 0, steps, paints again, steps on: every sample row of the run, in order. */
async function paintedRun(r: Recorder, killAt: number | null): Promise<number[]> {
  r.client.load('heat-plate', plateParams, null, 2);
  await frameAt(r, 0);
  r.client.interact(paint(0.3));
  for (const target of [10, 20, 30]) {
    await frameAt(r, target);
    if (target === 20) r.client.interact(paint(0.7));
    if (target === killAt) {
      r.workers[r.workers.length - 1]!.kill();
      await until(() => r.notices.some((notice) => notice.includes('goes on from there')));
    }
  }
  await frameAt(r, 60);
  return r.frames.flatMap((frame) => Array.from(frame.samples));
}

afterEach(() => {
  for (const client of clients.splice(0)) client.dispose();
});

describe('SimClient', () => {
  test('a worker that dies is replaced and the run replayed: the samples are those of a run never interrupted', async () => {
    const uninterrupted = await paintedRun(recorder(), null);
    const r = recorder();
    const recovered = await paintedRun(r, 20);
    expect(r.workers).toHaveLength(2);
    expect(r.notices[0]).toContain('The simulation worker stopped');
    expect(r.errors).toEqual([]);
    // Nothing shown twice, nothing lost, every number the same, paint strokes included.
    expect(recovered).toEqual(uninterrupted);
    const times = r.frames.flatMap((frame) =>
      Array.from({ length: frame.samples.length / frame.sampleWidth }, (_, i) => frame.samples[i * frame.sampleWidth]!),
    );
    for (let i = 1; i < times.length; i++) expect(times[i]).toBeGreaterThan(times[i - 1]!);
  });

  test("a fresh worker's first advance past t = 0 has a longer budget, once: its code is compiled as it first runs", async () => {
    const r = recorder();
    r.client.load('heat-plate', plateParams, null, 2);
    for (const target of [0, 10, 20, 30]) {
      const count = r.frames.length;
      await until(() => r.client.requestFrame(target, 10));
      await until(() => r.frames.length > count);
    }
    expect(r.workers[0]!.budgets).toEqual([COLD_WORKER_BUDGET_MS, 10, 10]);
    // A worker that replaces it is as cold: its replay's first advance, and what follows as asked.
    r.workers[0]!.kill();
    await until(() => r.notices.some((notice) => notice.includes('goes on from there')));
    await frameAt(r, 40);
    expect(r.workers[1]!.budgets[0]).toBeGreaterThanOrEqual(COLD_WORKER_BUDGET_MS);
    expect(r.workers[1]!.budgets.at(-1)).toBe(60_000);
  });

  test('a load that fails is one error of that run, and the run asks for nothing more', async () => {
    const r = recorder();
    r.client.load('no-such-model', {}, null, 1);
    r.client.requestFrame(0, 10);
    await until(() => r.errors.length > 0);
    await new Promise((resolve) => setTimeout(resolve, 50));
    expect(r.errors).toEqual(['unknown model no-such-model']);
    expect(r.client.requestFrame(1, 10)).toBe(false);
    r.client.load('heat-plate', plateParams, null, 2);
    expect((await frameAt(r, 30)).t).toBeGreaterThan(0);
  });

  test('a load waits for a stuck frame only to its deadline: then a fresh worker starts the new run', async () => {
    const r = recorder();
    r.client.load('heat-plate', plateParams, null, 2);
    await frameAt(r, 0);
    r.workers[0]!.stuck = true;
    r.client.requestFrame(10, 10);
    await new Promise((resolve) => setTimeout(resolve, 100));
    expect(r.client.condition(performance.now() + 5000)).toContain('waiting for the worker');
    r.client.load('heat-plate', { ...plateParams, nx: 9 }, null, 2);
    await until(() => r.workers.length === 2);
    expect(r.notices[0]).toContain('which started the run afresh');
    const frame = await frameAt(r, 30);
    expect(frame.state).toHaveLength(9 * 17);
  });

  test('a pause waits for a stuck frame only to its deadline: the fresh worker is brought back to the last frame', async () => {
    const r = recorder();
    r.client.load('heat-plate', plateParams, null, 2);
    await frameAt(r, 0);
    const shown = await frameAt(r, 10);
    r.workers[0]!.stuck = true;
    r.client.requestFrame(20, 10);
    r.client.needAnswer();
    await until(() => r.notices.some((notice) => notice.includes('restored at t = 9.76563 s')));
    expect(r.frames[r.frames.length - 1]).toBe(shown);
    expect(r.client.condition(performance.now())).toBeNull();
    // It goes on from there, where the lost worker would have.
    const next = await frameAt(r, 20);
    expect(next.t).toBeGreaterThan(shown.t);
    expect(next.samples[0]).toBeGreaterThan(shown.t);
  });
});
