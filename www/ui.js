// Controls: the settings form, its inline validation messages and the URL query (both ways).
//
// The page's state is the settings object below. Every setting lives in the URL query, so a copied address
// reproduces the run:  ?n=20&rho=0.0012&method=proposed&operator=reverse&iterations=10000&seed=7&model=paper&speed=60
// (+ compare=1, restarts=… for two-opt, play=1 to start playing on load). A missing seed gets a fresh random
// one (written back into the address at once), so every run on screen has its seed in the URL.
//
// Validation is the core's: numbers are parsed here only syntactically (is it a whole number / a decimal?),
// then the wasm module checks ranges (`check_params`, `check_solver`, `check_seed`) and its message is shown
// next to the field (aria-invalid + an aria-live message). Errors raised while building a run are mapped back
// to a field by the field name the core puts in its messages.

export const SPEEDS = [1, 2, 5, 10, 20, 30, 60, 120, 240, 480, 1000, 2000, 5000, Infinity];
export const OPERATORS = ['reverse', 'exchange', 'jump', 'two-opt', 'exact'];
export const METHODS = ['proposed', 'fat'];
export const MODELS = ['paper', 'raw', 'capped', 'raw-capped'];
export const PAPER = { n: 20, rho: 0.0012 };

export const DEFAULTS = Object.freeze({
  n: 20, rho: 0.0012, method: 'proposed', operator: 'reverse', iterations: 10000, restarts: 300,
  seed: '', speed: 60, compare: false, model: 'paper',
});

const FIELD_OF = {
  n: 'n', density: 'rho', rho: 'rho', seed: 'seed', iterations: 'iterations', restarts: 'iterations',
  solver: 'operator', operator: 'operator', method: 'method', model: 'model',
};

/** The form field a core error message is about (`null`: no specific field). */
export function fieldOfError(message) {
  const m = /^invalid ([A-Za-z_]+)\b/.exec(message);
  if (m && FIELD_OF[m[1]]) return FIELD_OF[m[1]];
  return null;
}

const INT = /^\s*\+?\d+\s*$/;
const DEC = /^\s*\+?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?\s*$/;

function nearestSpeedIndex(v) {
  if (v === Infinity) return SPEEDS.length - 1;
  let best = 0;
  for (let i = 0; i < SPEEDS.length - 1; i++) {
    if (Math.abs(Math.log(SPEEDS[i]) - Math.log(v)) < Math.abs(Math.log(SPEEDS[best]) - Math.log(v))) best = i;
  }
  return best;
}

export function speedLabel(v) {
  return v === Infinity ? 'max' : `${v} steps/s`;
}

/** The solver object of the core's JSON form for the settings. */
export function solverOf(s) {
  if (s.operator === 'exact') return { solver: 'exact' };
  if (s.operator === 'two-opt') return { solver: 'two-opt', restarts: s.restarts };
  return { solver: 'rls', operator: s.operator, iterations: s.iterations };
}

const RUN_KEYS = ['n', 'rho', 'seed', 'method', 'compare', 'operator', 'iterations', 'restarts', 'model'];

function sameRun(a, b) {
  return RUN_KEYS.every((k) => a[k] === b[k]);
}

function slotOf(op) {
  return op === 'two-opt' ? 'two-opt' : op === 'exact' || !op ? null : 'rls';
}

export class Controls {
  /**
   * @param {object} core the wasm module's exports
   * @param {object} handlers {apply(settings), play(), step(), reset(), finish(), speed(v), newSeed()}
   */
  constructor(core, handlers) {
    this.core = core;
    this.h = handlers;
    this.limits = core.limits();
    this.form = document.getElementById('controls');
    this.el = {};
    for (const id of ['n', 'rho', 'seed', 'method', 'model', 'compare', 'operator', 'iterations', 'speed', 'speed-out',
      'r-init', 'play', 'step', 'reset', 'finish', 'new-seed', 'preset-paper', 'form-msg', 'share',
      'iterations-label', 'operator-help', 'n-help']) {
      this.el[id] = document.getElementById(id);
    }
    this.el.speed.max = String(SPEEDS.length - 1);
    this.el['n-help'].textContent =
      `a whole number, 1 to ${this.limits.n_max} (proposed method: up to ${this.limits.route_max_sheep})`;
    this.applied = null;     // the settings of the run on screen
    this.slots = { rls: String(DEFAULTS.iterations), 'two-opt': String(DEFAULTS.restarts) };
    this.wire();
  }

