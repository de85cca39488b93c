// Teaching tools on top of the page: the force overlay, the inspector, the equation panel, phase 1 one move at
// a time, the planned route ahead in phase 2, and the lessons. main.js calls a few hooks (attach after a run is
// built, beforeDraw / afterDraw around each frame's drawing, oneMove for phase 1's pace); the drawing goes
// through two of the renderer's layers (render.js' addLayer: 'teach-beneath' under the sheep, 'teach-above'
// over them), with the stage's camera viewport as the world→screen transform. The page draws only when
// something changed, so every change of this module's own state (the overlay, the selection) asks for a
// redraw (requestRedraw).
//
// The terms are computed on demand: one Terms.compute per side and frame, and only while the overlay is on or
// the inspector looks at that side, and only when the state changed (a new k, a new run, another sheep). Every
// number drawn or shown comes from the core (www/pkg) through typed-array views; nothing here recomputes one.
//
// URL keys (this module's): overlay=forces|off, inspect=<sheep 1…N>|dog, lesson=<id>, lesson_step=<1…steps>,
// embed=1|0. A bad value is refused with a message next to its control, and the page starts without it.
//
// Every user-visible word is in TEXT (one place, for translation).

import {
  Phase,
  SimulationSlot as S,
  DesignSlot as D,
  TermsSlot as T,
  MoveSlot as M,
  Operator,
  JoinKind,
  Terms,
  TermsLayout,
  CommandLayout,
  DogLayout,
  check_agent,
  term_table,
} from './pkg/sheepdog.js';
import { View } from './views.js';
import { Inspector } from './inspector.js';
import { EquationPanel, SHEEP_TERM_EQ } from './equations.js';
import { LessonRunner } from './lesson.js';
import { SPEEDS } from './ui.js';
import { addLayer, requestRedraw } from './render.js';
import { rich, h, put } from './text.js';
import { msg, t, bind, formatBig, onLang } from './i18n.js';
import { coreError, codes } from './core-errors.js';
import {
  ARROW,
  arrowPx,
  readOverlayPalette,
  drawSheepForces,
  drawDogForces,
  drawNeighbourhood,
  selectRing,
  drawMove,
  drawRouteAhead,
  pick,
} from './overlay.js';

/** This module's messages (www/i18n/<lang>.js, under `teach`). */
const OPERATOR_NAMES = { [Operator.Exchange]: 'exchange', [Operator.Jump]: 'jump', [Operator.Reverse]: 'reverse' };
const TEXT = {
  forces: msg('teach.forces'),
  forcesTitle: msg('teach.forcesTitle'),
  skip: msg('teach.skip'),
  skipTitle: msg('teach.skipTitle'),
  overlayBad: (v) => msg('teach.overlayBad', { v: JSON.stringify(v) }),
  legend: {
    title: msg('teach.legend.title'),
    sheep: ['separation', 'alignment', 'cohesion', 'flight'].map((k) => msg(`teach.legend.sheep.${k}`)),
    sum: msg('teach.legend.sum'),
    dog: ['attraction', 'repulsion', 'push'].map((k) => msg(`teach.legend.dog.${k}`)),
    dogSum: msg('teach.legend.dogSum'),
    sheepHead: msg('teach.legend.sheepHead'),
    dogHead: msg('teach.legend.dogHead'),
    scale: msg('teach.legend.scale', { px: ARROW.pxPerDecade }),
    scaleLabel: msg('teach.legend.scaleLabel'),
    all: (n) => msg('teach.legend.all', { count: n }),
    subset: (shown, n, stride) =>
      msg('teach.legend.subset', { shown, n, second: 1 + stride, third: 1 + 2 * stride, count: stride }),
    design: msg('teach.legend.design'),
  },
  move: {
    operator: (op) => msg(`teach.move.operator.${OPERATOR_NAMES[op]}`),
    what: (op) => msg(`teach.move.what.${OPERATOR_NAMES[op]}`),
    line: (it, op, i, j, si, sj) => msg('teach.move.line', { it, op, i, j, si, sj }),
    delta: msg('teach.move.delta'),
    kept: msg('teach.move.kept'),
    rejected: msg('teach.move.rejected'),
    count: (kept, all) => msg('teach.move.count', { kept, count: all }),
    key: msg('teach.move.key'),
    hint: (max) => msg('teach.move.hint', { max }),
  },
  model: {
    badge: (model) => msg('teach.model.badge', { model }),
    what: msg('teach.model.what'),
  },
  next: {
    label: msg('teach.next.label'),
    value: (nu, n, sheep) => msg('teach.next.value', { pi: `π${sub(nu)}`, nu, n, sheep }),
    done: msg('teach.next.done'),
    tag: (nu, sheep) => t('teach.next.tag', { pi: `π${sub(nu)}`, sheep }),
  },
};

