// `make dist`: the page as a static site and as one self-contained file (node only, no packages).
//
//   node .ci/dist.mjs [OUT]        OUT defaults to dist/ (git-ignored)
//
// Both without comments, indentation or blank lines in the scripts, the style sheet and the page (a third less
// to download gzipped; the sources keep them): a small tokenizer, checked by `node --check`.
//
// * OUT/site/: index.html and www/ as the page loads them (every URL relative: it runs on any static host and
//   from any subfolder), with both wasm builds (www/pkg/, and www/pkg-nosimd/ when it has been built) and the
//   committed paper runs the sweep view opens (www/figures/<model>/runs.csv), nothing else of www/figures.
// * OUT/sheepdog.html: one file that works opened from disk (file://), where a browser refuses module scripts
//   and fetches from other files. Every module of the page (the module graph from www/main.js and
//   www/worker.js, dynamic imports included: the sweep view, both catalogues, the lessons), the style sheet,
//   and the wasm builds (base64) are inlined: the modules as a JSON table of texts, in which every relative
//   import is replaced by a marker; at start-up a small loader makes each one a blob: URL (its imports' markers
//   replaced by their blob: URLs first), and `globalThis.__sheepdogFile(path)` gives the blob: URL of any
//   inlined file (www/wasm-build.js, www/pool.js use it for the wasm and the workers). `new URL(x,
//   import.meta.url)` becomes `globalThis.__sheepdogUrl(x, <this module's path>)`. The page's Content-Security-
//   Policy is kept, with the inline scripts and style by hash and blob: for the modules and workers.
//   Not inlined: the committed paper runs (8 MB; the sweep view's "open the published runs" then says it could
//   not read them; "Open CSV" reads any file).

import fs from 'node:fs';
import path from 'node:path';
import crypto from 'node:crypto';
import os from 'node:os';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const OUT = path.resolve(process.argv[2] || path.join(ROOT, 'dist'));
const BUILDS = ['pkg', 'pkg-nosimd'];
/** What a build folder holds that the page uses. */
const BUILD_FILES = ['sheepdog.js', 'sheepdog_bg.wasm', 'sheepdog_full_bg.wasm'];

const read = (rel) => fs.readFileSync(path.join(ROOT, rel));

const exists = (rel) => fs.existsSync(path.join(ROOT, rel));
const fail = (m) => {
  console.error(`dist: ${m}`);
  process.exit(1);
};

if (!exists('www/pkg/sheepdog_bg.wasm')) fail('www/pkg/ is not built (make wasm)');
const builds = BUILDS.filter((b) => exists(`www/${b}/sheepdog_bg.wasm`));

// ---------------------------------------------------------------- comments out
const REGEX_AFTER_WORD = new Set([
  'return',
  'typeof',
  'instanceof',
  'in',
  'of',
  'new',
  'delete',
  'void',
  'throw',
  'case',
  'do',
  'else',
  'yield',
  'await',
]);
/**
 * `src` (a script or module) without its comments, indentation and blank lines: a small tokenizer that knows
 * strings, template literals (with their ${} expressions), regular expressions (after an operator, a bracket or a
 * keyword that cannot end an expression) and comments. Line breaks stay where they were (so automatic semicolon
 * insertion reads the code as before). Every file it changes is checked by `node --check` below.
 */
