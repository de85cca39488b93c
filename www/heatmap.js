// The sweep's heatmaps, drawn from the core's heatmap objects (SweepRun.heatmap, open_runs; see
// src/wasm/sweep.rs): the layout of `sheepdog report`'s heatmap figures (Figures 12 and 13 as heatmaps: one
// panel per method, N upwards, ρ to the right, the value in each cell) and its colour scale (plotters'
// viridis; the core computes every fill, text colour and tick). This file only puts them on the page.
//
// Each panel is a table (role="grid"): every cell is focusable (one tab stop per panel, arrow keys move
// inside it) and carries its summary (runs, successes, mean ± sd) as its accessible name; hovering or
// focusing a cell shows the same text in a tooltip. Below the maps, a plain table holds every number.
// DOM updates touch only the cells whose text or colour changed, and each cell's text sits in a box of fixed
// size, so a changed cell is laid out alone (a sweep changes some cells several times a second).

import { t, msg, has, bind, onLang } from './i18n.js';

/** This module's messages (www/i18n/<lang>.js, under `heatmap`), as strings in the language on screen (the maps
 *  are drawn again after a switch). */
export const TEXT = {
  title: (metric) => t(`heatmap.titles.${metric}`),
  hasTitle: (metric) => has(`heatmap.titles.${metric}`),
  short: (metric) => t(`heatmap.short.${metric}`),
  method: (m) => (has(`heatmap.methods.${m}`) ? t(`heatmap.methods.${m}`) : m),
  axisN: 'N',
  axisRho: 'ρ (×10⁻⁴)',
  corner: 'N \\ ρ',
  scale: (title, lo, hi, log) => t(log ? 'heatmap.scaleLog' : 'heatmap.scale', { title, lo, hi }),
  panel: (title, method) => t('heatmap.panel', { title, method }),
  where: (method, n, rho) => t('heatmap.where', { method, n, rho }),
  notRun: () => t('heatmap.notRun'),
  waiting: () => t('heatmap.waiting'),
  running: (done, total) => t('heatmap.running', { done, count: total }),
  runs: (runs, ok) => t('heatmap.runs', { count: runs, ok, pct: runs ? Math.round((100 * ok) / runs) : 0 }),
  mean: (name, mean, sd, ok) => t(sd === null ? 'heatmap.meanNoSd' : 'heatmap.mean', { name, mean, sd: sd ?? '', count: ok }),
  noMean: (name) => t('heatmap.noMean', { name }),
  cell: (where, what) => t('heatmap.cell', { where, what }),
  parts: (parts) => (parts.length === 2 ? t('heatmap.twoParts', { a: parts[0], b: parts[1] }) : parts[0]),
  partial: (k) => `n = ${k}`,
  tableSummary: () => t('heatmap.tableSummary'),
  tableHead: () => ['method', 'n', 'rho', 'runs', 'successful', 'success', 'distance', 'kEnd'].map((k) => t(`heatmap.tableHead.${k}`)),
};

const DIGITS = { distance: 1, 'k-end': 1 };

/** ρ as the report labels it: in units of 10⁻⁴ (6, 8, 10, …). */
export function rhoLabel(rho) {
  const x = rho * 1e4;
  return Math.abs(x - Math.round(x)) < 1e-9 ? String(Math.round(x)) : String(Number(x.toPrecision(10)));
}

function fixed(v, metric) {
  return v === null || v === undefined ? null : v.toFixed(DIGITS[metric] ?? 1);
}

/** The summary of one cell (its accessible name and its tooltip). */
export function cellSummary(metric, cell) {
  const where = TEXT.where(TEXT.method(cell.method), cell.n, cell.rho);
  if (cell.total === 0) return TEXT.cell(where, TEXT.notRun());
  if (cell.value === null && cell.done < cell.total) {
    return TEXT.cell(where, cell.done === 0 ? TEXT.waiting() : TEXT.running(cell.done, cell.total));
  }
  const parts = [TEXT.runs(cell.runs, cell.successes)];
  if (metric !== 'success') {
    parts.push(cell.value === null
      ? TEXT.noMean(TEXT.short(metric))
      : TEXT.mean(TEXT.short(metric), fixed(cell.value, metric), fixed(cell.sd, metric), cell.successes));
  }
  return TEXT.cell(where, TEXT.parts(parts));
}

