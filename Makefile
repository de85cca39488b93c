# sheepdog: build, demo and test entry points.
#
#   make demo   install what is missing, build the wasm page, serve it on http://127.0.0.1:$(PORT)
#   make test   install what is missing, then fmt, JS lint + unit tests, clippy (native + wasm), cargo test,
#               browser tests (tests/web/ in Chromium, Firefox ESR, WebKitGTK, and without SIMD),
#               wasm build, page e2e (tests/e2e in Chromium), the smoke test in Firefox and WebKit
#               (tests/e2e/webdriver), the sweep on a one-node Slurm cluster (tests/cluster)
#   make check  the fast loop: fmt, clippy (native + wasm), cargo test, JS lint, JS unit tests, catalogues
#
# Both are idempotent: tools already installed at the right version are skipped in
# seconds (see .ci/tools). Other targets: tools, wasm, bench, bench-browser, clean, help.

SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c
.DEFAULT_GOAL := help
MAKEFLAGS += --no-builtin-rules --no-print-directory
export PATH := $(or $(CARGO_HOME),$(HOME)/.cargo)/bin:$(PATH)

PORT              ?= 8000
CARGO             ?= cargo
WASM_TARGET       := wasm32-unknown-unknown
WASM_PACK_VERSION ?= 0.15.1
WASM_OUT          := www/pkg
# The build without WebAssembly SIMD (Safari < 16.4, iPads left on iPadOS 15), same file names as $(WASM_OUT).
# An explicit RUSTFLAGS replaces .cargo/config.toml's wasm32 flags (+simd128 and the SLP vectoriser's threshold,
# which has nothing to pack into without SIMD); -simd128 says so even if a toolchain enabled it by default. Its own
# target dir: with the flags changed, sharing target/ would rebuild everything on every switch between the builds.
WASM_NOSIMD_OUT   := www/pkg-nosimd
NOSIMD_RUSTFLAGS  := -C target-feature=-simd128
NOSIMD_TARGET_DIR  = $(TARGET_DIR)/nosimd
# Each build's two modules: sheepdog_full_bg.wasm (the whole crate: the sweep view and the workers load it) and
# sheepdog_bg.wasm, the main view's lean module (the crate without its `sweep-view` feature: about half the bytes, so
# the first view loads sooner; docs/performance.md). One glue (sheepdog.js, the full build's) serves both:
# .ci/lean-wasm.mjs checks that the lean module's imports and exports are the full one's and that it instantiates
# through that glue. Their own target dirs, as above.
LEAN_TARGET_DIR    = $(TARGET_DIR)/lean
E2E_DIR           := tests/e2e
# ESLint + Prettier (pinned in tests/lint/package.json) over the page's JS and the tests' scripts.
LINT_DIR          := tests/lint
JS_FILES          := 'www/**/*.js' 'tests/**/*.mjs' '.ci/*.mjs'
ESLINT            := $(LINT_DIR)/node_modules/.bin/eslint --config $(LINT_DIR)/eslint.config.mjs --no-error-on-unmatched-pattern
PRETTIER          := $(LINT_DIR)/node_modules/.bin/prettier --config $(LINT_DIR)/prettier.config.mjs \
                     --ignore-path .gitignore --ignore-path $(LINT_DIR)/.prettierignore --no-error-on-unmatched-pattern