const SUBS = '₀₁₂₃₄₅₆₇₈₉';
function sub(n) {
  return String(n).replace(/\d/g, (d) => SUBS[d]);
}

/** The dog's names in every language (www/i18n/boot.js: 犬, 牧羊犬, …; there, not in the catalogues, since only the
 *  language on screen has its catalogue loaded), read as the core's "dog". */
const DOG_WORDS = Object.values(globalThis.SHEEPDOG_BOOT_TEXT).flatMap((b) => b.dogNames.split('|'));
/** A typed agent (the inspector's box, the URL, a lesson) as the core reads it: Unicode NFKC (full-width digits
 *  are ASCII), and the dog's Japanese names as "dog". The core still checks the result (check_agent). */
export function agentText(text) {
  const t = String(text).normalize('NFKC');
  return DOG_WORDS.includes(t.trim()) ? 'dog' : t;
}

/** The inspected dog's name in the URL: `dog` with one dog, `dog1` … `dogM` with several (agent −1 − j). */
function dogName(agent, m) {
  return m > 1 ? `dog${-agent}` : 'dog';
}

/** Phase 1 runs one RLS move per step (and draws it) at speeds up to this many steps per second. */
export const MOVE_SPEED_MAX = 5;
/** At most this many sheep get force arrows (every k-th sheep beyond). */
const MAX_ARROW_SHEEP = 150;
/** Click / tap reach, CSS px. */
const REACH = 16;

export class Teach {
  constructor(core, app) {
    this.core = core;
    this.app = app;
    this.memory = app.memory;
    this.overlay = false;
    this.sel = null; // {side, agent}: agent a sheep index (0-based) or −1 for the dog
    this.pendingInspect = null;
    this.per = []; // per side: views and the Terms object
    this.palette = readOverlayPalette();
    this.el = {
      overlay: document.getElementById('overlay'),
      overlayMsg: document.getElementById('overlay-msg'),
      skip: document.getElementById('skip'),
      legend: document.getElementById('force-legend'),
    };
    bind(this.el.overlay, TEXT.forces);
    bind(this.el.overlay, TEXT.forcesTitle, { attr: 'title' });
    bind(this.el.skip, TEXT.skip);
    bind(this.el.skip, TEXT.skipTitle, { attr: 'title' });
    // A switch of language: the canvas' labels (the next sheep's tag) are drawn again.
    onLang(() => requestRedraw());
    this.el.overlay.addEventListener('click', () => {
      this.setOverlay(!this.overlay);
      this.changed();
    });
    this.el.skip.addEventListener('click', () => app.skipDesign());
    this.buildLegend();
    this.wireEmbed();
    this.inspector = new Inspector(document.getElementById('inspector'), {
      pick: (text) => this.pickText(text),
      step: (d) => this.stepSheep(d),
      dog: () => this.nextDog(this.sel ? this.sel.side : 0),
      close: () => this.select(0, null),
    });
    this.equations = new EquationPanel(document.getElementById('equations-body'));
    this.lessons = new LessonRunner(
      {
        panel: document.getElementById('lesson'),
        select: document.getElementById('lesson-select'),
        msg: document.getElementById('lesson-msg'),
      },
      {
        run: (s, o) => this.runSettings(s, o),
        view: (v) => this.setView(v),
        metric: (name, side) => {
          const el = document.querySelector(`${side ? `[data-side="${side}"] ` : ''}[data-metric="${name}"]`);
          return el ? (el.dataset.name ?? el.textContent) : null;
        },
        metricText: (name, side) => {
          const el = document.querySelector(`${side ? `[data-side="${side}"] ` : ''}[data-metric="${name}"]`);
          return el ? el.textContent.trim() : null;
        },
        act: (what) => {
          if (what === 'step') app.singleStep();
          else if (what === 'finish') app.finish();
          else if (what === 'skip') app.skipDesign();
        },
        changed: () => this.changed(),
      },
    );
    window.matchMedia('(prefers-color-scheme: dark)').addEventListener('change', () => {
      this.palette = readOverlayPalette();
      requestRedraw();
    });
    // One pair of layers for every stage; the scene says which side it is (scene.teachIndex, set in prepare).
    addLayer('teach-beneath', (ctx, view, scene) => this.beneath(scene.teachIndex, ctx, view, scene), { order: -10 });
    addLayer('teach-above', (ctx, view, scene) => this.above(scene.teachIndex, ctx, view, scene), { order: 10 });
  }

  // ------------------------------------------------------------ URL and state