/** A new element: `attrs` as attributes (`class` as its class name), `text` as its text. */
export function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v; else e.setAttribute(k, v);
  }
  if (text !== undefined) bind(e, text);
  return e;
}

/** Sets an element's text where it differs, changing its text node in place (no node made or dropped, so the
 *  browser re-lays out that text only). */
function setText(node, text) {
  const t = node.firstChild;
  if (t && t.nodeType === Node.TEXT_NODE && !t.nextSibling) {
    if (t.data !== text) t.data = text;
  } else if (node.textContent !== text) {
    node.textContent = text;
  }
}

/** One metric's panels and colour bar. */
class MetricMaps {
  constructor(parent, metric, tooltip) {
    this.metric = metric;
    this.tooltip = tooltip;
    this.root = el('section', { class: 'heat-metric', 'data-metric-map': metric });
    this.title = el('h3', {}, TEXT.hasTitle(metric) ? msg(`heatmap.titles.${metric}`) : metric);
    this.panels = el('div', { class: 'heat-panels' });
    this.bar = el('div', { class: 'heat-bar', role: 'img' });
    this.gradient = el('div', { class: 'heat-gradient' });
    this.ticks = el('div', { class: 'heat-ticks', 'aria-hidden': 'true' });
    this.bar.append(this.gradient, this.ticks);
    this.root.append(this.title, this.panels, this.bar);
    parent.append(this.root);
    this.shape = '';
    this.cells = [];       // td elements, in the map's cell order
    this.last = [];        // what each td shows: text|fill|ink|label
    this.barKey = '';
    this.panels.addEventListener('pointerover', (e) => this.hover(e.target));
    this.panels.addEventListener('pointerout', () => this.tooltip.hide());
    this.panels.addEventListener('focusin', (e) => this.hover(e.target));
    this.panels.addEventListener('focusout', () => this.tooltip.hide());
  }

  /** Builds the panels for the map's axes (when they change). */
  build(map) {
    const shape = `${map.methods}|${map.ns}|${map.rhos}`;
    if (shape === this.shape) return;
    this.shape = shape;
    this.panels.replaceChildren();
    this.cells = new Array(map.cells.length);
    this.last = new Array(map.cells.length).fill('');
    this.columns = [];     // per panel and ρ: the cell boxes of that column
    this.chars = [];       // per column: the longest text of its cells, in characters (its cells' width)
    const per = map.ns.length * map.rhos.length;
    map.methods.forEach((method, k) => {
      const name = TEXT.method(method);
      const table = el('table', { class: 'heat-panel', role: 'grid', 'aria-label': TEXT.panel(TEXT.title(this.metric), name), 'data-method': method });
      table.append(el('caption', {}, name));
      for (let i = 0; i < map.rhos.length; i++) { this.columns.push([]); this.chars.push(0); }
      const body = el('tbody');
      // N ascends upwards, as in the report: the largest N is the first row.
      for (let j = map.ns.length - 1; j >= 0; j--) {
        const tr = el('tr');
        tr.append(el('th', { scope: 'row' }, String(map.ns[j])));
        for (let i = 0; i < map.rhos.length; i++) {
          const index = k * per + j * map.rhos.length + i;
          const td = el('td', { tabindex: '-1', 'data-n': String(map.ns[j]), 'data-rho': String(map.rhos[i]), 'data-cell': String(index) });
          // The cell's two lines in a box of fixed size (style.css: contain: strict), made once: an update only
          // changes their text, and a changed text lays out that box alone, not the table and the page.
          const box = el('div', { class: 'heat-cell' });
          const value = el('span', { class: 'heat-value' }), partial = el('span', { class: 'heat-partial' });
          value.append('');   // the text nodes that setText changes
          partial.append('');
          box.append(value, partial);
          td.append(box);
          this.columns[k * map.rhos.length + i].push(box);
          this.cells[index] = td;
          tr.append(td);
        }
        body.append(tr);
      }
      const foot = el('tr', { class: 'heat-axis' });
      foot.append(el('th', { scope: 'col', class: 'heat-corner', 'aria-label': TEXT.corner }, TEXT.axisN));
      for (const rho of map.rhos) foot.append(el('th', { scope: 'col' }, rhoLabel(rho)));
      body.append(foot);
      table.append(body);
      const note = el('p', { class: 'heat-axis-name', 'aria-hidden': 'true' }, TEXT.axisRho);
      const wrap = el('div', { class: 'heat-panel-box' });
      wrap.append(table, note);
      this.panels.append(wrap);
      // One tab stop per panel: its top-left cell; arrow keys move inside.
      const first = this.cells[k * per + (map.ns.length - 1) * map.rhos.length];
      if (first) first.tabIndex = 0;
      table.addEventListener('keydown', (e) => this.key(e, table));
    });
  }

