// One simulation step, native vs the wasm build in headless Chromium, side by side (not a test: it asserts
// nothing; it prints figures).
//
//   make bench-browser                    (builds the wasm page, runs the native criterion bench, then this)
//   npm --prefix tests/e2e run bench-step (after `make wasm` and `cargo bench --bench sim -- step/`)
//
// The step is the native `one step` benchmark's (benches/sim.rs): step k = 21 of a FAT run, seed 7,
// ρ = 0.001, on a fresh clone whose first, untimed step reserved its trails. In the browser the wasm export
// StepBench (src/wasm_bench.rs) prepares CLONES fresh clones (untimed), then one call steps each once; that call
// is timed with performance.now() (coarse in a page that is not cross-origin isolated, hence many clones per
// sample and many samples; the figure is their mean). Native figures are criterion's mean estimates, read from
// target/criterion/step/<N>/new/estimates.json.

import fs from 'node:fs';
import path from 'node:path';
import { serve } from './server.mjs';
import { launch, ROOT } from './browser.mjs';

const SIZES = (process.env.SIZES || '50,1000,10000').split(',').map(Number);
const SECONDS = Number(process.env.SECONDS_PER_SIZE || 3);
const CRITERION = path.resolve(process.env.CRITERION_DIR || path.join(ROOT, 'target', 'criterion'));

function native(n) {
  const f = path.join(CRITERION, 'step', String(n), 'new', 'estimates.json');
  if (!fs.existsSync(f)) return null;
  const e = JSON.parse(fs.readFileSync(f, 'utf8'));
  return e.mean.point_estimate / 1000; // ns → µs
}

const server = await serve(ROOT, '/bench/');
const browser = await launch();
const page = await browser.newPage();
page.on('pageerror', (e) => console.error('pageerror', e.message));
await page.goto(`${server.base}www/pkg/sheepdog.js`);
const ua = await page.evaluate(() => navigator.userAgent);
const fmt = (us) => (us >= 1000 ? `${(us / 1000).toFixed(2)} ms` : `${us.toFixed(2)} µs`);
console.log(`one step at k = 21 (FAT, seed 7, ρ = 0.001); browser: ${ua.match(/(Headless)?Chrome\/[\d.]+/)?.[0] ?? ua}`);
console.log('N'.padStart(6) + ' | native (criterion mean) | wasm in Chromium (mean of samples) | wasm / native | samples × clones');
for (const n of SIZES) {
  const r = await page.evaluate(async ({ url, n, seconds }) => {
    const m = await import(url);
    await m.default();
    const bench = new m.StepBench(n);
    // Enough clones for about 2 ms of stepping per sample (at most 400: each holds its reserved trails), so that
    // the timer's coarseness (0.1 ms with jitter in a page that is not cross-origin isolated) averages out
    // over the samples; the figure is the mean over all samples.
    let clones = 1;
    for (;;) {
      bench.prepare(clones);
      const t0 = performance.now();
      bench.run();
      if (performance.now() - t0 >= 2 || clones >= 400) break;
      clones = Math.min(400, clones * 2);
    }
    const samples = [];
    const end = performance.now() + seconds * 1000;
    while (performance.now() < end || samples.length < 10) {
      bench.prepare(clones);
      const t0 = performance.now();
      bench.run();
      samples.push((performance.now() - t0) * 1000 / clones);
    }
    const mean = samples.reduce((a, b) => a + b, 0) / samples.length;
    const check = bench.first_sheep_x_bits();
    bench.free();
    return { mean, count: samples.length, clones, check };
  }, { url: `${server.base}www/pkg/sheepdog.js`, n, seconds: SECONDS });
  const nat = native(n);
  const ratio = nat ? (r.mean / nat).toFixed(2) + ' ×' : '– (no criterion result)';
  console.log(`${String(n).padStart(6)} | ${(nat ? fmt(nat) : '–').padStart(23)} | ${fmt(r.mean).padStart(34)} | ${ratio.padStart(13)} | ${r.count} × ${r.clones}`);
}
await browser.close();
await server.close();
