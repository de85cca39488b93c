// Canvas drawing of one stage (the flock, the dog, the goal, the route) from typed-array views.
//
// World coordinates have y up (the paper's figures); the transform fits a world rectangle into the canvas,
// keeping the aspect ratio. The canvas backing store follows the element's CSS size times devicePixelRatio,
// so lines stay crisp on high-DPI screens. Nothing here allocates per frame except what the Canvas API does.

import { Phase } from './pkg/sheepdog.js';

const TAU = Math.PI * 2;

/** Reads the palette from CSS custom properties (so light/dark themes live in style.css). */
export function readPalette(el = document.documentElement) {
  const cs = getComputedStyle(el);
  const v = (name, fallback) => (cs.getPropertyValue(name).trim() || fallback);
  return {
    bg: v('--canvas-bg', '#fbfaf6'),
    grid: v('--canvas-grid', 'rgba(0,0,0,0.06)'),
    axis: v('--canvas-axis', 'rgba(0,0,0,0.18)'),
    text: v('--canvas-text', '#333'),
    muted: v('--canvas-muted', '#777'),
    sheep: v('--c-sheep', '#d1495b'),
    sheepEdge: v('--c-sheep-edge', '#7a1f2b'),
    gathered: v('--c-gathered', '#edae49'),
    gatheredEdge: v('--c-gathered-edge', '#8a5a00'),
    dog: v('--c-dog', '#2e6fdb'),
    trail: v('--c-trail', 'rgba(46,111,219,0.55)'),
    route: v('--c-route', '#444'),
    routeFaint: v('--c-route-faint', 'rgba(60,60,60,0.35)'),
    goal: v('--c-goal', 'rgba(48,160,90,0.18)'),
    goalEdge: v('--c-goal-edge', '#2f8f55'),
    start: v('--c-start', '#2e6fdb'),
    dest: v('--c-dest', '#7b3fb5'),
    placement: v('--c-placement', 'rgba(0,0,0,0.16)'),
  };
}

/** A "nice" step (1, 2 or 5 × 10^k) close to `raw`. */
export function niceStep(raw) {
  if (!(raw > 0) || !Number.isFinite(raw)) return 1;
  const p = 10 ** Math.floor(Math.log10(raw));
  const f = raw / p;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
}

/** An axis-aligned world rectangle that only grows (so the view does not jitter while the flock moves). */
export class Bounds {
  constructor() { this.reset(); }
  reset() { this.x0 = Infinity; this.y0 = Infinity; this.x1 = -Infinity; this.y1 = -Infinity; }
  addPoint(x, y, r = 0) {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    if (x - r < this.x0) this.x0 = x - r;
    if (y - r < this.y0) this.y0 = y - r;
    if (x + r > this.x1) this.x1 = x + r;
    if (y + r > this.y1) this.y1 = y + r;
  }
  /** Adds interleaved points xy[0..len). */
  addPoints(xy, len) {
    for (let i = 0; i + 1 < len; i += 2) this.addPoint(xy[i], xy[i + 1]);
  }
  union(b) { this.addPoint(b.x0, b.y0); this.addPoint(b.x1, b.y1); }
  grow(f) {
    const mx = (this.x1 - this.x0) * f, my = (this.y1 - this.y0) * f;
    this.x0 -= mx; this.x1 += mx; this.y0 -= my; this.y1 += my;
  }
  get valid() { return this.x1 > this.x0 && this.y1 > this.y0; }
}

