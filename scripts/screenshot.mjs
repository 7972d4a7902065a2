// Takes screenshots of pages of the built app (served by `npm run preview`), for looking at them.
// usage: node scripts/screenshot.mjs <query> <out.png> [waitMs]
import { chromium } from '@playwright/test';

const [query = '', out = 'screenshot.png', wait = '3000'] = process.argv.slice(2);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});
const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
page.on('console', (message) => console.log(`console.${message.type()}: ${message.text()}`));
page.on('pageerror', (error) => console.log(`pageerror: ${error.message}`));
await page.goto(`http://127.0.0.1:${process.env.SIMLAB_PORT ?? 4173}/${query}`);
await page.waitForTimeout(Number(wait));
await page.screenshot({ path: out, fullPage: true });
await browser.close();