  wire() {
    const { el } = this;
    const apply = () => this.apply();
    for (const id of ['n', 'rho', 'seed', 'iterations']) {
      el[id].addEventListener('change', apply);
      el[id].addEventListener('input', () => this.live(id));
      // Enter applies (the form has several text fields and no submit button, so no implicit submission).
      el[id].addEventListener('keydown', (e) => { if (e.key === 'Enter') { e.preventDefault(); apply(); } });
    }
    el.method.addEventListener('change', apply);
    el.model.addEventListener('change', apply);
    el.compare.addEventListener('change', apply);
    el.operator.addEventListener('change', () => {
      // The iterations box holds RLS iterations or two-opt restarts: each keeps its own text.
      const prev = slotOf(this.previousOperator), next = slotOf(el.operator.value);
      if (prev) this.slots[prev] = el.iterations.value;
      if (next) el.iterations.value = this.slots[next];
      this.previousOperator = el.operator.value;
      apply();
    });
    this.form.addEventListener('submit', (e) => { e.preventDefault(); apply(); });
    el['preset-paper'].addEventListener('click', () => {
      el.n.value = String(PAPER.n);
      el.rho.value = String(PAPER.rho);
      apply();
    });
    el['new-seed'].addEventListener('click', () => {
      el.seed.value = this.core.random_seed();
      apply();
    });
    el.speed.addEventListener('input', () => {
      const v = SPEEDS[Number(el.speed.value)];
      el['speed-out'].textContent = speedLabel(v);
      el.speed.setAttribute('aria-valuetext', speedLabel(v));
      this.h.speed(v);
      this.writeUrl();
    });
    el.play.addEventListener('click', () => this.h.play());
    el.step.addEventListener('click', () => this.h.step());
    el.reset.addEventListener('click', () => this.h.reset());
    el.finish.addEventListener('click', () => this.h.finish());
    document.addEventListener('keydown', (e) => this.key(e));
  }

  key(e) {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const t = e.target;
    const tag = t && t.tagName;
    if (tag === 'INPUT' || tag === 'SELECT' || tag === 'TEXTAREA' || (t && t.isContentEditable)) return;
    if (tag === 'BUTTON' && (e.key === ' ' || e.key === 'Enter')) return; // the button handles it
    if (e.key === ' ' || e.key === 'k') { e.preventDefault(); this.h.play(); }
    else if (e.key === 'ArrowRight' || e.key === '.') { e.preventDefault(); this.h.step(); }
    else if (e.key === 'r' || e.key === 'R') { this.h.reset(); }
    else if (e.key === 'e' || e.key === 'E') { this.h.finish(); }
  }

  syncEnabled() {
    const { el } = this;
    const op = el.operator.value;
    const proposed = el.method.value === 'proposed' || el.compare.checked;
    el.operator.disabled = !proposed;
    el.method.disabled = el.compare.checked;
    el.iterations.disabled = !proposed || op === 'exact';
    el['iterations-label'].textContent = op === 'two-opt' ? 'Restarts (kicks after the first descent)' : 'RLS iterations';
    el['operator-help'].textContent = {
      reverse: 'reverse a stretch of the route (the paper’s best)',
      exchange: 'swap two sheep in the order',
      jump: 'move one sheep to another place in the order',
      'two-opt': 'a strong heuristic, far beyond the paper’s RLS',
      exact: `the proven optimum (Held–Karp), N ≤ ${this.limits.exact_max_sheep}`,
    }[op] || '';
  }

