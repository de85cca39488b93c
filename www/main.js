// Start-up and the animation loop.
//
// The wasm module (www/pkg, built by `make wasm`) holds the model; this file only drives it and draws:
// * phase 1 (route design): a RouteDesign runs a batch of RLS iterations per frame; the dashed route and the
//   W plot follow it;
// * phase 2 (herding): a Simulation advances by fixed steps; in compare mode a FAT and a proposed (or
//   re-planning) run herd the same settled flock in lockstep. The re-planning method designs its first route
//   as the proposed method does; its re-plans happen inside the steps: their count and steps are snapshot
//   slots, and the route on the canvas is redrawn from the order followed now whenever a re-plan happens.
// The simulation rate is fixed in simulated units per second (the speed control), independent of the frame
// rate: an accumulator converts elapsed time into whole steps, a per-frame time budget caps the work (the
// backlog is dropped rather than letting frames pile up), and "Run to end" / speed "max" run as many steps as
// fit in the budget, so the page never freezes even at N = 2000.
//
// A frame is drawn only when something changed: a step, the camera (zoom, pan, follow), a stage's size, the theme,
// or a drawing layer's own request (render.js' requestRedraw). While "Run to end" runs, the frame's time goes to
// the steps (FINISH_BUDGET_MS a frame) and the stages are drawn at most every FINISH_DRAW_MS, with a progress
// bar (k of T) in the toolbar.
//
// Per frame, the only calls into wasm are the work (RouteDesign.step, Simulation.advance): each object keeps its
// per-frame scalars (counters, W, the dog, and the pointers and lengths of its arrays) in a snapshot that the
// work refreshes, read here through one Float64Array view indexed by the core's slot enums (DesignSlot,
// SimulationSlot); states are compared with the exported Outcome and Phase enums.

import './started.js';
import { View } from './views.js';
import { StageRenderer, readPalette, takeRedraw, requestRedraw } from './render.js';
import { Camera, Bounds, flockCore, attachPointer } from './camera.js';
import { LinePlot } from './plots.js';
import { Controls } from './ui.js';
import { Teach } from './teach.js';
import { Planner, plansInWorker, longTasks, compileModule, useModule } from './pool.js';
import { wasmBuildUrl } from './wasm-build.js';
import { coreError, setErrorContext } from './core-errors.js';
import {
  msg,
  joined,
  concat,
  tHtml,
  Html,
  formatFixed,
  bind,
  relabel,
  onLang,
  currentLang,
  escapeHtml,
  setLang,
  chooseLang,
  LANGS,
  CATALOGUES,
  loadLang,
  switchLang,
} from './i18n.js';

/** The start-up state shown from the first paint (www/boot.js; www/started.js, imported first, says the scripts
 *  ran). */
const boot = globalThis.sheepdogBoot || null;

/** The wasm build's glue module (www/pkg/ or www/pkg-nosimd/, chosen by www/wasm-build.js) and its enums: set
 *  by main() before anything uses them. */
let core, Outcome, S, D, DL;

/** RLS iterations per herding step of the speed control (so phase 1 takes a few seconds at the default). */
const ITERATIONS_PER_STEP = 40;
/** Two-opt rounds per herding step (the default 2000 restarts take about 3 s at the default speed). */
const ROUNDS_PER_STEP = 10;
/** Milliseconds of simulation work allowed per frame. */
const BUDGET_MS = 10;
/** While running to the end: the work per frame, and the least time between two drawings of the stages. */
const FINISH_BUDGET_MS = 40,
  FINISH_DRAW_MS = 250;
/** How long the finished route stays on screen before herding starts (when playing in real time). */
const HOLD_MS = 900;
/**
 * A sheep that moves farther than this per step between two drawn frames was "thrown": the dog moves about
 * K_d1 = 10 units a step and the capped readings cap a sheep's step at 10, so no ordinary step comes near it;
 * under the literal reading a 1/d² term (eqs. 4 and 7) at a tiny distance does.
 */
const KICK_PER_STEP = 100;

/** This file's messages (www/i18n/<lang>.js, under `main`). */
const TEXT = {
  title: (kind) => msg(`main.title.${kind}`),
  canvas: (kind) => msg(`main.canvas.${kind}`),
  unit: (kind) => msg(`main.unit.${UNITS.includes(kind) ? kind : 'rls'}`),
  wUnit: (kind) => msg(`main.wUnit.${UNITS.includes(kind) ? kind : 'rls'}`),
  success: (n, k) => msg('main.success', { count: n, k }),
  censored: (k) => msg('main.censored', { k }),
  waiting: (method) => msg('main.waiting', { who: msg(`main.who.${method}`) }),
  kicked: (d, steps, k, following) =>
    joined(
      steps === 0
        ? msg('main.kickedSettling', { d: Math.round(d) })
        : msg('main.kicked', { d: Math.round(d), count: steps, k }),
      msg('main.kickedWhy'),
      msg(following ? 'main.kickedFollowing' : 'main.kickedFitting'),
    ),
  outside: (n) => msg('main.outside', { count: n }),
  speedHelp: (it, rounds) => msg('main.speedHelp', { it, rounds }),
  wPlotEmpty: msg('main.wPlotEmpty'),
  jPlotEmpty: msg('main.jPlotEmpty'),
  jX: msg('main.jX'),
  wNote: (w, w0) => msg('main.wNote', { w: fmt.cost(w), w0: fmt.cost(w0) }),
  seriesLabel: (method) => msg(`main.seriesLabel.${method}`),
  phase: (name) => msg(`main.phase.${name}`),
  outcome: (name) => msg(`main.outcome.${name}`),
  progress: (k, t, secs) =>
    !Number.isFinite(secs)
      ? msg('main.progress', { k, t })
      : secs < 90
        ? msg('main.progressSeconds', { k, t, s: Math.max(1, Math.round(secs)) })
        : msg('main.progressMinutes', { k, t, m: Math.round(secs / 60) }),
  line: (r) =>
    concat(
      msg(r.success ? 'main.lineSuccess' : 'main.lineCensored', {
        who: msg(`main.who.${r.method}`),
        k: r.steps,
        j: fmt.dist(r.distance),
      }),
      r.method === 'replan' ? msg('main.replans', { count: r.replans }) : '',
      r.dogs > 1
        ? msg('main.lineDogs', {
            count: r.dogs,
            list: r.dog_distances.map((d, j) => String(msg('main.lineDog', { j: j + 1, d: fmt.dist(d) }))),
          })
        : '',
    ),
  // The re-planning method's line under its stage's metrics.
  replanNone: msg('main.replanNone'),
  replanned: (k, count) => msg('main.replanned', { k, count }),
  replanKept: (k, count, lastK) =>
    lastK >= 0 ? msg('main.replanKeptLast', { k, count, last: lastK }) : msg('main.replanKept', { k, count }),
  saving: (saving) =>
    tHtml(saving >= 0 ? 'main.saved' : 'main.costMore', {
      pct: new Html(
        `<strong><span data-metric="saving" data-value="${saving}">${formatFixed(Math.abs(saving), 1)}</span> %</strong>`,
      ),
    }),
  fatUnfinished: (t, kp, jp, jf) => tHtml('main.fatUnfinished', { t, kp, jp: fmt.dist(jp), jf: fmt.dist(jf) }),
  stopped: (m) => msg('main.stopped', { why: m }),
  noStart: (m) => msg('main.noStart', { why: m }),
  badView: (v) => msg('main.badView', { v }),
  // Several dogs (issue 25): J of dog j in the metrics.
  dogJ: (j) => msg('main.dogJ', { j }),
  legendDog: (j) => msg('main.legendDog', { j }),
  wPlotTeam: msg('main.wPlotTeam'),
  // www/boot.js' start-up failure message (www/i18n/boot.js), in the catalogue's words.
  bootFailed: (kind, why) => msg(`boot.${kind}`, { why }),
};

