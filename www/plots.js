// Small line plots on a canvas (no library): W against the iteration, J against the step.
//
// Each series is read straight from a typed-array view (wasm memory). A plot samples its series once per
// pixel column, so a frame costs O(width) whatever the series' length (10 000 RLS iterations, T steps), and a
// plot whose series, range and size did not change since it was last drawn is not drawn again.
//
// The J plot's inset (opts.inset = the key of the series to magnify): when FAT runs on to T while the proposed
// dog finished early, the proposed line would be a short stub in the corner of the full range. The inset
// magnifies [0, ~1.2 k_end] × [0, the largest J there] in the plot's empty top-left corner, both lines on the
// same linear scale (an honest comparison at equal k: no second axis with its own units, no log scale a class
// would have to learn), while the main plot still shows the whole run; a frame in the main plot marks the
// magnified region.

import { niceStep } from './render.js';
import { msg, currentLang } from './i18n.js';

/** Every user-visible string of this file. */
const TEXT = {
  empty: msg('plots.empty'),
  inset: msg('plots.inset'),
};

function fmtTick(v) {
  const a = Math.abs(v);
  if (a >= 1e6) return (v / 1e6).toFixed(a >= 1e7 ? 0 : 1) + 'M';
  if (a >= 1e4) return (v / 1e3).toFixed(0) + 'k';
  if (a >= 1e3) return (v / 1e3).toFixed(v % 1000 === 0 ? 0 : 1) + 'k';
  return String(Math.round(v * 100) / 100);
}

/** The inset appears when the magnified series spans less than this fraction of the x range. */
const INSET_BELOW = 0.15;

/** The largest value of the series' first `upto + 1` values (sampled: ≤ 512 reads a series, plus the ends). */
function seriesMax(series, upto = Infinity) {
  let m = 0;
  for (const s of series) {
    if (!s || s.len < 1) continue;
    const n = Math.min(s.len, Math.floor(upto) + 1);
    const stride = Math.max(1, Math.floor(n / 512));
    for (let i = 0; i < n; i += stride) if (s.data[i] > m) m = s.data[i];
    if (s.data[n - 1] > m) m = s.data[n - 1];
  }
  return m;
}

