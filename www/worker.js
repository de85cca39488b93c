// One Web Worker of the page's pool (www/pool.js): its own instance of the wasm module, and nothing else.
//
// Everything a worker does is Rust (src/wasm/worker.rs, through web-sys): this file only loads the module and
// hands control to `worker_main`, which answers the page's messages (sweep jobs, route plans, runs CSVs) and
// says {type: "ready"} first. The page's first message is {type: "module", module}: the compiled
// WebAssembly.Module it instantiated itself. A module worker (no SharedArrayBuffer, no cross-origin
// isolation): it runs on any static host and from a subfolder, loading ./pkg relative to this file.

import init, { worker_main } from './pkg/sheepdog.js';

// The page's first message carries its compiled module (www/pool.js), so the worker neither fetches nor compiles it.
const first = await new Promise((resolve) => { self.onmessage = (e) => resolve(e.data); });
await init(first && first.module ? { module_or_path: first.module } : undefined);
worker_main();
