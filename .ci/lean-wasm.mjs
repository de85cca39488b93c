// `make wasm`: installs the main view's lean module (the crate built without its `sweep-view` feature) beside a
// build's full module, after checking that the full build's glue can drive it (node only, no packages).
//
//   node .ci/lean-wasm.mjs LEAN.wasm DIR        LEAN.wasm beside its own glue (sheepdog.js); DIR: www/pkg or
//                                              www/pkg-nosimd, holding the full build's glue and sheepdog_full_bg.wasm
//
// The page imports one glue module (DIR/sheepdog.js) and instantiates either module with it: DIR/sheepdog_bg.wasm,
// the lean one, in the main view, and DIR/sheepdog_full_bg.wasm in the sweep view and the workers. That holds if
// every import of the lean module is one the glue provides (the full module's imports) and every export is the
// full module's, of the same kind: the glue reads an export only when the function using it is called, and the
// page calls none of the missing ones (the sweep view's and the workers'). An import is matched by what it does,
// not by its name: wasm-bindgen numbers some of them in each build (`__wbindgen_generic_0000000000000003`, its cast
// intrinsics), so the same number is another cast in the other build. Each import of the lean module is the import
// of the full glue whose function has the same text as the lean glue's (comments included: a cast's names its
// types), and is renamed to it in the module; none found is an error. Then every export must be the full module's,
// of the same kind, the lean module is instantiated through the full glue in Node and asked its version, choices,
// defaults and limits, and it is written to DIR/sheepdog_bg.wasm.

import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { pathToFileURL } from 'node:url';

const [leanPath, dir] = process.argv.slice(2);
const fail = (m) => {
  console.error(`lean-wasm: ${m}`);
  process.exit(1);
};
if (!leanPath || !dir) fail('usage: node .ci/lean-wasm.mjs LEAN.wasm DIR');
const fullPath = path.join(dir, 'sheepdog_full_bg.wasm');
const gluePath = path.join(dir, 'sheepdog.js');
for (const f of [leanPath, fullPath, gluePath]) if (!fs.existsSync(f)) fail(`${f} not found`);

/** The glue's imports, {module: {name: function}}, as it passes them to WebAssembly.Instance (initSync). */
async function importsOf(glueFile, bytes) {
  const Instance = WebAssembly.Instance;
  let seen = null;
  WebAssembly.Instance = function (module, imports) {
    seen = imports;
    return new Instance(module, imports);
  };
  try {
    const glue = await import(`${pathToFileURL(path.resolve(glueFile)).href}?${Math.random()}`);
    glue.initSync({ module: bytes });
  } finally {
    WebAssembly.Instance = Instance;
  }
  return seen;
}

// ---------------------------------------------------------------- the import section, renamed
const leb = (n) => {
  const out = [];
  do {
    let b = n & 0x7f;
    n >>>= 7;
    if (n) b |= 0x80;
    out.push(b);
  } while (n);
  return out;
};
function readLeb(b, p) {
  let r = 0,
    s = 0,
    c;
  do {
    c = b[p++];
    r |= (c & 0x7f) << s;
    s += 7;
  } while (c & 0x80);
  return [r >>> 0, p];
}
/** `bytes` with each import's field name `rename(module, name)`. */
function renameImports(bytes, rename) {
  const parts = [bytes.subarray(0, 8)];
  let p = 8;
  while (p < bytes.length) {
    const id = bytes[p];
    const [len, body] = readLeb(bytes, p + 1);
    const end = body + len;
    if (id !== 2) {
      parts.push(bytes.subarray(p, end));
      p = end;
      continue;
    }
    let [count, q] = readLeb(bytes, body);
    const out = [...leb(count)];
    const name = () => {
      const [n, at] = readLeb(bytes, q);
      q = at + n;
      return Buffer.from(bytes.subarray(at, at + n)).toString('utf8');
    };
    for (let i = 0; i < count; i++) {
      const module = name();
      const field = name();
      const descStart = q;
      const kind = bytes[q++];
      if (kind === 0) [, q] = readLeb(bytes, q);
      else if (kind === 1) {
        q++; // reftype
        const flags = bytes[q++];
        [, q] = readLeb(bytes, q);
        if (flags & 1) [, q] = readLeb(bytes, q);
      } else if (kind === 2) {
        const flags = bytes[q++];
        [, q] = readLeb(bytes, q);
        if (flags & 1) [, q] = readLeb(bytes, q);
      } else if (kind === 3) q += 2;
      else fail(`import ${module}.${field}: unknown kind ${kind}`);
      for (const s of [module, rename(module, field)]) {
        const b = Buffer.from(s, 'utf8');
        out.push(...leb(b.length), ...b);
      }
      out.push(...bytes.subarray(descStart, q));
    }
    if (q !== end) fail('the import section did not parse to its end');
    parts.push(Uint8Array.from([2, ...leb(out.length), ...out]));
    p = end;
  }
  return Buffer.concat(parts);
}

const full = fs.readFileSync(fullPath);
const leanGlue = path.join(path.dirname(leanPath), 'sheepdog.js');
if (!fs.existsSync(leanGlue)) fail(`${leanGlue} not found`);
const leanImports = await importsOf(leanGlue, fs.readFileSync(leanPath));
const fullImports = await importsOf(gluePath, full);
let renamed = 0;
const lean = renameImports(fs.readFileSync(leanPath), (module, name) => {
  const text = String(leanImports[module]?.[name]);
  const mine = fullImports[module] || {};
  if (name in mine && String(mine[name]) === text) return name;
  const same = Object.keys(mine).filter((k) => String(mine[k]) === text);
  if (same.length === 0) fail(`import ${module}.${name} (${text.slice(0, 80)}…) has no match in ${gluePath}`);
  renamed++;
  return same[0];
});

const key = (e) => `${e.name} (${e.kind})`;
const fullExports = new Set(WebAssembly.Module.exports(new WebAssembly.Module(full)).map(key));
const extraExports = WebAssembly.Module.exports(new WebAssembly.Module(lean))
  .map(key)
  .filter((k) => !fullExports.has(k));
if (extraExports.length) fail(`exports the full module does not have: ${extraExports.join(', ')}`);

const glue = await import(`${pathToFileURL(path.resolve(gluePath)).href}?check`);
let version;
try {
  glue.initSync({ module: lean });
  version = glue.version();
  // Calls whose values cross through the cast imports (strings, objects, maps): with a cast imported under another
  // build's number, choices() failed ("Map key is not a string").
  glue.choices();
  glue.default_params();
  glue.limits();
} catch (e) {
  fail(`does not instantiate through ${gluePath}: ${String(e).split('\n')[0]}`);
}

const out = path.join(dir, 'sheepdog_bg.wasm');
fs.writeFileSync(out, lean);
const gz = (b) => zlib.gzipSync(b, { level: 9 }).length;
console.log(
  `lean-wasm: ${out}, the main view's module (core ${version}): ${lean.length} bytes (${gz(lean)} gzipped; ${renamed} imports renamed to the full glue's); ` +
    `${fullPath}: ${full.length} bytes (${gz(full)} gzipped)`,
);