/** The solver families that name their phase-1 unit. */
const UNITS = ['two-opt', 'exact', 'rls'];

/** Route plans that may take longer than a frame (Held–Karp; two-opt on a large flock) are made here. */
const planner = new Planner();

const fmt = {
  int: (v) => String(v),
  /** J to 0.1 and W to 0.01, as the language writes decimals (Intl.NumberFormat). */
  dist: (v) => formatFixed(v, 1),
  cost: (v) => formatFixed(v, 2),
};

/**
 * One run on screen: a proposed run (design, then simulation) or a FAT run (simulation only). `kind` is
 * 'fat' or 'proposed'; `method` says which: 'fat', 'proposed' or 'replan' (a proposed-kind run whose
 * simulation re-plans with `replan`, the core's {every, drift, from}).
 */
class Side {
  constructor(memory, kind, settings, controls) {
    this.kind = kind;
    // kind 'strombom' (issue 26): Strömbom's dog, a simulation without a design, as FAT.
    this.method = kind === 'proposed' && settings.method === 'replan' ? 'replan' : kind;
    this.replan = this.method === 'replan' ? controls.replanOf(settings) : null;
    const params = {
      n: settings.n,
      density: settings.rho,
      model: core.model_options(settings.model),
      dog_start_mode: settings.dogStart,
      // Several dogs (issue 25); with one dog the team's settings are the core's defaults (they change nothing).
      dogs: settings.dogs,
      ...(settings.dogs > 1 ? { fat_dogs: settings.fatDogs, flight_combine: settings.flightCombine } : {}),
    };
    /** M, the number of dogs. */
    this.dogs = settings.dogs;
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
      replanSteps: new View(memory, Uint32Array),
      planned: new View(memory, Float64Array),
      dogRows: new View(memory, Float64Array),
      dogTrails: Array.from({ length: settings.dogs }, () => new View(memory, Float64Array)),
      dogRoutes: Array.from({ length: settings.dogs }, () => new View(memory, Uint32Array)),
    };
    // The re-plans seen so far, for the line under the metrics (read once per re-plan, not per frame).
    this.replanSeen = -1;
    this.lastReplanned = -1;
    this.replanText = '';
    this.design = null;
    this.sim = null;
    if (kind === 'proposed' && settings.dogs > 1) {
      // Several dogs (issue 25): the core splits the sheep among the dogs when the run is built (World::new: one
      // route per dog, planned at once, so there is no phase 1 to watch); the re-planning method refuses M > 1
      // with an error naming `dogs`.
      const method = { method: this.method, solver: controls.solverOf(settings) };
      if (this.replan) method.replan = this.replan;
      this.attach(new core.Simulation(params, method, settings.seed));
      this.stage = 'herd';
      this.params = this.sim.params();
    } else if (kind === 'proposed') {
      const solver = controls.solverOf(settings);
      const d = new core.RouteDesign(params, solver, settings.seed);
      this.design = d;
      // A solve that may block for longer than a frame runs in a worker at once; the plan it sends back is
      // checked against this design and followed (Simulation.from_plan: the CLI's run, bit for bit).
      this.plan = null;
      this.planError = null;
      this.offThread = plansInWorker(controls.kinds[settings.operator], settings.n);
      if (this.offThread) {
        planner.plan(params, solver, settings.seed).then(
          (r) => {
            if (this.design === d) {
              this.plan = r.plan;
              requestRedraw();
            }
          },
          (e) => {
            if (!e.cancelled && this.design === d) {
              this.planError = e;
              requestRedraw();
            }
          },
        );
      }
      this.stage = 'design';
      this.params = d.params();
      // What does not change during the design: read once.
      this.designConst = {
        snapPtr: d.snapshot_ptr(),
        snapLen: d.snapshot_len(),
        sheepPtr: d.sheep_ptr(),
        sheepLen: d.sheep_len(),
        budget: d.budget(),
        initialCost: d.initial_cost(),
      };
    } else {
      this.attach(
        kind === 'strombom'
          ? new core.Simulation(params, { method: 'strombom' }, settings.seed)
          : core.Simulation.fat(params, settings.seed),
      );
      this.stage = 'herd';
      this.params = this.sim.params();
    }
    this.n = settings.n;
    this.rInit = core.initial_radius(params);
    this.mask = kind === 'proposed' ? new Uint8Array(this.n) : null;
    this.maskCount = 0;
    this.trailScanned = new Array(settings.dogs).fill(0);
    this.trailBox = new Bounds();
    this.all = new Bounds();
    this.core = new Bounds();
    this.coreScratch = {};
    this.bannerKey = -1;
    this.banner = '';
    this.bannerGood = true;
    // Thrown sheep: the positions at the last drawn frame, and the biggest throw seen.
    this.prevXY = new Float64Array(2 * this.n);
    this.prevK = -1;
    this.kick = null;
    this.traceSeries = { data: null, len: 0, color: '', label: undefined };
    this.jSeries = { data: null, len: 0, color: '', label: undefined };
    this.scene = {
      params: this.params,
      rInit: this.rInit,
      stage: this.stage,
      sheep: null,
      sheepLen: 0,
      routeXY: null,
      order: null,
      orderLen: 0,
      trail: null,
      trailLen: 0,
      dogX: this.params.dog_start[0],
      dogY: this.params.dog_start[1],
      routeVersion: 0,
      target: -1,
      destination: -1,
      phase: -1,
      running: true,
      gatheredMask: this.mask,
      kind,
      sim: null,
      design: this.design,
      k: 0,
      sheepRadius: 0,
      // Several dogs: M, every dog's row (DogLayout) and trail (the renderer draws dog j from them when M > 1).
      dogs: settings.dogs,
      dogRows: null,
      dogTrails: new Array(settings.dogs).fill(null),
      // The proposed method for several dogs: each dog's route (views), drawn on the flock as it was at k = 0.
      dogRoutes: null,
    };
    if (kind === 'proposed' && settings.dogs > 1 && this.sim) {
      const rows = this.dogRows();
      this.scene.dogRoutes = Array.from({ length: settings.dogs }, (_, j) => this.dogRoute(rows, j));
      this.scene.routeXY = Float64Array.from(this.sheepXY()); // the positions the split was planned on (k = 0)
      this.scene.routeVersion = -1;
    }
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

