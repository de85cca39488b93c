// The native CLI for the e2e tests and the measurement scripts: the binary `make test` built (SHEEPDOG_BIN),
// else target/release or target/debug, else a release build.

import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { ROOT } from './browser.mjs';

/** The path of the `sheepdog` binary to compare the page with. */
export function findCli() {
  const candidates = [process.env.SHEEPDOG_BIN, path.join(ROOT, 'target/release/sheepdog'), path.join(ROOT, 'target/debug/sheepdog')];
  for (const c of candidates) if (c && fs.existsSync(c)) return c;
  execFileSync('cargo', ['build', '--release', '--bin', 'sheepdog'], { cwd: ROOT, stdio: 'inherit' });
  return path.join(ROOT, 'target/release/sheepdog');
}

/** The bytes `sheepdog sweep ARGS` writes (to a pipe). */
export function cliSweep(cli, args) {
  return execFileSync(cli, ['sweep', ...args, '--quiet', '--out', '/dev/stdout'], { maxBuffer: 1 << 28 });
}

/** `sweep` flags of a settings object ({n, rho, methods, trials, seed, model, …}: the CLI's names). */
export function sweepArgs(settings) {
  return Object.entries(settings).flatMap(([k, v]) => [`--${k}`, String(v)]);
}