  /** Reads this module's URL keys (after the run is built): overlay, inspect, lesson. */
  start(search) {
    const q = new URLSearchParams(search);
    if (q.has('overlay')) {
      const v = q.get('overlay');
      if (v === 'forces' || v === 'off') {
        this.setOverlay(v === 'forces');
        this.showOverlayError('');
      } else this.showOverlayError(TEXT.overlayBad(v));
    }
    if (q.has('inspect')) this.pickText(q.get('inspect'), { fromUrl: true });
    if (q.has('embed')) {
      const v = q.get('embed').normalize('NFKC').trim();
      if (v === '1') document.body.dataset.embed = '1';
      else if (v !== '0') this.showOverlayError(msg('page.embedBad', { v: JSON.stringify(q.get('embed')) }));
    }
    if (q.has('lesson'))
      this.lessons.start(q.get('lesson'), q.has('lesson_step') ? q.get('lesson_step') : undefined, q);
    this.changed();
  }

  /** The "Embed" button: shows an <iframe> snippet of the run on screen (embed=1: the map, its controls and the
   *  lesson), ready to copy. */
  wireEmbed() {
    const button = document.getElementById('embed'),
      box = document.getElementById('embed-box');
    const code = document.getElementById('embed-code');
    if (!button) return;
    button.addEventListener('click', () => {
      const open = box.hidden;
      box.hidden = !open;
      button.setAttribute('aria-expanded', String(open));
      if (open) {
        code.value = this.embedSnippet();
        code.focus();
        code.select();
      }
    });
  }

  /** The <iframe> of the page as it is now, with embed=1. */
  embedSnippet() {
    const url = new URL(location.href);
    url.searchParams.set('embed', '1');
    url.hash = '';
    const esc = (v) => String(v).replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
    return `<iframe src="${esc(url.href)}" title="${esc(t('page.embedFrame'))}" width="100%" height="720" style="border:0" allowfullscreen></iframe>`;
  }

  showOverlayError(text) {
    put(this.el.overlayMsg, text);
    codes(this.el.overlayMsg, text);
    if (text) this.el.overlay.setAttribute('aria-invalid', 'true');
    else this.el.overlay.removeAttribute('aria-invalid');
  }

  /** Adds this module's keys to the page's URL query. */
  query(q) {
    if (this.overlay) q.set('overlay', 'forces');
    if (this.sel)
      q.set('inspect', this.sel.agent < 0 ? dogName(this.sel.agent, this.dogs()) : String(this.sel.agent + 1));
    this.lessons.query(q);
  }

  /** This module's state changed: the address, and a redraw (the page draws only on change). */
  changed() {
    this.app.controls.writeUrl();
    requestRedraw();
  }

  setOverlay(on) {
    this.overlay = on;
    this.el.overlay.setAttribute('aria-pressed', String(on));
    this.el.legend.hidden = !on;
    if (on) this.showOverlayError('');
  }

  setView(v) {
    if (v.overlay !== undefined) this.setOverlay(!!v.overlay);
    if (v.inspect === null) this.select(0, null);
    else if (v.inspect !== undefined) this.pickText(String(v.inspect));
  }

  /** Runs `s` (a full or partial settings object) as if typed into the form; `reset`: rebuild even if unchanged. */
  runSettings(s, { reset }) {
    const c = this.app.controls;
    const before = c.applied;
    const full = { ...c.defaults, ...(before || {}), ...s };
    c.fill(full);
    this.app.speed = SPEEDS[Number(c.el.speed.value)];
    this.app.playing = false;
    c.setPlaying(false);
    const ok = c.apply();
    if (!ok) return new Error(document.getElementById('form-msg').textContent || t('teach.badLesson'));
    if (reset && c.applied === before) this.app.reset();
    return null;
  }

  // ------------------------------------------------------------ selection

  /** M, the number of dogs of the run on screen. */
  dogs() {
    const sides = this.app.sides;
    return sides.length ? sides[0].dogs : 1;
  }

  /** Selects the next dog after the one selected (dog 1 when none is): D on the map, the inspector's button. */
  nextDog(side) {
    const m = this.dogs();
    const cur = this.sel && this.sel.agent < 0 ? -1 - this.sel.agent : -1;
    this.select(side, -1 - ((cur + 1) % m));
  }

  /** Selects `agent` (sheep index, −1 − j dog j (0-based), null none) on side `side`. */
  select(side, agent) {
    this.sel = agent === null ? null : { side, agent };
    this.inspector.showError('');
    if (!this.sel) this.inspector.clear();
    this.changed();
  }

  /** Reads a sheep number or "dog" (the box, the URL, a lesson) with the core's check. */
  pickText(text, { fromUrl = false } = {}) {
    const sides = this.app.sides;
    if (!sides.length) {
      this.pendingInspect = text;
      return null;
    }
    const n = sides[0].n,
      dogs = sides[0].dogs;
    let agent;
    try {
      agent = check_agent(agentText(text), n, dogs);
    } catch (e) {
      const m = coreError(e, { n, dogs });
      this.inspector.showError(m, text);
      if (fromUrl) {
        this.sel = null;
        this.inspector.clear();
        this.inspector.showError(m, text);
      }
      return String(m);
    }
    this.select(this.sel ? Math.min(this.sel.side, sides.length - 1) : 0, agent);
    return null;
  }