export class StageRenderer {
  /** @param {HTMLCanvasElement} canvas */
  constructor(canvas, palette) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d', { alpha: false });
    this.palette = palette;
    this.dpr = 1;
    this.w = 1; this.h = 1;        // backing-store pixels
    this.scale = 1; this.ox = 0; this.oy = 0;
    this.view = new Bounds();
    this.dirtySize = true;
    const box = canvas.parentElement;
    this.resizeObserver = new ResizeObserver(() => { this.dirtySize = true; });
    this.resizeObserver.observe(box);
  }

  dispose() { this.resizeObserver.disconnect(); }

  /** Matches the backing store to the box's CSS size × devicePixelRatio (called at the start of a frame). */
  syncSize() {
    const dpr = window.devicePixelRatio || 1;
    if (!this.dirtySize && dpr === this.dpr) return;
    this.dirtySize = false;
    const box = this.canvas.parentElement;
    const cssW = Math.max(1, box.clientWidth), cssH = Math.max(1, box.clientHeight);
    this.dpr = dpr;
    this.fonts = {
      small: `${10 * dpr}px system-ui, sans-serif`,
      label: `600 ${13 * dpr}px system-ui, sans-serif`,
      scale: `${11 * dpr}px system-ui, sans-serif`,
    };
    this.w = Math.round(cssW * dpr);
    this.h = Math.round(cssH * dpr);
    if (this.canvas.width !== this.w) this.canvas.width = this.w;
    if (this.canvas.height !== this.h) this.canvas.height = this.h;
    this.canvas.style.width = cssW + 'px';
    this.canvas.style.height = cssH + 'px';
    this.fit();
  }

  /** Sets the world rectangle to show. */
  setView(b) {
    this.view.reset();
    this.view.union(b);
    this.fit();
  }

  fit() {
    const b = this.view;
    if (!b.valid) return;
    const pad = 14 * this.dpr;
    const sw = (this.w - 2 * pad) / (b.x1 - b.x0), sh = (this.h - 2 * pad) / (b.y1 - b.y0);
    this.scale = Math.max(1e-9, Math.min(sw, sh));
    const cx = (b.x0 + b.x1) / 2, cy = (b.y0 + b.y1) / 2;
    this.ox = this.w / 2 - cx * this.scale;
    this.oy = this.h / 2 + cy * this.scale;
  }

  sx(x) { return this.ox + x * this.scale; }
  sy(y) { return this.oy - y * this.scale; }

  /**
   * Draws one frame of a scene (main.js fills one reused scene object per side):
   * * `stage`: 'design' (phase 1) or 'herd' (phase 2); `params`: the run's parameters; `rInit`: R_init (eq. 27);
   * * `sheep`, `sheepLen`: the sheep positions (interleaved x, y) and their count of values;
   * * `routeXY`, `order`, `orderLen`, `routeVersion`: the positions the route was planned on, the order π, its
   *   length and a number that changes whenever π does (the route layer is redrawn only then);
   * * `trail`, `trailLen`: the dog's trail (interleaved x, y); `dogX`, `dogY`: the dog;
   * * `target`, `destination`: the target sheep of the last step and π_ν (−1: none); `phase`: a Phase value
   *   (−1 while designing); `running`: whether the run goes on;
   * * `gatheredMask`: 1 for each sheep in I (null under FAT); `banner`, `bannerGood`: the caption, if any.
   */
  draw(s) {
    this.syncSize();
    const { ctx, palette: c, dpr } = this;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = c.bg;
    ctx.fillRect(0, 0, this.w, this.h);
    if (!this.view.valid) return;

    this.drawGrid();
    const p = s.params;
    // Placement disk (eq. 27): where the flock was scattered before settling.
    if (s.rInit > 0) {
      ctx.setLineDash([2 * dpr, 5 * dpr]);
      ctx.strokeStyle = c.placement;
      ctx.lineWidth = 1 * dpr;
      ctx.beginPath();
      ctx.arc(this.sx(p.goal[0]), this.sy(p.goal[1]), s.rInit * this.scale, 0, TAU);
      ctx.stroke();
      ctx.setLineDash([]);
    }
    // Goal disk g_r and G.
    const gx = this.sx(p.goal[0]), gy = this.sy(p.goal[1]);
    ctx.fillStyle = c.goal;
    ctx.strokeStyle = c.goalEdge;
    ctx.lineWidth = 1.5 * dpr;
    ctx.beginPath();
    ctx.arc(gx, gy, Math.max(2 * dpr, p.goal_radius * this.scale), 0, TAU);
    ctx.fill();
    ctx.stroke();
    this.label('G', gx, gy, c.goalEdge, 'center');

    // Planned route S → π → G over the positions it was planned on (a cached layer: see routeLayer()).
    if (s.routeXY && s.orderLen > 0) {
      ctx.drawImage(this.routeLayer(s), 0, 0);
    }

    // Dog's trail.
    if (s.trail && s.trailLen >= 4) this.drawTrail(s.trail, s.trailLen);

    // Start S.
    const sxp = this.sx(p.dog_start[0]), syp = this.sy(p.dog_start[1]);
    const q = 5 * dpr;
    ctx.fillStyle = c.bg;
    ctx.strokeStyle = c.start;
    ctx.lineWidth = 2 * dpr;
    ctx.fillRect(sxp - q, syp - q, 2 * q, 2 * q);
    ctx.strokeRect(sxp - q, syp - q, 2 * q, 2 * q);
    this.label('S', sxp + 8 * dpr, syp - 8 * dpr, c.start, 'left');

    const sheep = s.sheep, n2 = s.sheepLen;
    const r = Math.min(6, Math.max(n2 <= 400 ? 2.6 : 1.5, 1.5 * this.scale / dpr)) * dpr;

    // Proposed-method overlays: the provisional destination x_πν with its g_r disk (the gather test, eq. 21),
    // or, while approaching, the r_d disk around π₁ (the capture test, eq. 19).
    if (s.stage === 'herd' && s.destination >= 0) {
      const dx = this.sx(sheep[2 * s.destination]), dy = this.sy(sheep[2 * s.destination + 1]);
      this.ring(dx, dy, p.goal_radius * this.scale, c.dest, [5 * dpr, 4 * dpr]);
      this.ring(dx, dy, r + 4 * dpr, c.dest, null, 2.2);
    } else if (s.stage === 'herd' && s.phase === Phase.Approach && s.orderLen > 0) {
      const f = s.order[0];
      const dx = this.sx(sheep[2 * f]), dy = this.sy(sheep[2 * f + 1]);
      this.ring(dx, dy, p.capture_radius * this.scale, c.dest, [5 * dpr, 4 * dpr]);
      this.ring(dx, dy, r + 4 * dpr, c.dest, null, 2.2);
    }
    // Dog → target sheep (the attraction term v_d1, eq. 12).
    if (s.stage === 'herd' && s.target >= 0 && s.running) {
      ctx.strokeStyle = c.dog;
      ctx.globalAlpha = 0.45;
      ctx.lineWidth = 1 * dpr;
      ctx.setLineDash([1.5 * dpr, 3 * dpr]);
      ctx.beginPath();
      ctx.moveTo(this.sx(s.dogX), this.sy(s.dogY));
      ctx.lineTo(this.sx(sheep[2 * s.target]), this.sy(sheep[2 * s.target + 1]));
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.globalAlpha = 1;
    }

    // Sheep: two batched paths (outside / inside I).
    const mask = s.gatheredMask;
    for (let pass = 0; pass < (mask ? 2 : 1); pass++) {
      ctx.beginPath();
      for (let i = 0, j = 0; j + 1 < n2; i++, j += 2) {
        if (mask && (mask[i] === 1) !== (pass === 1)) continue;
        const x = this.sx(sheep[j]), y = this.sy(sheep[j + 1]);
        ctx.moveTo(x + r, y);
        ctx.arc(x, y, r, 0, TAU);
      }
      ctx.fillStyle = pass === 1 ? c.gathered : c.sheep;
      ctx.fill();
      if (r >= 2.5 * dpr) {
        ctx.lineWidth = Math.max(0.8, 0.18 * r);
        ctx.strokeStyle = pass === 1 ? c.gatheredEdge : c.sheepEdge;
        ctx.stroke();
      }
    }
    // Route positions as numbers (phase 1, small flocks): π position of each sheep.
    if (s.stage === 'design' && s.orderLen > 0 && s.orderLen <= 40) {
      ctx.font = this.fonts.small;
      ctx.fillStyle = c.muted;
      ctx.textAlign = 'left';
      ctx.textBaseline = 'bottom';
      for (let t = 0; t < s.orderLen; t++) {
        const i = s.order[t];
        ctx.fillText(String(t + 1), this.sx(sheep[2 * i]) + r + 1 * dpr, this.sy(sheep[2 * i + 1]) - r * 0.3);
      }
    }

    // Dog.
    if (Number.isFinite(s.dogX)) {
      const x = this.sx(s.dogX), y = this.sy(s.dogY);
      const rd = Math.max(r * 1.35, 4.5 * dpr);
      ctx.beginPath();
      ctx.arc(x, y, rd, 0, TAU);
      ctx.fillStyle = c.dog;
      ctx.fill();
      ctx.lineWidth = 2 * dpr;
      ctx.strokeStyle = c.bg;
      ctx.stroke();
    }
    this.drawScaleBar();
    if (s.banner) this.drawBanner(s.banner, s.bannerGood);
  }

  /**
   * The route drawn on its own canvas, redrawn only when the route, the view or the size changed. A long
   * route is costly to rasterise in software (thousands of long antialiased segments), and in phase 2 it never
   * changes; in phase 1 a big route (N > 300) is redrawn at most about 8 times per second.
   */
  routeLayer(s) {
    let L = this.layer;
    if (!L) {
      L = this.layer = { canvas: document.createElement('canvas'), w: 0, h: 0, scale: 0, ox: 0, oy: 0, stage: '', version: -1, palette: null, time: -Infinity, cost: 0 };
    }
    const sameView = L.w === this.w && L.h === this.h && L.scale === this.scale && L.ox === this.ox && L.oy === this.oy
      && L.stage === s.stage && L.palette === this.palette;
    if (sameView && L.version === s.routeVersion) return L.canvas;
    const now = performance.now();
    // A big route still changing (phase 1): redraw it at most every 120 ms, and rarely enough that redrawing
    // takes under a tenth of the time (a random 2000-sheep tour costs tens of ms to rasterise in software).
    if (sameView && s.orderLen > 300 && now - L.time < Math.max(120, 10 * L.cost)) return L.canvas;
    const cv = L.canvas;
    if (cv.width !== this.w) cv.width = this.w;
    if (cv.height !== this.h) cv.height = this.h;
    const ctx = cv.getContext('2d');
    ctx.clearRect(0, 0, cv.width, cv.height);
    const c = this.palette;
    const design = s.stage === 'design';
    this.drawRoute(ctx, s.routeXY, s.order, s.orderLen, s.params, design ? c.route : c.routeFaint, design ? 1.6 : 1.2);
    ctx.getImageData(0, 0, 1, 1); // rasterise now, so that the cost below is the real one
    Object.assign(L, { w: this.w, h: this.h, scale: this.scale, ox: this.ox, oy: this.oy, stage: s.stage, version: s.routeVersion, palette: this.palette, time: now, cost: performance.now() - now });
    return cv;
  }

  ring(x, y, radius, color, dash, width = 1.4) {
    const { ctx, dpr } = this;
    ctx.strokeStyle = color;
    ctx.lineWidth = width * dpr;
    if (dash) ctx.setLineDash(dash);
    ctx.beginPath();
    ctx.arc(x, y, Math.max(1, radius), 0, TAU);
    ctx.stroke();
    if (dash) ctx.setLineDash([]);
  }

  label(text, x, y, color, align) {
    const { ctx, dpr } = this;
    ctx.font = this.fonts.label;
    ctx.textAlign = align;
    ctx.textBaseline = 'middle';
    ctx.lineWidth = 3 * dpr;
    ctx.strokeStyle = this.palette.bg;
    ctx.strokeText(text, x, y);
    ctx.fillStyle = color;
    ctx.fillText(text, x, y);
  }

  drawGrid() {
    const { ctx, dpr } = this;
    const step = niceStep(110 * dpr / this.scale);
    ctx.strokeStyle = this.palette.grid;
    ctx.lineWidth = 1;
    ctx.beginPath();
    const wx0 = (0 - this.ox) / this.scale, wx1 = (this.w - this.ox) / this.scale;
    const wy1 = (this.oy - 0) / this.scale, wy0 = (this.oy - this.h) / this.scale;
    for (let x = Math.ceil(wx0 / step) * step; x <= wx1; x += step) {
      const px = Math.round(this.sx(x)) + 0.5;
      ctx.moveTo(px, 0); ctx.lineTo(px, this.h);
    }
    for (let y = Math.ceil(wy0 / step) * step; y <= wy1; y += step) {
      const py = Math.round(this.sy(y)) + 0.5;
      ctx.moveTo(0, py); ctx.lineTo(this.w, py);
    }
    ctx.stroke();
    this.gridStep = step;
  }

  drawScaleBar() {
    const { ctx, dpr } = this;
    const step = this.gridStep || niceStep(60 * dpr / this.scale);
    const len = step * this.scale;
    const x = 14 * dpr, y = this.h - 14 * dpr;
    ctx.strokeStyle = this.palette.text;
    ctx.lineWidth = 2 * dpr;
    ctx.beginPath();
    ctx.moveTo(x, y - 4 * dpr); ctx.lineTo(x, y); ctx.lineTo(x + len, y); ctx.lineTo(x + len, y - 4 * dpr);
    ctx.stroke();
    ctx.font = this.fonts.scale;
    ctx.fillStyle = this.palette.text;
    ctx.textAlign = 'left';
    ctx.textBaseline = 'bottom';
    if (this.scaleStep !== step) { this.scaleStep = step; this.scaleText = `${step} units`; }
    ctx.fillText(this.scaleText, x + len + 6 * dpr, y + 2 * dpr);
  }

  drawRoute(ctx, xy, order, len, p, color, width) {
    const { dpr } = this;
    ctx.strokeStyle = color;
    ctx.lineWidth = width * dpr;
    // Dashes cost time proportional to the drawn length in software rasterisers (headless Chromium: ~100 ms
    // for a 2000-sheep tour); beyond a few hundred sheep they are invisible anyway, so the route is solid there.
    if (len <= 300) ctx.setLineDash([6 * dpr, 4 * dpr]);
    ctx.lineJoin = 'miter';
    ctx.beginPath();
    ctx.moveTo(this.sx(p.dog_start[0]), this.sy(p.dog_start[1]));
    for (let t = 0; t < len; t++) {
      const i = order[t];
      ctx.lineTo(this.sx(xy[2 * i]), this.sy(xy[2 * i + 1]));
    }
    ctx.lineTo(this.sx(p.goal[0]), this.sy(p.goal[1]));
    ctx.stroke();
    ctx.setLineDash([]);
  }

  /** The trail as one polyline, skipping points closer than ~0.7 px to the last drawn one. */
  drawTrail(xy, len) {
    const { ctx, dpr } = this;
    ctx.strokeStyle = this.palette.trail;
    ctx.lineWidth = 1.6 * dpr;
    ctx.lineJoin = 'miter';
    ctx.beginPath();
    let lx = this.sx(xy[0]), ly = this.sy(xy[1]);
    ctx.moveTo(lx, ly);
    const eps = 0.7 * dpr;
    for (let j = 2; j + 1 < len; j += 2) {
      const x = this.sx(xy[j]), y = this.sy(xy[j + 1]);
      if (Math.abs(x - lx) + Math.abs(y - ly) >= eps || j + 2 >= len) {
        ctx.lineTo(x, y);
        lx = x; ly = y;
      }
    }
    ctx.stroke();
  }

  drawBanner(text, good) {
    const { ctx, dpr } = this;
    let size = 14 * dpr;
    ctx.font = `600 ${size}px system-ui, sans-serif`;
    const room = this.w - 28 * dpr, tw = ctx.measureText(text).width;
    if (tw > room) {
      size = Math.max(9 * dpr, size * room / tw);
      ctx.font = `600 ${size}px system-ui, sans-serif`;
    }
    const w = Math.min(this.w - 8 * dpr, ctx.measureText(text).width + 24 * dpr), h = size + 14 * dpr;
    const x = (this.w - w) / 2, y = 12 * dpr;
    ctx.fillStyle = good ? this.palette.goalEdge : this.palette.sheep;
    ctx.globalAlpha = 0.92;
    ctx.beginPath();
    if (ctx.roundRect) ctx.roundRect(x, y, w, h, 6 * dpr); else ctx.rect(x, y, w, h);
    ctx.fill();
    ctx.globalAlpha = 1;
    ctx.fillStyle = '#fff';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(text, this.w / 2, y + h / 2);
  }
}
