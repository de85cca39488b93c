// Small line plots on a canvas (no library): W against the iteration, J against the step.
//
// Each series is read straight from a typed-array view (wasm memory). A plot samples its series once per
// pixel column, so a frame costs O(width) whatever the series' length (10 000 RLS iterations, T steps).

import { niceStep } from './render.js';

function fmtTick(v) {
  const a = Math.abs(v);
  if (a >= 1e6) return (v / 1e6).toFixed(a >= 1e7 ? 0 : 1) + 'M';
  if (a >= 1e4) return (v / 1e3).toFixed(0) + 'k';
  if (a >= 1e3) return (v / 1e3).toFixed(v % 1000 === 0 ? 0 : 1) + 'k';
  return String(Math.round(v * 100) / 100);
}

export class LinePlot {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {{xLabel: string, empty?: string}} opts the x axis' label and the text shown while no series has data
   */
  constructor(canvas, palette, opts) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.palette = palette;
    this.opts = opts;
    this.dpr = 1;
    this.dirty = true;
    this.ro = new ResizeObserver(() => { this.dirty = true; });
    this.ro.observe(canvas);
  }

  sync() {
    const dpr = window.devicePixelRatio || 1;
    if (!this.dirty && dpr === this.dpr) return;
    this.dirty = false;
    this.dpr = dpr;
    const w = Math.max(1, this.canvas.clientWidth), h = Math.max(1, this.canvas.clientHeight);
    this.canvas.width = Math.round(w * dpr);
    this.canvas.height = Math.round(h * dpr);
    this.font = `${10.5 * dpr}px system-ui, sans-serif`;
  }

  /**
   * @param {Array<{data: ArrayLike<number>, len: number, color: string, label?: string}>} series
   *   y values at x = 0, 1, …, len − 1
   * @param {number} xMax the x range to show (at least every series' len − 1)
   * @param {string} [note] a caption drawn in the plot's top-right corner
   */
  draw(series, xMax, note) {
    this.sync();
    const { ctx, dpr, palette: c } = this;
    const W = this.canvas.width, H = this.canvas.height;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, W, H);
    const left = 44 * dpr, right = 10 * dpr, top = 10 * dpr, bottom = 22 * dpr;
    const pw = W - left - right, ph = H - top - bottom;
    if (pw < 10 || ph < 10) return;

    let yMax = 0, any = false;
    for (const s of series) {
      if (!s || s.len < 1) continue;
      any = true;
      const stride = Math.max(1, Math.floor(s.len / 512));
      for (let i = 0; i < s.len; i += stride) if (s.data[i] > yMax) yMax = s.data[i];
      if (s.data[s.len - 1] > yMax) yMax = s.data[s.len - 1];
    }
    xMax = Math.max(1, xMax);
    const yStep = niceStep((yMax || 1) / 4);
    const yTop = Math.max(yStep, Math.ceil((yMax || 1) / yStep) * yStep);
    const xStep = niceStep(xMax / 4);

    // Axes and ticks.
    ctx.font = this.font;
    ctx.strokeStyle = c.grid;
    ctx.fillStyle = c.muted;
    ctx.lineWidth = 1;
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    ctx.beginPath();
    for (let y = 0; y <= yTop + 1e-9; y += yStep) {
      const py = Math.round(top + ph - (y / yTop) * ph) + 0.5;
      ctx.moveTo(left, py); ctx.lineTo(left + pw, py);
      ctx.fillText(fmtTick(y), left - 5 * dpr, py);
    }
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    for (let x = 0; x <= xMax + 1e-9; x += xStep) {
      const px = Math.round(left + (x / xMax) * pw) + 0.5;
      ctx.moveTo(px, top); ctx.lineTo(px, top + ph);
      ctx.fillText(fmtTick(x), px, top + ph + 4 * dpr);
    }
    ctx.stroke();
    ctx.strokeStyle = c.axis;
    ctx.beginPath();
    ctx.moveTo(left + 0.5, top); ctx.lineTo(left + 0.5, top + ph + 0.5); ctx.lineTo(left + pw, top + ph + 0.5);
    ctx.stroke();
    ctx.textAlign = 'right';
    ctx.textBaseline = 'bottom';
    ctx.fillText(this.opts.xLabel, left + pw, H - 0.5 * dpr);

    if (!any) {
      ctx.textAlign = 'center';
      ctx.textBaseline = 'middle';
      ctx.fillText(this.opts.empty || 'no data yet', left + pw / 2, top + ph / 2);
      return;
    }
    // Series: one sample per pixel column (the last value in the column: W and J are monotone).
    ctx.lineWidth = 1.8 * dpr;
    ctx.lineJoin = 'round';
    for (const s of series) {
      if (!s || s.len < 1) continue;
      ctx.strokeStyle = s.color;
      ctx.beginPath();
      const cols = Math.max(1, Math.ceil(((s.len - 1) / xMax) * pw));
      ctx.moveTo(left, top + ph - (s.data[0] / yTop) * ph);
      for (let col = 1; col <= cols; col++) {
        const i = Math.min(s.len - 1, Math.round((col / pw) * xMax));
        ctx.lineTo(left + (i / xMax) * pw, top + ph - (s.data[i] / yTop) * ph);
      }
      ctx.stroke();
      // End point.
      const ex = left + ((s.len - 1) / xMax) * pw, ey = top + ph - (s.data[s.len - 1] / yTop) * ph;
      ctx.fillStyle = s.color;
      ctx.beginPath();
      ctx.arc(ex, ey, 2.6 * dpr, 0, Math.PI * 2);
      ctx.fill();
    }
    // Legend (series with labels), top right.
    let ly = top + 4 * dpr;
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
}
