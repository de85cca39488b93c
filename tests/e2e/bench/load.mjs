// The page's load on a school link, measured (a measurement script, not a test: it asserts nothing).
//
//   SHEEPDOG_ROOT=DIR node tests/e2e/bench/load.mjs     (make bench-load; npm --prefix tests/e2e run bench-load)
//
// Serves DIR (index.html, www/; default: the repository) from tests/e2e/server.mjs with gzip, under a subfolder,
// and loads it in headless Chromium with the network of issue 23 (CDP Network.emulateNetworkConditions:
// 1.6 Mbit/s down and up, 150 ms round trips), the cache disabled, RUNS times (default 3) per view. For each
// load it reports, in ms from the navigation's start:
// * text: the first contentful paint;
// * indicator: the first frame in which a loading indicator is visible (www/boot.js' #boot banner with its text),
//   "none" for a page without one;
// * ready: the page says it is ready (<body data-ready="1">), and then whether Play works (a click on Play
//   starts the run: <body data-state> leaves "ready");
// * kB and requests: the bytes transferred (CDP encodedDataLength: headers and compressed bodies) and the
//   responses, once the network has been quiet for a second after ready (the wasm's response is reported
//   finished only after the page may have compiled it from the stream, so the count at ready runs short).
// Then the median of the runs, and the budget of issue 23: the indicator within 500 ms, ready with Play working
// within 2000 ms, at most 300 kB.
//
// Environment: SHEEPDOG_ROOT, CHROMIUM_PATH, RUNS, VIEWS (comma-separated: run,sweep; default both),
// KBPS (default 1600), RTT_MS (default 150), LANG_UNDER_TEST (the browser's language, default en), DETAIL=1 (the
// first run's responses, largest first, with the bytes transferred for each).

import { launch, ROOT } from '../browser.mjs';
import { serve } from '../server.mjs';

const RUNS = Number(process.env.RUNS || 3);
const VIEWS = (process.env.VIEWS || 'run,sweep')
  .split(',')
  .map((s) => s.trim())
  .filter(Boolean);
const KBPS = Number(process.env.KBPS || 1600);
const RTT = Number(process.env.RTT_MS || 150);
const LANG = process.env.LANG_UNDER_TEST || 'en';
const DETAIL = process.env.DETAIL === '1';
const BUDGET = { indicator: 500, ready: 2000, kB: 300 };

/** Records, in the page, when the indicator is first visible and when the page says ready (performance.now()). */
function probe() {
  const marks = { indicator: null, ready: null };
  window.__loadMarks = marks;
  const look = () => {
    const now = performance.now();
    const box = document.getElementById('boot');
    if (
      marks.indicator === null &&
      box &&
      !box.hidden &&
      box.offsetParent !== null &&
      (box.querySelector('.boot-text')?.textContent || '').trim()
    )
      marks.indicator = now;
    if (marks.ready === null && document.body && document.body.dataset.ready === '1') marks.ready = now;
    if (marks.ready === null) requestAnimationFrame(look);
  };
  requestAnimationFrame(look);
  new MutationObserver(() => {
    if (marks.ready === null && document.body && document.body.dataset.ready === '1') marks.ready = performance.now();
  }).observe(document, { subtree: true, attributes: true, attributeFilter: ['data-ready'] });
}

