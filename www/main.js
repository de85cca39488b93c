// Start-up and the animation loop.
//
// The wasm module (www/pkg, built by `make wasm`) holds the model; this file only drives it and draws:
// * phase 1 (route design): a RouteDesign runs a batch of RLS iterations per frame; the dashed route and the
//   W plot follow it;
// * phase 2 (herding): a Simulation advances by fixed steps; in compare mode a FAT and a proposed run herd
//   the same settled flock in lockstep.
// The simulation rate is fixed in simulated units per second (the speed control), independent of the frame
// rate: an accumulator converts elapsed time into whole steps, a per-frame time budget caps the work (the
// backlog is dropped rather than letting frames pile up), and "Run to end" / speed "max" run as many steps as
// fit in the budget, so the page never freezes even at N = 2000.
//
// Per frame, the only calls into wasm are the work (RouteDesign.step, Simulation.advance): each object keeps its
// per-frame scalars (counters, W, the dog, and the pointers and lengths of its arrays) in a snapshot that the
// work refreshes, read here through one Float64Array view indexed by the core's slot enums (DesignSlot,
// SimulationSlot); states are compared with the exported Outcome and Phase enums.

import init, * as core from './pkg/sheepdog.js';
import { View } from './views.js';
import { StageRenderer, Bounds, readPalette } from './render.js';
import { LinePlot } from './plots.js';
import { Controls, SPEEDS, speedLabel } from './ui.js';

const { Outcome, SimulationSlot: S, DesignSlot: D } = core;

/** RLS iterations per herding step of the speed control (so phase 1 takes a few seconds at the default). */
const ITERATIONS_PER_STEP = 40;
/** Two-opt rounds per herding step (the default 2000 restarts take about 3 s at the default speed). */
const ROUNDS_PER_STEP = 10;
/** Milliseconds of simulation work allowed per frame. */
const BUDGET_MS = 10;
/** How long the finished route stays on screen before herding starts (when playing in real time). */
const HOLD_MS = 900;

const fmt = {
  int: (v) => String(v),
  dist: (v) => (Number.isFinite(v) ? v.toFixed(1) : '–'),
  cost: (v) => (Number.isFinite(v) ? v.toFixed(2) : '–'),
};

/** One run on screen: a proposed run (design, then simulation) or a FAT run (simulation only). */
class Side {
  constructor(memory, kind, settings, controls) {
    this.kind = kind;
    const params = { n: settings.n, density: settings.rho, model: core.model_options(settings.model) };
    this.v = {
      designSnap: new View(memory, Float64Array),
      designSheep: new View(memory, Float64Array),
      order: new View(memory, Uint32Array),
      trace: new View(memory, Float64Array),
      simSnap: new View(memory, Float64Array),
      sheep: new View(memory, Float64Array),
      trail: new View(memory, Float64Array),
      jtrail: new View(memory, Float64Array),
      gathered: new View(memory, Uint32Array),
    };
    this.design = null;
    this.sim = null;
    if (kind === 'proposed') {
      const d = new core.RouteDesign(params, controls.solverOf(settings), settings.seed);
      this.design = d;
      this.stage = 'design';
      this.params = d.params();
      // What does not change during the design: read once.
      this.designConst = {
        snapPtr: d.snapshot_ptr(), snapLen: d.snapshot_len(), sheepPtr: d.sheep_ptr(), sheepLen: d.sheep_len(),
        budget: d.budget(), initialCost: d.initial_cost(),
      };
    } else {
      this.attach(core.Simulation.fat(params, settings.seed));
      this.stage = 'herd';
      this.params = this.sim.params();
    }
    this.n = settings.n;
    this.rInit = core.initial_radius(params);
    this.mask = kind === 'proposed' ? new Uint8Array(this.n) : null;
    this.maskCount = 0;
    this.trailScanned = 0;
    this.trailBox = new Bounds();
    this.bannerKey = -1;
    this.traceSeries = { data: null, len: 0, color: '', label: undefined };
    this.jSeries = { data: null, len: 0, color: '', label: undefined };
    this.target = new Bounds();
    this.scene = {
      params: this.params, rInit: this.rInit, stage: this.stage, sheep: null, sheepLen: 0, routeXY: null,
      order: null, orderLen: 0, trail: null, trailLen: 0, dogX: this.params.dog_start[0],
      dogY: this.params.dog_start[1], routeVersion: 0, target: -1, destination: -1, phase: -1, running: true,
      gatheredMask: this.mask, banner: '', bannerGood: true,
    };
  }

