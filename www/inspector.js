// The inspector: what moves one agent (a sheep or the dog) in the step it takes next, as text.
//
// It is the text alternative for the selected agent: every number it shows is the core's (read by teach.js from
// the wasm Terms views; nothing is recomputed here), and each is an element with a data-metric name and, in
// data-value, the exact value: a vector as "x y" (JavaScript's shortest round-trip form of each f64, the same
// numbers `sheepdog step --terms` prints), a count, or a sheep number. Sheep are numbered 1…N as in the paper
// (the core's 0-based index + 1) everywhere the page shows them.
//
//   sheep: term-separation, term-alignment, term-cohesion, term-flight (data-value: the unweighted v_i,l;
//          data-weighted: K_sl v_i,l), velocity (v_i[k]), neighbours (|S_i|), position, inspect-k
//   dog:   dog-attraction, dog-repulsion, dog-push (unweighted; data-weighted), dog-velocity (v_d[k]), target,
//          nearest (sheep numbers), push-point, join-test (capture | gather | none), join-distance, join-radius,
//          join-passed, inspect-k; for the re-planning method also replans (the count; data-steps: the step k
//          of each re-plan, space-separated)
//
// Every user-visible word is in TEXT (one place, for translation).

import { Phase, JoinKind, StrombomMode, TermsLayout as L } from './pkg/sheepdog.js';
import { rich, putRich, h, put } from './text.js';
import { msg } from './i18n.js';
import { codes } from './core-errors.js';

/** This module's messages (www/i18n/<lang>.js, under `inspector`). */
const TEXT = {
  title: msg('inspector.title'),
  pickLabel: (n) => msg('inspector.pickLabel', { n }),
  pickLabelDogs: (n, m) => msg('inspector.pickLabelDogs', { n, m }),
  prev: msg('inspector.prev'),
  next: msg('inspector.next'),
  dog: msg('inspector.dog'),
  close: msg('inspector.close'),
  hint: msg('inspector.hint'),
  numbering: msg('inspector.numbering'),
  sheepTitle: (i, side, facts) =>
    msg(facts.length ? 'inspector.sheepTitleFacts' : 'inspector.sheepTitle', { i, side, facts }),
  dogTitle: (side) => msg('inspector.dogTitle', { side }),
  // Several dogs (issue 25): which dog, and its J_j.
  dogTitleOf: (j, m, side) => msg('inspector.dogTitleOf', { j, m, side }),
  dogDistance: (j) => msg('inspector.dogDistance', { j }),
  side: (compare, side) => (compare ? msg(`inspector.side.${side}`) : ''),
  replans: (count, steps, more) =>
    count === 0
      ? msg('inspector.replansNone')
      : msg(more ? 'inspector.replansMore' : 'inspector.replans', { count, steps, more }),
  routePos: (p, n) => msg('inspector.routePos', { p, n, pi: `π${sub(p)}` }),
  gathered: msg('inspector.gathered'),
  atStep: (k) => msg('inspector.atStep', { k, next: k + 1 }),
  position: msg('inspector.position'),
  dogPosition: msg('inspector.dogPosition'),
  neighbours: msg('inspector.neighbours'),
  neighbourList: (r, list, more) =>
    msg(!list.length ? 'inspector.neighbourNone' : more ? 'inspector.neighbourMore' : 'inspector.neighbourList', {
      r,
      list,
      more,
    }),
  head: ['term', 'unweighted', 'weighted'].map((k) => msg(`inspector.head.${k}`)),
  sheepTerms: (name) => msg(`inspector.sheepTerms.${name}`),
  dogTerms: (name) => msg(`inspector.dogTerms.${name}`),
  eq: (n) => msg('inspector.eq', { n }),
  velocity: msg('inspector.velocity'),
  velocityCapped: (cap) => msg('inspector.velocityCapped', { cap }),
  dogVelocity: msg('inspector.dogVelocity'),
  size: (s) => msg('inspector.size', { s }),
  vectorSize: (v, s) => msg('inspector.vectorSize', { v, s }),
  target: (key, sheep) => msg(`inspector.target.${key}`, { sheep }),
  nearest: (key, sheep) => msg(`inspector.nearest.${key}`, { sheep }),
  targetLabel: msg('inspector.targetLabel'),
  nearestLabel: msg('inspector.nearestLabel'),
  pushLabel: msg('inspector.pushLabel'),
  pushPoint: (eq, v) => msg(eq === 26 ? 'inspector.pushPoint.route' : 'inspector.pushPoint.goal', { v }),
  // Strömbom's dog (issue 26): its target point, its mode and f(N).
  strombomPoint: (v) => msg('inspector.pushPoint.strombom', { v }),
  strombomMode: (mode, f, stopped) =>
    msg(`inspector.strombom.${mode === StrombomMode.Collect ? 'collect' : 'drive'}${stopped ? 'Stopped' : ''}`, { f }),
  phase: (name, nu, n) =>
    nu > 0
      ? msg(nu > n ? 'inspector.phaseAllJoined' : 'inspector.phaseNu', {
          phase: msg(`main.phase.${name}`),
          nu: Math.min(nu, n),
        })
      : msg('inspector.phase', { phase: msg(`main.phase.${name}`) }),
  join: {
    none: msg('inspector.join.none'),
    capture: (d, r, passed) => msg(passed ? 'inspector.join.capturePassed' : 'inspector.join.capture', { d, r }),
    gather: (d, r, who, passed) => msg(passed ? 'inspector.join.gatherPassed' : 'inspector.join.gather', { d, r, who }),
  },
  noForces: msg('inspector.noForces'),
  // several dogs (issue 25): a dog of the proposed method's team whose sheep are all home
  resting: msg('inspector.resting'),
  waitingDog: msg('inspector.waitingDog'),
};

