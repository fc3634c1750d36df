import { defineConfig } from "vitest/config";

// The API runs on its own port during development; in production FastAPI serves dist/ and the
// API from one origin, so the client only ever uses relative URLs.
const apiTarget = process.env["SPINLAB_API_URL"] ?? "http://127.0.0.1:8000";

export default defineConfig({
  oxc: {
    jsx: { runtime: "automatic", importSource: "preact" },
  },
  server: {
    proxy: {
      "/api": { target: apiTarget, changeOrigin: false },
      "/healthz": { target: apiTarget, changeOrigin: false },
    },
  },
  build: {
    outDir: "dist",
    emptyOutDir: true,
    sourcemap: false,
    // plotly.js is one prebuilt ~4.7 MB module, loaded lazily in its own chunk by charts/plot.ts.
    chunkSizeWarningLimit: 5000,
    rolldownOptions: {
      // Timing reports depend on the machine's load, not on the code: keep build logs stable.
      checks: { bundlerTimings: false },
    },
  },
  test: {
    include: ["tests/**/*.test.ts", "tests/**/*.test.tsx"],
    environment: "node",
  },
});