TARGET_DIR        := $(abspath $(or $(CARGO_TARGET_DIR),target))
ARTIFACTS         := $(TARGET_DIR)/e2e
CHROMIUM          := /usr/bin/chromium
CHROMEDRIVER      := /usr/bin/chromedriver
FIREFOX           := /usr/bin/firefox-esr
GECKODRIVER       := $(or $(CARGO_HOME),$(HOME)/.cargo)/bin/geckodriver
WEBKITDRIVER      := /usr/bin/WebKitWebDriver
# wasm-opt from the npm package binaryen (installed by tests/e2e's package.json).
# Never Debian's binaryen: it produces broken wasm. Set WASM_OPT= to skip.
WASM_OPT          ?= $(E2E_DIR)/node_modules/.bin/wasm-opt
WASM_OPT_FLAGS    ?= -O
# Profile for the native test suite. Empty = the dev/test profile: on 2 cores a cold
# `cargo test` builds in ~1 min of CPU vs ~4.5 min for --release (codegen-units=1 + LTO),
# and re-linking each integration test with LTO after an edit costs minutes.
# Pass CARGO_TEST_FLAGS=--release to test the optimised build.
CARGO_TEST_FLAGS  ?=
CLI_PROFILE_DIR   := $(if $(findstring --release,$(CARGO_TEST_FLAGS)),release,debug)
# Extra flags for the browser tests, e.g. WASM_TEST_FLAGS=--release
WASM_TEST_FLAGS   ?=
# The no-SIMD browser test checks the optimised build, as shipped in $(WASM_NOSIMD_OUT).
WASM_NOSIMD_TEST_FLAGS ?= --release
# The browser tests, tests/web/main.rs (cargo's test target "web"): always `--test web`.
WEB_TEST          := $(firstword $(wildcard tests/web.rs tests/web/main.rs))
# On CI the committed Cargo.lock must already be up to date.
CARGO_LOCKED      ?= $(if $(CI),--locked,)

export WASM_PACK_VERSION WASM_TARGET E2E_DIR

.PHONY: help tools tools-rust tools-wasm-pack tools-wasm-bindgen tools-chromium tools-firefox tools-webkit tools-fonts \
        tools-node tools-slurm tools-lint wasm wasm-bench wasm-bench-run demo serve dist test check fmt-check clippy check-features doc-check \
        test-native clippy-wasm lint-js fmt-js test-unit test-web test-web-firefox test-web-webkit test-web-nosimd \
        test-i18n test-docs test-e2e test-smoke-firefox test-smoke-webkit test-smoke-dist-firefox test-cluster bench bench-browser \
        bench-browser-rounds bench-load clean

help:
	@echo 'make demo    build the WebAssembly page and serve it on http://127.0.0.1:$(PORT)/ (PORT=...)'
	@echo 'make test    fmt, JS lint + unit tests, clippy, rustdoc, cargo test, browser tests, wasm build, page e2e, Slurm job array'
	@echo 'make check   the fast loop, no browser: fmt, clippy (native + wasm), rustdoc, cargo test, lint-js, test-unit, test-i18n'
	@echo 'make lint-js ESLint + prettier --check over www/**/*.js, tests/**/*.mjs, .ci/*.mjs (make fmt-js: prettier --write)'
	@echo 'make test-unit   unit tests of the page'"'"'s pure modules (node --test tests/unit/*.test.mjs)'
	@echo 'make test-cluster  the sweep as a Slurm job array on a one-node cluster started here (root; installs slurm-wlm, munge)'
	@echo 'make tools   install what is missing (rust wasm target, wasm-pack, wasm-bindgen-cli, chromium, firefox-esr + geckodriver, webkit2gtk-driver + xvfb, a Japanese font, node deps, slurm)'
	@echo 'make wasm    wasm-pack build into $(WASM_OUT) and, without SIMD, $(WASM_NOSIMD_OUT), + wasm-opt (each: the main view'"'"'s lean module and the full one)'
	@echo 'make wasm-bench  the same with the bench feature (StepBench) into www/pkg-bench, for bench-browser'
	@echo 'make wasm-bench-run  the main view'"'"'s lean module with the bench feature into www/pkg-bench-run'
	@echo 'make test-web-firefox / test-web-webkit / test-web-nosimd   tests/web/ in Firefox ESR / WebKitGTK / Chromium without SIMD'
	@echo 'make test-smoke-firefox / test-smoke-webkit   the page smoke test (tests/e2e/webdriver) in Firefox ESR / WebKitGTK (also without SIMD)'
	@echo 'make bench   cargo bench'
	@echo 'make bench-browser   one step natively (criterion) and in headless Chromium (wasm), side by side'
	@echo 'make bench-browser-rounds   the same in turns, size by size, ROUNDS=5 rounds: the median ratio'
	@echo 'make dist    dist/site/ (the static site, for any host or subfolder) and dist/sheepdog.html (one file, opens from disk)'
	@echo 'make bench-load   the load of the page at 1.6 Mbit/s, 150 ms RTT, gzip, cache off: indicator, ready, kB (ROOT=dir to measure another copy)'
	@echo 'make clean   remove build outputs'