  get designing() {
    return this.stage === 'design';
  }
  get running() {
    return this.stage === 'design' || (this.sim !== null && this.ss[S.Outcome] === Outcome.Running);
  }
  get k() {
    return this.sim ? this.ss[S.K] : 0;
  }

  /** Ends phase 1: the simulation along the designed route (the CLI's run for this seed). */
  startHerding() {
    this.attach(
      this.replan
        ? core.Simulation.replanning_from_design(this.design, undefined, this.replan)
        : core.Simulation.from_design(this.design, undefined),
    );
    this.stage = 'herd';
  }

  /** The re-plans so far: {count, steps (a Uint32Array view of their steps k)} (one reused object), or null
   *  unless re-planning. */
  replans() {
    if (!this.replan || !this.sim) return null;
    const ss = this.ss,
      r = this.replanView || (this.replanView = { count: 0, steps: null });
    r.count = ss[S.Replans];
    r.steps = this.v.replanSteps.get(ss[S.ReplanStepsPtr], r.count);
    return r;
  }

  /** The line about the last re-plan, rebuilt only when a re-plan has happened. */
  replanLine() {
    if (!this.replan || !this.sim) return '';
    const count = this.ss[S.Replans];
    if (count === this.replanSeen) return this.replanText;
    for (let i = Math.max(0, this.replanSeen); i < count; i++) {
      const r = this.sim.replan(i);
      if (r.adopted) this.lastReplanned = r.step;
    }
    this.replanSeen = count;
    if (count === 0) this.replanText = TEXT.replanNone;
    else {
      const last = this.sim.replan(count - 1);
      this.replanText = last.adopted
        ? TEXT.replanned(last.step, count)
        : TEXT.replanKept(last.step, count, this.lastReplanned);
    }
    return this.replanText;
  }

  /** Whether this side waits for its plan from the worker. */
  get waitingForPlan() {
    return this.offThread && this.stage === 'design' && !this.plan && !this.planError;
  }

  designStep(count) {
    if (this.offThread) {
      if (this.planError) throw this.planError;
      if (!this.plan) return true; // still planning in the worker
      this.attach(
        this.replan
          ? core.Simulation.replanning_from_plan(this.design, this.plan, undefined, this.replan)
          : core.Simulation.from_plan(this.design, this.plan, undefined),
      );
      this.stage = 'herd';
      return false;
    }
    const going = this.design.step(count);
    if (!going) this.startHerding();
    return going;
  }