const SUPERS = '⁰¹²³⁴⁵⁶⁷⁸⁹';
const SUBS = '₀₁₂₃₄₅₆₇₈₉';
function sub(n) {
  return String(n).replace(/\d/g, (d) => SUBS[d]);
}

/** A number for reading: 4 significant digits, × 10ⁿ outside 0.001 … 99 999, a true minus sign. */
export function num(v) {
  if (!Number.isFinite(v)) return String(v);
  if (v === 0) return '0';
  const a = Math.abs(v);
  let s;
  if (a >= 1e5 || a < 1e-3) {
    const [m, e] = v.toExponential(2).split('e');
    s = `${m} × 10${e
      .replace('+', '')
      .replace('-', '⁻')
      .replace(/\d/g, (d) => SUPERS[d])}`;
  } else {
    s = String(Number(v.toPrecision(4)));
  }
  return s.replace('-', '−');
}

/** A symbol such as "v_i,1" or "K_s1" as an element with a subscript. */
function symbol(text, cls) {
  const [base, low] = text.split('_');
  const el = h('span', { class: cls }, base);
  if (low) el.append(h('sub', { text: low }));
  return el;
}

const vec = (x, y) => `(${num(x)}, ${num(y)})`;
/** The exact value of an f64: the shortest text that reads back to it (with the sign of −0 kept). */
const f64 = (v) => (Object.is(v, -0) ? '-0' : String(v));
const exact = (x, y) => `${f64(x)} ${f64(y)}`;

/** As put(), with the subscript notation of text.js in `text`. */
function putR(el, text, value) {
  putRich(el, text);
  if (value !== undefined && el.dataset.value !== value) el.dataset.value = value;
}