# ---------------------------------------------------------------- tools
tools: tools-rust tools-wasm-pack tools-wasm-bindgen tools-chromium tools-firefox tools-webkit tools-fonts tools-node \
       tools-slurm

tools-rust:
	@.ci/tools rust
tools-wasm-pack:
	@.ci/tools wasm-pack
tools-wasm-bindgen:
	@.ci/tools wasm-bindgen
tools-chromium:
	@.ci/tools chromium
tools-firefox:
	@.ci/tools firefox
tools-webkit:
	@.ci/tools webkit
tools-fonts:
	@.ci/tools fonts
tools-node:
	@.ci/tools node
tools-slurm:
	@.ci/tools slurm

# ---------------------------------------------------------------- wasm + demo
# wasm-opt is off in Cargo.toml ([package.metadata.wasm-pack.profile.release]) and
# --no-opt is passed, so wasm-pack never tries to download binaryen; --mode no-install
# makes it use the wasm-bindgen on PATH (checked by tools-wasm-bindgen) and never fetch one.
# The build without SIMD is the same crate with other RUSTFLAGS; its glue JS must be the SIMD build's, byte for
# byte (the page imports one glue and instantiates whichever module www/wasm-build.js picks).
WASM_PACK_BUILD = wasm-pack --log-level warn build --mode no-install --release --target web \
	  --no-pack --no-typescript --no-opt $(CARGO_LOCKED)
wasm: tools-rust tools-wasm-pack tools-wasm-bindgen tools-node
	$(WASM_PACK_BUILD) --out-dir $(WASM_OUT)
	@.ci/wasm-opt "$(WASM_OPT)" $(WASM_OPT_FLAGS) -- $(WASM_OUT)/sheepdog_bg.wasm
	@mv $(WASM_OUT)/sheepdog_bg.wasm $(WASM_OUT)/sheepdog_full_bg.wasm
	CARGO_TARGET_DIR=$(NOSIMD_TARGET_DIR) RUSTFLAGS='$(NOSIMD_RUSTFLAGS)' $(WASM_PACK_BUILD) --out-dir $(WASM_NOSIMD_OUT)
	@WASM_SIMD=0 .ci/wasm-opt "$(WASM_OPT)" $(WASM_OPT_FLAGS) -- $(WASM_NOSIMD_OUT)/sheepdog_bg.wasm
	@mv $(WASM_NOSIMD_OUT)/sheepdog_bg.wasm $(WASM_NOSIMD_OUT)/sheepdog_full_bg.wasm
	@cmp $(WASM_OUT)/sheepdog.js $(WASM_NOSIMD_OUT)/sheepdog.js || \
	  { echo 'make wasm: the glue JS of the builds with and without SIMD differ' >&2; exit 1; }
	CARGO_TARGET_DIR=$(LEAN_TARGET_DIR) $(WASM_PACK_BUILD) --out-dir $(LEAN_TARGET_DIR)/pkg -- --no-default-features
	@.ci/wasm-opt "$(WASM_OPT)" $(WASM_OPT_FLAGS) -- $(LEAN_TARGET_DIR)/pkg/sheepdog_bg.wasm
	@node .ci/lean-wasm.mjs $(LEAN_TARGET_DIR)/pkg/sheepdog_bg.wasm $(WASM_OUT)
	CARGO_TARGET_DIR=$(LEAN_TARGET_DIR)-nosimd RUSTFLAGS='$(NOSIMD_RUSTFLAGS)' $(WASM_PACK_BUILD) \
	  --out-dir $(LEAN_TARGET_DIR)-nosimd/pkg -- --no-default-features
	@WASM_SIMD=0 .ci/wasm-opt "$(WASM_OPT)" $(WASM_OPT_FLAGS) -- $(LEAN_TARGET_DIR)-nosimd/pkg/sheepdog_bg.wasm
	@node .ci/lean-wasm.mjs $(LEAN_TARGET_DIR)-nosimd/pkg/sheepdog_bg.wasm $(WASM_NOSIMD_OUT)