  hover(target) {
    const td = target && target.closest ? target.closest('td[data-cell]') : null;
    if (!td) return;
    this.tooltip.show(td, td.getAttribute('aria-label'));
  }

  key(e, table) {
    const td = e.target.closest('td[data-cell]');
    if (!td) return;
    const tr = td.parentElement;
    const col = [...tr.children].indexOf(td);
    const rows = [...table.tBodies[0].rows].filter((r) => !r.classList.contains('heat-axis'));
    const row = rows.indexOf(tr);
    const moves = { ArrowLeft: [0, -1], ArrowRight: [0, 1], ArrowUp: [-1, 0], ArrowDown: [1, 0] };
    const m = moves[e.key];
    if (!m) return;
    e.preventDefault();
    const r = Math.max(0, Math.min(rows.length - 1, row + m[0]));
    const c = Math.max(1, Math.min(tr.children.length - 1, col + m[1]));
    const next = rows[r].children[c];
    if (next && next !== td) {
      td.tabIndex = -1;
      next.tabIndex = 0;
      next.focus();
    }
  }

  update(map) {
    this.build(map);
    const per = map.ns.length * map.rhos.length, nr = map.rhos.length;
    const chars = this.chars.map(() => 3);
    map.cells.forEach((cell, i) => {
      const td = this.cells[i];
      let text = cell.text, fill = cell.fill, ink = cell.ink, state = 'value';
      if (cell.total === 0) { text = '—'; state = 'not-run'; }
      else if (cell.value === null && cell.done < cell.total) { text = cell.done ? `${cell.done}/${cell.total}` : ''; state = 'waiting'; }
      else if (cell.value === null) state = 'none';   // every run done, none successful: the report's grey, no value
      const col = Math.floor(i / per) * nr + (i % per) % nr;
      if (text.length > chars[col]) chars[col] = text.length;
      // Everything the cell shows and says (its summary is made of these): only a changed cell is touched.
      const key = `${text}|${fill}|${ink}|${cell.done}|${cell.runs}|${cell.successes}|${cell.value}|${cell.sd}|${cell.partial}`;
      if (this.last[i] === key) return;
      this.last[i] = key;
      if (td.dataset.state !== state) td.dataset.state = state;
      const filled = state === 'value' || state === 'none';
      td.style.background = filled ? fill : '';
      td.style.color = filled ? ink : '';
      td.setAttribute('aria-label', cellSummary(this.metric, cell));
      if (state === 'value') td.dataset.value = String(cell.value ?? ''); else delete td.dataset.value;
      const [value, partial] = td.firstChild.children;
      setText(value, text);
      setText(partial, state === 'value' && cell.partial !== null ? TEXT.partial(cell.partial) : '');
    });
    // A column's cells are as wide as its longest text (in whole characters: this changes rarely).
    chars.forEach((n, col) => {
      if (n === this.chars[col]) return;
      this.chars[col] = n;
      for (const box of this.columns[col]) box.style.setProperty('--heat-chars', String(n));
    });
    this.drawBar(map);
  }

  drawBar(map) {
    const s = map.scale;
    const key = `${s.lo}|${s.hi}|${s.empty}`;
    if (key === this.barKey) return;
    this.barKey = key;
    const n = s.stops.length - 1;
    this.gradient.style.background =
      `linear-gradient(to right, ${s.stops.map((c, i) => `${c} ${((100 * i) / n).toFixed(4)}%`).join(', ')})`;
    this.ticks.replaceChildren(...s.ticks.map((t) => {
      const tick = el('span', {}, t.label);
      tick.style.left = `${100 * t.at}%`;
      return tick;
    }));
    const first = s.ticks[0]?.label ?? '', last = s.ticks[s.ticks.length - 1]?.label ?? '';
    this.bar.setAttribute('aria-label', TEXT.scale(TEXT.title(this.metric), first, last, s.log));
    this.bar.hidden = s.log && s.empty;
  }
}

