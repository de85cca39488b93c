// The worker pool: module Web Workers, each with its own instance of the wasm module (www/worker.js), for the
// work that can take longer than a frame — a sweep's runs and long route plans — so the main thread only
// draws.
//
// * No SharedArrayBuffer, no threads inside wasm: each worker is a separate instance that gets small plain
//   messages (job numbers in, the finished runs' CSV lines out, a group at most every 50 ms; see
//   src/wasm/worker.rs). So the page needs no cross-origin isolation headers and runs on any static host and
//   from a subfolder.
// * SweepPool: as many workers as the user chose (default: navigator.hardwareConcurrency, at most
//   MAX_WORKERS). Jobs are handed out in grid order in small batches, sized to about BATCH_MS of work each
//   from the measured time per run; every worker holds two batches, so it never waits for the main thread
//   between them. Cancelling terminates the workers at once (a worker is busy inside a run and would read a
//   "cancel" message only after its batch); resizing terminates the surplus workers and hands their unfinished
//   jobs back to the front of the queue, so no job is lost or run twice.
// * Planner: one worker for route plans (Held–Karp, two-opt on large flocks); a new request terminates an
//   unfinished one.

import { msg } from './i18n.js';
import { workerScript } from './wasm-build.js';
/** User-visible strings of this module. */
export const TEXT = {
  noWorkers: msg('pool.noWorkers'),
  workerFailed: (what) => msg('pool.workerFailed', { what }),
  noWasm: msg('pool.noWasm'),
};

/** The most workers the pool starts (each holds a wasm instance of a few MB). */
export const MAX_WORKERS = 16;
/** The work per batch a worker is given, in milliseconds (of measured run time). */
const BATCH_MS = 200;
/** The largest batch (jobs). */
const MAX_BATCH = 64;

/** The compiled wasm module (compileModule() or www/boot.js, then useModule()), shared with every worker, and
 *  its build (www/wasm-build.js: {build, js, wasm}): a worker loads the same build's glue. */
let wasmModule = null;
let wasmBuild = null;

/** The page's compiled module (or, where the page runs the lean module, the full one's URL: www/main.js) and its
 *  build, for every worker started from now on. */
export function useModule(module, build) {
  wasmModule = module;
  wasmBuild = build;
}

/**
 * Compiles the wasm module at `url` once, for the page and its workers: the page instantiates it
 * (`init({module_or_path})`) and every worker is sent the same compiled WebAssembly.Module, so no worker fetches or
 * compiles it again (on two cores, four compilations of the module at a sweep's start took the main thread's core
 * too). Compiled while it streams; a host that serves .wasm without its MIME type: compiled from the bytes. An
 * error says what failed in `bootKind` ('fetch' or 'compile', www/boot.js' messages).
 */
export async function compileModule(url) {
  let r;
  try {
    r = await fetch(url);
  } catch (e) {
    throw Object.assign(new Error(String(e && e.message ? e.message : e)), { bootKind: 'fetch' });
  }
  if (!r.ok) throw Object.assign(new Error(`HTTP ${r.status}`), { bootKind: 'fetch' });
  try {
    const streamed =
      typeof WebAssembly.compileStreaming === 'function' &&
      /^application\/wasm\b/.test(r.headers.get('content-type') || '');
    return await (streamed ? WebAssembly.compileStreaming(r) : WebAssembly.compile(await r.arrayBuffer()));
  } catch (e) {
    throw Object.assign(new Error(String(e && e.message ? e.message : e)), { bootKind: 'compile' });
  }
}

/** The pool's default size: one worker per logical core, at most MAX_WORKERS. */
export function defaultWorkers() {
  const n = Number(navigator.hardwareConcurrency) || 2;
  return Math.max(1, Math.min(MAX_WORKERS, Math.floor(n)));
}

/** Starts one worker; resolves with it once its wasm instance says ready. */
function spawn(name, onMessage, onFailure) {
  let worker, script;
  try {
    script = workerScript(wasmBuild);
    worker = new Worker(script.url, { type: script.type, name });
  } catch {
    return Promise.reject(new Error(String(TEXT.noWorkers)));
  }
  // The first message: the compiled module and its build's glue (www/worker.js waits for it; null: the worker
  // picks the build and fetches its own).
  worker.postMessage({ type: 'module', module: wasmModule, glue: script.glue });
  return new Promise((resolve, reject) => {
    let ready = false;
    worker.onmessage = (e) => {
      if (!ready && e.data && e.data.type === 'ready') {
        ready = true;
        resolve(worker);
        return;
      }
      onMessage(e.data);
    };
    worker.onerror = (e) => {
      e.preventDefault();
      const err = new Error(String(TEXT.workerFailed(e.message || TEXT.noWasm)));
      if (!ready) reject(err);
      else onFailure(err);
    };
  });
}