  /** Holds `sim` and what does not change during its run. */
  attach(sim) {
    this.sim = sim;
    this.simConst = { snapPtr: sim.snapshot_ptr(), snapLen: sim.snapshot_len(), trailCapacity: sim.trail_capacity() };
  }

  free() {
    if (this.sim) this.sim.free();
    if (this.design) this.design.free();
    this.sim = this.design = null;
  }

  /** The design's snapshot (indexed by DesignSlot), as of its last step. */
  get ds() {
    const c = this.designConst;
    return this.v.designSnap.get(c.snapPtr, c.snapLen);
  }

  /** The simulation's snapshot (indexed by SimulationSlot), as of its last step. */
  get ss() {
    const c = this.simConst;
    return this.v.simSnap.get(c.snapPtr, c.snapLen);
  }

  get designing() { return this.stage === 'design'; }
  get running() { return this.stage === 'design' || (this.sim !== null && this.ss[S.Outcome] === Outcome.Running); }

  /** Ends phase 1: the simulation along the designed route (the CLI's run for this seed). */
  startHerding() {
    this.attach(core.Simulation.from_design(this.design, undefined));
    this.stage = 'herd';
  }

  designStep(count) {
    const going = this.design.step(count);
    if (!going) this.startHerding();
    return going;
  }

  sheepXY() {
    if (this.sim) {
      const ss = this.ss;
      return this.v.sheep.get(ss[S.SheepPtr], ss[S.SheepLen]);
    }
    return this.designSheepXY();
  }

  designSheepXY() {
    const c = this.designConst;
    return this.v.designSheep.get(c.sheepPtr, c.sheepLen);
  }

  /** A view of the dog's reserved trail (interleaved x, y): x_d[0..=k] are its first snapshot[TrailLen] values. */
  trail() {
    const ss = this.ss;
    return this.v.trail.get(ss[S.TrailPtr], ss[S.TrailLen], 2 * this.simConst.trailCapacity);
  }

  /** W per iteration so far (a reused {data, len} object). */
  trace() {
    if (!this.design) return null;
    const t = this.traceSeries, ds = this.ds;
    t.len = ds[D.TraceLen];
    t.data = this.v.trace.get(ds[D.TracePtr], t.len);
    return t;
  }

  /** J[0..=k] (a reused series object for the plot). */
  jTrail() {
    if (!this.sim) return null;
    const j = this.jSeries, ss = this.ss;
    j.len = ss[S.DistanceTrailLen];
    j.data = this.v.jtrail.get(ss[S.DistanceTrailPtr], j.len, this.simConst.trailCapacity);
    return j;
  }

  phaseName(names) {
    if (this.stage === 'design') return 'design';
    return names.phase[this.ss[S.Phase]];
  }

