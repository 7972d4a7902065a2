import { defineConfig } from 'vite';

// Relative base: the built site works from any sub-path of a static host and inside an iframe.
export default defineConfig({
  base: './',
  worker: { format: 'es' },
  build: { target: 'es2022', chunkSizeWarningLimit: 5000 },
  preview: { host: '127.0.0.1', port: 4173, strictPort: true },
});
