// Canvas drawing of one stage (the flock, the dog, the goal, the route) from typed-array views.
//
// World coordinates have y up (the paper's figures); the transform is the stage's Viewport of the shared
// Camera (camera.js: zoom, pan, fit, follow). The canvas backing store follows the box's CSS size times
// devicePixelRatio, so lines stay crisp on high-DPI screens. The flock is drawn as stamps (sheep-layer.js: the
// vector look at a fraction of the cost), the route from a cached layer, the rest as a few batched paths.
// Nothing here allocates per frame except what the Canvas API does.
//
// # Layers (the extension point for overlays)
// Other modules draw on the stages through registered layers:
//
//   import { addLayer, requestRedraw } from './render.js';
//   const remove = addLayer('forces', (ctx, camera, scene) => { … }, { order: 10 });
//
// * A layer is called for every stage, every time the stage is drawn, after the base scene: with `order < 0`
//   after the goal, the route and the trail but below the sheep; with `order >= 0` above the sheep and the dog
//   (lower orders first). Same name again replaces the layer; `remove()` / `removeLayer(name)` takes it off.
// * `ctx` is the stage's 2D context with the identity transform (backing-store pixels); save/restore what you
//   change (the renderer resets the transform, alpha, dash and composite mode after each layer anyway).
// * `camera` is the stage's Viewport (camera.js): `sx(x)`, `sy(y)`, `toScreen(x, y)`, `toWorld(cssX, cssY)`,
//   `scale` (px per world unit), `dpr`, `w`, `h`, and the visible world rectangle `x0, y0, x1, y1`.
// * `scene` is the stage's scene object (documented at StageRenderer.draw): the sheep positions, the dog, the
//   trail, the route, plus `kind` ('fat' | 'proposed'), `sim` (the wasm Simulation, or null while designing),
//   `design` (the wasm RouteDesign or null), `k` and `sheepRadius` (px, as the sheep were drawn).
// * The page draws only when something changed (a step, the camera, the size, the theme). A layer whose own
//   state changed (a checkbox, a hovered sheep) calls `requestRedraw()`; the next animation frame redraws.
// * Clicks on a stage that did not drag fire a `worldclick` event on its canvas (see camera.js).

import { t, currentLang } from './i18n.js';
import { Phase, DogLayout as DL } from './pkg/sheepdog.js';
import { SheepLayer } from './sheep-layer.js';
import { Viewport } from './camera.js';

export { Bounds } from './camera.js';

/** Every user-visible string of this file. */
export const TEXT = {
  goal: 'G',
  start: 'S',
  scale: (step) => t('render.scale', { count: step }),
};

const TAU = Math.PI * 2;
/** The dogs' numbers drawn beside them (several dogs). */
const DOG_NUMBERS = ['1', '2', '3', '4', '5', '6', '7', '8'];
/** The trail's last TRAIL_FADE steps are drawn in TRAIL_CHUNKS pieces, fading in; older parts are faint. */
const TRAIL_FADE = 400,
  TRAIL_CHUNKS = 8,
  TRAIL_OLD_ALPHA = 0.28;

const registry = [];
let redrawWanted = true;

/** Adds (or replaces) the drawing layer `name`; returns a function that removes it. See the top of this file. */
export function addLayer(name, draw, { order = 0 } = {}) {
  removeLayer(name);
  registry.push({ name, draw, order });
  registry.sort((a, b) => a.order - b.order);
  redrawWanted = true;
  return () => removeLayer(name);
}

export function removeLayer(name) {
  const i = registry.findIndex((l) => l.name === name);
  if (i >= 0) {
    registry.splice(i, 1);
    redrawWanted = true;
  }
}

/** Asks for a redraw of every stage at the next animation frame (for layers whose own state changed). */
export function requestRedraw() {
  redrawWanted = true;
}

/** Whether a redraw was asked for since the last call (main.js' frame loop). */
export function takeRedraw() {
  const r = redrawWanted;
  redrawWanted = false;
  return r;
}

