// Controls: the settings form, its inline validation messages and the URL query (both ways).
//
// The page's state is a settings object {n, rho, method, operator, iterations, restarts, seed, model, speed,
// compare}. Every setting lives in the URL query, so a copied address reproduces the run:
//   ?n=20&rho=0.0012&method=proposed&operator=reverse&iterations=10000&seed=7&model=paper&speed=60
// (+ compare=1, restarts=… for two-opt, play=1 to start playing on load). A missing seed gets a fresh random
// one (written back into the address at once), so every run on screen has its seed in the URL.
//
// What the options are, their defaults and their limits come from the core (`choices()`, `limits()`,
// `default_params()`): this file only holds their human labels, keyed by the core's names. The select menus are
// built from the core's lists; a name without a label (or a label for a name the core does not have) is
// reported on the console, which the page test treats as a failure, so a new option needs just its label here.
//
// Validation is the core's: numbers are parsed here only syntactically (is it a whole number / a decimal?),
// then the wasm module checks ranges (`check_params`, `check_solver`, `check_seed`, `check_choice`) and its
// message is shown next to the field (aria-invalid + an aria-live message). An error raised while building a
// run carries the core field it concerns (`error.field`), which FORM_FIELD maps to the form control.

export const SPEEDS = [1, 2, 5, 10, 20, 30, 60, 120, 240, 480, 1000, 2000, 5000, Infinity];

/** The page's own starting choices: the speed, and the method (where it differs from the core on purpose). */
const PAGE_START = {
  // The page opens on the method the paper proposes (the CLI's default method is FAT, the baseline).
  method: 'proposed',
  speed: 60,
};

/** Human labels of the core's option names; a function gets {limits, stepCap}. */
const LABELS = {
  model: {
    paper: 'paper: eqs. 1–7 literally',
    raw: 'raw: alignment averages raw velocities',
    capped: (c) => `capped: a sheep steps at most ${c.stepCap}`,
    'raw-capped': 'raw + capped',
  },
  method: {
    fat: 'FAT: farthest agent targeting',
    proposed: 'Proposed: TSP route, then gather',
  },
  solver: {
    exchange: 'RLS · Exchange',
    jump: 'RLS · Jump',
    reverse: 'RLS · Reverse',
    exact: (c) => `Exact (Held–Karp, N ≤ ${c.limits.exact_max_sheep})`,
    'two-opt': '2-opt + Or-opt (iterated local search)',
  },
};

/** The help line under the solver menu, by solver name. */
const SOLVER_HELP = {
  exchange: 'swap two sheep in the order',
  jump: 'move one sheep to another place in the order',
  reverse: 'reverse a stretch of the route (the paper’s best)',
  exact: (c) => `the proven optimum (Held–Karp), N ≤ ${c.limits.exact_max_sheep}`,
  'two-opt': 'a strong heuristic, far beyond the paper’s RLS',
};

/** The form control that shows an error on a core field (`error.field`); other fields go to the form's line. */
const FORM_FIELD = {
  n: 'n', density: 'rho', seed: 'seed', iterations: 'iterations', restarts: 'iterations',
  solver: 'operator', operator: 'operator', method: 'method', model: 'model',
};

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

/** The text of `table[name]` (a string, or a function of `context`), or null. */
function textOf(table, name, context) {
  const t = table[name];
  return t === undefined ? null : typeof t === 'function' ? t(context) : t;
}

/**
 * Checks that `table` labels exactly the core's `names`; reports what is missing or stale on the console
 * (the page test fails on console errors).
 */
function checkLabels(what, table, names) {
  for (const name of names) if (!(name in table)) console.error(`no label for the ${what} "${name}"`);
  for (const name of Object.keys(table)) if (!names.includes(name)) console.error(`a label for a ${what} the core does not have: "${name}"`);
}

const RUN_KEYS = ['n', 'rho', 'seed', 'method', 'compare', 'operator', 'iterations', 'restarts', 'model'];

function sameRun(a, b) {
  return RUN_KEYS.every((k) => a[k] === b[k]);
}