  /** Fills the reused scene object for the renderer (no allocation in steady state). */
  fillScene(waiting) {
    const s = this.scene;
    s.stage = this.stage;
    s.sheep = this.sheepXY();
    s.sheepLen = s.sheep.length;
    if (this.design) {
      const ds = this.ds;
      s.routeXY = this.designSheepXY();
      s.orderLen = ds[D.OrderLen];
      s.routeVersion = ds[D.Accepted];
      s.order = this.v.order.get(ds[D.OrderPtr], s.orderLen);
    }
    if (this.sim) {
      const ss = this.ss;
      s.trail = this.trail();
      s.trailLen = ss[S.TrailLen];
      s.dogX = ss[S.DogX];
      s.dogY = ss[S.DogY];
      s.target = ss[S.Target];
      s.destination = ss[S.Destination];
      const outcome = ss[S.Outcome];
      s.running = outcome === Outcome.Running;
      s.phase = ss[S.Phase];
      if (this.mask) {
        const gl = ss[S.GatheredLen];
        if (gl > this.maskCount) {
          const g = this.v.gathered.get(ss[S.GatheredPtr], gl);
          for (let i = this.maskCount; i < gl; i++) this.mask[g[i]] = 1;
          this.maskCount = gl;
        }
      }
      const key = outcome * 2 + (waiting ? 1 : 0);
      if (key !== this.bannerKey) {   // build the text once per change, not every frame
        this.bannerKey = key;
        const k = ss[S.K];
        if (outcome === Outcome.Success) { s.banner = `All ${this.n} sheep in the goal at k = ${k}`; s.bannerGood = true; }
        else if (outcome === Outcome.Censored) { s.banner = `Censored at T = ${k}: not all sheep in the goal`; s.bannerGood = false; }
        else if (waiting) { s.banner = 'Waiting for the route design (FAT plans none)'; s.bannerGood = true; }
        else s.banner = '';
      }
    } else {
      s.banner = '';
      s.phase = -1;
    }
    return s;
  }
}

/** One stage element (canvas + metrics) for a side. */
class Stage {
  constructor(container, kind, palette, compare, solverKind) {
    const tpl = document.getElementById('stage-template');
    this.root = tpl.content.firstElementChild.cloneNode(true);
    this.root.dataset.side = kind;
    this.root.querySelector('.stage-title').textContent =
      kind === 'fat' ? 'FAT — farthest agent targeting' : 'Proposed — TSP route, then gather';
    if (!compare) this.root.classList.add('single');
    container.appendChild(this.root);
    const canvas = this.root.querySelector('canvas');
    canvas.setAttribute('aria-label', kind === 'fat'
      ? 'Herding with the FAT method: sheep, dog, goal and the dog’s trail'
      : 'Route design and herding with the proposed method: sheep, dog, goal, the planned route and the dog’s trail');
    this.renderer = new StageRenderer(canvas, palette);
    this.metrics = {};
    for (const el of this.root.querySelectorAll('[data-metric]')) this.metrics[el.dataset.metric] = el;
    if (kind === 'fat') for (const el of this.root.querySelectorAll('.m-design')) el.hidden = true;
    // The unit of phase 1's progress, by solver family: RLS iterations, two-opt rounds, or the one exact solve.
    const unit = { 'two-opt': 'round', exact: 'solved' }[solverKind] || 'iteration';
    this.metrics.iteration.previousElementSibling.textContent = unit;
    this.last = {};
  }

  dispose() {
    this.renderer.dispose();
    this.root.remove();
  }

  /** Writes a metric (text only when it changed); `exact` goes to data-value (full precision). */
  set(name, text, exact) {
    const el = this.metrics[name];
    if (!el) return;
    if (this.last[name] !== text) { el.textContent = text; this.last[name] = text; }
    if (exact !== undefined) {
      const v = String(exact);
      if (el.dataset.value !== v) el.dataset.value = v;
    }
  }
}