  /** One iteration of the search; for RLS the move is kept for display (teach.js). A plan made in a worker is
   *  followed once it has arrived. */
  designStepOne() {
    if (this.offThread) return this.designStep(1);
    const going = this.design.step_one();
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

  /** Every dog's row (DogLayout.Stride values per dog: position, J_j, trail, target), or null before herding. */
  dogRows() {
    if (!this.sim) return null;
    const ss = this.ss;
    return this.v.dogRows.get(ss[S.DogsPtr], DL.Stride * ss[S.Dogs]);
  }

  /** A view of dog j's reserved trail (0-based; interleaved x, y, `rows[DL.Stride * j + DL.TrailLen]` values). */
  dogTrail(rows, j) {
    const o = DL.Stride * j;
    return this.v.dogTrails[j].get(rows[o + DL.TrailPtr], rows[o + DL.TrailLen], 2 * this.simConst.trailCapacity);
  }

  /** Dog j's planned route (0-based; a Uint32Array view of `rows[DL.Stride * j + DL.RouteLen]` sheep), under the
   *  proposed method for several dogs. */
  dogRoute(rows, j) {
    const o = DL.Stride * j;
    return this.v.dogRoutes[j].get(rows[o + DL.RoutePtr], rows[o + DL.RouteLen]);
  }

  /** W per iteration so far (a reused {data, len} object). */
  trace() {
    if (!this.design) return null;
    const t = this.traceSeries,
      ds = this.ds;
    if (this.offThread && this.sim) {
      // Planned in a worker: W before and after the solve.
      if (!this.planTrace) this.planTrace = Float64Array.of(this.designConst.initialCost, this.sim.route_cost());
      t.len = 2;
      t.data = this.planTrace;
      return t;
    }
    t.len = ds[D.TraceLen];
    t.data = this.v.trace.get(ds[D.TracePtr], t.len);
    return t;
  }

  /** J[0..=k] (a reused series object for the plot). */
  jTrail() {
    if (!this.sim) return null;
    const j = this.jSeries,
      ss = this.ss;
    j.len = ss[S.DistanceTrailLen];
    j.data = this.v.jtrail.get(ss[S.DistanceTrailPtr], j.len, this.simConst.trailCapacity);
    return j;
  }

  phaseName(names) {
    return this.stage === 'design' ? 'design' : names.phase[this.ss[S.Phase]];
  }

  /**
   * What the camera should show of this side: `all` (fit mode: the goal disk, S, the placement disk, every
   * sheep, the dog and its whole trail) and `core` (follow mode: the bulk of the flock and the dog).
   */
  bounds() {
    const p = this.params,
      all = this.all,
      c = this.core;
    all.reset();
    all.addPoint(p.goal[0], p.goal[1], Math.max(p.goal_radius, this.rInit));
    all.addPoint(p.dog_start[0], p.dog_start[1], 12);
    const xy = this.sheepXY();
    all.addPoints(xy, xy.length);
    c.reset();
    flockCore(xy, xy.length, 2 * p.interaction_radius, c, this.coreScratch);
    if (this.sim) {
      // Every dog and its whole trail (one dog: the paper's x_d[0..=k]).
      const rows = this.dogRows();
      for (let d = 0; d < this.dogs; d++) {
        const o = DL.Stride * d;
        const tl = rows[o + DL.TrailLen];
        const trail = this.dogTrail(rows, d);
        for (let j = this.trailScanned[d]; j + 1 < tl; j += 2) this.trailBox.addPoint(trail[j], trail[j + 1]);
        this.trailScanned[d] = tl;
        all.addPoint(rows[o + DL.X], rows[o + DL.Y], 12);
        c.addPoint(rows[o + DL.X], rows[o + DL.Y], 12);
      }
      all.union(this.trailBox);
    } else {
      c.addPoint(p.dog_start[0], p.dog_start[1], 12);
    }
    c.atLeast(4 * p.goal_radius);
    return this;
  }

  /**
   * Compares the sheep with the last drawn frame: records the biggest throw (see KICK_PER_STEP). The first
   * time, a sheep farther beyond the placement disk than the settling steps could carry it ordinarily was
   * thrown while the flock settled (before k = 0).
   */
  checkKicks() {
    const xy = this.sheepXY(),
      prev = this.prevXY;
    if (this.prevK < 0) {
      const p = this.params;
      let far = 0;
      for (let j = 0; j + 1 < xy.length; j += 2)
        far = Math.max(far, Math.hypot(xy[j] - p.goal[0], xy[j + 1] - p.goal[1]));
      const beyond = far - this.rInit;
      if (beyond > KICK_PER_STEP * p.settling_steps) this.kick = { d: beyond, steps: 0, k: 0 };
    }
    if (!this.sim) {
      if (this.prevK < 0) {
        prev.set(xy.subarray(0, prev.length));
        this.prevK = 0;
      }
      return;
    }
    const k = this.ss[S.K];
    const steps = k - this.prevK;
    if (this.prevK >= 0 && steps > 0) {
      let best = 0;
      for (let j = 0; j + 1 < xy.length; j += 2) {
        const dx = xy[j] - prev[j],
          dy = xy[j + 1] - prev[j + 1];
        const d2 = dx * dx + dy * dy;
        if (d2 > best) best = d2;
      }
      const d = Math.sqrt(best);
      if (d > KICK_PER_STEP * steps && (!this.kick || d > this.kick.d)) this.kick = { d, steps, k };
    }
    if (steps !== 0) {
      prev.set(xy.subarray(0, prev.length));
      this.prevK = k;
    }
  }

  /** Fills the reused scene object for the renderer (no allocation in steady state). */
  fillScene(waiting) {
    const s = this.scene;
    s.stage = this.stage;
    s.sheep = this.sheepXY();
    s.sheepLen = s.sheep.length;
    s.design = this.design;
    s.sim = this.sim;
    if (this.design) {
      const ds = this.ds;
      s.routeXY = this.designSheepXY();
      s.orderLen = ds[D.OrderLen];
      s.routeVersion = ds[D.Accepted];
      s.order = this.v.order.get(ds[D.OrderPtr], s.orderLen);
    }
    if (this.sim && this.offThread) {
      // The route the worker planned (the design on screen never ran).
      s.orderLen = this.sim.order_len();
      s.order = this.v.order.get(this.sim.order_ptr(), s.orderLen);
      s.routeVersion = -2;
    }
    if (this.sim && this.replan) {
      // Re-planning: the order followed now, on the positions it was (last) planned on; a new version per re-plan.
      const sim = this.sim;
      s.orderLen = sim.order_len();
      s.order = this.v.order.get(sim.order_ptr(), s.orderLen);
      s.routeXY = this.v.planned.get(sim.planned_positions_ptr(), sim.planned_positions_len());
      s.routeVersion = -3 - this.ss[S.Replans];
    }
    if (this.sim) {
      const ss = this.ss;
      s.trail = this.trail();
      s.trailLen = ss[S.TrailLen];
      s.dogX = ss[S.DogX];
      s.dogY = ss[S.DogY];
      if (this.dogs > 1) {
        const rows = this.dogRows();
        s.dogRows = rows;
        for (let d = 0; d < this.dogs; d++) s.dogTrails[d] = this.dogTrail(rows, d);
      }
      s.target = ss[S.Target];
      s.destination = ss[S.Destination];
      s.k = ss[S.K];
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
      if (key !== this.bannerKey) {
        // build the text once per change, not every frame
        this.bannerKey = key;
        const k = ss[S.K];
        if (outcome === Outcome.Success) {
          this.banner = TEXT.success(this.n, k);
          this.bannerGood = true;
        } else if (outcome === Outcome.Censored) {
          this.banner = TEXT.censored(k);
          this.bannerGood = false;
        } else if (waiting) {
          this.banner = TEXT.waiting(this.method);
          this.bannerGood = true;
        } else this.banner = '';
      }
    } else {
      this.banner = '';
      s.phase = -1;
      s.k = 0;
    }
    return s;
  }
}

/** Counts the sheep outside the world rectangle of `v`. */
function countOutside(xy, v) {
  let n = 0;
  for (let j = 0; j + 1 < xy.length; j += 2) {
    const x = xy[j],
      y = xy[j + 1];
    if (!(x >= v.x0 && x <= v.x1 && y >= v.y0 && y <= v.y1)) n++;
  }
  return n;
}

/** One stage element (canvas, banners, metrics) for a side. */
class Stage {
  constructor(container, kind, palette, camera, compare, solverKind, method = kind, dogs = 1) {
    const tpl = document.getElementById('stage-template');
    this.root = tpl.content.firstElementChild.cloneNode(true);
    this.root.dataset.side = kind;
    this.root.dataset.method = method;
    relabel(this.root); // the template's words, in the language on screen
    bind(this.root.querySelector('.stage-title'), TEXT.title(method));
    if (!compare) this.root.classList.add('single');
    container.appendChild(this.root);
    const canvas = this.root.querySelector('canvas');
    bind(canvas, TEXT.canvas(method), { attr: 'aria-label' });
    this.renderer = new StageRenderer(canvas, palette, camera);
    this.detach = attachPointer(canvas, camera, this.renderer.view);
    this.bannerEl = this.root.querySelector('.stage-banner');
    this.noticeEl = this.root.querySelector('.stage-notice');
    this.outsideEl = this.root.querySelector('.stage-outside');
    this.replanEl = this.root.querySelector('.stage-replan');
    this.root.querySelector('.m-replan').hidden = method !== 'replan';
    // Several dogs (issue 25): J_j of each dog after the team's J, each named by its number and colour.
    if (dogs > 1) {
      const after = this.root.querySelector('[data-metric="distance"]').parentElement;
      for (let j = dogs; j >= 1; j--) {
        const div = document.createElement('div'),
          dt = document.createElement('dt'),
          dd = document.createElement('dd'),
          key = document.createElement('span');
        div.className = 'm-dog';
        key.className = `key dog-key d${j}`;
        key.setAttribute('aria-hidden', 'true');
        const label = document.createElement('span');
        bind(label, TEXT.dogJ(j));
        dt.append(key, label);
        dd.dataset.metric = `distance-dog-${j}`;
        dd.textContent = '–';
        div.append(dt, dd);
        after.after(div);
      }
    }
    this.metrics = {};
    for (const el of this.root.querySelectorAll('[data-metric]')) this.metrics[el.dataset.metric] = el;
    // Phase 1's figures: the proposed method's; with several dogs the split is planned at once (no phase 1).
    if (kind !== 'proposed' || dogs > 1) for (const el of this.root.querySelectorAll('.m-design')) el.hidden = true;
    // The unit of phase 1's progress, by solver family: RLS iterations, two-opt rounds, or the one exact solve.
    bind(this.metrics.iteration.previousElementSibling, TEXT.unit(solverKind));
    this.last = {};
  }