/** Runs a sweep's jobs on a pool of workers. */
export class SweepPool {
  /**
   * @param {{row(job: number, line: string, ms: number): void, failed(err: Error): void, idle(): void}} on
   *   row: a run finished (its CSV line); failed: a worker failed (the pool has stopped); idle: every job
   *   handed to the pool is done.
   */
  constructor(on) {
    this.on = on;
    this.slots = []; // {worker, batches: [[job, ...], ...], open: Set of jobs not finished}
    this.queue = []; // job numbers still to hand out, in order
    this.head = 0;
    this.settings = null;
    this.size = 0;
    this.msPerJob = 0; // running mean of a run's time in a worker
    this.runs = 0;
    this.generation = 0; // bumped by stop(): messages of stopped workers are ignored
  }

  /** Whether jobs are being run. */
  get running() {
    return this.settings !== null;
  }

  /** The number of live workers. */
  get workers() {
    return this.slots.length;
  }

  /** Jobs handed to workers and not finished. */
  get inFlight() {
    return this.slots.reduce((s, w) => s + w.open.size, 0);
  }

  /** Starts running `jobs` (job numbers in grid order) of the sweep of `settings` on `size` workers. */
  start(settings, jobs, size) {
    this.stop();
    this.settings = settings;
    this.queue = Array.from(jobs);
    this.head = 0;
    if (this.queue.length === 0) {
      queueMicrotask(() => this.on.idle());
      this.settings = null;
      return;
    }
    this.resize(size);
  }

  /** Stops at once: terminates every worker; unfinished jobs are dropped (the caller knows what is done). */
  stop() {
    this.generation++;
    for (const s of this.slots) if (s.worker) s.worker.terminate();
    this.slots = [];
    this.settings = null;
    this.queue = [];
    this.head = 0;
  }

  /** Grows or shrinks the pool to `size` workers (while running; otherwise only remembered). */
  resize(size) {
    this.size = Math.max(1, Math.min(MAX_WORKERS, size | 0));
    if (!this.running) return;
    while (this.slots.length > this.size) {
      const s = this.slots.pop();
      if (s.worker) s.worker.terminate();
      // Its unfinished jobs go back to the front of the queue, in order.
      const back = [...s.open].sort((a, b) => a - b);
      this.queue.splice(this.head, 0, ...back);
    }
    const generation = this.generation;
    for (let i = this.slots.length; i < this.size; i++) {
      const slot = { worker: null, batches: [], open: new Set() };
      this.slots.push(slot);
      spawn(
        `sweep-${i + 1}`,
        (m) => this.message(slot, m, generation),
        (err) => this.fail(err, generation),
      )
        .then((worker) => {
          // Stopped or shrunk while it started: not needed any more.
          if (generation !== this.generation || !this.slots.includes(slot)) {
            worker.terminate();
            return;
          }
          slot.worker = worker;
          this.feed(slot);
          this.feed(slot);
        })
        .catch((err) => this.fail(err, generation));
    }
  }

  /** The next batch size: about BATCH_MS of work at the measured time per run. */
  batchSize() {
    if (this.runs < 4) return 1;
    return Math.max(1, Math.min(MAX_BATCH, Math.round(BATCH_MS / Math.max(this.msPerJob, 0.01))));
  }

  /** Hands `slot` its next batch, if any jobs are left. */
  feed(slot) {
    if (!this.running || !slot.worker || this.head >= this.queue.length) return;
    const jobs = this.queue.slice(this.head, this.head + this.batchSize());
    this.head += jobs.length;
    slot.batches.push(jobs);
    for (const j of jobs) slot.open.add(j);
    slot.worker.postMessage({ type: 'run', settings: this.settings, jobs });
  }

  message(slot, m, generation) {
    if (generation !== this.generation || !this.slots.includes(slot)) return;
    if (m.type === 'rows') {
      for (let i = 0; i < m.jobs.length; i++) {
        slot.open.delete(m.jobs[i]);
        this.runs++;
        this.msPerJob += (m.ms[i] - this.msPerJob) / Math.min(this.runs, 50);
        this.on.row(m.jobs[i], m.lines[i], m.ms[i]);
      }
    } else if (m.type === 'ran') {
      slot.batches.shift();
      this.feed(slot);
      if (this.head >= this.queue.length && this.inFlight === 0) {
        this.stop();
        this.on.idle();
      }
    } else if (m.type === 'error') {
      this.fail(Object.assign(new Error(m.message), { field: m.field, code: m.code, job: m.job }), generation);
    }
  }