async function measure(browser, url, view) {
  const context = await browser.newContext({ locale: LANG, viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  const cdp = await context.newCDPSession(page);
  await cdp.send('Network.enable');
  await cdp.send('Network.setCacheDisabled', { cacheDisabled: true });
  const bps = (KBPS * 1000) / 8;
  await cdp.send('Network.emulateNetworkConditions', {
    offline: false,
    latency: RTT,
    downloadThroughput: bps,
    uploadThroughput: bps,
  });
  let bytes = 0,
    responses = 0,
    last = Date.now();
  const urls = [];
  // Requests sent and not yet finished (or failed): the wait below ends only when none is left, since under load
  // the wasm's loadingFinished can come more than a second after the last other event (it was then left out).
  const pending = new Set();
  let t0 = null; // the navigation's request, in CDP's clock (s)
  const ends = new Map(); // requestId -> when it ended (ms after t0), for DETAIL=1
  cdp.on('Network.requestWillBeSent', (e) => {
    if (t0 === null) t0 = e.timestamp;
    pending.add(e.requestId);
    last = Date.now();
  });
  // A response cut off (dist/site's wasm is reported "aborted" once the page has compiled it from the stream) has
  // no loadingFinished: its bytes are the sum of its dataReceived chunks.
  const chunks = new Map();
  const byId = new Map(); // requestId -> [url, bytes], for DETAIL=1
  const note = (id, b) => {
    const e = byId.get(id);
    if (e) e[1] = b;
  };
  cdp.on('Network.dataReceived', (e) => {
    chunks.set(e.requestId, (chunks.get(e.requestId) || 0) + e.encodedDataLength);
    last = Date.now();
  });
  cdp.on('Network.loadingFailed', (e) => {
    ends.set(e.requestId, (e.timestamp - t0) * 1000);
    if (pending.delete(e.requestId) && chunks.has(e.requestId)) {
      bytes += chunks.get(e.requestId);
      note(e.requestId, chunks.get(e.requestId));
      responses++;
    }
    last = Date.now();
  });
  cdp.on('Network.loadingFinished', (e) => {
    ends.set(e.requestId, (e.timestamp - t0) * 1000);
    bytes += e.encodedDataLength;
    note(e.requestId, e.encodedDataLength);
    responses++;
    pending.delete(e.requestId);
    last = Date.now();
  });
  cdp.on('Network.responseReceived', (e) => {
    urls.push(e.response.url);
    byId.set(e.requestId, [e.response.url, 0, e.requestId]);
    last = Date.now();
  });
  await page.addInitScript(probe);
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url, { waitUntil: 'commit' });
  await page.waitForFunction(() => document.body && ['1', 'error'].includes(document.body.dataset.ready), null, {
    timeout: 120_000,
  });
  const atReady = { bytes, responses };
  const marks = await page.evaluate(() => {
    const fcp = performance.getEntriesByName('first-contentful-paint')[0];
    const nav = performance.getEntriesByType('navigation')[0];
    const at = nav ? { html: nav.responseEnd, parsed: nav.domInteractive } : {};
    return { ...window.__loadMarks, ...at, text: fcp ? fcp.startTime : null, state: document.body.dataset.ready };
  });
  let play = null;
  if (view === 'run' && marks.state === '1') {
    await page.click('#play');
    play = await page
      .waitForFunction(() => document.body.dataset.state && document.body.dataset.state !== 'ready', null, {
        timeout: 10_000,
      })
      .then(
        () => true,
        () => false,
      );
  }
  const giveUp = Date.now() + 60_000; // a request that never ends (none is expected) must not hang the script
  while ((pending.size > 0 && Date.now() < giveUp) || Date.now() - last < 1000)
    await new Promise((r) => setTimeout(r, 100));
  await context.close();
  return {
    text: marks.text,
    indicator: marks.indicator,
    ready: marks.state === '1' ? marks.ready : null,
    play,
    kB: atReady.bytes / 1000,
    requests: atReady.responses,
    kBQuiet: bytes / 1000,
    requestsQuiet: responses,
    errors,
    detail: [...byId.values()].map(([u, b, id]) => [u, b, ends.get(id)]),
    html: marks.html,
    parsed: marks.parsed,
    wasm: urls.filter((u) => u.endsWith('.wasm')).map((u) => u.split('/').slice(-2).join('/')),
  };
}

const median = (xs) => {
  const v = xs.filter((x) => x !== null && x !== undefined).sort((a, b) => a - b);
  return v.length ? v[Math.floor((v.length - 1) / 2)] : null;
};
const ms = (v) => (v === null || v === undefined ? 'none' : `${Math.round(v)} ms`);

const server = await serve(ROOT, '/classroom/sheepdog/', {}, { gzip: true });
const browser = await launch();
console.log(
  `load: ${ROOT} from a gzip-serving server, ${KBPS / 1000} Mbit/s, ${RTT} ms RTT, cache disabled, ${RUNS} runs per view, browser language ${LANG}`,
);
try {
  for (const view of VIEWS) {
    const url = `${server.base}${view === 'run' ? '' : `?view=${view}`}`;
    const runs = [];
    for (let i = 0; i < RUNS; i++) {
      const r = await measure(browser, url, view);
      runs.push(r);
      console.log(
        `  ${view} #${i + 1}: text ${ms(r.text)}, indicator ${ms(r.indicator)}, ready ${ms(r.ready)}` +
          `${r.play === null ? '' : r.play ? ' (Play works)' : ' (Play does nothing)'}, ${r.kBQuiet.toFixed(1)} kB in ${r.requestsQuiet} requests` +
          ` (${r.kB.toFixed(1)} kB, ${r.requests} reported finished when ready), wasm ${r.wasm.join(' ') || 'none'}${r.errors.length ? `, page errors: ${r.errors.join('; ')}` : ''}`,
      );
    }
    if (DETAIL) console.log(`    the page's HTML in at ${ms(runs[0].html)}, parsed at ${ms(runs[0].parsed)}`);
    if (DETAIL)
      for (const [u, b, end] of runs[0].detail.sort((a, b) => b[1] - a[1]))
        console.log(
          `    ${(b / 1000).toFixed(1).padStart(6)} kB, done at ${ms(end).padStart(7)}  ${u.replace(server.base, '')}`,
        );
    const m = {
      text: median(runs.map((r) => r.text)),
      indicator: median(runs.map((r) => r.indicator)),
      ready: median(runs.map((r) => r.ready)),
      kB: median(runs.map((r) => r.kBQuiet)),
      requests: median(runs.map((r) => r.requestsQuiet)),
    };
    const verdict =
      view === 'run'
        ? ` | budget: indicator ${m.indicator !== null && m.indicator <= BUDGET.indicator ? 'met' : 'missed'}, ready ${m.ready !== null && m.ready <= BUDGET.ready && runs.every((r) => r.play) ? 'met' : 'missed'}, ${m.kB <= BUDGET.kB ? 'met' : 'missed'} (<= ${BUDGET.kB} kB)`
        : '';
    console.log(
      `${view} median: text ${ms(m.text)}, indicator ${ms(m.indicator)}, ready ${ms(m.ready)}, ${m.kB.toFixed(1)} kB in ${m.requests} requests${verdict}`,
    );
  }
} finally {
  await browser.close();
  await server.close();
}