class App {
  constructor(memory) {
    this.memory = memory;
    this.names = { phase: core.phase_names(), outcome: core.outcome_names() };
    this.palette = readPalette();
    this.sides = [];
    this.stages = [];
    this.playing = false;
    this.finishing = false;
    this.acc = 0;
    this.last = performance.now();
    this.holdUntil = 0;
    this.chunk = { design: 64, herd: 1 };   // adaptive batch sizes (about 1 ms of work each)
    this.stagesEl = document.getElementById('stages');
    this.wSeries = [];
    this.jSeriesList = [];
    this.wNoteCost = NaN;
    this.wNote = '';
    this.verdict = document.getElementById('verdict');
    this.wPlot = new LinePlot(document.getElementById('plot-w'), this.palette,
      { xLabel: 'iteration', empty: 'FAT plans no route' });
    this.jPlot = new LinePlot(document.getElementById('plot-j'), this.palette,
      { xLabel: 'step k', empty: 'press Play' });
    this.controls = new Controls(core, {
      apply: (s) => this.apply(s),
      play: () => this.togglePlay(),
      step: () => this.singleStep(),
      reset: () => this.reset(),
      finish: () => this.finish(),
      speed: (v) => { this.speed = v; this.acc = 0; },
    });
    this.speed = this.controls.defaults.speed;
    document.getElementById('speed-help').textContent =
      `herding steps per second; the route search runs ${ITERATIONS_PER_STEP} RLS iterations or ${ROUNDS_PER_STEP} two-opt rounds per step`;
    const media = window.matchMedia('(prefers-color-scheme: dark)');
    media.addEventListener('change', () => this.repaint());
    // Per-frame timings for the frame-time script (tests/e2e/perf.mjs, through window.__sheepdog):
    // rAF deltas, the simulation part and the whole work of each frame, in ms (ring buffers).
    this.frameTimes = new Float64Array(1200);
    this.simTimes = new Float64Array(1200);
    this.workTimes = new Float64Array(1200);
    this.frameCount = 0;
    this.stepTime = 0;
  }

  repaint() {
    this.palette = readPalette();
    for (const st of this.stages) st.renderer.palette = this.palette;
    this.wPlot.palette = this.jPlot.palette = this.palette;
  }

  /**
   * Builds the runs for `settings`; if that fails, keeps the old run and returns the error (the core's carry
   * the field they concern in `error.field`).
   */
  apply(settings) {
    const kinds = settings.compare ? ['fat', 'proposed'] : [settings.method];
    const sides = [];
    try {
      for (const k of kinds) sides.push(new Side(this.memory, k, settings, this.controls));
    } catch (e) {
      for (const s of sides) s.free();
      return e instanceof Error ? e : new Error(String(e));
    }
    for (const s of this.sides) s.free();
    for (const st of this.stages) st.dispose();
    this.sides = sides;
    this.settings = settings;
    this.stagesEl.classList.toggle('compare', settings.compare);
    const solverKind = this.controls.kinds[settings.operator];
    this.stages = kinds.map((k) => new Stage(this.stagesEl, k, this.palette, settings.compare, solverKind));
    this.wPlot.opts.xLabel = { 'two-opt': 'round', exact: 'solve' }[solverKind] || 'iteration';
    this.acc = 0;
    this.finishing = false;
    this.holdUntil = 0;
    for (let i = 0; i < sides.length; i++) this.updateView(sides[i], this.stages[i].renderer, true);
    this.verdict.textContent = '';
    this.verdict.className = 'verdict';
    document.body.dataset.state = 'ready';
    return null;
  }

  reset() {
    if (this.settings) this.apply(this.settings);
  }

  togglePlay() {
    this.playing = !this.playing;
    if (this.playing && !this.anyRunning()) { this.reset(); this.playing = true; }
    this.finishing = false;
    this.acc = 0;
    this.controls.setPlaying(this.playing);
  }

  finish() {
    if (!this.anyRunning()) return;
    this.finishing = true;
    this.playing = true;
    this.holdUntil = 0;
    this.controls.setPlaying(true);
  }

  anyRunning() { return this.sides.some((s) => s.running); }
  designing() { return this.sides.some((s) => s.designing); }

  singleStep() {
    this.playing = false;
    this.finishing = false;
    this.controls.setPlaying(false);
    if (this.designing()) {
      for (const s of this.sides) if (s.designing) s.designStep(1);
    } else {
      for (const s of this.sides) if (s.sim && s.running) s.sim.step();
    }
  }