# The same build with the `bench` feature (StepBench, src/wasm_bench.rs) into www/pkg-bench/, for
# tests/e2e/bench/bench-step.mjs only: the page's build above leaves StepBench out.
wasm-bench: tools-rust tools-wasm-pack tools-wasm-bindgen tools-node
	wasm-pack --log-level warn build --mode no-install --release --target web \
	  --out-dir www/pkg-bench --no-pack --no-typescript --no-opt $(CARGO_LOCKED) -- --features bench
	@.ci/wasm-opt "$(WASM_OPT)" $(WASM_OPT_FLAGS) -- www/pkg-bench/*_bg.wasm

# The main view's lean module with the `bench` feature into www/pkg-bench-run/, to compare its step with the full
# build's: WASM_PKG=pkg-bench-run npm --prefix tests/e2e run bench-step, in turns with the default www/pkg-bench/.
wasm-bench-run: tools-rust tools-wasm-pack tools-wasm-bindgen tools-node
	CARGO_TARGET_DIR=$(LEAN_TARGET_DIR)-bench wasm-pack --log-level warn build --mode no-install --release --target web \
	  --out-dir www/pkg-bench-run --no-pack --no-typescript --no-opt $(CARGO_LOCKED) -- --no-default-features --features bench
	@.ci/wasm-opt "$(WASM_OPT)" $(WASM_OPT_FLAGS) -- www/pkg-bench-run/*_bg.wasm

# `make demo` = build + serve; `make serve` serves what is already built.
demo: wasm
	@$(MAKE) serve

serve:
	@test -f index.html || { echo 'make: no index.html at the repo root yet' >&2; exit 1; }
	@echo ''
	@echo '  sheepdog demo: http://127.0.0.1:$(PORT)/   (Ctrl-C to stop; another port: make demo PORT=8080)'
	@echo ''
	python3 -m http.server --bind 127.0.0.1 $(PORT)

# ---------------------------------------------------------------- test
# Steps run in this order; `make -k test` (as .ci/run does) runs every step even
# after one fails, skips only what depends on the failure, and still exits non-zero.
test: tools fmt-check lint-js test-unit clippy check-features doc-check test-native clippy-wasm test-web test-web-firefox \
      test-web-webkit test-web-nosimd test-i18n test-docs wasm test-e2e test-smoke-firefox test-smoke-webkit \
      test-smoke-dist-firefox test-cluster
	@echo 'make test: all steps passed'

# The fast loop while editing: no browser, no wasm build, no cluster.
check: fmt-check clippy doc-check clippy-wasm test-native lint-js test-unit test-i18n
	@echo 'make check: all steps passed'

fmt-check: tools-rust
	$(CARGO) fmt --all --check $(if $(CI),-- --color=never,)

clippy: tools-rust
	$(CARGO) clippy $(CARGO_LOCKED) --all-targets -- -D warnings

# The library alone, without the CLI's crates: it builds with --no-default-features, and none of clap, rayon,
# indicatif or plotters is among its normal dependencies then (Cargo.toml's features cli, parallel, plot).
check-features: tools-rust
	$(CARGO) build $(CARGO_LOCKED) --lib --no-default-features
	@if $(CARGO) tree $(CARGO_LOCKED) --no-default-features -e normal --prefix none | grep -E '^(clap|rayon|indicatif|plotters) '; then \
	  echo 'check-features: the library without default features pulls the crates above' >&2; exit 1; \
	else echo 'check-features: the library builds without clap, rayon, indicatif and plotters'; fi

# The library's API docs build without a warning (a broken or private intra-doc link fails).
doc-check: tools-rust
	RUSTDOCFLAGS='-D warnings' $(CARGO) doc $(CARGO_LOCKED) --no-deps --lib

# --no-fail-fast: a failing unit test must not hide the integration tests' results.
test-native: tools-rust
	$(CARGO) test $(CARGO_LOCKED) --no-fail-fast $(CARGO_TEST_FLAGS)

clippy-wasm: tools-rust
	$(CARGO) clippy $(CARGO_LOCKED) --target $(WASM_TARGET) --lib -- -D warnings
	$(CARGO) clippy $(CARGO_LOCKED) --target $(WASM_TARGET) --lib --features bench -- -D warnings
	$(CARGO) clippy $(CARGO_LOCKED) --target $(WASM_TARGET) --lib --no-default-features -- -D warnings

# Only tests/web/ is a browser test; the other test files are cfg'd out on wasm32.
# .ci/wasm-browser-test writes the WebDriver capabilities (root-safe Chromium flags,
# fresh profile) to target/wasm-browser-test/webdriver-chrome.json and points
# WASM_BINDGEN_TEST_WEBDRIVER_JSON at it, then runs
#   wasm-pack test --headless --chrome --chromedriver /usr/bin/chromedriver -- --test web
# The same suite runs in Firefox ESR (geckodriver), in WebKitGTK (WebKitWebDriver under xvfb-run; Safari's engine)
# and, in Chromium, built without SIMD: the pinned runs and the parity tests hold the results of every build to the
# native ones, bit for bit. The three reuse test-web's build; the no-SIMD one builds into $(NOSIMD_TARGET_DIR).
web_test = @if [ -n "$(WEB_TEST)" ]; then $(1) .ci/wasm-browser-test -- $(CARGO_LOCKED) --test web; \
	else echo '$@: no tests/web.rs yet: SKIPPED'; fi
test-web: tools-rust tools-wasm-pack tools-wasm-bindgen tools-chromium
	$(call web_test,CHROMEDRIVER_BIN=$(CHROMEDRIVER) CHROMIUM_BIN=$(CHROMIUM) WASM_TEST_FLAGS="$(WASM_TEST_FLAGS)")
test-web-firefox: tools-rust tools-wasm-pack tools-wasm-bindgen tools-firefox
	$(call web_test,BROWSER=firefox GECKODRIVER_BIN=$(GECKODRIVER) FIREFOX_BIN=$(FIREFOX) WASM_TEST_FLAGS="$(WASM_TEST_FLAGS)")
test-web-webkit: tools-rust tools-wasm-pack tools-wasm-bindgen tools-webkit
	$(call web_test,BROWSER=safari SAFARIDRIVER_BIN=$(WEBKITDRIVER) WASM_TEST_FLAGS="$(WASM_TEST_FLAGS)")
test-web-nosimd: tools-rust tools-wasm-pack tools-wasm-bindgen tools-chromium
	$(call web_test,CARGO_TARGET_DIR=$(NOSIMD_TARGET_DIR) RUSTFLAGS='$(NOSIMD_RUSTFLAGS)' CHROMEDRIVER_BIN=$(CHROMEDRIVER) \
	  CHROMIUM_BIN=$(CHROMIUM) WASM_TEST_FLAGS="$(WASM_NOSIMD_TEST_FLAGS)")

# The page's message catalogues (www/i18n/): the same keys and placeholders in every language, every key used,
# no user-visible string left inline in index.html or www/*.js (tests/i18n/check.mjs; node only, no browser).
test-i18n:
	node tests/i18n/check.mjs

# Every relative link and #anchor of the Markdown (README.md, docs/, www/figures/) resolves (tests/docs/; node only).
test-docs:
	node --test tests/docs/

# ESLint (recommended rules, each folder's globals: tests/lint/eslint.config.mjs) and Prettier's check; both run,
# and either failing fails the step. `make fmt-js` rewrites the files in Prettier's style.
tools-lint:
	@E2E_DIR=$(LINT_DIR) .ci/tools node
lint-js: tools-lint
	@status=0; \
	$(ESLINT) $(JS_FILES) || status=1; \
	$(PRETTIER) --check $(JS_FILES) || status=1; \
	exit $$status
fmt-js: tools-lint
	$(PRETTIER) --write --log-level warn $(JS_FILES)

# The page's pure modules (camera, text, pool scheduling, heatmap scales) under node's test runner: no browser.
test-unit:
	node --test tests/unit/*.test.mjs

# The page test drives /usr/bin/chromium with playwright-core against the built page
# and compares it with the native CLI. It gets: SHEEPDOG_ROOT (the directory it serves:
# index.html, www/), SHEEPDOG_BIN (the CLI, built here from the current sources so a
# stale target/release binary is never used), CHROMIUM_PATH, and ARTIFACTS_DIR
# (screenshots, under target/ so they are git-ignored).
test-e2e: wasm tools-node tools-chromium tools-fonts
	@if [ -f $(E2E_DIR)/package.json ]; then \
	  $(CARGO) build $(CARGO_LOCKED) $(CARGO_TEST_FLAGS) --bin sheepdog; \
	  mkdir -p $(ARTIFACTS); \
	  SHEEPDOG_ROOT=$(CURDIR) SHEEPDOG_BIN=$(TARGET_DIR)/$(CLI_PROFILE_DIR)/sheepdog \
	  CHROMIUM_PATH=$(CHROMIUM) ARTIFACTS_DIR=$(ARTIFACTS) \
	    npm --prefix $(E2E_DIR) test; \
	else echo 'test-e2e: no $(E2E_DIR)/package.json yet: SKIPPED'; fi

# The page's smoke test in Firefox ESR and WebKitGTK (tests/e2e/webdriver/smoke.mjs, through its own small WebDriver
# client: playwright cannot drive Debian's builds of these): load; play, and the step count grows; a lesson opens;
# the sweep view runs a small sweep in workers and its CSV is `sheepdog sweep`'s, byte for byte. WebKit runs it
# twice: as it is, and with WebAssembly SIMD switched off (JSC_useWasmSIMD=false), where the page must pick
# $(WASM_NOSIMD_OUT). SMOKE_URL=... tests another copy of the page (e.g. file:///.../dist/sheepdog.html).
smoke = $(CARGO) build $(CARGO_LOCKED) $(CARGO_TEST_FLAGS) --bin sheepdog; \
	  SHEEPDOG_ROOT=$(CURDIR) SHEEPDOG_BIN=$(TARGET_DIR)/$(CLI_PROFILE_DIR)/sheepdog
# MiniBrowser has no headless mode: it runs on an Xvfb screen of the test's window size (xvfb-run's own is 640x480x8).
XVFB_RUN := xvfb-run -a -s '-screen 0 1366x900x24'
SMOKE_TEST := node --test $(E2E_DIR)/webdriver/smoke.test.mjs
test-smoke-firefox: wasm tools-firefox
	$(smoke) BROWSER=firefox GECKODRIVER_BIN=$(GECKODRIVER) FIREFOX_BIN=$(FIREFOX) SMOKE_EXPECT_BUILD=simd $(SMOKE_TEST)
test-smoke-webkit: wasm tools-webkit
	$(smoke) BROWSER=webkit WEBKITDRIVER_BIN=$(WEBKITDRIVER) SMOKE_EXPECT_BUILD=simd $(XVFB_RUN) $(SMOKE_TEST)
	$(smoke) BROWSER=webkit WEBKITDRIVER_BIN=$(WEBKITDRIVER) SMOKE_EXPECT_BUILD=nosimd JSC_useWasmSIMD=false \
	  $(XVFB_RUN) $(SMOKE_TEST)
# The single-file copy (make dist: dist/sheepdog.html) opened from disk, in Firefox (Chromium: tests/e2e/boot.test.mjs).
test-smoke-dist-firefox: dist tools-firefox
	$(smoke) BROWSER=firefox GECKODRIVER_BIN=$(GECKODRIVER) FIREFOX_BIN=$(FIREFOX) \
	  SMOKE_URL=file://$(CURDIR)/dist/sheepdog.html $(SMOKE_TEST)

# The sweep on a real Slurm (tests/cluster/run.sh): a one-node cluster started here (munged, slurmctld and
# slurmd on localhost, free ports, everything in a temporary folder that is removed again) runs
# examples/slurm/sweep.sbatch as a 4-task job array of 1 CPU each; one task is requeued after its CSV is cut
# back to a partial line; `sheepdog merge` of the shards must be byte for byte the single-machine
# `sheepdog sweep`, and a merge without one shard refused. Needs root (sudo is used if you are not); Debian's
# slurm-wlm and munge are installed when missing (~30 s with apt-get update). Takes 14-29 s under load 10-13
# (the CLI built). Own build of the CLI, so under `make -k test` a failing unit test does not skip it.
test-cluster: tools-slurm
	$(CARGO) build $(CARGO_LOCKED) $(CARGO_TEST_FLAGS) --bin sheepdog
	SHEEPDOG=$(TARGET_DIR)/$(CLI_PROFILE_DIR)/sheepdog tests/cluster/run.sh

# ---------------------------------------------------------------- misc
bench: tools-rust
	$(CARGO) bench $(CARGO_LOCKED)

# One step natively (criterion, benches/sim.rs) and in headless Chromium (the wasm build), side by side.
bench-browser: wasm-bench tools-chromium
	$(CARGO) bench $(CARGO_LOCKED) --bench sim -- 'step/'
	CHROMIUM_PATH=$(CHROMIUM) CRITERION_DIR=$(TARGET_DIR)/criterion npm --prefix $(E2E_DIR) run --silent bench-step

# The same, natively and in the browser in turns, size by size, ROUNDS rounds (default 5): on a VM whose speed
# drifts from minute to minute only measurements seconds apart compare; prints the median of the rounds' ratios.
bench-browser-rounds: wasm-bench tools-chromium
	CHROMIUM_PATH=$(CHROMIUM) CRITERION_DIR=$(TARGET_DIR)/criterion ROUNDS=$(or $(ROUNDS),5) \
	  SECONDS_PER_SIZE=2 npm --prefix $(E2E_DIR) run --silent bench-step

# The page's load on a school link (tests/e2e/bench/load.mjs): 1.6 Mbit/s, 150 ms round trips, a gzip-serving
# server, cache disabled; the loading indicator's and the ready page's times and the bytes, against issue 23's
# budget. ROOT=DIR measures another copy (e.g. a worktree of main: its www/pkg must be built).
bench-load: wasm tools-chromium tools-node
	SHEEPDOG_ROOT=$(abspath $(or $(ROOT),$(CURDIR))) CHROMIUM_PATH=$(CHROMIUM) npm --prefix $(E2E_DIR) run --silent bench-load

# dist/site/ (the static site) and dist/sheepdog.html (one self-contained file that works from file://): .ci/dist.mjs.
dist: wasm
	node .ci/dist.mjs

clean:
	$(CARGO) clean
	rm -rf $(WASM_OUT) $(WASM_NOSIMD_OUT) $(E2E_DIR)/node_modules $(LINT_DIR)/node_modules