  stepSheep(delta) {
    const n = this.app.sides.length ? this.app.sides[0].n : 0;
    if (!n) return;
    const side = this.sel ? this.sel.side : 0;
    const cur = this.sel && this.sel.agent >= 0 ? this.sel.agent : delta > 0 ? -1 : 0;
    this.select(side, (cur + delta + n) % n);
  }

  // ------------------------------------------------------------ runs

  /** After main.js built the sides and stages of a run. */
  attach(sides, stages) {
    for (const p of this.per) if (p.terms) p.terms.free();
    this.per = sides.map((side, i) => this.prepare(side, stages[i], i));
    if (this.sel && (this.sel.side >= sides.length || this.sel.agent >= sides[0].n || this.sel.agent < -sides[0].dogs))
      this.select(0, null);
    this.inspector.setN(sides[0].n, sides[0].dogs);
    this.equations.setRun(
      sides.map((s) => s.kind),
      sides[0].params,
    );
    this.table = term_table(sides[0].params);
    if (this.pendingInspect !== null) {
      const t = this.pendingInspect;
      this.pendingInspect = null;
      this.pickText(t, { fromUrl: true });
    }
  }

  prepare(side, stage, index) {
    const m = this.memory;
    const p = {
      side,
      stage,
      terms: null,
      simRef: null,
      k: -1,
      listOf: -2,
      orderRef: null,
      v: {
        snap: new View(m, Float64Array),
        unweighted: new View(m, Float64Array),
        weighted: new View(m, Float64Array),
        vel: new View(m, Float64Array),
        counts: new View(m, Uint32Array),
        dog: new View(m, Float64Array),
        dogs: new View(m, Float64Array),
        commands: new View(m, Float64Array),
        list: new View(m, Uint32Array),
        move: new View(m, Float64Array),
        before: new View(m, Uint32Array),
        tried: new View(m, Uint32Array),
        order: new View(m, Uint32Array),
      },
      moveKey: '',
      nextKey: '',
      order: null,
      orderLen: 0,
      pos: null,
    };
    // The stage's extra lines: the RLS move (phase 1) and the next sheep of the route (phase 2).
    const head = stage.root.querySelector('.stage-head');
    const metric = (name) => h('span', { 'data-metric': name });
    p.moveEl = h('div', { class: 'move-line', hidden: '' });
    p.moveText = {
      line: h('span', { class: 'move-what' }),
      delta: metric('move-delta'),
      kept: metric('move-kept'),
      count: h('span', { class: 'move-count' }),
      what: h('span', { class: 'move-op' }),
      key: h('span', { class: 'move-key', text: TEXT.move.key }),
      i: metric('move-i'),
      j: metric('move-j'),
      it: metric('move-iteration'),
      accepted: metric('move-accepted'),
    };
    const t = p.moveText;
    for (const el of [t.i, t.j, t.it, t.accepted]) el.hidden = true;
    p.moveEl.append(
      h(
        'p',
        {},
        t.line,
        ' ',
        h('strong', {}, TEXT.move.delta, ' ', t.delta),
        ' → ',
        t.kept,
        '. ',
        t.count,
        t.i,
        t.j,
        t.it,
        t.accepted,
      ),
      h('p', { class: 'move-small' }, t.what, ' ', t.key),
    );
    p.hintEl = h('p', { class: 'move-hint', hidden: '' });
    head.append(p.moveEl, p.hintEl);
    // The model reading of the run, named on the stage, with a link to what it means (index.html #model-explain).
    const what = h('a', { href: '#model-explain', class: 'model-what', text: TEXT.model.what });
    what.addEventListener('click', (e) => {
      e.preventDefault();
      const box = document.getElementById('model-explain');
      box.open = true;
      box.scrollIntoView({ block: 'nearest' });
      box.querySelector('summary').focus({ preventScroll: true });
    });
    const badge = h(
      'p',
      { class: 'model-badge', 'data-metric': 'model', 'data-value': this.app.settings.model },
      h('span', { text: TEXT.model.badge(this.app.settings.model) }),
      ' — ',
      what,
    );
    head.querySelector('.stage-title').after(badge);
    if (side.kind === 'proposed') {
      const dd = h('dd', { 'data-metric': 'next', text: '–' });
      p.nextEl = dd;
      stage.root
        .querySelector('.metrics')
        .append(h('div', { class: 'm-next' }, h('dt', { text: TEXT.next.label }), dd));
    }
    // Input on the map: click / tap to inspect (camera.js' worldclick: a click that did not drag); keys when it
    // has focus.
    const canvas = stage.root.querySelector('canvas');
    canvas.tabIndex = 0;
    canvas.setAttribute('aria-describedby', 'canvas-hint');
    const keys = canvas.getAttribute('aria-keyshortcuts') || '';
    if (!keys.includes('Escape')) canvas.setAttribute('aria-keyshortcuts', `${keys} ArrowUp ArrowDown D Escape`.trim());
    canvas.addEventListener('worldclick', (e) => this.click(index, e.detail));
    canvas.addEventListener('keydown', (e) => this.canvasKey(index, e));
    side.scene.teachIndex = index;
    return p;
  }

