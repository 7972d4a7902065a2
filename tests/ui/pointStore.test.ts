import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { PointStore } from '../../src/ui/pointCloud';
import { axisRange } from '../../src/ui/plots';

const store = (capacity: number) => new PointStore(capacity, (values) => axisRange([values], { pad: 0.05 }));

describe('PointStore', () => {
  it('keeps the newest points up to its capacity, in slot order i % capacity', () => {
    const points = store(4);
    for (let i = 0; i < 10; i++) points.push(i, -i);
    expect(points.total).toBe(10);
    expect(points.length).toBe(4);
    expect([...points.xs].sort((a, b) => a - b)).toEqual([6, 7, 8, 9]);
    expect(points.xs[9 % 4]).toBe(9);
    expect(points.ys[9 % 4]).toBe(-9);
  });

  it('its memory does not grow with the points added', () => {
    const points = store(100);
    const { xs, ys } = points;
    for (let i = 0; i < 100_000; i++) points.push(Math.sin(i), Math.cos(i));
    expect(points.xs).toBe(xs);
    expect(points.ys).toBe(ys);
    expect(points.length).toBe(100);
  });

  it('its ranges hold every kept finite point, whatever the points', () => {
    fc.assert(
      fc.property(fc.array(fc.tuple(fc.double(), fc.double()), { maxLength: 60 }), (added) => {
        const points = store(16);
        for (const [x, y] of added) {
          points.push(x, y);
          const { x: rx, y: ry } = points.ranges();
          for (const [range, values] of [
            [rx, points.xs],
            [ry, points.ys],
          ] as const) {
            expect(Number.isFinite(range[0]) && Number.isFinite(range[1]) && range[0] < range[1]).toBe(true);
            for (const value of values.subarray(0, points.length).filter(Number.isFinite)) {
              expect(value).toBeGreaterThanOrEqual(range[0]);
              expect(value).toBeLessThanOrEqual(range[1]);
            }
          }
        }
      }),
    );
  });

  it('keeps its ranges (the same object) while the points fall inside them, so the axes stay put', () => {
    const points = store(1000);
    points.push(-1, -1);
    points.push(1, 1);
    const first = points.ranges();
    points.push(0.5, -0.5);
    points.push(Number.NaN, 0);
    expect(points.ranges()).toBe(first);
    points.push(2, 0);
    const wider = points.ranges();
    expect(wider).not.toBe(first);
    expect(wider.x[1]).toBeGreaterThanOrEqual(2);
  });

  it('shrinks its ranges once the ring has turned over past a far point', () => {
    const points = store(10);
    points.push(100, 100);
    for (let i = 0; i < 10; i++) points.push(i / 10, i / 10);
    points.ranges();
    for (let i = 0; i < 10; i++) points.push(i / 10, i / 10);
    expect(points.ranges().x[1]).toBeLessThan(2);
  });

  it('starts empty after a clear', () => {
    const points = store(10);
    points.push(5, 5);
    points.ranges();
    points.clear();
    expect(points.length).toBe(0);
    points.push(-5, -5);
    expect(points.ranges().x[0]).toBeLessThanOrEqual(-5);
    expect(points.ranges().x[1]).toBeLessThan(5);
  });
});
