// Sweep throughput in the browser next to the native CLI, and the main thread's longest task (not a test: it
// asserts nothing, it prints figures).
//
//   cargo build --release --bin sheepdog && make wasm
//   SHEEPDOG_BIN=target/release/sheepdog npm --prefix tests/e2e run bench-sweep
//   REPEAT=3 GRID='n=10,20&rho=0.0008,0.0012&methods=fat,reverse&trials=10&model=paper' npm … run bench-sweep
//   PARTS=frames,exact npm --prefix tests/e2e run bench-sweep      (parts 2 and 3 only; any CLI will do)
//
// 1. Per-core throughput on the same work: `sheepdog sweep --threads 1` and the page's pool with 1 worker run
//    the same grid (GRID, the page's URL keys = the CLI's flags); runs per second of wall time, best of REPEAT.
//    (The page's time runs from the Run click to the last row; the CLI's is the whole process.)
// 2. The page while a sweep runs on 2 workers (FRAMES_GRID: the paper's 100 cells a map): requestAnimationFrame deltas (fps) and the longest main-thread
//    task (PerformanceObserver 'longtask': every task over 50 ms; none means the longest was under 50 ms).
// 3. Exact planning at N = 20 (Held–Karp): the longest main-thread task while the page plans and herds
//    (?operator=exact&n=20&speed=max, Run to end: the plan comes from a worker), and, for comparison, the
//    same solve on the main thread as the page did it before (RouteDesign.finish() in the page).
// `uptime` is printed with each figure: the machine may be shared.

import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { serve } from './server.mjs';
import { launch, ROOT } from './browser.mjs';
import { findCli, sweepArgs } from './cli.mjs';

const REPEAT = Number(process.env.REPEAT || 3);
/** Which parts to run (PARTS=frames,exact skips the throughput part, which wants a release CLI and a quiet
 *  machine). */
const PARTS = new Set((process.env.PARTS || 'throughput,frames,exact').split(','));
const GRID = process.env.GRID || 'n=10,20&rho=0.0008,0.0012&methods=fat,reverse&trials=10&model=paper';
const settings = Object.fromEntries(new URLSearchParams(GRID));
/** The sweep of part 2: the paper's layout (5 × 5 cells × 4 methods = 100 heatmap cells a map), few trials. */
const FRAMES_GRID = process.env.FRAMES_GRID || 'n=10,20,30,40,50&rho=0.0006,0.0008,0.001,0.0012,0.0014&methods=fat,reverse,exchange,jump&trials=2&model=raw-capped';
const uptime = () => execFileSync('uptime', { encoding: 'utf8' }).trim().replace(/^.*load average/, 'load average');

function cliRun(cli) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'sheepdog-bench-sweep-'));
  const out = path.join(dir, 'runs.csv');
  const t = process.hrtime.bigint();
  execFileSync(cli, ['sweep', '--threads', '1', '--quiet', ...sweepArgs(settings), '--out', out], { stdio: ['ignore', 'ignore', 'pipe'] });
  const s = Number(process.hrtime.bigint() - t) / 1e9;
  const runs = fs.readFileSync(out, 'utf8').split('\n').length - 2;
  fs.rmSync(dir, { recursive: true, force: true });
  return { s, runs };
}

async function pageSweep(browser, base, workers, grid = GRID) {
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await ctx.newPage();
  await page.goto(`${base}?view=sweep&${grid}`);
  await page.waitForFunction(() => document.body.dataset.ready === '1');
  await page.fill('#sw-workers', String(workers));
  await page.press('#sw-workers', 'Enter');
  await page.dispatchEvent('#sw-workers', 'change');
  const t0 = await page.evaluate(() => performance.now());
  const frames0 = await page.evaluate(() => window.__sheepdog.sweep.view.frameCount);
  await page.click('#sw-run');
  await page.waitForFunction(() => document.getElementById('sweep-view').dataset.status === 'done', undefined, { timeout: 900_000, polling: 200 });
  const r = await page.evaluate(({ t0, frames0 }) => {
    const h = window.__sheepdog.sweep;
    const s = h.state();
    const frames = h.view.frameCount - frames0;
    const f = h.frameStats(Math.min(frames, 1200));
    return { s: s.finishedIn, runs: s.total, ms: s.ms, deltas: f.deltas.slice(1), work: f.work.slice(1), rowMax: f.rowMax, long: window.__sheepdog.longTasks(t0) };
  }, { t0, frames0 });
  await ctx.close();
  return r;
}