  dispose() {
    this.detach();
    this.renderer.dispose();
    this.root.remove();
  }

  /**
   * Writes a metric (text only when it changed); `exact` goes to data-value (full precision), `id` (a core
   * name such as the phase's, the same in every language) to data-name.
   */
  set(name, text, exact, id) {
    const el = this.metrics[name];
    if (!el) return;
    if (this.last[name] !== text) {
      el.textContent = text;
      this.last[name] = text;
    }
    if (id !== undefined && el.dataset.name !== id) el.dataset.name = id;
    if (exact !== undefined) {
      const v = String(exact);
      if (el.dataset.value !== v) el.dataset.value = v;
    }
  }

  /** Shows `text` in the element `el` (hidden when empty), with `cls` as its variant class. */
  show(el, key, text, cls) {
    if (this.last[key] === text + cls) return;
    this.last[key] = text + cls;
    el.textContent = text;
    el.hidden = !text;
    if (cls !== undefined) el.dataset.tone = cls;
  }
}

class App {
  constructor(memory) {
    this.memory = memory;
    this.names = { phase: core.phase_names(), outcome: core.outcome_names() };
    this.palette = readPalette();
    this.camera = new Camera();
    this.sides = [];
    this.stages = [];
    this.playing = false;
    this.finishing = false;
    this.acc = 0;
    this.last = performance.now();
    this.holdUntil = 0;
    this.chunk = { design: 64, herd: 1 }; // adaptive batch sizes (about 1 ms of work each)
    this.stagesEl = document.getElementById('stages');
    this.wSeries = [];
    this.jSeriesList = [];
    this.wNoteCost = NaN;
    this.wNote = '';
    this.verdict = document.getElementById('verdict');
    this.progress = {
      root: document.getElementById('finish-status'),
      bar: document.getElementById('finish-progress'),
      text: document.getElementById('finish-text'),
      t0: 0,
      k0: 0,
    };
    this.wPlot = new LinePlot(document.getElementById('plot-w'), this.palette, {
      xLabel: TEXT.wUnit('rls'),
      empty: TEXT.wPlotEmpty,
    });
    this.jPlot = new LinePlot(document.getElementById('plot-j'), this.palette, {
      xLabel: TEXT.jX,
      empty: TEXT.jPlotEmpty,
      inset: 'proposed',
    });
    this.controls = new Controls(core, {
      apply: (s) => this.apply(s),
      play: () => this.togglePlay(),
      step: () => this.singleStep(),
      reset: () => this.reset(),
      finish: () => this.finish(),
      speed: (v) => {
        this.speed = v;
        this.acc = 0;
      },
      camera: this.camera,
      query: (q) => this.teach && this.teach.query(q),
    });
    this.teach = new Teach(core, this);
    this.speed = this.controls.defaults.speed;
    bind(document.getElementById('speed-help'), TEXT.speedHelp(ITERATIONS_PER_STEP, ROUNDS_PER_STEP));
    const media = window.matchMedia('(prefers-color-scheme: dark)');
    media.addEventListener('change', () => this.repaint());
    // A switch of language: every text written per frame is written again (the run itself is untouched).
    onLang(() => {
      for (const st of this.stages) {
        st.last = {};
        st.kick = undefined;
        st.outside = -1;
      }
      for (const s of this.sides) s.bannerKey = -1;
      this.verdict.dataset.done = '0';
      this.wNoteCost = NaN;
      this.dirty = true;
    });
    // Per-frame timings for the frame-time script (tests/e2e/bench/perf.mjs, through window.__sheepdog):
    // rAF deltas, the simulation part and the whole work of each frame, in ms (ring buffers).
    this.frameTimes = new Float64Array(1200);
    this.simTimes = new Float64Array(1200);
    this.workTimes = new Float64Array(1200);
    this.frameCount = 0;
    /** Frames in which the stages were drawn (a frame in which nothing changed draws nothing). */
    this.drawCount = 0;
    this.dirty = true;
    this.lastDraw = -Infinity;
    this.drawnCamera = -1;
    this.stepTime = 0;
  }

  repaint() {
    this.palette = readPalette();
    for (const st of this.stages) st.renderer.palette = this.palette;
    this.wPlot.palette = this.jPlot.palette = this.palette;
    this.dirty = true;
  }

  /**
   * Builds the runs for `settings`; if that fails, keeps the old run and returns the error (the core's carry
   * the field they concern in `error.field`).
   */
  apply(settings) {
    // The re-planning method is a proposed-kind run (design, then herding) that re-plans; compare puts FAT
    // beside the proposed or the re-planning method.
    // Strömbom's dog (issue 26) is its own kind, compared with FAT or (against=proposed) the proposed method.
    const other = settings.method === 'strombom' ? 'strombom' : 'proposed';
    // The baseline on the left, as FAT beside the proposed method.
    const pair = other === 'strombom' && settings.against === 'proposed' ? ['strombom', 'proposed'] : ['fat', other];
    const kinds = settings.compare ? pair : [settings.method === 'fat' ? 'fat' : other];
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
    this.stages = sides.map(
      (side) =>
        new Stage(
          this.stagesEl,
          side.kind,
          this.palette,
          this.camera,
          settings.compare,
          solverKind,
          side.method,
          side.dogs,
        ),
    );
    this.writeTeamLegend(settings.dogs);
    this.teach.attach(sides, this.stages);
    this.wPlot.opts.xLabel = TEXT.wUnit(solverKind);
    this.acc = 0;
    this.finishing = false;
    this.holdUntil = 0;
    this.camera.refit(); // a new run: fit at once
    this.verdict.textContent = '';
    this.verdict.className = 'verdict';
    this.progress.root.hidden = true;
    document.body.dataset.state = 'ready';
    this.dirty = true;
    return null;
  }