export class Controls {
  /**
   * @param {object} core the wasm module's exports
   * @param {object} handlers {apply(settings) → null | Error, play(), step(), reset(), finish(), speed(v)}
   */
  constructor(core, handlers) {
    this.core = core;
    this.h = handlers;
    this.limits = core.limits();
    this.choices = core.choices();
    /** Each solver's family (`rls`, `exact`, `two-opt`: the tag of its JSON form), by solver name. */
    this.kinds = Object.fromEntries(this.choices.solver.names.map((s) => [s, core.solver_kind(s)]));
    const table1 = core.default_params();
    this.context = { limits: this.limits, stepCap: core.model_options('capped').step_cap };
    /** The settings a page without a query starts from. */
    this.defaults = Object.freeze({
      n: table1.n, rho: table1.density, method: PAGE_START.method, operator: this.choices.solver.default,
      iterations: this.limits.default_iterations, restarts: this.limits.default_restarts, seed: '', speed: PAGE_START.speed,
      compare: false, model: this.choices.model.default,
    });
    this.form = document.getElementById('controls');
    this.el = {};
    for (const id of ['n', 'rho', 'seed', 'method', 'model', 'compare', 'operator', 'iterations', 'speed', 'speed-out',
      'r-init', 'play', 'step', 'reset', 'finish', 'new-seed', 'preset-paper', 'form-msg', 'share',
      'iterations-label', 'operator-help', 'n-help']) {
      this.el[id] = document.getElementById(id);
    }
    this.buildMenus();
    this.el.speed.max = String(SPEEDS.length - 1);
    this.el['n-help'].textContent =
      `a whole number, 1 to ${this.limits.n_max} (proposed method: up to ${this.limits.route_max_sheep})`;
    this.el['preset-paper'].textContent = `Paper example: N = ${table1.n}, ρ = ${table1.density}`;
    this.applied = null;     // the settings of the run on screen
    this.slots = { rls: String(this.defaults.iterations), 'two-opt': String(this.defaults.restarts) };
    this.wire();
  }

  /** Fills the model, method and solver menus with the core's names and this file's labels. */
  buildMenus() {
    const { choices: c, context } = this;
    checkLabels('model reading', LABELS.model, c.model.names);
    checkLabels('method', LABELS.method, c.method.names);
    checkLabels('solver', LABELS.solver, c.solver.names);
    checkLabels('solver help', SOLVER_HELP, c.solver.names);
    const option = (table, name) => {
      const o = document.createElement('option');
      o.value = name;
      o.textContent = textOf(table, name, context) ?? name;
      return o;
    };
    this.el.model.replaceChildren(...c.model.names.map((m) => option(LABELS.model, m)));
    this.el.method.replaceChildren(...c.method.names.map((m) => option(LABELS.method, m)));
    // The solvers in two groups: the paper's RLS operators, then the stronger solvers.
    const rls = document.createElement('optgroup');
    rls.label = 'RLS mutation (the paper)';
    const strong = document.createElement('optgroup');
    strong.label = 'Stronger solvers';
    for (const s of c.solver.names) (this.kinds[s] === 'rls' ? rls : strong).append(option(LABELS.solver, s));
    this.el.operator.replaceChildren(rls, strong);
  }

  /**
   * Which text the iterations box holds for a solver, by its family: RLS iterations ('rls'), two-opt restarts
   * ('two-opt'), or none (null: exact has no budget).
   */
  slotOf(name) {
    const kind = this.kinds[name];
    return kind === 'rls' || kind === 'two-opt' ? kind : null;
  }