  /** A click or tap on stage `index` at CSS point (cssX, cssY) of its canvas. */
  click(index, { cssX, cssY }) {
    const p = this.per[index],
      v = p.stage.renderer.view,
      side = p.side;
    const px = cssX * v.dpr,
      py = cssY * v.dpr;
    const xy = side.sheepXY();
    const dogX = side.sim ? side.ss[S.DogX] : side.params.dog_start[0];
    const dogY = side.sim ? side.ss[S.DogY] : side.params.dog_start[1];
    let hit = pick(v, xy, side.n, dogX, dogY, px, py, REACH * v.dpr);
    const rows = side.dogs > 1 ? side.dogRows() : null;
    if (rows) {
      // Several dogs: the nearest of every dog and sheep within reach (a dog wins a tie).
      const d2 = (x, y) => (v.sx(x) - px) ** 2 + (v.sy(y) - py) ** 2;
      let best = hit === null ? (REACH * v.dpr) ** 2 : hit >= 0 ? d2(xy[2 * hit], xy[2 * hit + 1]) : d2(dogX, dogY);
      for (let j = 0; j < side.dogs; j++) {
        const o = DogLayout.Stride * j;
        const d = d2(rows[o + DogLayout.X], rows[o + DogLayout.Y]);
        if (d <= best) {
          best = d;
          hit = -1 - j;
        }
      }
    }
    if (hit !== null) this.select(index, hit);
  }

  canvasKey(index, e) {
    if (e.ctrlKey || e.metaKey || e.altKey || e.shiftKey) return; // Shift + arrows pan the view (ui.js)
    if (e.key === 'ArrowDown' || e.key === 'ArrowUp') {
      e.preventDefault();
      if (!this.sel || this.sel.side !== index) this.sel = { side: index, agent: this.sel ? this.sel.agent : -1 };
      this.stepSheep(e.key === 'ArrowDown' ? 1 : -1);
    } else if (e.key === 'd' || e.key === 'D') {
      this.nextDog(index);
    } else if (e.key === 'Escape') {
      this.select(index, null);
    }
  }

  /** Whether phase 1 runs (and draws) one RLS move per step at this speed. */
  oneMove(speed) {
    return speed <= MOVE_SPEED_MAX;
  }

  // ------------------------------------------------------------ per frame

  /** Brings side `i`'s terms up to date if the overlay or the inspector needs them (one compute per change). */
  beforeDraw(i) {
    const p = this.per[i];
    if (!p) return;
    const side = p.side;
    const inspected = this.sel && this.sel.side === i;
    if (!side.sim || !(this.overlay || inspected)) return;
    const k = side.ss[S.K];
    const listOf = inspected && this.sel.agent >= 0 ? this.sel.agent : -1;
    if (p.simRef === side.sim && p.k === k && p.listOf === listOf) return;
    if (!p.terms) p.terms = new Terms();
    p.terms.compute(side.sim, listOf >= 0 ? listOf : undefined);
    p.simRef = side.sim;
    p.k = k;
    p.listOf = listOf;
  }

  /** Whether side `i`'s terms are those of its current state. */
  fresh(p) {
    return !!(p.terms && p.simRef === p.side.sim && p.k === p.side.ss[S.K]);
  }

  /** The terms' snapshot and views of side p (call only when fresh). */
  views(p) {
    const v = p.v,
      s = v.snap.get(p.terms.snapshot_ptr(), p.terms.snapshot_len());
    const n = s[T.SheepLen];
    return {
      snap: s,
      slots: T,
      unweighted: v.unweighted.get(s[T.UnweightedPtr], TermsLayout.SheepStride * n),
      weighted: v.weighted.get(s[T.WeightedPtr], TermsLayout.SheepStride * n),
      velocities: v.vel.get(s[T.VelocitiesPtr], 2 * n),
      counts: v.counts.get(s[T.NeighbourCountsPtr], n),
      dog: v.dog.get(s[T.DogPtr], TermsLayout.DogLen),
      // Several dogs: each dog's terms (TermsLayout.DogLen per dog) and command (CommandLayout.Stride per dog).
      dogs: v.dogs.get(s[T.DogsPtr], TermsLayout.DogLen * s[T.Dogs]),
      commands: v.commands.get(s[T.CommandsPtr], CommandLayout.Stride * s[T.Dogs]),
      m: s[T.Dogs],
      list: v.list.get(s[T.NeighbourListPtr], s[T.NeighbourListLen]),
      listLen: s[T.NeighbourListLen],
      n,
    };
  }