  /**
   * Keeps each stage's world rectangle around what matters: the goal disk, S, the placement disk, the sheep,
   * the dog and its whole trail. It grows at once when something would leave the view (with room to spare,
   * so that a drifting flock does not re-fit every frame) and shrinks slowly when the view is much too big.
   */
  updateView(side, renderer, initial) {
    const t = side.target;
    t.reset();
    const p = side.params;
    t.addPoint(p.goal[0], p.goal[1], Math.max(p.goal_radius, side.rInit));
    t.addPoint(p.dog_start[0], p.dog_start[1], 12);
    const xy = side.sheepXY();
    t.addPoints(xy, xy.length);
    if (side.sim) {
      const tl = side.ss[S.TrailLen];
      const trail = side.trail();
      for (let j = side.trailScanned; j + 1 < tl; j += 2) side.trailBox.addPoint(trail[j], trail[j + 1]);
      side.trailScanned = tl;
      if (side.trailBox.valid) t.union(side.trailBox);
    }
    t.grow(0.04);
    const v = renderer.view;
    if (initial || !v.valid) { renderer.setView(t); return; }
    const inside = t.x0 >= v.x0 && t.x1 <= v.x1 && t.y0 >= v.y0 && t.y1 <= v.y1;
    if (!inside) {
      t.grow(0.08);
      v.x0 = Math.min(v.x0, t.x0); v.y0 = Math.min(v.y0, t.y0);
      v.x1 = Math.max(v.x1, t.x1); v.y1 = Math.max(v.y1, t.y1);
      renderer.fit();
    } else if ((v.x1 - v.x0) * (v.y1 - v.y0) > 2.5 * (t.x1 - t.x0) * (t.y1 - t.y0)) {
      const a = 0.06;
      v.x0 += (t.x0 - v.x0) * a; v.y0 += (t.y0 - v.y0) * a;
      v.x1 += (t.x1 - v.x1) * a; v.y1 += (t.y1 - v.y1) * a;
      renderer.fit();
    }
  }

  /** Runs `units` of phase-1 work (iterations or rounds) within the frame budget; returns false if cut short. */
  runDesign(units, t0) {
    while (units > 0) {
      const c = Math.max(1, Math.min(units, Math.floor(this.chunk.design)));
      const t = performance.now();
      for (const s of this.sides) if (s.designing) s.designStep(c);
      const dt = performance.now() - t;
      this.chunk.design = Math.min(1e6, Math.max(1, dt > 0 ? c * (1 / dt) : this.chunk.design * 2));
      units -= c;
      if (!this.designing()) return true;
      if (performance.now() - t0 > BUDGET_MS) return units <= 0;
    }
    return true;
  }

  /** Runs `units` herding steps (each side in lockstep) within the frame budget. */
  runHerd(units, t0) {
    while (units > 0) {
      const c = Math.max(1, Math.min(units, Math.floor(this.chunk.herd)));
      const t = performance.now();
      for (const s of this.sides) if (s.sim && s.running) s.sim.advance(c);
      const dt = performance.now() - t;
      this.stepTime = dt / c;
      this.chunk.herd = Math.min(1e5, Math.max(1, dt > 0 ? c * (1 / dt) : this.chunk.herd * 2));
      units -= c;
      if (!this.anyRunning()) return true;
      if (performance.now() - t0 > BUDGET_MS) return units <= 0;
    }
    return true;
  }

  /** Phase-1 units per second: RLS iterations or two-opt rounds (ITERATIONS_PER_STEP or ROUNDS_PER_STEP per
   *  herding step), or the one exact solve at once. */
  designRate() {
    const slot = this.controls.slotOf(this.settings.operator);
    if (slot === null) return Infinity;
    return this.speed * (slot === 'two-opt' ? ROUNDS_PER_STEP : ITERATIONS_PER_STEP);
  }

  advance(dt, now) {
    const t0 = performance.now();
    const max = this.finishing || this.speed === Infinity;
    if (this.designing()) {
      const rate = max ? Infinity : this.designRate();
      let units;
      if (rate === Infinity) units = Number.MAX_SAFE_INTEGER;
      else { this.acc += dt * rate; units = Math.floor(this.acc); this.acc -= units; }
      if (units > 0 && !this.runDesign(units, t0)) this.acc = 0;
      if (!this.designing()) { this.acc = 0; this.holdUntil = max ? 0 : now + HOLD_MS; }
      return;
    }
    if (now < this.holdUntil) return;
    if (!this.anyRunning()) {
      this.playing = this.finishing = false;
      this.controls.setPlaying(false);
      return;
    }
    let units;
    if (max) units = Number.MAX_SAFE_INTEGER;
    else { this.acc += dt * this.speed; units = Math.floor(this.acc); this.acc -= units; }
    if (units > 0 && !this.runHerd(units, t0)) this.acc = 0;
  }