function stripJs(src) {
  let out = '';
  let i = 0;
  const n = src.length;
  const stack = []; // for templates: brace depth at which a ${ opened
  let depth = 0;
  let last = ''; // last significant character emitted in code
  let word = ''; // the identifier that ended at `last`, if any
  const isId = (c) => /[\w$\u0080-\uffff]/.test(c);
  const regexAllowed = () =>
    last === '' || '(,=:[!&|?{};+-*%<>~^'.includes(last) || (isId(last) && REGEX_AFTER_WORD.has(word));
  const newline = () => {
    out = out.replace(/[ \t]+$/, '');
    if (out !== '' && !out.endsWith('\n')) out += '\n';
    while (i < n && /[ \t\r\n]/.test(src[i])) i++;
  };
  const template = () => {
    // at the char after ` or after the } closing ${...}
    while (i < n) {
      const c = src[i];
      if (c === '\\') {
        out += c + src[i + 1];
        i += 2;
        continue;
      }
      if (c === '`') {
        out += c;
        i++;
        last = '`';
        word = '';
        return;
      }
      if (c === '$' && src[i + 1] === '{') {
        out += '${';
        i += 2;
        stack.push(depth);
        depth++;
        last = '{';
        word = '';
        return;
      }
      out += c;
      i++;
    }
  };
  while (i < n) {
    const c = src[i];
    if (c === '/' && src[i + 1] === '/') {
      while (i < n && src[i] !== '\n') i++;
      continue;
    }
    if (c === '/' && src[i + 1] === '*') {
      const end = src.indexOf('*/', i + 2);
      if (end < 0) throw new Error('unterminated comment');
      const body = src.slice(i, end + 2);
      i = end + 2;
      if (body.includes('\n')) {
        newline();
      } else if (!/\s$/.test(out)) out += ' ';
      continue;
    }
    if (c === '\n' || c === '\r') {
      newline();
      continue;
    }
    if (c === ' ' || c === '\t') {
      if (!out.endsWith(' ') && !out.endsWith('\n') && out !== '') out += ' ';
      i++;
      continue;
    }
    if (c === "'" || c === '"') {
      let j = i + 1;
      while (j < n && src[j] !== c) {
        if (src[j] === '\\') j++;
        if (src[j] === '\n') throw new Error(`newline in a string at ${j}`);
        j++;
      }
      out += src.slice(i, j + 1);
      i = j + 1;
      last = c;
      word = '';
      continue;
    }
    if (c === '`') {
      out += c;
      i++;
      template();
      continue;
    }
    if (c === '/' && regexAllowed()) {
      let j = i + 1,
        cls = false;
      while (j < n) {
        const d = src[j];
        if (d === '\\') {
          j += 2;
          continue;
        }
        if (d === '\n') throw new Error(`newline in a regex at ${i}: ${src.slice(i, i + 40)}`);
        if (cls) {
          if (d === ']') cls = false;
        } else if (d === '[') cls = true;
        else if (d === '/') break;
        j++;
      }
      j++;
      while (j < n && /[a-z]/i.test(src[j])) j++;
      out += src.slice(i, j);
      i = j;
      last = '/';
      word = 'regex';
      continue;
    }
    if (c === '{') {
      depth++;
    }
    if (c === '}') {
      if (stack.length && stack[stack.length - 1] === depth - 1) {
        depth--;
        stack.pop();
        out += c;
        i++;
        template();
        continue;
      }
      depth--;
    }
    if (isId(c)) {
      let j = i;
      while (j < n && isId(src[j])) j++;
      word = src.slice(i, j);
      out += word;
      i = j;
      last = word[word.length - 1];
      continue;
    }
    out += c;
    i++;
    last = c;
    word = '';
  }
  return out.replace(/[ \t]+$/, '').trimEnd() + '\n';
}