  /** The planned order of side p's simulation (proposed), read once per simulation. */
  order(p) {
    const sim = p.side.sim;
    if (!sim || p.side.kind !== 'proposed') return null;
    if (p.orderRef !== sim) {
      p.orderRef = sim;
      p.orderLen = sim.order_len();
      p.orderPtr = sim.order_ptr();
    }
    return p.v.order.get(p.orderPtr, p.orderLen);
  }

  /** The last RLS move of side p's design, or null when none is to be shown. */
  move(p) {
    const d = p.side.design;
    if (!d || p.side.stage !== 'design') return null;
    const m = p.v.move.get(d.move_snapshot_ptr(), d.move_snapshot_len());
    return m[M.Drawn] === 1 ? m : null;
  }

  /** Drawn under the sheep: the candidate move (phase 1), the route ahead (phase 2), the inspected neighbourhood. */
  beneath(i, ctx, r, scene) {
    const p = this.per[i];
    if (!p) return;
    const side = p.side,
      pal = this.palette,
      dotR = scene.sheepRadius || 3 * r.dpr;
    const xy = side.sheepXY();
    const m = this.move(p);
    if (m) {
      const len = m[M.OrderLen];
      const before = p.v.before.get(m[M.BeforePtr], len),
        tried = p.v.tried.get(m[M.TriedPtr], len);
      drawMove(
        ctx,
        r,
        pal,
        xy,
        side.params,
        before,
        tried,
        len,
        m[M.I],
        m[M.J],
        { i: `i = ${m[M.I] + 1}`, j: `j = ${m[M.J] + 1}` },
        dotR,
      );
    }
    if (side.sim) {
      const order = this.order(p);
      const ss = side.ss;
      const nu = ss[S.Nu];
      if (order && nu >= 1 && nu <= p.orderLen && ss[S.Outcome] === 0) {
        drawRouteAhead(
          ctx,
          r,
          pal,
          xy,
          order,
          p.orderLen,
          nu - 1,
          ss[S.DogX],
          ss[S.DogY],
          side.params,
          TEXT.next.tag(nu, order[nu - 1] + 1),
          dotR,
        );
      }
    }
    if (this.sel && this.sel.side === i && this.sel.agent >= 0) {
      const a = this.sel.agent;
      const t = this.fresh(p) ? this.views(p) : null;
      drawNeighbourhood(ctx, r, pal, xy, a, side.params.interaction_radius, t && t.list, t ? t.listLen : 0, dotR);
    }
  }

  /** Drawn over everything: the force arrows and the dog's ring. */
  above(i, ctx, r, scene) {
    const p = this.per[i];
    if (!p) return;
    const side = p.side,
      pal = this.palette;
    if (this.overlay && this.fresh(p)) {
      const t = this.views(p);
      const stride = t.n > MAX_ARROW_SHEEP ? Math.ceil(t.n / MAX_ARROW_SHEEP) : 1;
      const extra = this.sel && this.sel.side === i ? this.sel.agent : -1;
      drawSheepForces(ctx, r, pal, side.sheepXY(), t.weighted, t.velocities, t.n, stride, extra);
      if (t.m > 1) {
        const rows = side.dogRows();
        for (let j = 0; j < t.m; j++) {
          const o = DogLayout.Stride * j;
          const dl = TermsLayout.DogLen;
          drawDogForces(
            ctx,
            r,
            pal,
            rows[o + DogLayout.X],
            rows[o + DogLayout.Y],
            t.dogs.subarray(dl * j, dl * (j + 1)),
          );
        }
      } else drawDogForces(ctx, r, pal, side.ss[S.DogX], side.ss[S.DogY], t.dog);
    }
    if (this.sel && this.sel.side === i && this.sel.agent < 0) {
      const [x, y] = this.dogAt(side, -1 - this.sel.agent);
      selectRing(ctx, r, pal, r.sx(x), r.sy(y), Math.max((scene.sheepRadius || 3 * r.dpr) * 1.35, 4.5 * r.dpr));
    }
  }

  /** Dog j's position (0-based) on `side`: its start before herding. */
  dogAt(side, j) {
    if (side.sim && side.dogs > 1) {
      const rows = side.dogRows(),
        o = DogLayout.Stride * j;
      return [rows[o + DogLayout.X], rows[o + DogLayout.Y]];
    }
    if (side.sim) return [side.ss[S.DogX], side.ss[S.DogY]];
    return side.params.dog_start;
  }

  /** After the frame's drawing: the inspector, the stage lines, the legend, the equations, the lesson. */
  afterDraw() {
    const sides = this.app.sides;
    if (!sides.length) return;
    let anyDesign = false;
    for (let i = 0; i < this.per.length; i++) {
      const p = this.per[i];
      if (p.side.stage === 'design') anyDesign = true;
      this.writeMove(p);
      this.writeNext(p);
    }
    if (this.el.skip.hidden === anyDesign) this.el.skip.hidden = !anyDesign;
    this.writeInspector();
    this.writeLegend();
    this.writeEquations();
    this.lessons.tick();
  }