  /** The legend's line for several dogs: "Dog 1", "Dog 2", … each with its colour (hidden with one dog). */
  writeTeamLegend(m) {
    const item = document.getElementById('legend-team'),
      list = document.getElementById('legend-dogs');
    item.hidden = m <= 1;
    const items = [];
    for (let j = 1; j <= m && m > 1; j++) {
      const li = document.createElement('li'),
        key = document.createElement('span'),
        name = document.createElement('span');
      key.className = `key dog-key d${j}`;
      li.dataset.dog = String(j);
      bind(name, TEXT.legendDog(j));
      li.append(key, name);
      items.push(li);
    }
    list.replaceChildren(...items);
  }

  reset() {
    if (this.settings) this.apply(this.settings);
  }

  togglePlay() {
    this.playing = !this.playing;
    if (this.playing && !this.anyRunning()) {
      this.reset();
      this.playing = true;
    }
    this.finishing = false;
    this.progress.root.hidden = true;
    this.acc = 0;
    this.controls.setPlaying(this.playing);
    this.dirty = true;
  }

  finish() {
    if (!this.anyRunning()) return;
    this.finishing = true;
    this.playing = true;
    this.holdUntil = 0;
    this.progress.t0 = performance.now();
    this.progress.k0 = this.maxK();
    this.progress.root.hidden = false;
    this.controls.setPlaying(true);
  }

  anyRunning() {
    return this.sides.some((s) => s.running);
  }

  /** "Skip to herding": finishes the route search at once (its whole budget: the CLI's route) and starts herding. */
  skipDesign() {
    for (const s of this.sides) {
      if (!s.designing) continue;
      if (s.offThread)
        s.designStep(1); // never solved here: herding starts as soon as the worker's plan is in
      else {
        s.design.finish();
        s.startHerding();
      }
    }
    this.holdUntil = 0;
    this.acc = 0;
    this.dirty = true;
  }

  designing() {
    return this.sides.some((s) => s.designing);
  }
  maxK() {
    return this.sides.reduce((m, s) => Math.max(m, s.k), 0);
  }

  singleStep() {
    this.playing = false;
    this.finishing = false;
    this.progress.root.hidden = true;
    this.controls.setPlaying(false);
    if (this.designing()) {
      for (const s of this.sides) if (s.designing) s.designStepOne();
    } else {
      for (const s of this.sides) if (s.sim && s.running) s.sim.step();
    }
    this.dirty = true;
  }

  /** Runs `units` of phase-1 work (iterations or rounds) within `budget` ms; returns false if cut short. */
  runDesign(units, t0, budget) {
    if (!this.finishing && this.teach.oneMove(this.speed)) {
      // Slow speeds: one iteration at a time, each RLS move drawn (teach.js).
      for (; units > 0 && this.designing(); units--) for (const s of this.sides) if (s.designing) s.designStepOne();
      return true;
    }
    while (units > 0) {
      const c = Math.max(1, Math.min(units, Math.floor(this.chunk.design)));
      const t = performance.now();
      for (const s of this.sides) if (s.designing) s.designStep(c);
      const dt = performance.now() - t;
      this.chunk.design = Math.min(1e6, Math.max(1, dt > 0 ? c * (1 / dt) : this.chunk.design * 2));
      units -= c;
      if (!this.designing()) return true;
      if (performance.now() - t0 > budget) return units <= 0;
    }
    return true;
  }

  /** Runs `units` herding steps (each side in lockstep) within `budget` ms. */
  runHerd(units, t0, budget) {
    while (units > 0) {
      const c = Math.max(1, Math.min(units, Math.floor(this.chunk.herd)));
      const t = performance.now();
      for (const s of this.sides) if (s.sim && s.running) s.sim.advance(c);
      const dt = performance.now() - t;
      this.stepTime = dt / c;
      this.chunk.herd = Math.min(1e5, Math.max(1, dt > 0 ? c * (1 / dt) : this.chunk.herd * 2));
      units -= c;
      if (!this.anyRunning()) return true;
      if (performance.now() - t0 > budget) return units <= 0;
    }
    return true;
  }

  /** Phase-1 units per second: RLS iterations or two-opt rounds (ITERATIONS_PER_STEP or ROUNDS_PER_STEP per
   *  herding step; one per step at the slow speeds of teach.oneMove), or the one exact solve at once. */
  designRate() {
    const slot = this.controls.slotOf(this.settings.operator);
    if (slot === null) return Infinity;
    if (this.teach.oneMove(this.speed)) return this.speed;
    return this.speed * (slot === 'two-opt' ? ROUNDS_PER_STEP : ITERATIONS_PER_STEP);
  }

  /** The work of one frame; returns whether anything changed. */
  advance(dt, now) {
    const t0 = performance.now();
    const max = this.finishing || this.speed === Infinity;
    const budget = this.finishing ? FINISH_BUDGET_MS : BUDGET_MS;
    if (this.designing()) {
      // A plan being made in a worker: nothing to do here until it arrives (it asks for a redraw).
      if (this.sides.every((s) => !s.designing || s.waitingForPlan)) return false;
      const rate = max ? Infinity : this.designRate();
      let units;
      if (rate === Infinity) units = Number.MAX_SAFE_INTEGER;
      else {
        this.acc += dt * rate;
        units = Math.floor(this.acc);
        this.acc -= units;
      }
      if (units > 0 && !this.runDesign(units, t0, budget)) this.acc = 0;
      if (!this.designing()) {
        this.acc = 0;
        this.holdUntil = max ? 0 : now + HOLD_MS;
      }
      return units > 0;
    }
    if (now < this.holdUntil) return false;
    if (!this.anyRunning()) {
      this.playing = this.finishing = false;
      this.controls.setPlaying(false);
      this.progress.root.hidden = true;
      return true;
    }
    let units;
    if (max) units = Number.MAX_SAFE_INTEGER;
    else {
      this.acc += dt * this.speed;
      units = Math.floor(this.acc);
      this.acc -= units;
    }
    if (units > 0 && !this.runHerd(units, t0, budget)) this.acc = 0;
    return units > 0;
  }

