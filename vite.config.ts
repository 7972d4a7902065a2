import { defineConfig, type Plugin } from 'vite';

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
      // A classic script (public/boot.js), which runs where modules cannot: from a file. The lab's
      // page only: the example deck (docs/deck/index.html) has no #app for its notice.
      ...(path === '/index.html' ? [{ tag: 'script', attrs: { src: './boot.js' }, injectTo: 'body' as const }] : []),
    ],
    generateBundle() {
      this.emitFile({
        type: 'asset',
        fileName: '_headers',
        source: `/*\n  Content-Security-Policy: ${CONTENT_SECURITY_POLICY}\n`,
      });
    },
  };
}

// Relative base: the built site works from any sub-path of a static host and inside an iframe.
export default defineConfig({
  base: './',
  plugins: [contentSecurityPolicy()],
  worker: { format: 'es' },
  build: {
    target: 'es2022',
    chunkSizeWarningLimit: 5000,
    // The example slide deck (docs/embedding.md) is a second page of the site: docs/deck/index.html.
    rolldownOptions: { input: { main: 'index.html', deck: 'docs/deck/index.html' } },
  },
  // The preview serves the policy as a header too, the form that also covers the workers' scripts.
  preview: {
    host: '127.0.0.1',
    port: 4173,
    strictPort: true,
    headers: { 'Content-Security-Policy': CONTENT_SECURITY_POLICY },
  },
});