function frameSummary(deltas) {
  const s = [...deltas].sort((a, b) => a - b);
  const mean = s.reduce((a, b) => a + b, 0) / s.length;
  return { mean, fps: 1000 / mean, p95: s[Math.floor(0.95 * (s.length - 1))], max: s[s.length - 1], n: s.length };
}

const longest = (tasks) => (tasks.length ? Math.max(...tasks.map((t) => t.duration)) : 0);
const f1 = (x) => x.toFixed(1);

async function main() {
  const cli = findCli();
  const server = await serve(ROOT, '/bench/');
  const browser = await launch();
  try {
    console.log(`grid: ${GRID}`);
    console.log(`CLI: ${cli}`);
    // 1. Throughput per core.
    if (PARTS.has('throughput')) {
      let native = null, browser1 = null;
      for (let i = 0; i < REPEAT; i++) {
        const n = cliRun(cli);
        if (!native || n.s < native.s) native = n;
        const b = await pageSweep(browser, server.base, 1);
        if (!browser1 || b.s < browser1.s) browser1 = b;
      }
      const nRate = native.runs / native.s, bRate = browser1.runs / browser1.s;
      console.log(`\nthroughput, one core (best of ${REPEAT}), ${uptime()}`);
      console.log(`  native  sheepdog sweep --threads 1 ${sweepArgs(settings).join(' ')}: ${native.runs} runs in ${native.s.toFixed(2)} s = ${f1(nRate)} runs/s`);
      console.log(`  browser pool of 1 worker, same grid:            ${browser1.runs} runs in ${browser1.s.toFixed(2)} s = ${f1(bRate)} runs/s (in-worker run time ${(browser1.ms / 1000).toFixed(2)} s)`);
      console.log(`  browser / native per core: ${(bRate / nRate).toFixed(2)}`);
    }

    // 2. The page during a sweep on two workers.
    if (PARTS.has('frames')) {
      const two = await pageSweep(browser, server.base, 2, FRAMES_GRID);
      const fr = frameSummary(two.deltas);
      console.log(`\nduring a sweep on 2 workers (${FRAMES_GRID}: ${two.runs} runs in ${two.s.toFixed(2)} s), ${uptime()}`);
      const wk = frameSummary(two.work);
      console.log(`  frames: ${fr.n}, ${f1(fr.fps)} fps (mean delta), p95 ${f1(fr.p95)} ms, max ${f1(fr.max)} ms`);
      console.log(`  JS work per frame (the page's own timing): mean ${f1(wk.mean)} ms, p95 ${f1(wk.p95)} ms, max ${f1(wk.max)} ms; longest handling of one arriving row ${f1(two.rowMax)} ms`);
      console.log(`  longest main-thread task: ${two.long.length ? `${f1(longest(two.long))} ms (${two.long.length} tasks over 50 ms)` : 'under 50 ms (no long task)'}`);
    }

    // 3. Exact planning at N = 20.
    if (PARTS.has('exact')) {
      const ctx = await browser.newContext({ viewport: { width: 1280, height: 900 } });
      const page = await ctx.newPage();
      await page.goto(`${server.base}?n=20&rho=0.0012&operator=exact&seed=7&speed=max`);
      await page.waitForFunction(() => document.body.dataset.ready === '1');
      const t0 = await page.evaluate(() => performance.now());
      await page.click('#finish');
      await page.waitForFunction(() => ['success', 'censored'].includes(document.querySelector('[data-metric="outcome"]').dataset.name), undefined, { timeout: 120_000 });
      const after = await page.evaluate((t0) => window.__sheepdog.longTasks(t0), t0);
      const before = await page.evaluate(async () => {
        const core = await import('./www/pkg/sheepdog.js');
        const t = performance.now();
        const d = new core.RouteDesign({ n: 20, density: 0.0012 }, { solver: 'exact' }, '7');
        d.finish();
        const ms = performance.now() - t;
        d.free();
        await new Promise((r) => setTimeout(r, 100));
        return { ms, long: window.__sheepdog.longTasks(t - 1) };
      });
      await ctx.close();
      console.log(`\nexact planning (Held–Karp) at N = 20, seed 7, ${uptime()}`);
      console.log(`  on the main thread (the page before): one task of ${f1(before.ms)} ms (longtask entry ${f1(longest(before.long))} ms)`);
      console.log(`  in a worker (the page now), plan + herding to the end: longest main-thread task ${after.length ? `${f1(longest(after))} ms` : 'under 50 ms (no long task)'}`);
    }
  } finally {
    await browser.close();
    await server.close();
  }
}

main().catch((e) => { console.error(e); process.exit(1); });
