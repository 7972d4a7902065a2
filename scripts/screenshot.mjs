// Takes screenshots of pages of the built app (served by `npm run preview`), for looking at them.
// usage: node scripts/screenshot.mjs <query> <out.png> [waitMs] [WIDTHxHEIGHT] [iframe]
//   WIDTHxHEIGHT: the viewport (default 1400x1000); with `iframe`, the page is shown inside an
//   iframe of that size on an otherwise empty page, as a slide deck embeds it.
import { chromium } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from './chromium.mjs';

const [query = '', out = 'screenshot.png', wait = '3000', size = '1400x1000', mode = ''] = process.argv.slice(2);
const [width, height] = size.split('x').map(Number);
const url = `http://127.0.0.1:${process.env.SIMLAB_PORT ?? 4173}/${query}`;
const browser = await chromium.launch({
  executablePath: findChromium() ?? '/usr/bin/chromium',
  args: CHROMIUM_ARGS,
});
const inFrame = mode === 'iframe';
const page = await browser.newPage({
  viewport: inFrame ? { width: width + 40, height: height + 40 } : { width, height },
});
page.on('console', (message) => console.log(`console.${message.type()}: ${message.text()}`));
page.on('pageerror', (error) => console.log(`pageerror: ${error.message}`));
if (inFrame) {
  await page.setContent(
    `<body style="margin:20px;background:#888"><iframe src="${url}" width="${width}" height="${height}" style="border:0;background:#fff"></iframe></body>`,
  );
} else {
  await page.goto(url);
}
await page.waitForTimeout(Number(wait));
await page.screenshot({ path: out, fullPage: !inFrame });
await browser.close();
