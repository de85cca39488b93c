// Which wasm build this browser runs: www/pkg/ (WebAssembly SIMD, simd128) or www/pkg-nosimd/ (the same crate
// built without it, for browsers without SIMD: Safari before 16.4, iPads that stop at iPadOS 15). Both builds
// give bit-identical runs; only the speed differs.
//
// The choice is feature detection, never the user agent: WebAssembly.validate() of a tiny module that uses one
// SIMD instruction (the probe of wasm-feature-detect: a function returning i8x16.popcnt(i8x16.splat(0))).
// The page (www/main.js) and its workers (www/worker.js) ask the same question and load the same build.
//
// The single-file copy (dist/sheepdog.html, .ci/dist.mjs) holds its files inline: there
// `globalThis.__sheepdogFile(path)` turns a path of the site into the inlined file's blob: URL, and its workers are
// classic scripts (workerScript).

/** The SIMD probe: (module (func (result v128) i32.const 0 i8x16.splat i8x16.popcnt)). */
const SIMD_PROBE = new Uint8Array([
  0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11,
]);

/** The two builds' folders, relative to www/. */
export const BUILDS = { simd: 'pkg', nosimd: 'pkg-nosimd' };

/** Whether this browser has WebAssembly SIMD (false without WebAssembly at all). */
export function hasSimd() {
  try {
    return typeof WebAssembly === 'object' && WebAssembly.validate(SIMD_PROBE);
  } catch {
    return false;
  }
}

/** The build this browser runs: 'simd' or 'nosimd'. `?wasm=nosimd` in the page's address forces the build
 *  without SIMD (for tests on a browser that has SIMD). */
export function wasmBuild() {
  const q = typeof location === 'object' ? new URLSearchParams(location.search).get('wasm') : null;
  return q === 'nosimd' || !hasSimd() ? 'nosimd' : 'simd';
}

/** The URL of a file of the site given relative to www/ (`pkg/sheepdog.js`): next to this module, or the
 *  inlined copy's blob: URL in the single-file page. */
export function siteUrl(rel) {
  const inline = globalThis.__sheepdogFile;
  if (typeof inline === 'function') return inline(`www/${rel}`);
  return new URL(rel, import.meta.url).href;
}

/**
 * The chosen build's glue module (import() it; the same for both builds) and its two wasm files: {build, js, wasm,
 * full}. `wasm` is the main view's module: on a server the lean one (`make wasm`: the crate without its `sweep-view`
 * feature, so without the sweep view's and the workers' code; about half the bytes); `full` is the whole crate,
 * which the sweep view and every worker load. The single-file copy holds only the full module, under `wasm`'s name:
 * there both are the same file. The one glue drives both modules (.ci/lean-wasm.mjs checks it).
 */
export async function wasmBuildUrl(build = wasmBuild()) {
  const dir = BUILDS[build];
  const wasm = siteUrl(`${dir}/sheepdog_bg.wasm`);
  // One glue module for both builds: `make wasm` checks that the two builds' sheepdog.js are the same file, and the
  // page's modules import the glue's enums and functions (term_table, Terms, check_agent) statically from
  // ./pkg/sheepdog.js, so that is the instance main.js must initialise, with either build's wasm.
  const full = typeof globalThis.__sheepdogFile === 'function' ? wasm : siteUrl(`${dir}/sheepdog_full_bg.wasm`);
  return { build, js: siteUrl(`${BUILDS.simd}/sheepdog.js`), wasm, full };
}

/**
 * How a worker of the page starts, for the page's build `build` (wasmBuildUrl's): {url, type, glue} for
 * `new Worker(url, {type})` and its first message (www/pool.js). On a server: the module worker www/worker.js, told
 * the build's glue module. In the single-file copy opened from disk, where a browser starts no module worker and
 * lets a worker load no other script, `globalThis.__sheepdogClassicWorker(build)` gives a classic worker that
 * holds the build's glue itself (.ci/dist.mjs).
 */
export function workerScript(build) {
  const classic = globalThis.__sheepdogClassicWorker;
  if (typeof classic === 'function' && build) return classic(build.build);
  return { url: siteUrl('worker.js'), type: 'module', glue: build ? build.js : null };
}