export class LinePlot {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {{xLabel: string, empty?: string, inset?: string}} opts the x axis' label, the text shown while no
   *   series has data, and the key of the series the inset magnifies (none: no inset)
   */
  constructor(canvas, palette, opts) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.palette = palette;
    this.opts = opts;
    this.dpr = 1;
    this.dirty = true;
    this.signature = '';
    this.drawn = 0;
    this.insetShown = false;
    this.ro = new ResizeObserver(() => {
      this.dirty = true;
    });
    this.ro.observe(canvas);
  }

  sync() {
    const dpr = window.devicePixelRatio || 1;
    if (!this.dirty && dpr === this.dpr) return false;
    this.dirty = false;
    this.dpr = dpr;
    const w = Math.max(1, this.canvas.clientWidth),
      h = Math.max(1, this.canvas.clientHeight);
    this.canvas.width = Math.round(w * dpr);
    this.canvas.height = Math.round(h * dpr);
    this.font = `${10.5 * dpr}px system-ui, sans-serif`;
    return true;
  }

  /**
   * @param {Array<{data: ArrayLike<number>, len: number, color: string, label?: string, key?: string}>} series
   *   y values at x = 0, 1, …, len − 1
   * @param {number} xMax the x range to show (at least every series' len − 1)
   * @param {string} [note] a caption drawn in the plot's top-right corner
   */
  draw(series, xMax, note) {
    const resized = this.sync();
    // Nothing new since the last drawing: keep it (the series only grow, so length and last value tell).
    let sig = `${currentLang()}|${xMax}|${note}|${this.opts.xLabel}|${this.opts.empty}|${this.palette.text}|`;
    for (const s of series) sig += s ? `${s.len}:${s.len ? s.data[s.len - 1] : ''}:${s.color}:${s.label};` : '-;';
    if (!resized && sig === this.signature) return;
    this.signature = sig;
    this.drawn++;
    const { ctx, dpr, palette: c } = this;
    const W = this.canvas.width,
      H = this.canvas.height;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, W, H);
    const left = 44 * dpr,
      right = 10 * dpr,
      top = 10 * dpr,
      bottom = 22 * dpr;
    const pw = W - left - right,
      ph = H - top - bottom;
    if (pw < 10 || ph < 10) return;

    const any = series.some((s) => s && s.len >= 1);
    xMax = Math.max(1, xMax);
    const yMax = seriesMax(series);
    const yStep = niceStep((yMax || 1) / 4);
    const yTop = Math.max(yStep, Math.ceil((yMax || 1) / yStep) * yStep);
    const box = { left, top, pw, ph, xMax, yTop };
    this.axes(box, 4, true);
    ctx.textAlign = 'right';
    ctx.textBaseline = 'bottom';
    ctx.fillStyle = c.muted;
    ctx.fillText(String(this.opts.xLabel), left + pw, H - 0.5 * dpr);

    if (!any) {
      ctx.textAlign = 'center';
      ctx.textBaseline = 'middle';
      // A message longer than the plot is wide (a sentence, as with several dogs) goes on several lines.
      const lines = wrapLines(ctx, String(this.opts.empty || TEXT.empty), pw - 8 * dpr);
      const lh = 1.25 * parseFloat(ctx.font) || 14 * dpr;
      lines.forEach((l, i) => ctx.fillText(l, left + pw / 2, top + ph / 2 + (i - (lines.length - 1) / 2) * lh));
      this.insetShown = false;
      return;
    }
    for (const s of series) this.line(s, box, true);
    this.inset(series, box);
    // Legend (series with labels), top right.
    let ly = top + 4 * dpr;
    ctx.font = this.font;
    ctx.textAlign = 'right';
    ctx.textBaseline = 'top';
    for (const s of series) {
      if (!s || !s.label) continue;
      ctx.fillStyle = s.color;
      ctx.fillRect(left + pw - 4 * dpr - ctx.measureText(s.label).width - 16 * dpr, ly + 5 * dpr, 10 * dpr, 2.5 * dpr);
      ctx.fillText(s.label, left + pw - 4 * dpr, ly);
      ly += 14 * dpr;
    }
    if (note) {
      ctx.fillStyle = c.muted;
      ctx.fillText(note, left + pw - 4 * dpr, ly);
    }
  }

  /** Grid, ticks (`ticks` a side, labelled when `labels`) and the axis lines of the box. */
  axes(b, ticks, labels) {
    const { ctx, dpr, palette: c } = this;
    const { left, top, pw, ph, xMax, yTop } = b;
    const yStep = niceStep(yTop / ticks),
      xStep = niceStep(xMax / ticks);
    ctx.font = this.font;
    ctx.strokeStyle = c.grid;
    ctx.fillStyle = c.muted;
    ctx.lineWidth = 1;
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    ctx.beginPath();
    for (let y = 0; y <= yTop + 1e-9; y += yStep) {
      const py = Math.round(top + ph - (y / yTop) * ph) + 0.5;
      ctx.moveTo(left, py);
      ctx.lineTo(left + pw, py);
      if (labels) ctx.fillText(fmtTick(y), left - 5 * dpr, py);
    }
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    for (let x = 0; x <= xMax + 1e-9; x += xStep) {
      const px = Math.round(left + (x / xMax) * pw) + 0.5;
      ctx.moveTo(px, top);
      ctx.lineTo(px, top + ph);
      if (labels) ctx.fillText(fmtTick(x), px, top + ph + 4 * dpr);
    }
    ctx.stroke();
    ctx.strokeStyle = c.axis;
    ctx.beginPath();
    ctx.moveTo(left + 0.5, top);
    ctx.lineTo(left + 0.5, top + ph + 0.5);
    ctx.lineTo(left + pw, top + ph + 0.5);
    ctx.stroke();
  }

  /** One series in box `b`, up to x = b.xMax: one sample per pixel column (the last value in the column:
   *  W and J are monotone), and its end point when it ends inside the box. */
  line(s, b, endPoint) {
    if (!s || s.len < 1) return;
    const { ctx, dpr } = this;
    const { left, top, pw, ph, xMax, yTop } = b;
    const last = Math.min(s.len - 1, Math.floor(xMax));
    const Y = (v) => top + ph - (Math.min(v, yTop) / yTop) * ph;
    ctx.lineWidth = 1.8 * dpr;
    ctx.lineJoin = 'round';
    ctx.strokeStyle = s.color;
    ctx.beginPath();
    const cols = Math.max(1, Math.ceil((last / xMax) * pw));
    ctx.moveTo(left, Y(s.data[0]));
    for (let col = 1; col <= cols; col++) {
      const i = Math.min(last, Math.round((col / pw) * xMax));
      ctx.lineTo(left + (i / xMax) * pw, Y(s.data[i]));
    }
    ctx.stroke();
    if (endPoint && last === s.len - 1) {
      ctx.fillStyle = s.color;
      ctx.beginPath();
      ctx.arc(left + (last / xMax) * pw, Y(s.data[last]), 2.6 * dpr, 0, Math.PI * 2);
      ctx.fill();
    }
  }

  /** The magnifying inset (see the top of this file), when it is needed. */
  inset(series, main) {
    this.insetShown = false;
    const key = this.opts.inset;
    const target = key && series.find((s) => s && s.key === key);
    if (!target || target.len < 2 || series.length < 2) return;
    const span = target.len - 1;
    if (span >= INSET_BELOW * main.xMax) return;
    const { ctx, dpr, palette: c } = this;
    const xMax = Math.max(10, niceStep((span * 1.2) / 4) * Math.ceil((span * 1.2) / niceStep((span * 1.2) / 4)));
    const yIn = seriesMax(series, xMax);
    const yStep = niceStep((yIn || 1) / 3);
    const yTop = Math.max(yStep, Math.ceil((yIn || 1) / yStep) * yStep);
    // The magnified region, framed in the main plot.
    ctx.strokeStyle = c.muted;
    ctx.lineWidth = 1 * dpr;
    ctx.setLineDash([3 * dpr, 2 * dpr]);
    const fx = main.left,
      fw = (xMax / main.xMax) * main.pw,
      fh = (yTop / main.yTop) * main.ph,
      fy = main.top + main.ph - fh;
    ctx.strokeRect(fx + 0.5, fy + 0.5, Math.max(2, fw), Math.max(2, fh));
    // The inset: top-left, 40 % × 45 % of the plot area (above a line from the origin to the far corner).
    const b = {
      left: main.left + 30 * dpr,
      top: main.top + 4 * dpr,
      pw: main.pw * 0.4,
      ph: main.ph * 0.45,
      xMax,
      yTop,
    };
    ctx.setLineDash([]);
    ctx.fillStyle = c.bg;
    ctx.fillRect(b.left - 28 * dpr, b.top - 2 * dpr, b.pw + 32 * dpr, b.ph + 18 * dpr);
    ctx.strokeStyle = c.axis;
    ctx.strokeRect(b.left - 28 * dpr + 0.5, b.top - 2 * dpr + 0.5, b.pw + 32 * dpr, b.ph + 18 * dpr);
    this.axes(b, 2, true);
    ctx.save();
    ctx.beginPath();
    ctx.rect(b.left, b.top - 2 * dpr, b.pw + 2 * dpr, b.ph + 2 * dpr);
    ctx.clip();
    for (const s of series) this.line(s, b, true);
    ctx.restore();
    ctx.fillStyle = c.muted;
    ctx.textAlign = 'right';
    ctx.textBaseline = 'top';
    ctx.fillText(String(TEXT.inset), b.left + b.pw, b.top);
    this.insetShown = true;
  }
}

/** `text` cut into lines no wider than `width` on `ctx`: at spaces, and inside a word (or a text without spaces,
 *  as Japanese is) where one is wider than the line. */
function wrapLines(ctx, text, width) {
  const lines = [];
  let line = '';
  for (const word of text.split(/(?<= )/)) {
    if (!line || ctx.measureText(line + word).width <= width) {
      line += word;
      continue;
    }
    lines.push(line.trimEnd());
    line = word;
  }
  if (line) lines.push(line.trimEnd());
  return lines.flatMap((l) => {
    const out = [''];
    for (const ch of l) {
      const last = out.length - 1;
      if (out[last] && ctx.measureText(out[last] + ch).width > width) out.push(ch);
      else out[last] += ch;
    }
    return out;
  });
}
