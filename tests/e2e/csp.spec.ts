import { models } from '../../src/models/registry';
import { CSP_VIOLATION, expect, test, waitForTime } from './fixtures';

// The built page carries its Content-Security-Policy in a <meta>, and the preview serves it as a
// header too (vite.config.ts). The fixtures fail a test on any violation.

// Every model page runs under it in its contract test (contracts.spec.ts), whose fixture fails on a violation.
test('the gallery runs under the policy, given in a <meta> and, by the preview, as a header', async ({ page }) => {
  const response = await page.goto('./');
  const header = response?.headers()['content-security-policy'];
  const meta = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
  expect(meta).toContain("script-src 'self'");
  expect(header).toBe(meta);
  await expect(page.getByTestId(`model-${models[0]!.id}`)).toBeVisible();
});

test('the policy is in force: no eval, no inline script, no worker from a blob', async ({ page, problems }) => {
  // page.evaluate runs as the debugger, which the policy does not bind; eval is tried by a script the
  // page loads from its own origin, as the lab's own code would.
  await page.route('**/csp-probe.js', (route) =>
    route.fulfill({
      contentType: 'text/javascript',
      body: `for (const [name, attempt] of [['eval', () => eval('1')], ['Function', () => new Function('return 1')], ['setTimeout', () => setTimeout('window.timerRan = true')]])
        try { attempt(); window[name + 'Outcome'] = 'ran'; } catch (error) { window[name + 'Outcome'] = error.name; }`,
    }),
  );
  await page.goto('./?model=pulley-chaos');
  await waitForTime(page, 0.2);
  const outcome = await page.evaluate(async () => {
    const marks = window as unknown as Record<string, unknown>;
    const probe = document.createElement('script');
    probe.src = './csp-probe.js';
    const loaded = new Promise((resolve) => probe.addEventListener('load', resolve));
    document.head.append(probe);
    await loaded;
    const inline = document.createElement('script');
    inline.textContent = 'window.inlineScriptRan = true';
    document.head.append(inline);
    const handler = document.createElement('img');
    handler.setAttribute('onerror', 'window.inlineHandlerRan = true');
    handler.src = 'data:,not-an-image';
    document.body.append(handler);
    // A refused worker is not an exception: it fires 'error' instead of running.
    const blobWorker = new Worker(URL.createObjectURL(new Blob(['postMessage(1)'], { type: 'text/javascript' })));
    const worker = new Promise((resolve) => {
      blobWorker.addEventListener('message', () => resolve('ran'));
      blobWorker.addEventListener('error', () => resolve('refused'));
    });
    // Give the timer, the inline handler and the script the chance to run.
    await new Promise((resolve) => setTimeout(resolve, 300));
    return {
      eval: marks.evalOutcome,
      Function: marks.FunctionOutcome,
      timer: marks.timerRan === true,
      inline: marks.inlineScriptRan === true,
      handler: marks.inlineHandlerRan === true,
      worker: await worker,
    };
  });
  expect(outcome).toEqual({
    eval: 'EvalError',
    Function: 'EvalError',
    timer: false,
    inline: false,
    handler: false,
    worker: 'refused',
  });
  // Each refusal was reported; the fixtures would fail the test on them, so they are taken off its list.
  const refusals = problems.filter((problem) => /Content Security Policy|CSP violation/.test(problem));
  for (const directive of [
    'script-src refused eval',
    'script-src-elem refused inline',
    'script-src-attr refused inline',
    'worker-src refused blob',
  ])
    expect(refusals).toContain(`console.error: ${CSP_VIOLATION} ${directive}`);
  problems.splice(0, problems.length, ...problems.filter((problem) => !refusals.includes(problem)));
});

test('a page on another origin may embed the lab in an iframe', async ({ page, baseURL }) => {
  // The slides and the lab each come from an origin of their own. Both go through the browser's
  // router (Chromium keeps public pages off local addresses); the lab's responses, the policy
  // header with them, are the preview server's.
  await page.route('http://slides.test/**', (route) =>
    route.fulfill({
      contentType: 'text/html',
      body: '<h1>Lecture 3</h1><iframe src="http://lab.test/?model=pendulum&embed=1" width="1000" height="700"></iframe>',
    }),
  );
  await page.route('http://lab.test/**', async (route) => {
    const { pathname, search } = new URL(route.request().url());
    const response = await route.fetch({ url: new URL(`.${pathname}${search}`, baseURL).href });
    expect(response.headers()['content-security-policy']).toContain("script-src 'self'");
    await route.fulfill({ response });
  });
  await page.goto('http://slides.test/lecture.html');
  const frame = page.frameLocator('iframe');
  await expect
    .poll(async () => Number(await frame.getByTestId('sim-time').textContent()), { timeout: 20_000 })
    .toBeGreaterThan(0.2);
  // The lab goes on loading its plots and equations: the requests in flight are answered (their
  // headers checked) before the routes go, or the test ends under them.
  await page.unrouteAll({ behavior: 'wait' });
});