  /** The solver object of the core's JSON form for the settings. */
  solverOf(s) {
    const kind = this.kinds[s.operator];
    if (kind === 'rls') return { solver: kind, operator: s.operator, iterations: s.iterations };
    if (kind === 'two-opt') return { solver: kind, restarts: s.restarts };
    return { solver: kind };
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
      const prev = this.slotOf(this.previousOperator), next = this.slotOf(el.operator.value);
      if (prev) this.slots[prev] = el.iterations.value;
      if (next) el.iterations.value = this.slots[next];
      this.previousOperator = el.operator.value;
      apply();
    });
    this.form.addEventListener('submit', (e) => { e.preventDefault(); apply(); });
    el['preset-paper'].addEventListener('click', () => {
      el.n.value = String(this.defaults.n);
      el.rho.value = String(this.defaults.rho);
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

  /** The label of the iterations box for solver `op` (`short`: its name in messages). */
  budgetLabel(op, short = false) {
    if (this.slotOf(op) !== 'two-opt') return 'RLS iterations';
    return short ? 'Restarts' : 'Restarts (kicks after the first descent)';
  }

  syncEnabled() {
    const { el } = this;
    const op = el.operator.value;
    const proposed = el.method.value === 'proposed' || el.compare.checked;
    el.operator.disabled = !proposed;
    el.method.disabled = el.compare.checked;
    el.iterations.disabled = !proposed || this.slotOf(op) === null;
    el['iterations-label'].textContent = this.budgetLabel(op);
    el['operator-help'].textContent = textOf(SOLVER_HELP, op, this.context) ?? '';
  }

  /** Puts `s` (a settings object, possibly with raw strings from a URL) into the form fields. */
  fill(s) {
    const { el, choices: c, defaults: d } = this;
    el.n.value = String(s.n);
    el.rho.value = String(s.rho);
    el.seed.value = String(s.seed);
    el.method.value = c.method.names.includes(s.method) ? s.method : d.method;
    el.model.value = c.model.names.includes(s.model) ? s.model : d.model;
    el.operator.value = c.solver.names.includes(s.operator) ? s.operator : d.operator;
    this.previousOperator = el.operator.value;
    this.slots = { rls: String(s.iterations), 'two-opt': String(s.restarts) };
    el.iterations.value = this.slots[this.slotOf(el.operator.value) || 'rls'];
    el.compare.checked = !!s.compare;
    const si = nearestSpeedIndex(s.speed);
    el.speed.value = String(si);
    el['speed-out'].textContent = speedLabel(SPEEDS[si]);
    el.speed.setAttribute('aria-valuetext', speedLabel(SPEEDS[si]));
    this.syncEnabled();
  }

  /**
   * Reads settings from a URL query string. Unknown numbers are kept raw so that validation reports them; an
   * unknown name is replaced by the default and the core's message for it is returned in `messages`.
   */
  fromQuery(search) {
    const q = new URLSearchParams(search);
    const s = { ...this.defaults };
    const messages = {};
    if (q.has('n')) s.n = q.get('n');
    if (q.has('rho')) s.rho = q.get('rho');
    if (q.has('seed')) s.seed = q.get('seed');
    // Each named setting: [URL key, core field].
    for (const [key, field] of [['method', 'method'], ['operator', 'solver'], ['model', 'model']]) {
      if (!q.has(key)) continue;
      try { s[key] = this.core.check_choice(field, q.get(key)); } catch (e) { messages[key] = e.message; }
    }
    if (q.has('iterations')) s.iterations = q.get('iterations');
    if (q.has('restarts')) s.restarts = q.get('restarts');
    if (q.has('compare')) s.compare = q.get('compare') === '1' || q.get('compare') === 'true';
    if (q.has('speed')) {
      const v = q.get('speed');
      const x = v === 'max' ? Infinity : Number(v);
      if (x > 0) s.speed = x;
    }
    return { settings: s, messages, play: q.get('play') === '1' };
  }

  /** Parses and validates the form. Returns {settings} or {errors: {field: message}}. */
  read() {
    const { el, core, limits } = this;
    const errors = {};
    const s = { ...this.defaults };
    const tryCore = (f) => { try { f(); return null; } catch (e) { return String(e.message || e); } };

    const nText = el.n.value;
    if (!INT.test(nText)) errors.n = `N must be a whole number (1 to ${limits.n_max})`;
    else {
      s.n = parseInt(nText, 10);
      const m = tryCore(() => core.check_params({ n: s.n }));
      if (m) errors.n = m;
    }
    const rText = el.rho.value;
    if (!DEC.test(rText)) errors.rho = `ρ must be a positive decimal number, e.g. ${this.defaults.rho}`;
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
    const slot = this.slotOf(s.operator);
    if (slot) this.slots[slot] = el.iterations.value;
    const last = this.applied || this.defaults;
    const toInt = (text, fallback) => (INT.test(text) ? parseInt(text, 10) : fallback);
    s.iterations = toInt(this.slots.rls, last.iterations);
    s.restarts = toInt(this.slots['two-opt'], last.restarts);
    if (slot && (s.method === 'proposed' || s.compare)) {
      const max = slot === 'two-opt' ? limits.max_restarts : limits.max_iterations;
      const text = this.slots[slot];
      if (!INT.test(text) || Number(text) > max) {
        errors.iterations = `${this.budgetLabel(s.operator, true)} must be a whole number from 0 to ${max}`;
      } else {
        const m = tryCore(() => core.check_solver(this.solverOf(s)));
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
      const field = FORM_FIELD[err.field];
      const text = String(err.message || err);
      this.showMessages(field ? { [field]: text } : { _: text });
      return false;
    }
    this.showMessages({});
    this.applied = r.settings;
    this.writeUrl();
    this.live('n');
    return true;
  }

  /** Live feedback while typing: R_init (eq. 27) next to ρ. */
  live() {
    const { el } = this;
    let text = '–';
    if (INT.test(el.n.value) && DEC.test(el.rho.value)) {
      const params = { n: parseInt(el.n.value, 10), density: Number(el.rho.value) };
      try { text = this.core.initial_radius(params).toFixed(2); } catch { /* shown on apply */ }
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
    if (this.slotOf(s.operator) === 'two-opt') q.set('restarts', String(s.restarts));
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