  frame(now) {
    const dt = Math.min(0.1, Math.max(0, (now - this.last) / 1000));
    const slot = this.frameCount % this.frameTimes.length;
    this.frameTimes[slot] = now - this.last;
    this.last = now;
    const t0 = performance.now();
    if (this.playing && this.sides.length) this.advance(dt, now);
    const t1 = performance.now();
    this.draw();
    this.simTimes[slot] = t1 - t0;
    this.workTimes[slot] = performance.now() - t0;
    this.frameCount++;
  }

  draw() {
    if (!this.sides.length) return;
    const waiting = this.designing();
    for (let i = 0; i < this.sides.length; i++) {
      const side = this.sides[i], st = this.stages[i];
      this.updateView(side, st.renderer, false);
      st.renderer.draw(side.fillScene(waiting && side.kind === 'fat'));
      this.writeMetrics(side, st);
    }
    this.drawPlots();
    this.writeState();
  }

  writeMetrics(side, st) {
    st.set('phase', side.phaseName(this.names));
    if (side.design) {
      const ds = side.ds;
      st.set('iteration', fmt.int(ds[D.Iteration]), ds[D.Iteration]);
      st.set('cost', fmt.cost(ds[D.Cost]), ds[D.Cost]);
      st.set('accepted', fmt.int(ds[D.Accepted]), ds[D.Accepted]);
    }
    if (side.sim) {
      const ss = side.ss;
      st.set('step', fmt.int(ss[S.K]), ss[S.K]);
      st.set('distance', fmt.dist(ss[S.Distance]), ss[S.Distance]);
      st.set('in-goal', fmt.int(ss[S.InGoal]), ss[S.InGoal]);
      st.set('gathered', side.kind === 'proposed' ? fmt.int(ss[S.GatheredLen]) : '–');
      st.set('outcome', this.names.outcome[ss[S.Outcome]]);
    } else {
      st.set('step', '0', 0);
      st.set('distance', fmt.dist(0), 0);
      st.set('in-goal', '–');
      st.set('gathered', '0');
      st.set('outcome', 'designing');
    }
  }

  drawPlots() {
    const c = this.palette;
    let proposed = null;
    for (const s of this.sides) if (s.kind === 'proposed') proposed = s;
    if (proposed) {
      const t = proposed.trace();
      t.color = c.dog;
      const dc = proposed.designConst;
      const w = proposed.ds[D.Cost];
      if (w !== this.wNoteCost) { this.wNoteCost = w; this.wNote = `W = ${fmt.cost(w)} (start ${fmt.cost(dc.initialCost)})`; }
      this.wSeries[0] = t;
      this.wSeries.length = 1;
      this.wPlot.draw(this.wSeries, dc.budget, this.wNote);
    } else {
      this.wSeries.length = 0;
      this.wPlot.draw(this.wSeries, 1);
    }
    const series = this.jSeriesList;
    series.length = 0;
    let xMax = 0;
    for (const s of this.sides) {
      const j = s.jTrail();
      if (!j) continue;
      j.color = s.kind === 'fat' ? c.sheep : c.dog;
      j.label = this.sides.length > 1 ? (s.kind === 'fat' ? 'FAT' : 'proposed') : undefined;
      series.push(j);
      xMax = Math.max(xMax, j.len - 1);
    }
    // Grow the x range in nice jumps so the plot does not rescale every frame.
    const x = Math.max(100, xMax);
    const xr = 2 ** Math.ceil(Math.log2(x / 100)) * 100;
    this.jPlot.draw(series, xr);
  }