  frame(now) {
    const dt = Math.min(0.1, Math.max(0, (now - this.last) / 1000));
    const slot = this.frameCount % this.frameTimes.length;
    this.frameTimes[slot] = now - this.last;
    this.last = now;
    const t0 = performance.now();
    if (this.playing && this.sides.length && this.advance(dt, now)) this.dirty = true;
    const t1 = performance.now();
    if (takeRedraw()) this.dirty = true;
    if (this.camera.version !== this.drawnCamera) this.dirty = true;
    for (const st of this.stages) if (st.renderer.dirtySize) this.dirty = true;
    // While running to the end, the stages are drawn a few times a second (the steps get the time).
    const throttled = this.finishing && this.anyRunning() && now - this.lastDraw < FINISH_DRAW_MS;
    if (this.dirty && !throttled) {
      this.dirty = false;
      this.lastDraw = now;
      this.draw(now);
    }
    this.simTimes[slot] = t1 - t0;
    this.workTimes[slot] = performance.now() - t0;
    this.frameCount++;
  }

  draw(now) {
    if (!this.sides.length) return;
    this.drawCount++;
    for (const st of this.stages) st.renderer.syncSize();
    // The camera looks at every side (compare: one scale for both panels, each centred on its own flock).
    const alls = this.viewAlls || (this.viewAlls = []),
      cores = this.viewCores || (this.viewCores = []);
    alls.length = 0;
    cores.length = 0;
    for (const side of this.sides) {
      side.bounds();
      alls.push(side.all);
      cores.push(side.core);
    }
    // In follow mode the camera eases towards the flock: keep drawing until it has arrived.
    if (this.camera.track(alls, cores, now) && this.camera.mode === 'follow') this.dirty = true;
    this.drawnCamera = this.camera.version;
    const waiting = this.designing();
    for (let i = 0; i < this.sides.length; i++) {
      const side = this.sides[i],
        st = this.stages[i];
      side.checkKicks();
      this.teach.beforeDraw(i);
      st.renderer.draw(side.fillScene(waiting && side.kind !== 'proposed'));
      st.show(st.bannerEl, 'banner', side.banner, side.bannerGood ? 'good' : 'bad');
      const kick = side.kick,
        following = this.camera.mode === 'follow';
      if (st.kick !== kick || st.following !== following) {
        st.kick = kick;
        st.following = following;
        st.show(st.noticeEl, 'notice', kick ? TEXT.kicked(kick.d, kick.steps, kick.k, following) : '', 'warn');
      }
      const outside = countOutside(side.sheepXY(), st.renderer.view);
      if (st.outside !== outside) {
        st.outside = outside;
        st.show(st.outsideEl, 'outside', outside ? TEXT.outside(outside) : '', '');
      }
      this.writeMetrics(side, st);
    }
    this.drawPlots();
    this.writeState();
    this.teach.afterDraw();
    if (this.finishing) this.writeProgress(now);
  }

  /** The "Run to end" progress: k of T, and the time left at the rate so far. */
  writeProgress(now) {
    const p = this.progress;
    const T = this.sides[0].params.max_steps;
    const k = this.maxK();
    const rate = (k - p.k0) / Math.max(1e-3, (now - p.t0) / 1000);
    p.bar.max = T;
    p.bar.value = k;
    p.text.textContent = String(TEXT.progress(k, T, rate > 0 && !this.designing() ? (T - k) / rate : NaN));
  }

  writeMetrics(side, st) {
    const phase = side.phaseName(this.names);
    st.set('phase', String(TEXT.phase(phase)), undefined, phase);
    if (side.offThread && side.sim) {
      // Planned in a worker: the plan's figures (exact: its one solve).
      const dc = side.designConst,
        w = side.sim.route_cost();
      st.set('iteration', fmt.int(dc.budget), dc.budget);
      st.set('cost', fmt.cost(w), w);
      st.set('accepted', fmt.int(dc.budget), dc.budget);
    } else if (side.design) {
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
      const outcome = this.names.outcome[ss[S.Outcome]];
      st.set('outcome', String(TEXT.outcome(outcome)), undefined, outcome);
      if (side.replan) {
        st.set('replans', fmt.int(ss[S.Replans]), ss[S.Replans]);
        st.show(st.replanEl, 'replan', side.replanLine(), '');
      }
      if (side.dogs > 1) {
        const rows = side.dogRows();
        for (let j = 0; j < side.dogs; j++) {
          const d = rows[DL.Stride * j + DL.Distance];
          st.set(`distance-dog-${j + 1}`, fmt.dist(d), d);
        }
      }
    } else {
      for (let j = 1; j <= side.dogs; j++) st.set(`distance-dog-${j}`, fmt.dist(0), 0);
      st.set('step', '0', 0);
      st.set('distance', fmt.dist(0), 0);
      st.set('in-goal', '–');
      st.set('gathered', '0');
      st.set('outcome', String(TEXT.outcome('designing')), undefined, 'designing');
      if (side.replan) {
        st.set('replans', '0', 0);
        st.show(st.replanEl, 'replan', '', '');
      }
    }
  }