  fail(err, generation) {
    if (generation !== this.generation) return;
    this.stop();
    this.on.failed(err);
  }
}

/** Plans routes in a worker of its own (see the module comment). */
export class Planner {
  constructor() {
    this.worker = null;
    this.starting = null;
    this.pending = null; // {id, resolve, reject, progress}
    this.nextId = 1;
  }

  async ensure() {
    if (this.worker) return this.worker;
    if (!this.starting) {
      this.starting = spawn(
        'planner',
        (m) => this.message(m),
        (err) => this.failAll(err),
      ).then(
        (w) => {
          this.worker = w;
          this.starting = null;
          return w;
        },
        (err) => {
          this.starting = null;
          throw err;
        },
      );
    }
    return this.starting;
  }

  /**
   * The plan of (params, solver, seed), as the core's RouteDesign finishes it: resolves with {plan, ms};
   * `progress({iteration, budget, cost})` is called about ten times a second during a long search. A new
   * request, or cancel(), rejects the previous one (with a `cancelled` flag).
   */
  async plan(params, solver, seed, progress = () => {}) {
    this.cancel();
    const id = this.nextId++;
    const worker = await this.ensure();
    return new Promise((resolve, reject) => {
      this.pending = { id, resolve, reject, progress };
      worker.postMessage({ type: 'plan', id, params, solver, seed });
    });
  }

  /** Drops the request in flight (terminating its worker if it is still busy with it). */
  cancel() {
    const p = this.pending;
    if (!p) return;
    this.pending = null;
    if (this.worker) {
      this.worker.terminate();
      this.worker = null;
    }
    p.reject(Object.assign(new Error('cancelled'), { cancelled: true }));
  }

  message(m) {
    const p = this.pending;
    if (!p || m.id !== p.id) return;
    if (m.type === 'planning') p.progress(m);
    else if (m.type === 'planned') {
      this.pending = null;
      p.resolve({ plan: m.plan, ms: m.ms });
    } else if (m.type === 'error') {
      this.pending = null;
      p.reject(Object.assign(new Error(m.message), { field: m.field, code: m.code }));
    }
  }

  failAll(err) {
    const p = this.pending;
    this.pending = null;
    if (this.worker) {
      this.worker.terminate();
      this.worker = null;
    }
    if (p) p.reject(err);
  }

  /** Terminates the worker. */
  dispose() {
    this.cancel();
    if (this.worker) this.worker.terminate();
    this.worker = null;
  }
}

/** Reads a runs CSV in a worker (parsing 10 000 rows takes longer than a frame): resolves with what
 *  `open_runs` returns, or rejects with the core's message. */
export async function openRunsInWorker(text, name) {
  let settle;
  const done = new Promise((resolve, reject) => {
    settle = { resolve, reject };
  });
  const worker = await spawn(
    'open-csv',
    (m) => {
      if (m.type === 'opened') settle.resolve(m.file);
      else if (m.type === 'error') settle.reject(Object.assign(new Error(m.message), { field: m.field, code: m.code }));
    },
    (err) => settle.reject(err),
  );
  worker.postMessage({ type: 'open', id: 1, text, name });
  try {
    return await done;
  } finally {
    worker.terminate();
  }
}

/** The solver families whose plan goes to a worker: Held–Karp always (one solve is 0.2–1 s at N = 20, and
 *  cannot be split into frames); two-opt on flocks above TWO_OPT_WORKER_N (one round then takes longer than a
 *  frame). RLS stays on the main thread: an iteration is cheap, so the page animates it in frame-sized batches. */
export const TWO_OPT_WORKER_N = 300;

/** Whether the page plans a route of solver family `kind` on `n` sheep in a worker. */
export function plansInWorker(kind, n) {
  return kind === 'exact' || (kind === 'two-opt' && n > TWO_OPT_WORKER_N);
}

/** The main thread's long tasks (over 50 ms, the browser's PerformanceObserver 'longtask' entries) since the
 *  page started: [{start, duration}] in ms, for the tests and the measurement script. */
const LONG_TASKS = [];
if (typeof PerformanceObserver !== 'undefined' && PerformanceObserver.supportedEntryTypes?.includes('longtask')) {
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) LONG_TASKS.push({ start: e.startTime, duration: e.duration });
  }).observe({ type: 'longtask', buffered: true });
}

/** The long tasks that started at or after `since` (a performance.now() time). */
export function longTasks(since = 0) {
  return LONG_TASKS.filter((t) => t.start >= since);
}