  /** Puts `s` (a settings object, possibly with raw strings from a URL) into the form fields. */
  fill(s) {
    const { el } = this;
    el.n.value = String(s.n);
    el.rho.value = String(s.rho);
    el.seed.value = String(s.seed);
    el.method.value = METHODS.includes(s.method) ? s.method : DEFAULTS.method;
    el.model.value = MODELS.includes(s.model) ? s.model : DEFAULTS.model;
    el.operator.value = OPERATORS.includes(s.operator) ? s.operator : DEFAULTS.operator;
    this.previousOperator = el.operator.value;
    this.slots = { rls: String(s.iterations), 'two-opt': String(s.restarts) };
    el.iterations.value = this.slots[slotOf(el.operator.value) || 'rls'];
    el.compare.checked = !!s.compare;
    const si = nearestSpeedIndex(s.speed);
    el.speed.value = String(si);
    el['speed-out'].textContent = speedLabel(SPEEDS[si]);
    el.speed.setAttribute('aria-valuetext', speedLabel(SPEEDS[si]));
    this.syncEnabled();
  }

  /** Reads settings from a URL query string; unknown values are kept raw so that validation reports them. */
  static fromQuery(search) {
    const q = new URLSearchParams(search);
    const s = { ...DEFAULTS };
    const pre = {};
    if (q.has('n')) s.n = q.get('n');
    if (q.has('rho')) s.rho = q.get('rho');
    if (q.has('seed')) s.seed = q.get('seed');
    if (q.has('method')) {
      const m = q.get('method');
      if (METHODS.includes(m)) s.method = m; else pre.method = `unknown method "${m}": choose fat or proposed`;
    }
    if (q.has('operator')) {
      const o = q.get('operator');
      if (OPERATORS.includes(o)) s.operator = o;
      else pre.operator = `unknown operator "${o}": choose one of ${OPERATORS.join(', ')}`;
    }
    if (q.has('model')) {
      const m = q.get('model');
      if (MODELS.includes(m)) s.model = m; else pre.model = `unknown model "${m}": choose one of ${MODELS.join(', ')}`;
    }
    if (q.has('iterations')) s.iterations = q.get('iterations');
    if (q.has('restarts')) s.restarts = q.get('restarts');
    if (q.has('compare')) s.compare = q.get('compare') === '1' || q.get('compare') === 'true';
    if (q.has('speed')) {
      const v = q.get('speed');
      const x = v === 'max' ? Infinity : Number(v);
      if (x > 0) s.speed = x;
    }
    return { settings: s, messages: pre, play: q.get('play') === '1' };
  }

  /** Parses and validates the form. Returns {settings} or {errors: {field: message}}. */
  read() {
    const { el, core } = this;
    const errors = {};
    const s = { ...DEFAULTS };
    const tryCore = (f) => { try { f(); return null; } catch (e) { return String(e.message || e); } };

    const nText = el.n.value;
    if (!INT.test(nText)) errors.n = `N must be a whole number (1 to ${this.limits.n_max})`;
    else {
      s.n = parseInt(nText, 10);
      const m = tryCore(() => core.check_params({ n: s.n }));
      if (m) errors.n = m;
    }
    const rText = el.rho.value;
    if (!DEC.test(rText)) errors.rho = `ρ must be a positive decimal number, e.g. 0.0012`;
    else {
      s.rho = Number(rText);
      const m = tryCore(() => core.check_params({ density: s.rho }));
      if (m) errors.rho = m;
    }
    try { s.seed = core.check_seed(el.seed.value); } catch (e) {
      errors.seed = el.seed.value.trim() === '' ? 'a seed is needed: type a whole number or press “New seed”' : e.message;
    }
    s.method = el.method.value;
    s.model = el.model.value;
    s.compare = el.compare.checked;
    s.operator = el.operator.value;
    const slot = slotOf(s.operator);
    if (slot) this.slots[slot] = el.iterations.value;
    const last = this.applied || DEFAULTS;
    const toInt = (text, fallback) => (INT.test(text) ? parseInt(text, 10) : fallback);
    s.iterations = toInt(this.slots.rls, last.iterations);
    s.restarts = toInt(this.slots['two-opt'], last.restarts);
    if (slot && (s.method === 'proposed' || s.compare)) {
      const what = slot === 'two-opt' ? 'restarts' : 'iterations';
      const max = slot === 'two-opt' ? this.limits.max_restarts : this.limits.max_iterations;
      const text = this.slots[slot];
      if (!INT.test(text) || Number(text) > max) {
        errors.iterations = `invalid ${what} = ${text.trim() || '(empty)'}: must be an integer in 0..=${max}`;
      } else {
        const m = tryCore(() => core.check_solver(solverOf(s)));
        if (m) errors.iterations = m;
      }
    }
    s.speed = SPEEDS[Number(el.speed.value)];
    return Object.keys(errors).length ? { errors } : { settings: s };
  }

