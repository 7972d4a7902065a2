import { defineConfig, type Plugin } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';

/**
 * The built page's Content-Security-Policy: scripts and workers only from the page's own origin,
 * no inline script, no eval, no plugins, no <base>. Styles may be inline: KaTeX writes style
 * attributes into its markup and Plotly injects <style> rules. Images may be data: or blob: URLs
 * (Plotly's icons and its "download as PNG"), fonts data: URLs (the build inlines KaTeX's smallest).
 *
 * frame-ancestors is left out on purpose: instructors embed the lab in their slides, from any
 * host or from a local file, and `frame-ancestors *` would still refuse a file: slide deck. With
 * no account and nothing to submit there is nothing for a framing page to trick a reader into.
 */
export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self'",
  "worker-src 'self'",
  "style-src 'self' 'unsafe-inline'",
  "img-src 'self' data: blob:",
  "font-src 'self' data:",
  "connect-src 'self'",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');

/**
 * Writes the policy into the built index.html as a <meta>, which every static host serves, and as a
 * Netlify/Cloudflare-style `_headers` file for hosts that honour it. Only the build: the dev server
 * injects inline scripts for hot reloading, which the policy would refuse.
 */
function contentSecurityPolicy(): Plugin {
  return {
    name: 'simlab-content-security-policy',
    apply: 'build',
    transformIndexHtml: (_html, { path }) => [
      {
        tag: 'meta',
        attrs: { 'http-equiv': 'Content-Security-Policy', content: CONTENT_SECURITY_POLICY },
        injectTo: 'head-prepend',
      },
      // The lab's page only: the example deck (docs/deck/index.html) has no #app for the file notice,
      // and is no part of the installed app.
      ...(path === '/index.html'
        ? [
            // A classic script (public/boot.js), which runs where modules cannot: from a file.
            { tag: 'script', attrs: { src: './boot.js' }, injectTo: 'body' as const },
            { tag: 'link', attrs: { rel: 'manifest', href: `./${MANIFEST_FILE}` }, injectTo: 'head' as const },
          ]
        : []),
    ],
    generateBundle() {
      this.emitFile({
        type: 'asset',
        fileName: '_headers',
        source: `/*\n  Content-Security-Policy: ${CONTENT_SECURITY_POLICY}\n`,
      });
      this.emitFile({ type: 'asset', fileName: MANIFEST_FILE, source: JSON.stringify(WEB_APP_MANIFEST, null, 2) });
    },
  };
}

/** The entry that starts the lab page's simulation worker (see startWorkerFirst). */
const EARLY_ENTRY = 'start-worker';

/**
 * Gives the built lab page a second, async module script ahead of its main one: a chunk of a few
 * hundred bytes (src/engine/startWorkerEarly.ts) that starts the simulation worker as soon as it
 * arrives. Imported from main.ts alone, the worker would start only once the main chunk (about
 * 300 kB) had been fetched and compiled, and the worker's own start-up (its chunk, a model's code,
 * mathjs) is what a model page's first frame waits for. main.ts still imports the module, for the
 * dev server, and the bundler shares it between the two chunks, so it runs once.
 */
function startWorkerFirst(): Plugin {
  return {
    name: 'simlab-start-worker-first',
    apply: 'build',
    transformIndexHtml: {
      order: 'post',
      handler: (_html, { path, bundle }) => {
        if (path !== '/index.html' || !bundle) return [];
        const chunk = Object.values(bundle).find(
          (output) => output.type === 'chunk' && output.isEntry && output.name === EARLY_ENTRY,
        );
        if (!chunk) throw new Error(`the build has no chunk for the entry ${EARLY_ENTRY}`);
        // async: run on arrival, not after the document and the main script, in order.
        const attrs = { type: 'module', async: true, crossorigin: true, src: `./${chunk.fileName}` };
        return [{ tag: 'script', attrs, injectTo: 'head' }];
      },
    },
  };
}

const MANIFEST_FILE = 'manifest.webmanifest';

/**
 * What a browser needs to install the lab as an app. Every URL is relative to the manifest, so an
 * installed lab opens where it was installed from, on any sub-path. The icons are drawn from the
 * favicon by scripts/icons.mjs.
 */
const WEB_APP_MANIFEST = {
  name: 'SimLab: dynamics of engineering systems',
  short_name: 'SimLab',
  description: 'Interactive simulations of the classic models of engineering dynamics, live in the browser.',
  lang: 'en',
  start_url: './',
  scope: './',
  id: './',
  display: 'standalone',
  // The light theme's accent and background (src/ui/theme.ts; offline.spec.ts holds them equal).
  theme_color: '#1f5fbf',
  background_color: '#ffffff',
  icons: [
    { src: 'icons/icon-192.png', sizes: '192x192', type: 'image/png', purpose: 'any' },
    { src: 'icons/icon-512.png', sizes: '512x512', type: 'image/png', purpose: 'any' },
    { src: 'icons/maskable-512.png', sizes: '512x512', type: 'image/png', purpose: 'maskable' },
  ],
};

/**
 * The service worker (Workbox's generateSW): it precaches every file the lab's page can ask for, so
 * after one visit the gallery and every model page open with no network, models not visited yet
 * included. It is registered by src/ui/offline.ts, after the page has loaded.
 */
function offline(): Plugin[] {
  return VitePWA({
    strategies: 'generateSW',
    // A new version waits until the reader takes it (src/ui/offline.ts), never swapping code under a run.
    registerType: 'prompt',
    injectRegister: false,
    // The manifest is ours (above): the plugin would link one from the deck's page too, where it is not.
    manifest: false,
    workbox: {
      // Fonts: woff2 only. KaTeX's CSS offers woff and ttf after it, for browsers without woff2, and
      // every browser with a service worker reads woff2.
      globPatterns: ['**/*.{html,js,css,svg,png,woff2,webmanifest}'],
      // The example deck (docs/deck/) is an instructor's page, not the lab's.
      globIgnores: ['docs/**', 'assets/deck-*'],
      // Plotly's chunk is about 1.2 MB; Workbox would leave out, with only a warning, a file above its limit.
      maximumFileSizeToCacheInBytes: 4 * 1024 * 1024,
      // A model page is index.html with a query (?model=…&omega=2): every query is the same document.
      ignoreURLParametersMatching: [/./],
      navigateFallback: null,
      // The first visit's page comes under the worker at once, so its later requests are served offline.
      clientsClaim: true,
    },
  });
}

// Relative base: the built site works from any sub-path of a static host and inside an iframe.
export default defineConfig({
  base: './',
  plugins: [contentSecurityPolicy(), startWorkerFirst(), offline()],
  worker: { format: 'es' },
  build: {
    target: 'es2022',
    chunkSizeWarningLimit: 5000,
    // The example slide deck (docs/embedding.md) is a second page of the site: docs/deck/index.html.
    rolldownOptions: {
      input: { main: 'index.html', deck: 'docs/deck/index.html', [EARLY_ENTRY]: 'src/engine/startWorkerEarly.ts' },
    },
  },
  // The preview serves the policy as a header too, the form that also covers the workers' scripts.
  preview: {
    host: '127.0.0.1',
    port: 4173,
    strictPort: true,
    headers: { 'Content-Security-Policy': CONTENT_SECURITY_POLICY },
  },
});