export class Inspector {
  /**
   * @param {HTMLElement} root the panel
   * @param {object} handlers {pick(text) → error message | null, step(delta), dog(), close()}
   */
  constructor(root, handlers) {
    this.root = root;
    this.h = handlers;
    this.kind = ''; // the body's layout: 'sheep' | 'dog' | ''
    this.el = {};
    const input = h('input', {
      id: 'inspect-input',
      type: 'text',
      inputmode: 'numeric',
      autocomplete: 'off',
      spellcheck: 'false',
      'aria-describedby': 'inspect-msg inspect-hint',
    });
    const label = h('label', { for: 'inspect-input', id: 'inspect-label' });
    const btn = (id, text, aria) =>
      h('button', { type: 'button', id, ...(aria ? { 'aria-label': aria, title: aria } : {}) }, text);
    const prev = btn('inspect-prev', '◀', TEXT.prev),
      next = btn('inspect-next', '▶', TEXT.next);
    const dog = btn('inspect-dog', TEXT.dog),
      close = btn('inspect-close', TEXT.close);
    const msg = h('p', { id: 'inspect-msg', class: 'msg', role: 'alert', 'aria-live': 'polite' });
    this.body = h('div', { id: 'inspect-body', class: 'inspect-body' });
    root.replaceChildren(
      h('h2', { id: 'inspector-title', text: TEXT.title }),
      h('div', { class: 'field' }, label, h('div', { class: 'row' }, input, prev, next, dog, close)),
      msg,
      h('small', { id: 'inspect-hint', class: 'help', text: TEXT.hint }),
      this.body,
      h('small', { class: 'help', text: TEXT.numbering }),
    );
    Object.assign(this.el, { input, label, msg, close });
    const pick = () => this.h.pick(input.value);
    input.addEventListener('change', pick);
    input.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') {
        e.preventDefault();
        pick();
      }
    });
    prev.addEventListener('click', () => this.h.step(-1));
    next.addEventListener('click', () => this.h.step(1));
    dog.addEventListener('click', () => this.h.dog());
    close.addEventListener('click', () => this.h.close());
    this.setN(0);
  }

  /** The box's label for N sheep and M dogs (several dogs: dog1 … dogM). */
  setN(n, m = 1) {
    put(this.el.label, m > 1 ? TEXT.pickLabelDogs(n || 'N', m) : TEXT.pickLabel(n || 'N'));
  }

  /** Shows a refused value (from the box or the URL) next to the box. */
  showError(text, value) {
    put(this.el.msg, text || '');
    codes(this.el.msg, text);
    if (value !== undefined) this.el.input.value = value;
    if (text) this.el.input.setAttribute('aria-invalid', 'true');
    else this.el.input.removeAttribute('aria-invalid');
  }

  /** The box shows the selection (unless the user is typing in it). */
  showSelection(text) {
    if (document.activeElement !== this.el.input && this.el.input.value !== text) this.el.input.value = text;
  }

  clear() {
    if (this.kind !== '') {
      this.body.replaceChildren();
      this.kind = '';
    }
    this.showSelection('');
    delete this.root.dataset.inspect;
    delete this.root.dataset.inspectSide;
  }

  /** Rebuilds the body's layout for a sheep or the dog. */
  layout(kind, table) {
    if (this.kind === kind && this.table === table) return;
    this.kind = kind;
    this.table = table;
    const e = this.el;
    e.who = h('p', { class: 'inspect-who' });
    e.note = h('p', { class: 'inspect-note' });
    e.k = h('p', { class: 'inspect-k', metric: 'inspect-k' });
    const rows = [];
    const termRow = (key, info, label, metric) => {
      const name = h('th', { scope: 'row' });
      name.append(h('span', { class: `fkey f-${key}` }), rich(label), ' ', symbol(info.symbol, 'sym'));
      const eq = h('span', { class: 'eqno' });
      const gain = symbol(info.gain_symbol, 'gain');
      gain.append(` = ${info.gain}`);
      name.append(' ', eq, h('br'), gain);
      const raw = h('td', { metric });
      const w = h('td', { class: 'weighted' });
      const size = h('span', { class: 'size' });
      const tr = h('tr', { 'data-term': key }, name, raw, w);
      rows.push(tr);
      e[metric] = { raw, w, size, eq, info };
    };
    if (kind === 'sheep') {
      e.position = h('dd', { metric: 'position' });
      e.neighbourLabel = h('dt');
      e.neighbours = h('dd', { metric: 'neighbours' });
      e.neighbourList = h('span', { class: 'inspect-list' });
      for (const info of table.sheep) termRow(info.name, info, TEXT.sheepTerms(info.name), `term-${info.name}`);
      e.velocityLabel = h('th', { scope: 'row', colspan: '1' });
      e.velocity = h('td', { metric: 'velocity', colspan: '2' });
      rows.push(h('tr', { class: 'sum' }, e.velocityLabel, e.velocity));
      const nb = h(
        'dl',
        { class: 'inspect-facts' },
        h('dt', {}, rich(TEXT.position)),
        e.position,
        e.neighbourLabel,
        e.neighbours,
      );
      e.neighbours.after(h('dd', { class: 'wide' }, e.neighbourList));
      this.body.replaceChildren(e.who, e.k, nb, this.termTable(rows), e.note);
    } else {
      e.position = h('dd', { metric: 'position' });
      e.phase = h('p', { class: 'inspect-phase', metric: 'inspect-phase' });
      e.targetLabel = h('dt');
      e.target = h('dd', { metric: 'target' });
      e.nearestLabel = h('dt');
      e.nearest = h('dd', { metric: 'nearest' });
      e.pushLabel = h('dt');
      e.push = h('dd', { metric: 'push-point' });
      e.distanceLabel = h('dt', { hidden: '' });
      e.distance = h('dd', { metric: 'dog-distance', hidden: '' });
      for (const info of table.dog) termRow(info.name, info, TEXT.dogTerms(info.name), `dog-${info.name}`);
      e.velocityLabel = h('th', { scope: 'row' }, rich(TEXT.dogVelocity));
      e.velocity = h('td', { metric: 'dog-velocity', colspan: '2' });
      rows.push(h('tr', { class: 'sum' }, e.velocityLabel, e.velocity));
      e.join = h('p', { class: 'inspect-join', metric: 'join-test' });
      e.joinDistance = h('span', { metric: 'join-distance', hidden: '' });
      e.joinRadius = h('span', { metric: 'join-radius', hidden: '' });
      e.joinPassed = h('span', { metric: 'join-passed', hidden: '' });
      e.replans = h('p', { class: 'inspect-replans', metric: 'replans', hidden: '' });
      const facts = h(
        'dl',
        { class: 'inspect-facts' },
        h('dt', {}, rich(TEXT.dogPosition)),
        e.position,
        e.targetLabel,
        e.target,
        e.nearestLabel,
        e.nearest,
        e.pushLabel,
        e.push,
        e.distanceLabel,
        e.distance,
      );
      this.body.replaceChildren(
        e.who,
        e.phase,
        e.k,
        e.replans,
        facts,
        this.termTable(rows),
        e.join,
        e.joinDistance,
        e.joinRadius,
        e.joinPassed,
        e.note,
      );
    }
  }

  termTable(rows) {
    const head = h('tr', {}, ...TEXT.head.map((t) => h('th', { scope: 'col', text: t })));
    return h('table', { class: 'inspect-terms' }, h('thead', {}, head), h('tbody', {}, ...rows));
  }

  /** Writes one term's cells from views: unweighted at raw[o], raw[o+1], weighted at w[o], w[o+1]. */
  term(cell, eq, raw, w, o) {
    const x = raw[o],
      y = raw[o + 1],
      wx = w[o],
      wy = w[o + 1];
    put(cell.raw, vec(x, y), exact(x, y), { weighted: exact(wx, wy) });
    put(cell.w, vec(wx, wy));
    put(cell.eq, TEXT.eq(eq));
    put(cell.size, TEXT.size(num(Math.hypot(wx, wy))));
    if (cell.size.parentNode !== cell.w) cell.w.append(cell.size);
  }

  /**
   * Shows sheep `i` (0-based). `d`: {n, side, k, xy, terms: null | {unweighted, weighted, velocities, counts,
   * list, listLen}, params, routePos (1-based or 0), gathered, table}.
   */
  showSheep(i, d) {
    this.layout('sheep', d.table);
    const e = this.el;
    this.root.dataset.inspect = String(i + 1);
    this.root.dataset.inspectSide = d.side;
    this.showSelection(String(i + 1));
    const facts = [d.routePos > 0 ? TEXT.routePos(d.routePos, d.n) : '', d.gathered ? TEXT.gathered : ''].filter(
      Boolean,
    );
    put(e.who, TEXT.sheepTitle(i + 1, TEXT.side(d.compare, d.side), facts), String(i + 1));
    const x = d.xy[2 * i],
      y = d.xy[2 * i + 1];
    put(e.position, vec(x, y), exact(x, y));
    putR(e.neighbourLabel, TEXT.neighbours);
    const t = d.terms;
    if (!t) {
      put(e.k, '', '');
      put(e.neighbours, '–', '');
      put(e.neighbourList, '');
      for (const info of d.table.sheep) {
        const c = e[`term-${info.name}`];
        put(c.raw, '–', '');
        put(c.w, '–');
        put(c.eq, TEXT.eq(info.equation));
      }
      putR(e.velocityLabel, TEXT.velocity);
      put(e.velocity, '–', '');
      put(e.note, TEXT.noForces);
      return;
    }
    put(e.k, TEXT.atStep(d.k), String(d.k));
    put(e.note, '');
    const count = t.counts[i];
    put(e.neighbours, String(count), String(count));
    const shown = Math.min(t.listLen, 24);
    const names = [];
    for (let j = 0; j < shown; j++) names.push(t.list[j] + 1);
    putR(e.neighbourList, TEXT.neighbourList(d.params.interaction_radius, names, t.listLen - shown));
    d.table.sheep.forEach((info, tIdx) =>
      this.term(e[`term-${info.name}`], info.equation, t.unweighted, t.weighted, L.SheepStride * i + 2 * tIdx),
    );
    const cap = d.params.model && d.params.model.step_cap;
    putR(e.velocityLabel, cap ? TEXT.velocityCapped(cap) : TEXT.velocity);
    const vx = t.velocities[2 * i],
      vy = t.velocities[2 * i + 1];
    put(e.velocity, TEXT.vectorSize(vec(vx, vy), num(Math.hypot(vx, vy))), exact(vx, vy));
  }

  /** The re-planning method's re-plans (count and steps) in the dog's view; hidden for the other methods. */
  showReplans(r) {
    const el = this.el.replans;
    el.hidden = !r;
    if (!r) return;
    const key = r.count ? `${r.count}:${r.steps[0]}:${r.steps[r.count - 1]}` : '0';
    if (el.replanKey === key) return; // rebuilt only when a re-plan has happened (or another run is shown)
    el.replanKey = key;
    const shown = Math.min(r.count, 40);
    const steps = Array.from(r.steps.subarray(0, shown));
    put(el, TEXT.replans(r.count, steps, r.count - shown), String(r.count), {
      steps: Array.from(r.steps.subarray(0, r.count)).join(' '),
    });
  }

  /**
   * Shows the dog. `d`: {side, k, dogX, dogY, phaseName, terms: null | {dog (TermsLayout.DogLen f64), snap (TermsSlot values),
   * slots, command?: {target, nearest, pushX, pushY} (several dogs: this dog's, not dog 1's)}, params, n, table,
   * replans: null | {count, steps (Uint32Array of the re-plans' steps)}, dog (0-based), dogs (M), distance (J_j)}.
   */
  showDog(d) {
    this.layout('dog', d.table);
    const e = this.el;
    this.showReplans(d.replans);
    const team = d.dogs > 1;
    const name = team ? `dog${d.dog + 1}` : 'dog';
    this.root.dataset.inspect = name;
    this.root.dataset.inspectSide = d.side;
    this.showSelection(name);
    put(
      e.who,
      team
        ? TEXT.dogTitleOf(d.dog + 1, d.dogs, TEXT.side(d.compare, d.side))
        : TEXT.dogTitle(TEXT.side(d.compare, d.side)),
      name,
    );
    e.distanceLabel.hidden = e.distance.hidden = !team;
    if (team) {
      putR(e.distanceLabel, TEXT.dogDistance(d.dog + 1));
      put(e.distance, num(d.distance), f64(d.distance));
    }
    put(e.position, vec(d.dogX, d.dogY), exact(d.dogX, d.dogY));
    const t = d.terms;
    if (!t) {
      put(e.k, '', '');
      put(e.phase, '');
      for (const el of [e.targetLabel, e.nearestLabel, e.pushLabel, e.target, e.nearest, e.push]) put(el, '', '');
      put(e.velocity, '–', '');
      for (const info of d.table.dog) {
        const c = e[`dog-${info.name}`];
        put(c.raw, '–', '');
        put(c.w, '–');
        put(c.eq, TEXT.eq(info.equation));
      }
      putR(e.join, '', 'none');
      put(e.note, TEXT.waitingDog);
      return;
    }
    const { snap: s, slots: S, dog } = t;
    // This dog's decision: with several dogs its own row (phase, ν, command, join test), else the snapshot's.
    const c = t.command || {
      target: s[S.Target],
      nearest: s[S.Nearest],
      pushX: s[S.PushX],
      pushY: s[S.PushY],
      phase: s[S.Phase],
      nu: s[S.Nu],
      pushEquation: s[S.PushEquation],
      resting: false,
      joinKind: s[S.JoinKind],
      joinFarthest: s[S.JoinFarthest],
      joinDistance: s[S.JoinDistance],
      joinRadius: s[S.JoinRadius],
      joinPassed: s[S.JoinPassed],
    };
    const phase = c.phase;
    const key =
      phase === Phase.Approach
        ? 'approach'
        : phase === Phase.Gather
          ? 'gather'
          : phase === Phase.Drive
            ? 'drive'
            : phase === Phase.Strombom
              ? 'strombom'
              : 'fat';
    const strombom = phase === Phase.Strombom;
    put(e.k, TEXT.atStep(d.k), String(d.k));
    put(e.note, c.resting ? TEXT.resting : '');
    const phaseName = (t.command && t.command.phaseName) || d.phaseName;
    put(e.phase, c.resting ? TEXT.resting : TEXT.phase(phaseName, c.nu, d.n));
    put(e.targetLabel, TEXT.targetLabel);
    putR(e.target, TEXT.target(key, c.target + 1), String(c.target + 1));
    put(e.nearestLabel, TEXT.nearestLabel);
    putR(e.nearest, TEXT.nearest(key, c.nearest + 1), String(c.nearest + 1));
    const pushEq = c.pushEquation;
    put(e.pushLabel, TEXT.pushLabel);
    const point = vec(c.pushX, c.pushY);
    putR(e.push, strombom ? TEXT.strombomPoint(point) : TEXT.pushPoint(pushEq, point), exact(c.pushX, c.pushY));
    d.table.dog.forEach((info, tIdx) => {
      const eq = tIdx === 2 ? pushEq : info.equation;
      this.term(e[`dog-${info.name}`], eq, dog.subarray(L.DogUnweighted), dog.subarray(L.DogWeighted), 2 * tIdx);
    });
    const vx = dog[L.DogVelocity],
      vy = dog[L.DogVelocity + 1];
    put(e.velocity, TEXT.vectorSize(vec(vx, vy), num(Math.hypot(vx, vy))), exact(vx, vy));
    const kind = c.joinKind;
    if (strombom) {
      putR(
        e.join,
        TEXT.strombomMode(s[S.StrombomMode], num(s[S.CohesionRadius]), s[S.Stopped] === 1),
        s[S.StrombomMode] === StrombomMode.Collect ? 'collect' : 'drive',
      );
      put(e.joinDistance, '', '');
      put(e.joinRadius, '', '');
      put(e.joinPassed, '', '');
    } else if (kind < 0) {
      putR(e.join, TEXT.join.none, 'none');
      put(e.joinDistance, '', '');
      put(e.joinRadius, '', '');
      put(e.joinPassed, '', '');
    } else {
      const dist = c.joinDistance,
        rad = c.joinRadius,
        passed = c.joinPassed === 1;
      const text =
        kind === JoinKind.Capture
          ? TEXT.join.capture(num(dist), num(rad), passed)
          : TEXT.join.gather(num(dist), num(rad), c.joinFarthest + 1, passed);
      putR(e.join, text, kind === JoinKind.Capture ? 'capture' : 'gather');
      put(e.joinDistance, num(dist), f64(dist));
      put(e.joinRadius, num(rad), f64(rad));
      put(e.joinPassed, String(passed), String(passed));
    }
  }
}

export { TEXT as INSPECTOR_TEXT };