  /** Shows `messages` ({field: text}); fields not named are cleared. */
  showMessages(messages) {
    for (const field of ['n', 'rho', 'seed', 'model', 'method', 'operator', 'iterations']) {
      const input = this.el[field];
      const msg = document.getElementById(`${field}-msg`);
      const text = messages[field] || '';
      if (msg.textContent !== text) msg.textContent = text;
      if (text) input.setAttribute('aria-invalid', 'true'); else input.removeAttribute('aria-invalid');
      input.closest('.field').classList.toggle('invalid', !!text);
    }
    const general = messages._ || '';
    if (this.el['form-msg'].textContent !== general) this.el['form-msg'].textContent = general;
  }

  /** Validates and, if everything is valid, hands the settings to the app (which builds the run). */
  apply() {
    this.syncEnabled();
    const r = this.read();
    if (r.errors) {
      this.showMessages(r.errors);
      return false;
    }
    if (this.applied && sameRun(this.applied, r.settings)) {
      // Nothing that defines the run changed (e.g. Enter, then the blur's change event): keep it going.
      this.showMessages({});
      return true;
    }
    const err = this.h.apply(r.settings);
    if (err) {
      const field = fieldOfError(err);
      this.showMessages(field ? { [field]: err } : { _: err });
      return false;
    }
    this.showMessages({});
    this.applied = r.settings;
    this.writeUrl();
    this.live('n');
    return true;
  }

  /** Live feedback while typing: R_init next to ρ. */
  live() {
    const { el } = this;
    let text = '–';
    if (INT.test(el.n.value) && DEC.test(el.rho.value)) {
      try { text = this.core.initial_radius(parseInt(el.n.value, 10), Number(el.rho.value)).toFixed(2); } catch { /* shown on apply */ }
    }
    if (el['r-init'].textContent !== text) el['r-init'].textContent = text;
  }

  /** The query string of the applied settings (and the current speed). */
  query() {
    const s = this.applied;
    if (!s) return '';
    const q = new URLSearchParams();
    q.set('n', String(s.n));
    q.set('rho', String(s.rho));
    q.set('method', s.method);
    q.set('operator', s.operator);
    q.set('iterations', String(s.iterations));
    if (s.operator === 'two-opt') q.set('restarts', String(s.restarts));
    q.set('seed', s.seed);
    q.set('model', s.model);
    const v = SPEEDS[Number(this.el.speed.value)];
    q.set('speed', v === Infinity ? 'max' : String(v));
    if (s.compare) q.set('compare', '1');
    return '?' + q.toString();
  }

  writeUrl() {
    const q = this.query();
    if (!q) return;
    const url = location.pathname + q + location.hash;
    if (location.search !== q) history.replaceState(null, '', url);
    this.el.share.href = url;
  }

  setPlaying(playing) {
    const b = this.el.play;
    b.setAttribute('aria-pressed', playing ? 'true' : 'false');
    b.textContent = playing ? '❚❚ Pause' : '▶ Play';
  }
}
