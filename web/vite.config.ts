/// <reference types="vitest/config" />
import { defineConfig } from "vite";
import react from "@vitejs/plugin-react";

// The build goes into the Python package, which serves it (`gaitscope open`).
export default defineConfig({
  plugins: [react()],
  base: "/",
  build: {
    outDir: "../src/gaitscope/server/static",
    emptyOutDir: true,
    chunkSizeWarningLimit: 5000,
  },
  server: { proxy: { "/api": "http://127.0.0.1:8765" } },
  test: { environment: "node", include: ["src/**/*.test.ts"] },
});