/** A style sheet without its comments. */
const stripCss = (css) =>
  css
    .replace(/\/\*[\s\S]*?\*\//g, '')
    .replace(/[ \t]+$/gm, '')
    .replace(/\n{2,}/g, '\n');
/** The page without its HTML comments. */
const stripHtml = (html) => html.replace(/<!--[\s\S]*?-->\s*/g, '');

/** Checks that the stripped module still parses (node --check, as an ES module). */
const checkDir = fs.mkdtempSync(path.join(os.tmpdir(), 'sheepdog-dist-'));
function checked(rel, text) {
  const f = path.join(checkDir, `${rel.replace(/\//g, '_')}.mjs`);
  fs.writeFileSync(f, text);
  try {
    execFileSync(process.execPath, ['--check', f], { stdio: 'pipe' });
  } catch (e) {
    fail(`${rel} does not parse once its comments are stripped: ${String(e.stderr).split('\n').slice(0, 5).join(' ')}`);
  }
  return text;
}
/** A page file as dist writes it: scripts, the style sheet and the page without comments. */
function minified(rel) {
  const text = read(rel).toString('utf8');
  if (rel.endsWith('.js')) return checked(rel, stripJs(text));
  if (rel.endsWith('.css')) return stripCss(text);
  if (rel.endsWith('.html')) return stripHtml(text);
  return null;
}

// ---------------------------------------------------------------- the site
function copy(rel, to = path.join(OUT, 'site', rel)) {
  fs.mkdirSync(path.dirname(to), { recursive: true });
  const text = minified(rel);
  if (text === null) fs.copyFileSync(path.join(ROOT, rel), to);
  else fs.writeFileSync(to, text);
}
function walk(rel, out = []) {
  for (const e of fs.readdirSync(path.join(ROOT, rel), { withFileTypes: true })) {
    const p = `${rel}/${e.name}`;
    if (e.isDirectory()) walk(p, out);
    else out.push(p);
  }
  return out;
}
fs.rmSync(path.join(OUT, 'site'), { recursive: true, force: true });
fs.rmSync(path.join(OUT, 'sheepdog.html'), { force: true });
copy('index.html');
const pageFiles = walk('www').filter((p) => !/^www\/(?:pkg[^/]*|figures)\//.test(p));
for (const p of pageFiles) copy(p);
for (const b of builds) for (const f of BUILD_FILES) copy(`www/${b}/${f}`);
const runs = fs
  .readdirSync(path.join(ROOT, 'www/figures'), { withFileTypes: true })
  .filter((e) => e.isDirectory() && exists(`www/figures/${e.name}/runs.csv`))
  .map((e) => `www/figures/${e.name}/runs.csv`);
for (const r of runs) copy(r);

// ---------------------------------------------------------------- the single file
/** A module's relative imports: static, side-effect, re-export and dynamic (string literals only). */
const IMPORT = /(\bfrom\s*|\bimport\s*\(\s*|\bimport\s+)(['"])(\.{1,2}\/[^'"]+)\2/g;
const META_URL = /new URL\(([^;]*?),\s*import\.meta\.url\)/g;
const marker = (p) => `__SHEEPDOG_FILE__(${p})`;
const resolve = (from, spec) => path.posix.normalize(path.posix.join(path.posix.dirname(from), spec));

const modules = {}; // path → {text, deps}
function addModule(p) {
  if (modules[p]) return;
  if (!exists(p)) fail(`${p} is imported but does not exist`);
  const src = minified(p);
  const deps = [],
    staticDeps = [];
  modules[p] = { deps, staticDeps };
  let text = src.replace(IMPORT, (whole, head, q, spec) => {
    const dep = resolve(p, spec);
    deps.push(dep);
    if (!head.includes('(')) staticDeps.push(dep);
    return `${head}${q}${marker(dep)}${q}`;
  });
  text = text.replace(META_URL, (whole, expr) => `globalThis.__sheepdogUrl(${expr}, ${JSON.stringify(p)})`);
  modules[p].text = text;
  for (const d of deps) addModule(d);
}
addModule('www/main.js');
addModule('www/worker.js');
for (const b of builds) addModule(`www/${b}/sheepdog.js`);

// The loader makes the blob: URLs depth first: an import cycle would never end.
{
  const state = {};
  const visit = (p, trail) => {
    if (state[p] === 'done') return;
    if (state[p] === 'open') fail(`import cycle: ${[...trail, p].join(' -> ')}`);
    state[p] = 'open';
    for (const d of modules[p].deps) visit(d, [...trail, p]);
    state[p] = 'done';
  };
  for (const p of Object.keys(modules)) visit(p, []);
}

// The site's page names the modules of its first view (main.js and its static imports): the browser fetches them
// at once instead of one level of imports per round trip. Not as <link rel="modulepreload"> in the page, whose
// responses, arriving while the page is parsed, held its first paint back (the loading banner 675 rather than 461
// ms after the start, median of 3, 2026-12-22): www/boot.js adds the links once the banner has been painted; the
// wasm, fetched from the start, keeps the link busy meanwhile.
{
  const seen = new Set();
  const visit = (p) => {
    if (seen.has(p)) return;
    seen.add(p);
    for (const d of modules[p].staticDeps) visit(d);
  };
  visit('www/main.js');
  const links = `<meta name="sheepdog-modules" content="${[...seen].join(' ')}">`;
  const page = path.join(OUT, 'site', 'index.html');
  const html = fs.readFileSync(page, 'utf8');
  const at = '<script type="module" src="www/main.js"></script>';
  if (!html.includes(at)) fail('index.html: no module script www/main.js');
  fs.writeFileSync(page, html.replace(at, `${links}\n  ${at}`));
}

const files = {};
for (const [p, m] of Object.entries(modules)) files[p] = { type: 'text/javascript', text: m.text };
for (const b of builds)
  files[`www/${b}/sheepdog_bg.wasm`] = {
    type: 'application/wasm',
    // The full module (the sweep view's and the workers'), under the main view's name: the single file holds
    // one module per build (www/wasm-build.js).
    base64: read(`www/${b}/sheepdog_full_bg.wasm`).toString('base64'),
  };

// The workers: from file:// a browser starts no module worker from a blob: URL, and a worker there loads no other
// script (import, import(), importScripts all fail), so each build's worker is one classic script: the glue module
// with its `export`s dropped (its declarations become the worker's globals), then what www/worker.js does.
const WORKER_START = `
self.onmessage = (e) => {
  self.onmessage = null;
  const first = e.data || {};
  __wbg_init({ module_or_path: first.module }).then(() => worker_main());
};`;
for (const b of builds) {
  const glue = modules[`www/${b}/sheepdog.js`].text;
  if (modules[`www/${b}/sheepdog.js`].deps.length)
    fail(`www/${b}/sheepdog.js imports other modules: it cannot be a classic worker`);
  const classic = glue
    .replace(/^export (?=(?:const|let|class|function|async function) )/gm, '')
    .replace(/^export \{[^}]*\};?$/gm, '');
  if (/^\s*(?:export|import)\b/m.test(classic))
    fail(`www/${b}/sheepdog.js: an export or import is left in its classic copy`);
  files[`www/${b}/worker.classic.js`] = { type: 'text/javascript', text: classic + WORKER_START };
}

/** Runs first: the table of inlined files as blob: URLs. */
const LOADER = `(function () {
  'use strict';
  // dist/sheepdog.html's loader (.ci/dist.mjs): every inlined file by its path in the site, as a blob: URL.
  const table = JSON.parse(document.getElementById('sheepdog-files').textContent);
  const urls = {};
  const make = (p) => {
    if (urls[p]) return urls[p];
    const f = table[p];
    if (!f) return null;
    let body;
    if (f.base64 !== undefined) {
      const s = atob(f.base64), bytes = new Uint8Array(s.length);
      for (let i = 0; i < s.length; i++) bytes[i] = s.charCodeAt(i);
      body = bytes;
    } else {
      body = f.text.replace(/__SHEEPDOG_FILE__\\(([^)]+)\\)/g, (whole, dep) => make(dep) || dep);
    }
    urls[p] = URL.createObjectURL(new Blob([body], { type: f.type }));
    return urls[p];
  };
  /** The blob: URL of the inlined file at \`p\` (a path in the site: www/main.js); a file not inlined keeps its
   *  relative path (it loads where the file sits next to a copy of www/ on a server). */
  globalThis.__sheepdogFile = (p) => make(p) || p;
  /** The single file's workers: a classic script per build, holding its glue (see .ci/dist.mjs). */
  globalThis.__sheepdogClassicWorker = (build) => {
    const dir = build === 'simd' ? 'pkg' : 'pkg-nosimd';
    return { url: make('www/' + dir + '/worker.classic.js'), type: 'classic', glue: null };
  };
  /** new URL(rel, import.meta.url) of the module at \`from\`. */
  globalThis.__sheepdogUrl = (rel, from) => {
    const p = new URL(String(rel), 'https://site.invalid/' + from).pathname.slice(1);
    return new URL(globalThis.__sheepdogFile(p), location.href);
  };
}());`;
const START = `document.addEventListener('DOMContentLoaded', () => {
  import(globalThis.__sheepdogFile('www/main.js')).catch((e) => {
    console.error(e);
    if (globalThis.sheepdogBoot) globalThis.sheepdogBoot.fail('module', String(e));
  });
});`;

const hash = (s) => `'sha256-${crypto.createHash('sha256').update(s, 'utf8').digest('base64')}'`;
const noClose = (name, s) => {
  if (/<\/script|<!--/i.test(s)) fail(`${name} holds "</script" or "<!--": it cannot be inlined as it is`);
  return s;
};
const classic = ['www/i18n/boot.js', 'www/boot.js'].map((p) => noClose(p, minified(p)));
const scripts = [LOADER, ...classic, START];
const css = minified('www/style.css');
if (/<\/style/i.test(css)) fail('www/style.css holds "</style"');
const csp = [
  "default-src 'self'",
  `script-src ${scripts.map(hash).join(' ')} blob: 'wasm-unsafe-eval'`,
  'worker-src blob:',
  "connect-src 'self' blob:",
  `style-src ${hash(css)}`,
  "img-src 'self' data: blob:",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');

let html = minified('index.html');
const replaceOnce = (re, by, what) => {
  if (!re.test(html)) fail(`index.html: no ${what}`);
  html = html.replace(re, () => by);
};
replaceOnce(
  /<meta http-equiv="Content-Security-Policy" content="[^"]*">/,
  `<meta http-equiv="Content-Security-Policy" content="${csp}">`,
  'Content-Security-Policy',
);
replaceOnce(/<link rel="stylesheet" href="www\/style\.css">/, `<style>${css}</style>`, 'style sheet link');
const table = JSON.stringify(files).replace(/</g, '\\u003c');
replaceOnce(
  /\s*<script src="www\/i18n\/boot\.js"><\/script>\s*<script src="www\/boot\.js"><\/script>\s*<script type="module" src="www\/main\.js"><\/script>/,
  `\n  <script type="application/json" id="sheepdog-files">${table}</script>\n${scripts.map((s) => `  <script>${s}</script>`).join('\n')}`,
  'start-up scripts',
);
if (/\b(?:src|href)="www\//.test(html)) fail('index.html still names a file under www/ (not inlined)');
fs.mkdirSync(OUT, { recursive: true });
fs.writeFileSync(path.join(OUT, 'sheepdog.html'), html);

// The site's page paints its loading state from its own bytes: the start-up scripts and the style sheet inline (by
// hash in its Content-Security-Policy), so the first paint waits for no other request (one round trip, where the
// linked files took three on a slow link). The files stay in www/ for the single file's table and any other page.
{
  const page = path.join(OUT, 'site', 'index.html');
  let site = fs.readFileSync(page, 'utf8');
  const once = (re, by, what) => {
    if (!re.test(site)) fail(`dist/site/index.html: no ${what}`);
    site = site.replace(re, () => by);
  };
  once(
    /<meta http-equiv="Content-Security-Policy" content="([^"]*)">/,
    `<meta http-equiv="Content-Security-Policy" content="${site
      .match(/<meta http-equiv="Content-Security-Policy" content="([^"]*)">/)[1]
      .replace("script-src 'self'", `script-src 'self' ${classic.map(hash).join(' ')}`)
      .replace("default-src 'self';", `default-src 'self'; style-src 'self' ${hash(css)};`)}">`,
    'Content-Security-Policy',
  );
  if (!site.includes(hash(css))) fail("dist/site/index.html: its Content-Security-Policy has no script-src 'self'");
  once(/<link rel="stylesheet" href="www\/style\.css">/, `<style>${css}</style>`, 'style sheet link');
  once(
    /<script src="www\/i18n\/boot\.js"><\/script>\s*<script src="www\/boot\.js"><\/script>/,
    classic.map((c) => `<script>${c}</script>`).join('\n  '),
    'start-up scripts',
  );
  fs.writeFileSync(page, site);
}
fs.rmSync(checkDir, { recursive: true, force: true });

const kb = (n) => `${Math.round(n / 1000)} kB`;
console.log(
  `dist: ${path.relative(ROOT, path.join(OUT, 'site'))}/ (${pageFiles.length + 1} page files, builds: ${builds.join(', ')}, ${runs.length} runs CSVs)`,
);
console.log(
  `dist: ${path.relative(ROOT, path.join(OUT, 'sheepdog.html'))} (${kb(Buffer.byteLength(html))}: ${Object.keys(modules).length} modules, builds: ${builds.join(', ')})`,
);