  drawPlots() {
    const c = this.palette;
    let proposed = null;
    for (const s of this.sides) if (s.kind === 'proposed') proposed = s;
    if (proposed && proposed.design) {
      const t = proposed.trace();
      t.color = c.dog;
      const dc = proposed.designConst;
      const w = proposed.offThread && proposed.sim ? proposed.sim.route_cost() : proposed.ds[D.Cost];
      if (w !== this.wNoteCost || this.wNoteLang !== currentLang()) {
        this.wNoteCost = w;
        this.wNoteLang = currentLang();
        this.wNote = String(TEXT.wNote(w, dc.initialCost));
      }
      this.wSeries[0] = t;
      this.wSeries.length = 1;
      this.wPlot.draw(this.wSeries, dc.budget, this.wNote);
    } else {
      this.wSeries.length = 0;
      // FAT plans no route; the proposed method for several dogs plans its split at once (no W to follow).
      this.wPlot.opts.empty = proposed ? TEXT.wPlotTeam : TEXT.wPlotEmpty;
      this.wPlot.draw(this.wSeries, 1);
    }
    const series = this.jSeriesList;
    series.length = 0;
    let xMax = 0;
    for (const s of this.sides) {
      const j = s.jTrail();
      if (!j) continue;
      // The baseline's colour: FAT's, or Strömbom's beside the proposed method (against=proposed).
      const baseline = s.kind === 'fat' || (s.kind === 'strombom' && this.sides.length > 1 && s === this.sides[0]);
      j.color = baseline ? c.sheep : c.dog;
      j.label = this.sides.length > 1 ? String(TEXT.seriesLabel(s.method)) : undefined;
      j.key = s.kind;
      j.done = !s.running;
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
    const state = this.designing()
      ? 'design'
      : this.anyRunning()
        ? this.sides.some((s) => s.ss[S.K] > 0)
          ? 'herd'
          : 'ready'
        : 'done';
    if (document.body.dataset.state !== state) document.body.dataset.state = state;
    if (state !== 'done' || this.verdict.dataset.done === '1') {
      if (state !== 'done') this.verdict.dataset.done = '0';
      return;
    }
    this.verdict.dataset.done = '1';
    const sums = this.sides.map((s) => ({ ...s.sim.summary(), kind: s.kind, method: s.method }));
    let html = sums.map((r) => `<p>${escapeHtml(TEXT.line(r))}</p>`).join('');
    const fat = sums.find((r) => r.kind === 'fat'),
      prop = sums.find((r) => r.kind === 'proposed');
    if (fat && prop && fat.success && prop.success) {
      const saving = (1 - prop.distance / fat.distance) * 100;
      html += `<p class="saving">${TEXT.saving(saving)}</p>`;
    } else if (fat && prop && prop.success && !fat.success) {
      // FAT never finished: compare the two dogs at the moment the proposed one was done.
      const j = this.sides.find((s) => s.kind === 'fat').jTrail();
      const at = j.data[Math.min(prop.steps, j.len - 1)];
      html += `<p class="note">${TEXT.fatUnfinished(fat.steps, prop.steps, prop.distance, at)}</p>`;
    }
    this.verdict.innerHTML = html;
    this.verdict.className = 'verdict shown';
  }
}

/** The sweep view (?view=sweep, www/sweep.js) instead of the single run. */
async function startSweep() {
  document.body.dataset.view = 'sweep';
  const root = document.getElementById('sweep-view');
  root.hidden = false;
  const { startSweepView } = await import('./sweep.js');
  const view = await startSweepView(core, root);
  window.__sheepdog = { version: core.version(), sweep: view.handles(), longTasks };
  if (boot) boot.ready();
  document.body.dataset.ready = '1';
}

/** The teachers' guide (?view=guide, www/guide.js) instead of the single run. */
async function startGuide() {
  document.body.dataset.view = 'guide';
  const root = document.getElementById('guide');
  root.hidden = false;
  const { showGuide } = await import('./guide.js');
  await showGuide(root);
  if (boot) boot.ready();
  document.body.dataset.ready = '1';
}

/** The language menu in the header: every catalogue by its own name; a choice switches the page in place (the run
 *  goes on) and puts `lang=` in the address. */
function languageMenu() {
  const select = document.getElementById('lang-select');
  select.replaceChildren(
    ...LANGS.map((l) => {
      const o = document.createElement('option');
      o.value = l;
      o.lang = l;
      o.textContent = CATALOGUES[l].name;
      return o;
    }),
  );
  // Labelled in every language at once, so that anyone finds it.
  document.getElementById('lang-label').textContent = LANGS.map((l) => CATALOGUES[l].languageLabel).join(' / ');
  select.value = currentLang();
  select.addEventListener('change', async () => {
    // The other language's catalogue is fetched on the first switch to it.
    try {
      await switchLang(select.value);
    } catch (e) {
      console.error(e);
      select.value = currentLang();
      return;
    }
    const q = new URLSearchParams(location.search);
    q.set('lang', select.value);
    history.replaceState(
      history.state,
      '',
      `${location.pathname}?${q.toString().replaceAll('%2C', ',')}${location.hash}`,
    );
  });
}

/**
 * Loads the core: the build www/wasm-build.js picks, its glue module and its compiled module. www/boot.js has
 * started fetching and compiling the wasm while the scripts loaded (`boot.core`, with the progress bar); without
 * it (a page that does not load boot.js) it is compiled here. The compiled module goes to the workers too.
 */
async function loadCore() {
  const early = boot && boot.core;
  const build = early ? await wasmBuildUrl(early.build) : await wasmBuildUrl();
  // The sweep view needs the full module; the others run on the lean one (www/wasm-build.js), whose workers then
  // fetch the full one themselves (a URL for pool.js to hand them instead of the compiled module).
  const url = new URLSearchParams(location.search).get('view') === 'sweep' ? build.full : build.wasm;
  const [glue, module] = await Promise.all([import(build.js), early ? early.module : compileModule(url)]);
  useModule(url === build.full ? module : build.full, build);
  core = glue;
  ({ Outcome, SimulationSlot: S, DesignSlot: D, DogLayout: DL } = core);
  if (boot) boot.step('starting');
  return core.default({ module_or_path: module });
}

async function main() {
  const lang = chooseLang(location.search).lang;
  await loadLang(lang);
  setLang(lang);
  languageMenu();
  const wasm = await loadCore();
  setErrorContext(core);
  const view = new URLSearchParams(location.search).get('view');
  if (view === 'sweep') return startSweep();
  if (view === 'guide') return startGuide();
  const app = new App(wasm.memory);
  const search = location.search; // read before start() rewrites the address
  const { play } = app.controls.start(search);
  app.teach.start(search);
  if (view !== null && view !== 'run') {
    const before = app.controls.generalMessage();
    app.controls.showMessages({ ...app.controls.shownMessages, _: joined(TEXT.badView(view), before) }, true);
  }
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
      app.controls.showMessages({ _: TEXT.stopped(coreError(e)) });
    }
  };
  requestAnimationFrame(loop);
  requestRedraw();
  // For tests and the frame-time script: read-only handles (the page itself never uses them).
  window.__sheepdog = {
    version: core.version(),
    app,
    longTasks,
    /** The camera's mode, centre, zoom, visible rectangle and each stage's scale (CSS px per unit). */
    camera: () => app.camera.state(),
    /** How many times the stages were drawn (a frame in which nothing changed draws nothing). */
    drawCount: () => app.drawCount,
    /** The timings of the last `count` frames (oldest first). */
    frameStats(count = 300) {
      const cap = app.frameTimes.length,
        n = Math.min(count, app.frameCount, cap);
      const pick = (a) => Array.from({ length: n }, (_, i) => a[(app.frameCount - n + i) % cap]);
      return {
        frames: app.frameCount,
        drawn: app.drawCount,
        deltas: pick(app.frameTimes),
        sim: pick(app.simTimes),
        work: pick(app.workTimes),
        stepMs: app.stepTime,
      };
    },
  };
  if (boot) boot.ready();
  document.body.dataset.ready = '1';
}

main().catch((e) => {
  console.error(e);
  // One message at the top of the page (www/boot.js), never a half-built page; without boot.js, under the form.
  if (boot) {
    const kind = e && e.bootKind ? e.bootKind : 'start',
      why = String(coreError(e));
    let message;
    try {
      message = String(TEXT.bootFailed(kind, why));
    } catch {
      message = undefined;
    } // no catalogue yet
    boot.fail(kind, why, message);
  } else {
    const msg = document.getElementById('form-msg');
    if (msg) bind(msg, TEXT.noStart(coreError(e)));
  }
  document.body.dataset.ready = 'error';
});
