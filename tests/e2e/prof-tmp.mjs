import { serve } from './server.mjs';
import { launch, ROOT } from './browser.mjs';
const server = await serve(ROOT, '/s/');
const browser = await launch();
const ctx = await browser.newContext({ viewport: { width: 1280, height: 900 } });
const page = await ctx.newPage();
const GRID = process.env.G || 'n=10,20,30,40,50&rho=0.0006,0.0008,0.001,0.0012,0.0014&methods=fat,reverse,exchange,jump&trials=6&model=raw-capped';
await page.goto(`${server.base}?view=sweep&${GRID}`);
await page.waitForFunction(() => document.body.dataset.ready === '1');
await page.fill('#sw-workers', '2'); await page.press('#sw-workers', 'Enter'); await page.dispatchEvent('#sw-workers', 'change');
const cdp = await ctx.newCDPSession(page);
await cdp.send('Profiler.enable');
await cdp.send('Profiler.setSamplingInterval', { interval: 100 });
await cdp.send('Profiler.start');
await page.click('#sw-run');
await page.waitForFunction(() => document.getElementById('sweep-view').dataset.status === 'done', undefined, { timeout: 900000, polling: 500 });
const { profile } = await cdp.send('Profiler.stop');
const byId = new Map(profile.nodes.map((n) => [n.id, n]));
const parent = new Map(); for (const n of profile.nodes) for (const c of n.children || []) parent.set(c, n.id);
const self = new Map(), total = new Map();
for (let i = 0; i < profile.samples.length; i++) {
  const dt = profile.timeDeltas[i] || 0;
  let id = profile.samples[i]; const n = byId.get(id); const cf = n.callFrame;
  const key = (cf) => `${cf.functionName || '(anon)'} ${cf.url.split('/').pop()}:${cf.lineNumber + 1}`;
  self.set(key(cf), (self.get(key(cf)) || 0) + dt);
  const seen = new Set();
  while (id !== undefined) { const k = key(byId.get(id).callFrame); if (!seen.has(k)) { seen.add(k); total.set(k, (total.get(k) || 0) + dt); } id = parent.get(id); }
}
const s = await page.evaluate(() => window.__sheepdog.sweep.state());
console.log('runs', s.total, 'in', s.finishedIn);
console.log('self:'); for (const [k, v] of [...self].sort((a, b) => b[1] - a[1]).slice(0, 25)) console.log((v / 1000).toFixed(1).padStart(8), k);
console.log('total:'); for (const [k, v] of [...total].sort((a, b) => b[1] - a[1]).slice(0, 30)) console.log((v / 1000).toFixed(1).padStart(8), k);
await browser.close(); await server.close();
