// One Web Worker of the page's pool (www/pool.js): its own instance of the wasm module, and nothing else.
//
// Everything a worker does is Rust (src/wasm/worker.rs, through web-sys): this file only loads the module and
// hands control to `worker_main`, which answers the page's messages (sweep jobs, route plans, runs CSVs) and
// says {type: "ready"} first. The page's first message is {type: "module", module, glue}: the compiled
// WebAssembly.Module it instantiated itself (or, from the main view, whose module is the lean one, the URL of the
// full module) and the URL of its build's glue (www/pkg/ or www/pkg-nosimd/, chosen
// by www/wasm-build.js). Without them the worker picks the build itself, by the same feature detection. A module
// worker (no SharedArrayBuffer, no cross-origin isolation): it runs on any static host, from a subfolder, and
// from a blob: URL in the single-file copy.

import { wasmBuildUrl } from './wasm-build.js';

// The page's first message carries its compiled module (www/pool.js), so the worker neither fetches nor compiles it.
const first = await new Promise((resolve) => {
  self.onmessage = (e) => resolve(e.data);
});
const glue = await import(first && first.glue ? first.glue : (await wasmBuildUrl()).js);
// The full module (the main view's lean one has no worker code): the page's compiled one or its URL.
await glue.default({ module_or_path: first && first.module ? first.module : (await wasmBuildUrl()).full });
glue.worker_main();
