// One Web Worker of the page's pool (www/pool.js): its own instance of the wasm module, and nothing else.
//
// Everything a worker does is Rust (src/wasm/worker.rs, through web-sys): this file only loads the module and
// hands control to `worker_main`, which answers the page's messages (sweep jobs, route plans, runs CSVs) and
// says {type: "ready"} first. A module worker (no SharedArrayBuffer, no cross-origin isolation): it runs on
// any static host and from a subfolder, loading ./pkg relative to this file.

import init, { worker_main } from './pkg/sheepdog.js';

await init();
worker_main();
