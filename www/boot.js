// The page's start-up, from the first paint: a classic script (not a module), so that it runs where module
// scripts do not (a page opened from disk, a browser too old for them) and can say so.
//
// * The loading state: the banner at the top of the page (#boot) says what is loading, with a progress bar for
//   the wasm (its fetch is streamed and its bytes counted); until the core is ready the controls are inert
//   (index.html marks them `inert data-boot-inert`) and Play's label says "Loading…".
// * The wasm is fetched and compiled here, at once, while the page's modules load (WebAssembly.compileStreaming
//   on the counted stream; from the bytes where the host does not serve application/wasm): `sheepdogBoot.core`
//   = {build, module: Promise<WebAssembly.Module>}. The build is the one www/wasm-build.js would pick (the same
//   SIMD probe): www/pkg/ or www/pkg-nosimd/; the module is the main view's lean one, or on ?view=sweep the full
//   one. www/main.js instantiates the module and calls ready() or fail().
// * One message at the top of the page for any start-up failure, in the page's language, saying what happened
//   and what to do, and nothing else of the page shown (never a half-built page): no WebAssembly, a module that
//   does not compile or download, module scripts that never ran (opened from disk: file://; a blocked or failed
//   script), an error while starting. Its words come from www/i18n/boot.js (loaded before this file), the same
//   as the catalogues' `boot` messages, since a failure can come before any catalogue.
//
// The single-file copy (dist/sheepdog.html) defines globalThis.__sheepdogFile(path) (a blob: URL of an inlined
// file) before this script runs: the wasm then comes from it, and file:// is no failure.
(function () {
  'use strict';
  const TABLE = globalThis.SHEEPDOG_BOOT_TEXT;
  const root = document.documentElement;
  const inline = typeof globalThis.__sheepdogFile === 'function' ? globalThis.__sheepdogFile : null;

  /** The page's language, as www/i18n.js' chooseLang picks it: ?lang=, else the browser's, else English. */
  function pickLang() {
    const langs = Object.keys(TABLE);
    const q = new URLSearchParams(location.search).get('lang');
    if (q !== null && langs.includes(q.trim().toLowerCase())) return q.trim().toLowerCase();
    for (const tag of navigator.languages || [navigator.language]) {
      const base = String(tag).toLowerCase().split('-')[0];
      if (langs.includes(base)) return base;
    }
    return langs[0];
  }
  const lang = pickLang();
  root.lang = lang;
  root.dataset.boot = 'loading';
  /** Fetches (and compiles) these modules now, before any import asks for them. */
  function preload(paths) {
    for (const href of paths) {
      const link = document.createElement('link');
      link.rel = 'modulepreload';
      link.href = href;
      document.head.appendChild(link);
    }
  }
  // The language's catalogue, fetched now rather than once the page's modules have all loaded and www/i18n.js asks
  // for it (one round trip less before the page is ready on a slow link); the single file holds it inline.
  if (!inline && document.head) preload([`www/i18n/${lang}.js`]);

  /** A boot message in the language on screen (<html lang>, which the page's language switch sets). */
  function text(key, params) {
    const t = (TABLE[root.lang] || TABLE[lang]).boot;
    return String(t[key]).replace(/\{(\w+)\}/g, (whole, name) =>
      params && name in params ? String(params[name]) : whole,
    );
  }

  const state = { what: 'page', bytes: 0, total: 0, failed: false };
  let box = null,
    line = null,
    bar = null;

  /** Writes the banner (once the document has been parsed). */
  function render() {
    if (!box) return;
    if (state.failed) return;
    line.textContent = state.what === 'core' ? text('core', { kb: Math.round(state.bytes / 1000) }) : text(state.what);
    if (state.what === 'core' && state.total > 0) {
      bar.max = state.total;
      bar.value = Math.min(state.bytes, state.total);
    } else if (state.what === 'starting') {
      bar.max = 1;
      bar.value = 1;
    } else {
      bar.removeAttribute('value'); // indeterminate
    }
  }

  let queued = false;
  /** render() in the next frame, once however many chunks of the wasm arrive before it (a slow link delivers it
   *  in hundreds: a render each kept the main thread from parsing the page). */
  function soon() {
    if (queued) return;
    queued = true;
    requestAnimationFrame(() => {
      queued = false;
      render();
    });
  }
  /** Shows the banner once it has been parsed with its progress bar, its last element (an observer below calls
   *  this as the page is parsed, so that the banner is in the first paint, not only once the whole page has been
   *  parsed); at the end of parsing, also Play's label. */
  function attach() {
    if (!box) {
      const el = document.getElementById('boot');
      if (!el || !el.querySelector('progress')) return;
      box = el;
      line = box.querySelector('.boot-text');
      bar = box.querySelector('progress');
      box.hidden = false;
      // The sweep view's and the guide's addresses: their layout from the first paint (www/main.js' startSweep
      // and startGuide set the same).
      const view = new URLSearchParams(location.search).get('view');
      if (view === 'sweep' || view === 'guide') document.body.dataset.view = view;
      // dist/site's page names its first view's modules (.ci/dist.mjs): fetched from the frame after the banner's.
      const modules = document.querySelector('meta[name="sheepdog-modules"]');
      if (modules && typeof requestAnimationFrame === 'function')
        requestAnimationFrame(() => setTimeout(() => preload(modules.content.split(' ')), 0));
    }
    if (document.readyState === 'loading') {
      if (state.failed) show();
      else render();
      return;
    }
    const play = document.getElementById('play');
    if (play && !play.textContent.trim()) play.textContent = text('loading');
    if (state.failed) show();
    else render();
  }

  /** The failure message, and nothing else of the page. */
  function show() {
    if (!box) return;
    box.setAttribute('role', 'alert');
    box.dataset.tone = 'bad';
    line.textContent = state.failedTitle;
    const detail = box.querySelector('.boot-detail');
    detail.textContent = state.failedText;
    detail.hidden = false;
    bar.hidden = true;
  }

  const boot = {
    lang,
    /** Set by www/main.js' first line: the module scripts ran. */
    started: false,
    /** {build, module}: the wasm fetched and compiling (null where it cannot be). */
    core: null,
    /** What is loading now: 'page', 'core', 'starting'. */
    step(what) {
      state.what = what;
      render();
    },
    /** `kind`: a message of www/i18n/boot.js (file, module, noWasm, compile, fetch, start); `why`: the browser's
     *  own words, for {why}; `message`: the whole text already in the page's words (www/main.js). */
    fail(kind, why, message) {
      if (state.failed) return;
      state.failed = true;
      state.failedTitle = text('failed');
      state.failedText = message || text(kind, { why: why || '' });
      root.dataset.boot = 'failed';
      show();
    },
    /** The core is ready: the banner goes, the controls come alive. */
    ready() {
      if (state.failed) return;
      root.dataset.boot = 'ready';
      if (box) box.hidden = true;
      for (const el of document.querySelectorAll('[data-boot-inert]')) el.inert = false;
    },
  };
  globalThis.sheepdogBoot = boot;

  if (document.readyState === 'loading') {
    document.addEventListener('readystatechange', attach, { once: true });
    if (typeof MutationObserver === 'function') {
      const seen = new MutationObserver(() => {
        attach();
        if (box) seen.disconnect();
      });
      seen.observe(document.documentElement, { childList: true, subtree: true });
      document.addEventListener('readystatechange', () => seen.disconnect(), { once: true });
    }
  } else attach();

  if (typeof WebAssembly !== 'object' || typeof WebAssembly.compile !== 'function') {
    boot.fail('noWasm');
    return;
  }
  if (location.protocol === 'file:' && !inline) {
    boot.fail('file');
    return;
  }
  // The page's modules never ran: a blocked or failed module script, or no module scripts at all. (The
  // single-file copy imports them itself, after the load event may have fired, and reports a failure itself.)
  if (!inline)
    window.addEventListener('load', () => {
      if (!boot.started) boot.fail('module');
    });

  // The build (www/wasm-build.js: the same probe, the same ?wasm=nosimd), fetched and compiled now.
  const PROBE = [
    0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11,
  ];
  let simd;
  try {
    simd = WebAssembly.validate(new Uint8Array(PROBE));
  } catch {
    simd = false;
  }
  const build = !simd || new URLSearchParams(location.search).get('wasm') === 'nosimd' ? 'nosimd' : 'simd';
  // The main view's lean module (sheepdog_bg.wasm, about half the bytes), the sweep view's the full one (with the
  // workers' code); the single-file copy holds the full module under the lean one's name (www/wasm-build.js).
  const file =
    !inline && new URLSearchParams(location.search).get('view') === 'sweep'
      ? 'sheepdog_full_bg.wasm'
      : 'sheepdog_bg.wasm';
  const path = `www/${build === 'simd' ? 'pkg' : 'pkg-nosimd'}/${file}`;
  const tagged = (kind) => (e) => {
    throw Object.assign(new Error(String(e && e.message ? e.message : e)), { bootKind: kind });
  };

  /** The response, its body counted into the banner's progress bar as it streams. */
  function counted(r) {
    const encoded = r.headers.get('content-encoding');
    const length = Number(r.headers.get('content-length')) || 0;
    // A compressed response's length is its compressed size; the body comes decompressed (the wasm gzips to
    // about 40 %): the bar's end is then an estimate, and it stops short of it until the last byte.
    state.total = encoded && encoded !== 'identity' ? length * 2.6 : length;
    state.what = 'core';
    render();
    if (!r.body || typeof ReadableStream !== 'function') return r;
    const reader = r.body.getReader();
    const stream = new ReadableStream({
      async pull(controller) {
        const { done, value } = await reader.read();
        if (done) {
          state.total = state.bytes;
          render();
          controller.close();
          return;
        }
        state.bytes += value.byteLength;
        if (state.total && state.bytes > 0.98 * state.total) state.total = state.bytes / 0.98;
        soon();
        controller.enqueue(value);
      },
      cancel(reason) {
        return reader.cancel(reason);
      },
    });
    return new Response(stream, { status: r.status, headers: { 'content-type': r.headers.get('content-type') || '' } });
  }

  const module = fetch(inline ? inline(path) : path)
    .then((r) => {
      if (!r.ok) throw new Error(`HTTP ${r.status}`);
      return r;
    })
    .catch(tagged('fetch'))
    .then((r) => {
      const body = counted(r);
      const streamed =
        typeof WebAssembly.compileStreaming === 'function' &&
        /^application\/wasm\b/.test(r.headers.get('content-type') || '');
      return (
        streamed ? WebAssembly.compileStreaming(body) : body.arrayBuffer().then((b) => WebAssembly.compile(b))
      ).catch(tagged('compile'));
    });
  // A failure is reported by www/main.js (which awaits it); without main.js running, by the load handler.
  module.catch(() => {});
  boot.core = { build, module };
})();