  writeMove(p) {
    const m = this.move(p);
    const designing = p.side.stage === 'design' && p.side.design;
    const rls = designing && this.app.controls.kinds[this.app.settings.operator] === 'rls';
    if (p.hintEl.hidden === !!(rls && !m)) p.hintEl.hidden = !(rls && !m);
    if (rls && !m) put(p.hintEl, TEXT.move.hint(MOVE_SPEED_MAX));
    if (!m) {
      if (!p.moveEl.hidden) p.moveEl.hidden = true;
      return;
    }
    const key = `${m[M.Iteration]}`;
    if (p.moveEl.hidden) p.moveEl.hidden = false;
    if (key === p.moveKey) return;
    p.moveKey = key;
    const t = p.moveText,
      op = m[M.Operator],
      kept = m[M.Kept] === 1;
    put(
      t.line,
      TEXT.move.line(m[M.Iteration], TEXT.move.operator(op), m[M.I] + 1, m[M.J] + 1, m[M.SheepI] + 1, m[M.SheepJ] + 1),
    );
    const d = m[M.Delta];
    put(t.delta, (d > 0 ? '+' : '') + d.toFixed(2).replace('-', '−'), String(d));
    put(t.kept, kept ? TEXT.move.kept : TEXT.move.rejected, kept ? 'kept' : 'rejected');
    put(t.count, TEXT.move.count(m[M.Accepted], m[M.Iteration]));
    put(t.what, TEXT.move.what(op));
    put(t.i, '', String(m[M.I] + 1));
    put(t.j, '', String(m[M.J] + 1));
    put(t.it, '', String(m[M.Iteration]));
    put(t.accepted, '', String(m[M.Accepted]));
    p.moveEl.classList.toggle('kept', kept);
  }

  writeNext(p) {
    if (!p.nextEl) return;
    const side = p.side;
    let text = '–',
      value = '';
    if (side.sim) {
      const order = this.order(p);
      const nu = side.ss[S.Nu];
      if (order && nu >= 1 && nu <= p.orderLen) {
        text = TEXT.next.value(nu, p.orderLen, order[nu - 1] + 1);
        value = String(order[nu - 1] + 1);
      } else if (nu > p.orderLen) text = TEXT.next.done;
    }
    const key = `${text}|${value}`;
    if (key === p.nextKey) return;
    p.nextKey = key;
    put(p.nextEl, text, value);
  }

  writeInspector() {
    const sel = this.sel;
    if (!sel) return;
    const p = this.per[sel.side];
    if (!p) return;
    const side = p.side;
    const t = this.fresh(p) ? this.views(p) : null;
    const compare = this.per.length > 1;
    const k = side.sim ? side.ss[S.K] : 0;
    if (sel.agent >= 0) {
      this.inspector.showSheep(sel.agent, {
        n: side.n,
        side: side.kind,
        compare,
        k,
        xy: side.sheepXY(),
        terms: t,
        params: side.params,
        table: this.table,
        routePos: this.routePosition(p, sel.agent),
        gathered: !!(side.mask && side.mask[sel.agent]),
      });
    } else {
      // Dog j (0-based); with several dogs its own terms, command and J_j.
      const j = -1 - sel.agent;
      const [dogX, dogY] = this.dogAt(side, j);
      let terms = t,
        distance = NaN;
      if (side.dogs > 1 && t && t.m > 1) {
        const dl = TermsLayout.DogLen,
          c = CommandLayout.Stride * j;
        terms = {
          ...t,
          dog: t.dogs.subarray(dl * j, dl * (j + 1)),
          command: {
            target: t.commands[c + CommandLayout.Target],
            nearest: t.commands[c + CommandLayout.Nearest],
            pushX: t.commands[c + CommandLayout.PushX],
            pushY: t.commands[c + CommandLayout.PushY],
            // this dog's own phase, ν and join test (the proposed method for several dogs)
            phase: t.commands[c + CommandLayout.Phase],
            phaseName: this.app.names.phase[t.commands[c + CommandLayout.Phase]] ?? null,
            nu: t.commands[c + CommandLayout.Nu],
            pushEquation: t.commands[c + CommandLayout.PushEquation],
            resting: t.commands[c + CommandLayout.Resting] === 1,
            joinKind: t.commands[c + CommandLayout.JoinKind],
            joinFarthest: t.commands[c + CommandLayout.JoinFarthest],
            joinDistance: t.commands[c + CommandLayout.JoinDistance],
            joinRadius: t.commands[c + CommandLayout.JoinRadius],
            joinPassed: t.commands[c + CommandLayout.JoinPassed],
          },
        };
      }
      if (side.dogs > 1) distance = side.sim ? side.dogRows()[DogLayout.Stride * j + DogLayout.Distance] : 0;
      this.inspector.showDog({
        side: side.kind,
        compare,
        k,
        n: side.n,
        params: side.params,
        table: this.table,
        dogX,
        dogY,
        dog: j,
        dogs: side.dogs,
        distance,
        phaseName: side.phaseName(this.app.names),
        terms,
        replans: side.replans(),
      });
    }
  }