  /** The page-level state (data-state on <body>) and the verdict text once every run has ended. */
  writeState() {
    const state = this.designing() ? 'design' : this.anyRunning() ? (this.sides.some((s) => s.ss[S.K] > 0) ? 'herd' : 'ready') : 'done';
    if (document.body.dataset.state !== state) document.body.dataset.state = state;
    if (state !== 'done' || this.verdict.dataset.done === '1') {
      if (state !== 'done') this.verdict.dataset.done = '0';
      return;
    }
    this.verdict.dataset.done = '1';
    const sums = this.sides.map((s) => ({ kind: s.kind, ...s.sim.summary() }));
    const line = (r) => `${r.kind === 'fat' ? 'FAT' : 'Proposed'}: ${r.success ? `success at k = ${r.steps}` : 'censored'}, dog travelled J = ${fmt.dist(r.distance)}`;
    let html = sums.map((r) => `<p>${line(r)}</p>`).join('');
    const fat = sums.find((r) => r.kind === 'fat'), prop = sums.find((r) => r.kind === 'proposed');
    if (fat && prop && fat.success && prop.success) {
      const saving = (1 - prop.distance / fat.distance) * 100;
      html += `<p class="saving">${saving >= 0 ? 'The route saved' : 'The route cost'} <strong><span data-metric="saving" data-value="${saving}">${Math.abs(saving).toFixed(1)}</span> %</strong> of the FAT dog’s travel.</p>`;
    } else if (fat && prop && prop.success && !fat.success) {
      // FAT never finished: compare the two dogs at the moment the proposed one was done.
      const j = this.sides.find((s) => s.kind === 'fat').jTrail();
      const at = j.data[Math.min(prop.steps, j.len - 1)];
      html += `<p class="note">FAT did not gather the flock within T = ${fat.steps} steps. At k = ${prop.steps}, when the proposed dog was done (J = ${fmt.dist(prop.distance)}), the FAT dog had travelled J = ${fmt.dist(at)}.</p>`;
    }
    this.verdict.innerHTML = html;
    this.verdict.className = 'verdict shown';
  }
}

async function main() {
  const wasm = await init();
  const app = new App(wasm.memory);
  const { settings, messages, play } = app.controls.fromQuery(location.search);
  if (settings.seed === '' || settings.seed === undefined) settings.seed = core.random_seed();
  app.controls.fill(settings);
  const ok = app.controls.apply();
  if (!ok) {
    // Invalid values in the URL: show why, and start from the defaults for the rest.
    const bad = app.controls.read();
    const shown = { ...(bad.errors || {}), ...messages };
    let seed;
    try { seed = core.check_seed(settings.seed); } catch { seed = core.random_seed(); }
    app.apply({ ...app.controls.defaults, seed });
    app.controls.showMessages(shown);
  } else if (Object.keys(messages).length) {
    app.controls.showMessages(messages);
  }
  app.speed = SPEEDS[Number(document.getElementById('speed').value)];
  document.getElementById('speed-out').textContent = speedLabel(app.speed);
  if (play) app.togglePlay();
  // The loop survives anything a frame throws: the run pauses and the message is shown (never a dead page).
  const loop = (t) => {
    requestAnimationFrame(loop);
    try {
      app.frame(t);
    } catch (e) {
      console.error(e);
      app.playing = app.finishing = false;
      app.controls.setPlaying(false);
      app.controls.showMessages({ _: `Stopped: ${e && e.message || e}` });
    }
  };
  requestAnimationFrame(loop);
  // For tests and the frame-time script: read-only handles (the page itself never uses them).
  window.__sheepdog = {
    version: core.version(),
    app,
    /** The timings of the last `count` frames (oldest first). */
    frameStats(count = 300) {
      const cap = app.frameTimes.length, n = Math.min(count, app.frameCount, cap);
      const pick = (a) => Array.from({ length: n }, (_, i) => a[(app.frameCount - n + i) % cap]);
      return { frames: app.frameCount, deltas: pick(app.frameTimes), sim: pick(app.simTimes), work: pick(app.workTimes), stepMs: app.stepTime };
    },
  };
  document.body.dataset.ready = '1';
}

main().catch((e) => {
  console.error(e);
  const msg = document.getElementById('form-msg');
  if (msg) msg.textContent = `The simulation could not start: ${e && e.message || e}`;
  document.body.dataset.ready = 'error';
});