/** Reads the palette from CSS custom properties (so light/dark themes live in style.css). */
export function readPalette(el = document.documentElement) {
  const cs = getComputedStyle(el);
  const v = (name, fallback) => cs.getPropertyValue(name).trim() || fallback;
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
    // Several dogs (issue 25): dog j's colour (--c-dog-1 … --c-dog-8: Okabe–Ito hues, each at least 3:1 against
    // the canvas in both themes; dog 1 is the one dog's blue). Each dog also carries its number.
    dogs: Array.from({ length: 8 }, (_, j) => v(`--c-dog-${j + 1}`, '#2e6fdb')),
  };
}

/** The opacity of a dog's trail with several dogs (drawn in the dog's own colour). */
const TEAM_TRAIL_ALPHA = 0.6;
/** The opacity of a dog's planned route with several dogs (the proposed method's split). */
const TEAM_ROUTE_ALPHA = 0.55;

/** A "nice" step (1, 2 or 5 × 10^k) close to `raw`. */
export function niceStep(raw) {
  if (!(raw > 0) || !Number.isFinite(raw)) return 1;
  const p = 10 ** Math.floor(Math.log10(raw));
  const f = raw / p;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
}

export class StageRenderer {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {object} palette readPalette()
   * @param {import('./camera.js').Camera} camera the camera shared by every stage
   */
  constructor(canvas, palette, camera) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d', { alpha: false });
    this.palette = palette;
    this.camera = camera;
    this.view = new Viewport(canvas);
    camera.viewports.push(this.view);
    this.sheepLayer = new SheepLayer();
    this.dpr = 1;
    this.dirtySize = true;
    this.drawn = 0;
    const box = canvas.parentElement;
    this.resizeObserver = new ResizeObserver(() => {
      this.dirtySize = true;
      redrawWanted = true;
    });
    this.resizeObserver.observe(box);
  }

  dispose() {
    this.resizeObserver.disconnect();
    const i = this.camera.viewports.indexOf(this.view);
    if (i >= 0) this.camera.viewports.splice(i, 1);
  }

  get w() {
    return this.view.w;
  }
  get h() {
    return this.view.h;
  }

  /** Matches the backing store to the box's CSS size × devicePixelRatio (called before the camera tracks). */
  syncSize() {
    const dpr = window.devicePixelRatio || 1;
    if (!this.dirtySize && dpr === this.dpr) return false;
    this.dirtySize = false;
    const box = this.canvas.parentElement;
    const cssW = Math.max(1, box.clientWidth),
      cssH = Math.max(1, box.clientHeight);
    this.dpr = dpr;
    this.fonts = {
      small: `${10 * dpr}px system-ui, sans-serif`,
      label: `600 ${13 * dpr}px system-ui, sans-serif`,
      scale: `${11 * dpr}px system-ui, sans-serif`,
    };
    this.view.resize(cssW, cssH, dpr);
    const { w, h } = this.view;
    if (this.canvas.width !== w) this.canvas.width = w;
    if (this.canvas.height !== h) this.canvas.height = h;
    this.canvas.style.width = cssW + 'px';
    this.canvas.style.height = cssH + 'px';
    this.sheepLayer.resize(w, h);
    return true;
  }

  sx(x) {
    return this.view.sx(x);
  }
  sy(y) {
    return this.view.sy(y);
  }
  get scale() {
    return this.view.scale;
  }

  /**
   * Draws one frame of a scene (main.js fills one reused scene object per side), through the camera's
   * current transform (call camera.track first):
   * * `stage`: 'design' (phase 1) or 'herd' (phase 2); `params`: the run's parameters; `rInit`: R_init (eq. 27);
   * * `sheep`, `sheepLen`: the sheep positions (interleaved x, y) and their count of values;
   * * `routeXY`, `order`, `orderLen`, `routeVersion`: the positions the route was planned on, the order π, its
   *   length and a number that changes whenever π does (the route layer is redrawn only then);
   * * `trail`, `trailLen`: the dog's trail (interleaved x, y); `dogX`, `dogY`: the dog;
   * * `target`, `destination`: the target sheep of the last step and π_ν (−1: none); `phase`: a Phase value
   *   (−1 while designing); `running`: whether the run goes on;
   * * `gatheredMask`: 1 for each sheep in I (null under FAT);
   * * `dogs` (M), `dogRows` (every dog's DogLayout row) and `dogTrails` (each dog's trail view): with M > 1 the
   *   dogs and trails are drawn from these, each in its colour and with its number;
   * * for layers: `kind`, `sim`, `design`, `k`; `sheepRadius` is set here.
   */
  draw(s) {
    const { ctx, palette: c, dpr, view } = this;
    this.drawn++;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.globalAlpha = 1;
    ctx.fillStyle = c.bg;
    ctx.fillRect(0, 0, view.w, view.h);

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
    const gx = this.sx(p.goal[0]),
      gy = this.sy(p.goal[1]);
    ctx.fillStyle = c.goal;
    ctx.strokeStyle = c.goalEdge;
    ctx.lineWidth = 1.5 * dpr;
    ctx.beginPath();
    ctx.arc(gx, gy, Math.max(2 * dpr, p.goal_radius * this.scale), 0, TAU);
    ctx.fill();
    ctx.stroke();
    this.label(TEXT.goal, gx, gy, c.goalEdge, 'center');

    // Planned route S → π → G over the positions it was planned on (a cached layer: see routeLayer()).
    if (s.routeXY && (s.orderLen > 0 || s.dogRoutes)) {
      ctx.drawImage(this.routeLayer(s), 0, 0);
    }

    // Dog's trail: the recent part fading in, the older part faint (with several dogs, each in its colour).
    const team = s.dogs > 1 && s.dogRows;
    if (team) {
      for (let j = 0; j < s.dogs; j++) {
        const len = s.dogRows[DL.Stride * j + DL.TrailLen];
        if (len >= 4) this.drawTrail(s.dogTrails[j], len, c.dogs[j], TEAM_TRAIL_ALPHA);
      }
    } else if (s.trail && s.trailLen >= 4) this.drawTrail(s.trail, s.trailLen);

    // Start S.
    const sxp = this.sx(p.dog_start[0]),
      syp = this.sy(p.dog_start[1]);
    const q = 5 * dpr;
    ctx.fillStyle = c.bg;
    ctx.strokeStyle = c.start;
    ctx.lineWidth = 2 * dpr;
    ctx.fillRect(sxp - q, syp - q, 2 * q, 2 * q);
    ctx.strokeRect(sxp - q, syp - q, 2 * q, 2 * q);
    this.label(TEXT.start, sxp + 8 * dpr, syp - 8 * dpr, c.start, 'left');

    const sheep = s.sheep,
      n2 = s.sheepLen;
    // Quantised to 1/8 px so that zooming reuses a few stamp sets.
    const r = Math.round(Math.min(6, Math.max(n2 <= 400 ? 2.6 : 1.5, (1.5 * this.scale) / dpr)) * dpr * 8) / 8;
    s.sheepRadius = r;

    // Proposed-method overlays: the provisional destination x_πν with its g_r disk (the gather test, eq. 21),
    // or, while approaching, the r_d disk around π₁ (the capture test, eq. 19).
    if (s.stage === 'herd' && s.destination >= 0) {
      const dx = this.sx(sheep[2 * s.destination]),
        dy = this.sy(sheep[2 * s.destination + 1]);
      this.ring(dx, dy, p.goal_radius * this.scale, c.dest, [5 * dpr, 4 * dpr]);
      this.ring(dx, dy, r + 4 * dpr, c.dest, null, 2.2);
    } else if (s.stage === 'herd' && s.phase === Phase.Approach && s.orderLen > 0) {
      const f = s.order[0];
      const dx = this.sx(sheep[2 * f]),
        dy = this.sy(sheep[2 * f + 1]);
      this.ring(dx, dy, p.capture_radius * this.scale, c.dest, [5 * dpr, 4 * dpr]);
      this.ring(dx, dy, r + 4 * dpr, c.dest, null, 2.2);
    }
    // Dog → target sheep (the attraction term v_d1, eq. 12); with several dogs, each dog to its own.
    if (team && s.stage === 'herd' && s.running) {
      ctx.globalAlpha = 0.55;
      ctx.lineWidth = 1 * dpr;
      ctx.setLineDash([1.5 * dpr, 3 * dpr]);
      for (let j = 0; j < s.dogs; j++) {
        const o = DL.Stride * j,
          t = s.dogRows[o + DL.Target];
        if (t < 0) continue;
        ctx.strokeStyle = c.dogs[j];
        ctx.beginPath();
        ctx.moveTo(this.sx(s.dogRows[o + DL.X]), this.sy(s.dogRows[o + DL.Y]));
        ctx.lineTo(this.sx(sheep[2 * t]), this.sy(sheep[2 * t + 1]));
        ctx.stroke();
      }
      ctx.setLineDash([]);
      ctx.globalAlpha = 1;
    } else if (s.stage === 'herd' && s.target >= 0 && s.running) {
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

    this.drawLayers(s, -Infinity, 0);

    // Sheep: stamped, outside I first, then the gathered set I on top.
    const mask = s.gatheredMask;
    const edge = r >= 2.5 * dpr;
    const lw = Math.max(0.8, 0.18 * r);
    const L = this.sheepLayer;
    L.begin();
    L.stamp(sheep, n2, mask, 0, view, r, c.sheep, edge ? c.sheepEdge : null, lw);
    if (mask) L.stamp(sheep, n2, mask, 1, view, r, c.gathered, edge ? c.gatheredEdge : null, lw);
    L.end(ctx);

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

    // Dog (with several dogs: each in its colour, its number beside it, so that colour is not the only cue).
    if (team) {
      const rd = Math.max(r * 1.35, 4.5 * dpr);
      for (let j = 0; j < s.dogs; j++) {
        const o = DL.Stride * j;
        const x = this.sx(s.dogRows[o + DL.X]),
          y = this.sy(s.dogRows[o + DL.Y]);
        ctx.beginPath();
        ctx.arc(x, y, rd, 0, TAU);
        ctx.fillStyle = c.dogs[j];
        ctx.fill();
        ctx.lineWidth = 2 * dpr;
        ctx.strokeStyle = c.bg;
        ctx.stroke();
      }
      for (let j = 0; j < s.dogs; j++) {
        const o = DL.Stride * j;
        this.label(
          DOG_NUMBERS[j],
          // outside the inspector's selection ring (overlay.js' selectRing: about rd + 7.5 px)
          this.sx(s.dogRows[o + DL.X]) + rd + 5 * dpr,
          this.sy(s.dogRows[o + DL.Y]) - rd - 5 * dpr,
          c.dogs[j],
          'left',
        );
      }
    } else if (Number.isFinite(s.dogX)) {
      const x = this.sx(s.dogX),
        y = this.sy(s.dogY);
      const rd = Math.max(r * 1.35, 4.5 * dpr);
      ctx.beginPath();
      ctx.arc(x, y, rd, 0, TAU);
      ctx.fillStyle = c.dog;
      ctx.fill();
      ctx.lineWidth = 2 * dpr;
      ctx.strokeStyle = c.bg;
      ctx.stroke();
    }
    this.drawLayers(s, 0, Infinity);
    this.drawScaleBar();
  }

  /** The registered layers with lo ≤ order < hi. */
  drawLayers(scene, lo, hi) {
    const { ctx } = this;
    for (const l of registry) {
      if (l.order < lo || l.order >= hi) continue;
      try {
        l.draw(ctx, this.view, scene);
      } finally {
        ctx.setTransform(1, 0, 0, 1, 0, 0);
        ctx.globalAlpha = 1;
        ctx.globalCompositeOperation = 'source-over';
        ctx.setLineDash([]);
      }
    }
  }

  /**
   * The route drawn on its own canvas, redrawn only when the route, the view or the size changed. A long
   * route is costly to rasterise in software (thousands of long antialiased segments), and in phase 2 it never
   * changes; in phase 1 a big route (N > 300) is redrawn at most about 8 times per second.
   */
  routeLayer(s) {
    let L = this.layer;
    if (!L) {
      L = this.layer = {
        canvas: document.createElement('canvas'),
        w: 0,
        h: 0,
        scale: 0,
        ox: 0,
        oy: 0,
        stage: '',
        version: -1,
        palette: null,
        time: -Infinity,
        cost: 0,
      };
    }
    const v = this.view;
    const sameView =
      L.w === v.w &&
      L.h === v.h &&
      L.scale === v.scale &&
      L.ox === v.ox &&
      L.oy === v.oy &&
      L.stage === s.stage &&
      L.palette === this.palette;
    if (sameView && L.version === s.routeVersion) return L.canvas;
    const now = performance.now();
    // A big route still changing (phase 1): redraw it at most every 120 ms, and rarely enough that redrawing
    // takes under a tenth of the time (a random 2000-sheep tour costs tens of ms to rasterise in software).
    if (sameView && s.orderLen > 300 && now - L.time < Math.max(120, 10 * L.cost)) {
      redrawWanted = true; // come back for the newest route
      return L.canvas;
    }
    const cv = L.canvas;
    if (cv.width !== v.w) cv.width = v.w;
    if (cv.height !== v.h) cv.height = v.h;
    const ctx = cv.getContext('2d');
    ctx.clearRect(0, 0, cv.width, cv.height);
    const c = this.palette;
    const design = s.stage === 'design';
    if (s.dogRoutes) {
      // Several dogs' routes (the proposed method's split): dog j from its start through its sheep to G, faint, in
      // its colour.
      ctx.globalAlpha = TEAM_ROUTE_ALPHA;
      for (let j = 0; j < s.dogs; j++) {
        const route = s.dogRoutes[j],
          trail = s.dogTrails[j];
        if (!trail) continue;
        this.drawRoute(ctx, s.routeXY, route, route.length, s.params, c.dogs[j], 1.4, trail[0], trail[1]);
      }
      ctx.globalAlpha = 1;
    } else
      this.drawRoute(
        ctx,
        s.routeXY,
        s.order,
        s.orderLen,
        s.params,
        design ? c.route : c.routeFaint,
        design ? 1.6 : 1.2,
      );
    ctx.getImageData(0, 0, 1, 1); // rasterise now, so that the cost below is the real one
    Object.assign(L, {
      w: v.w,
      h: v.h,
      scale: v.scale,
      ox: v.ox,
      oy: v.oy,
      stage: s.stage,
      version: s.routeVersion,
      palette: this.palette,
      time: now,
      cost: performance.now() - now,
    });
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
    const { ctx, dpr, view: v } = this;
    const step = niceStep((110 * dpr) / v.scale);
    ctx.strokeStyle = this.palette.grid;
    ctx.lineWidth = 1;
    ctx.beginPath();
    for (let x = Math.ceil(v.x0 / step) * step; x <= v.x1; x += step) {
      const px = Math.round(v.sx(x)) + 0.5;
      ctx.moveTo(px, 0);
      ctx.lineTo(px, v.h);
    }
    for (let y = Math.ceil(v.y0 / step) * step; y <= v.y1; y += step) {
      const py = Math.round(v.sy(y)) + 0.5;
      ctx.moveTo(0, py);
      ctx.lineTo(v.w, py);
    }
    ctx.stroke();
    this.gridStep = step;
  }

  drawScaleBar() {
    const { ctx, dpr } = this;
    const step = this.gridStep || niceStep((60 * dpr) / this.scale);
    const len = step * this.scale;
    const x = 14 * dpr,
      y = this.h - 14 * dpr;
    ctx.strokeStyle = this.palette.text;
    ctx.lineWidth = 2 * dpr;
    ctx.beginPath();
    ctx.moveTo(x, y - 4 * dpr);
    ctx.lineTo(x, y);
    ctx.lineTo(x + len, y);
    ctx.lineTo(x + len, y - 4 * dpr);
    ctx.stroke();
    ctx.font = this.fonts.scale;
    ctx.fillStyle = this.palette.text;
    ctx.textAlign = 'left';
    ctx.textBaseline = 'bottom';
    if (this.scaleStep !== step || this.scaleLang !== currentLang()) {
      this.scaleStep = step;
      this.scaleLang = currentLang();
      this.scaleText = TEXT.scale(step);
    }
    ctx.fillText(this.scaleText, x + len + 6 * dpr, y + 2 * dpr);
  }

  /** The route from (x0, y0) (default: the dog's start S) through `order` (`len` sheep at `xy`) to G. */
  drawRoute(ctx, xy, order, len, p, color, width, x0 = p.dog_start[0], y0 = p.dog_start[1]) {
    const { dpr } = this;
    ctx.strokeStyle = color;
    ctx.lineWidth = width * dpr;
    // Dashes cost time proportional to the drawn length in software rasterisers (headless Chromium: ~100 ms
    // for a 2000-sheep tour); beyond a few hundred sheep they are invisible anyway, so the route is solid there.
    if (len <= 300) ctx.setLineDash([6 * dpr, 4 * dpr]);
    ctx.lineJoin = 'miter';
    ctx.beginPath();
    ctx.moveTo(this.sx(x0), this.sy(y0));
    for (let t = 0; t < len; t++) {
      const i = order[t];
      ctx.lineTo(this.sx(xy[2 * i]), this.sy(xy[2 * i + 1]));
    }
    ctx.lineTo(this.sx(p.goal[0]), this.sy(p.goal[1]));
    ctx.stroke();
    ctx.setLineDash([]);
  }

  /**
   * The trail x_d[0..=k] (interleaved, `len` values): the points before the last TRAIL_FADE steps as one faint
   * polyline, the last TRAIL_FADE steps in TRAIL_CHUNKS pieces of rising opacity (the newest at full colour).
   * Points closer than ~0.7 px to the last drawn one are skipped.
   */
  drawTrail(xy, len, color = this.palette.trail, alpha = 1) {
    const { ctx, dpr } = this;
    ctx.strokeStyle = color;
    ctx.lineWidth = 1.6 * dpr;
    ctx.lineJoin = 'round';
    const points = len >> 1;
    const fadeFrom = Math.max(0, points - 1 - TRAIL_FADE);
    if (fadeFrom > 0) {
      ctx.globalAlpha = alpha * TRAIL_OLD_ALPHA;
      this.polyline(xy, 0, fadeFrom);
    }
    const chunk = Math.max(1, Math.ceil((points - 1 - fadeFrom) / TRAIL_CHUNKS));
    for (let a = fadeFrom, piece = 0; a < points - 1; a += chunk, piece++) {
      const b = Math.min(points - 1, a + chunk);
      // The newest piece is piece TRAIL_CHUNKS − 1 when the trail is long; a short trail is all newest.
      const age = (points - 1 - b) / Math.max(1, TRAIL_FADE);
      ctx.globalAlpha = alpha * (TRAIL_OLD_ALPHA + (1 - TRAIL_OLD_ALPHA) * (1 - age));
      this.polyline(xy, a, b);
    }
    ctx.globalAlpha = 1;
  }

  /** Strokes the trail's points a..=b. */
  polyline(xy, a, b) {
    const { ctx, dpr } = this;
    ctx.beginPath();
    let lx = this.sx(xy[2 * a]),
      ly = this.sy(xy[2 * a + 1]);
    ctx.moveTo(lx, ly);
    const eps = 0.7 * dpr;
    for (let i = a + 1; i <= b; i++) {
      const x = this.sx(xy[2 * i]),
        y = this.sy(xy[2 * i + 1]);
      if (Math.abs(x - lx) + Math.abs(y - ly) >= eps || i === b) {
        ctx.lineTo(x, y);
        lx = x;
        ly = y;
      }
    }
    ctx.stroke();
  }
}