  /** Sheep `a`'s position (1-based) in the route on screen: the design's current order, or the plan; 0 if none. */
  routePosition(p, a) {
    const side = p.side;
    let order, len;
    if (side.stage === 'design' && side.design) {
      const ds = side.ds;
      len = ds[D.OrderLen];
      order = p.v.order.get(ds[D.OrderPtr], len);
    } else {
      order = this.order(p);
      len = p.orderLen;
    }
    if (!order) return 0;
    for (let q = 0; q < len; q++) if (order[q] === a) return q + 1;
    return 0;
  }

  buildLegend() {
    const L = TEXT.legend;
    const row = (cls, text) => h('li', {}, h('span', { class: `fkey ${cls}` }), rich(text));
    const sheep = h(
      'ul',
      {},
      ...L.sheep.map((t, i) => row(`f-${['separation', 'alignment', 'cohesion', 'flight'][i]}`, t)),
      row('f-sum', L.sum),
    );
    const dog = h(
      'ul',
      {},
      ...L.dog.map((t, i) => row(`f-${['attraction', 'repulsion', 'push'][i]}`, t)),
      row('f-dog-sum', L.dogSum),
    );
    // The scale: one arrow per tick, lengths from the same function the canvas uses.
    const ns = 'http://www.w3.org/2000/svg';
    const svg = document.createElementNS(ns, 'svg');
    const width = arrowPx(ARROW.ticks[ARROW.ticks.length - 1]) + 60;
    svg.setAttribute('viewBox', `0 0 ${width} ${ARROW.ticks.length * 16 + 4}`);
    svg.setAttribute('role', 'img');
    bind(svg, L.scaleLabel, { attr: 'aria-label' });
    svg.classList.add('arrow-scale');
    ARROW.ticks.forEach((v, k) => {
      const y = 10 + 16 * k,
        len = arrowPx(v);
      const line = document.createElementNS(ns, 'path');
      line.setAttribute('d', `M4 ${y} h${len} m0 0 l-4 -2.5 m4 2.5 l-4 2.5`);
      const label = document.createElementNS(ns, 'text');
      label.setAttribute('x', String(len + 10));
      label.setAttribute('y', String(y + 4));
      label.textContent = formatBig(v);
      svg.append(line, label);
    });
    this.el.subset = h('p', { class: 'help', id: 'force-subset', 'data-metric': 'arrow-sheep' });
    this.el.legend.replaceChildren(
      h('h2', { text: L.title }),
      h('h3', { text: L.sheepHead }),
      sheep,
      h('h3', { text: L.dogHead }),
      dog,
      h('figure', { class: 'arrow-scale-box' }, svg, h('figcaption', { class: 'help', text: L.scale })),
      this.el.subset,
    );
  }

  writeLegend() {
    if (!this.overlay || !this.per.length) return;
    const p = this.per[0];
    const n = p.side.n;
    let text, value;
    if (!p.side.sim) {
      text = TEXT.legend.design;
      value = '0';
    } else if (n > MAX_ARROW_SHEEP) {
      const stride = Math.ceil(n / MAX_ARROW_SHEEP);
      const shown = Math.ceil(n / stride);
      text = TEXT.legend.subset(shown, n, stride);
      value = String(shown);
    } else {
      text = TEXT.legend.all(n);
      value = String(n);
    }
    put(this.el.subset, text, value);
  }

  writeEquations() {
    const drawn = [],
      inspected = [];
    const p0 = this.per[0];
    const phaseOf = (p) => (this.fresh(p) ? this.views(p).snap[T.Phase] : -1);
    const pushEq = (p) => (this.fresh(p) ? this.views(p).snap[T.PushEquation] : 14);
    if (this.overlay && p0 && p0.side.sim) drawn.push(3, ...SHEEP_TERM_EQ, 11, 12, 13, pushEq(p0));
    if (this.sel) {
      const p = this.per[this.sel.side];
      if (p && this.sel.agent >= 0) inspected.push(1, 3, ...SHEEP_TERM_EQ);
      else if (p && p.side.sim) {
        const ph = phaseOf(p);
        inspected.push(11, 12, 13, pushEq(p));
        if (ph === Phase.Gather) inspected.push(24, 25);
        else if (ph === Phase.Approach) inspected.push(25);
        else inspected.push(15, 16);
        if (this.fresh(p)) {
          const j = this.views(p).snap[T.JoinKind];
          if (j === JoinKind.Capture) inspected.push(19);
          if (j === JoinKind.Gather) inspected.push(21);
        }
      }
    }
    this.equations.highlight(drawn, inspected);
  }
}

export { TEXT as TEACH_TEXT };
