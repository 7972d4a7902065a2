// Draws the app's icons for the web app manifest (public/icons/*.png) from the favicon's own shapes
// (public/favicon.svg: a blue rounded square, a white parabola, a yellow ball), so that an installed
// lab looks like its tab. Run it after changing the favicon: `node scripts/icons.mjs`. It needs no
// download and no image library: each pixel's coverage of each shape comes from its distance to the
// shape's edge, and the PNG is written with node:zlib.
import { writeFileSync, mkdirSync } from 'node:fs';
import { deflateSync } from 'node:zlib';

/** The favicon's colours (public/favicon.svg; the blue is the light theme's accent). */
const BLUE = [0x1f, 0x5f, 0xbf];
const WHITE = [0xff, 0xff, 0xff];
const YELLOW = [0xff, 0xd4, 0x3b];

/** The favicon's drawing, in its 32-unit viewBox: M4 8 Q16 40 28 8, stroke 3; a ball at (16, 10), r 4. */
const CURVE = { from: [4, 8], control: [16, 40], to: [28, 8], halfWidth: 1.5 };
const BALL = { centre: [16, 10], radius: 4 };
const CORNER = 6;

/** The curve as a polyline fine enough that its distance errs by far less than a pixel at 512 px. */
const CURVE_POINTS = Array.from({ length: 257 }, (_, i) => {
  const t = i / 256;
  const a = (1 - t) * (1 - t);
  const b = 2 * t * (1 - t);
  const c = t * t;
  return [
    a * CURVE.from[0] + b * CURVE.control[0] + c * CURVE.to[0],
    a * CURVE.from[1] + b * CURVE.control[1] + c * CURVE.to[1],
  ];
});

function distanceToCurve(x, y) {
  let best = Infinity;
  for (let i = 1; i < CURVE_POINTS.length; i++) {
    const [ax, ay] = CURVE_POINTS[i - 1];
    const [bx, by] = CURVE_POINTS[i];
    const dx = bx - ax;
    const dy = by - ay;
    const projection = ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy);
    // Butt caps, as the SVG's stroke has: nothing beyond the curve's two ends.
    if ((i === 1 && projection < 0) || (i === CURVE_POINTS.length - 1 && projection > 1)) continue;
    const along = Math.max(0, Math.min(1, projection));
    best = Math.min(best, Math.hypot(x - ax - along * dx, y - ay - along * dy));
  }
  return best;
}

/** Signed distance to the rounded square 0..32 (negative inside). */
function distanceToSquare(x, y) {
  const qx = Math.abs(x - 16) - (16 - CORNER);
  const qy = Math.abs(y - 16) - (16 - CORNER);
  return Math.hypot(Math.max(qx, 0), Math.max(qy, 0)) + Math.min(Math.max(qx, qy), 0) - CORNER;
}

/**
 * An RGBA image of `size` px. `maskable`: the background fills the whole square and the drawing is
 * shrunk into the central safe circle (80 % of the size) that a launcher's mask always keeps.
 */
function drawIcon(size, maskable) {
  const artScale = maskable ? 0.7 : 1;
  const unitsPerPixel = 32 / size / artScale;
  // Coverage from a distance in favicon units: 1 inside, 0 outside, a one-pixel ramp across the edge.
  const cover = (distance) => Math.max(0, Math.min(1, 0.5 - distance / unitsPerPixel));
  const pixels = new Uint8Array(size * size * 4);
  for (let row = 0; row < size; row++)
    for (let column = 0; column < size; column++) {
      // The pixel's centre in favicon units, the drawing centred at (16, 16).
      const x = 16 + (column + 0.5 - size / 2) * unitsPerPixel;
      const y = 16 + (row + 0.5 - size / 2) * unitsPerPixel;
      // Every shape lies inside the square, so the square's coverage is the pixel's opacity.
      const alpha = maskable ? 1 : cover(distanceToSquare(x, y));
      const stroke = cover(distanceToCurve(x, y) - CURVE.halfWidth);
      const ball = cover(Math.hypot(x - BALL.centre[0], y - BALL.centre[1]) - BALL.radius);
      const at = (row * size + column) * 4;
      for (let channel = 0; channel < 3; channel++) {
        const onStroke = BLUE[channel] + (WHITE[channel] - BLUE[channel]) * stroke;
        pixels[at + channel] = Math.round(onStroke + (YELLOW[channel] - onStroke) * ball);
      }
      pixels[at + 3] = Math.round(alpha * 255);
    }
  return pixels;
}

const CRC_TABLE = Array.from({ length: 256 }, (_, n) => {
  let c = n;
  for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
  return c >>> 0;
});

function crc32(bytes) {
  let c = 0xffffffff;
  for (const byte of bytes) c = CRC_TABLE[(c ^ byte) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

function chunk(type, data) {
  const typed = Buffer.concat([Buffer.from(type, 'ascii'), data]);
  const length = Buffer.alloc(4);
  length.writeUInt32BE(data.length);
  const crc = Buffer.alloc(4);
  crc.writeUInt32BE(crc32(typed));
  return Buffer.concat([length, typed, crc]);
}

/** A PNG of 8-bit RGBA pixels, each row unfiltered. */
function encodePng(size, pixels) {
  const header = Buffer.alloc(13);
  header.writeUInt32BE(size, 0);
  header.writeUInt32BE(size, 4);
  header.set([8, 6, 0, 0, 0], 8);
  const rows = Buffer.alloc(size * (size * 4 + 1));
  for (let row = 0; row < size; row++)
    rows.set(pixels.subarray(row * size * 4, (row + 1) * size * 4), row * (size * 4 + 1) + 1);
  return Buffer.concat([
    Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk('IHDR', header),
    chunk('IDAT', deflateSync(rows, { level: 9 })),
    chunk('IEND', Buffer.alloc(0)),
  ]);
}

/** The files the manifest (vite.config.ts) and index.html name. */
const ICONS = [
  { file: 'icon-192.png', size: 192, maskable: false },
  { file: 'icon-512.png', size: 512, maskable: false },
  { file: 'maskable-512.png', size: 512, maskable: true },
  // iOS ignores the manifest's icons and rounds the corners of this opaque one itself.
  { file: 'apple-touch-icon.png', size: 180, maskable: true },
];

const folder = new URL('../public/icons/', import.meta.url);
mkdirSync(folder, { recursive: true });
for (const { file, size, maskable } of ICONS) {
  writeFileSync(new URL(file, folder), encodePng(size, drawIcon(size, maskable)));
  console.log(`public/icons/${file} (${size}×${size}${maskable ? ', maskable' : ''})`);
}