/** A tooltip shared by every cell. */
class Tooltip {
  constructor(parent) {
    this.el = el('div', { class: 'heat-tooltip', role: 'tooltip', id: 'heat-tooltip' });
    this.el.hidden = true;
    parent.append(this.el);
  }

  show(anchor, text) {
    this.el.textContent = text;
    this.el.hidden = false;
    const box = anchor.getBoundingClientRect();
    const host = this.el.offsetParent ? this.el.offsetParent.getBoundingClientRect() : { left: 0, top: 0 };
    const w = this.el.offsetWidth;
    const left = Math.max(4, Math.min(box.left - host.left + box.width / 2 - w / 2, (this.el.offsetParent?.clientWidth ?? innerWidth) - w - 4));
    this.el.style.left = `${left}px`;
    this.el.style.top = `${box.bottom - host.top + 6}px`;
  }

  hide() {
    this.el.hidden = true;
  }
}

/** The three heatmaps (success, mean J, mean k_end) and the table of their numbers. */
export class Heatmaps {
  /**
   * @param {HTMLElement} container
   * @param {string[]} metrics the core's metric names (heatmap_metric_names()), in HeatmapMetric order
   */
  constructor(container, metrics) {
    this.container = container;
    for (const m of metrics) if (!TEXT.hasTitle(m)) console.error(`no title for the heatmap metric "${m}"`);
    this.tooltip = new Tooltip(container);
    this.maps = metrics.map((m) => new MetricMaps(container, m, this.tooltip));
    this.details = el('details', { class: 'heat-table' });
    this.details.append(el('summary', {}, msg('heatmap.tableSummary')));
    this.table = el('table');
    this.details.append(this.table);
    container.append(this.details);
    this.latest = null;
    this.tableKey = '';
    this.details.addEventListener('toggle', () => this.fillTable());
    // A switch of language: every panel, cell summary and the table are built again in the new words.
    onLang(() => {
      for (const m of this.maps) m.shape = '';
      this.tableKey = '';
      this.tooltip.hide();
      if (this.latest) this.update(this.latest);
    });
  }

  /** Draws `maps` (one heatmap object per metric, in the constructor's order). */
  update(maps) {
    maps.forEach((m, i) => this.updateOne(i, m, false));
    if (this.details.open) this.fillTable();
  }

  /** Draws the heatmap of the constructor's `i`-th metric alone (a running sweep redraws one map a frame, so no
   *  frame does the work of all three); the table, if open, follows once every map is drawn. */
  updateOne(i, map, table = true) {
    this.latest = Object.assign([...(this.latest ?? this.maps.map(() => null))], { [i]: map });
    this.maps[i].update(map);
    if (i === 0) {
      const cells = String(map.cells.filter((c) => c.value !== null).length);
      if (this.container.dataset.cells !== cells) this.container.dataset.cells = cells;
    }
    if (table && this.details.open && i === this.maps.length - 1) this.fillTable();
  }

  /** The table of every number (built only while open). */
  fillTable() {
    const maps = this.latest;
    if (!maps || maps.includes(null) || !this.details.open) return;
    const [success, distance, steps] = maps;
    const key = success.cells.map((c) => `${c.done}/${c.runs}`).join() + distance.cells.map((c) => c.text).join();
    if (key === this.tableKey) return;
    this.tableKey = key;
    const head = el('tr');
    for (const h of TEXT.tableHead()) head.append(el('th', { scope: 'col' }, h));
    const thead = el('thead');
    thead.append(head);
    const body = el('tbody');
    success.cells.forEach((c, i) => {
      const tr = el('tr');
      const d = distance.cells[i], k = steps.cells[i];
      const pm = (x, metric) => (x.value === null ? '—' : `${fixed(x.value, metric)}${x.sd === null ? '' : ` ± ${fixed(x.sd, metric)}`}`);
      const complete = c.total > 0 && c.value !== null;
      const values = [TEXT.method(c.method), String(c.n), String(c.rho),
        complete ? String(c.runs) : (c.total ? TEXT.running(c.done, c.total) : TEXT.notRun()),
        complete ? String(c.successes) : '—', complete ? c.text : '—',
        complete ? pm(d, 'distance') : '—', complete ? pm(k, 'k-end') : '—'];
      values.forEach((v, j) => tr.append(el(j === 0 ? 'th' : 'td', j === 0 ? { scope: 'row' } : {}, v)));
      body.append(tr);
    });
    this.table.replaceChildren(thead, body);
  }
}
