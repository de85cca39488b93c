// Controls: the settings form, its inline validation messages and the URL query (both ways).
//
// The page's state is a settings object {n, rho, method, operator, iterations, restarts, seed, model, speed,
// compare, against, replanEvery, replanDrift, replanFrom, dogStart}. Every setting lives in the URL query, so a copied
// address reproduces the run:
//   ?n=20&rho=0.0012&method=proposed&operator=reverse&iterations=10000&seed=7&model=paper&speed=60
// (+ compare=1, against=fat|proposed with method=strombom, restarts=… for two-opt, play=1 to start playing on load, dog_start=random for a random dog
// start; with method=replan its triggers under the CLI's names: replan_every=K and/or replan_drift=D, and
// replan_from=dog|destination). As with the CLI, method=replan without either trigger runs both defaults
// (K = 100, D = 20), and a trigger not given is off; the re-planning keys without method=replan are refused.
// A missing seed gets a fresh random one (written back into the address at once), so every run on screen has
// its seed in the URL.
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
//
// Nothing is replaced silently. A typed value that is refused stays in its field, marked invalid with the
// message, and the run on screen stays the last valid one. A value from the URL that is refused (at start-up,
// `start()`) gets the same message at the same field, followed by what runs instead (the default for that
// field, a fresh seed for a bad seed), and the field shows what runs; the address is rewritten to the run on
// screen. That covers every key: an unknown name or number, a combination the core refuses while building the
// run (`?n=21&operator=exact`, `?n=5000&method=proposed`), a speed that is not one of the slider's, a `compare`
// or `play` that is not 1/0/true/false, a key given twice, and a key the page does not know.

import { putRich } from './text.js';
import { msg, joined, bind, currentLang, LANGS, CATALOGUES, Verbatim } from './i18n.js';
import { coreError, codes } from './core-errors.js';

export const SPEEDS = [1, 2, 5, 10, 20, 30, 60, 120, 240, 480, 1000, 2000, 5000, Infinity];

/** The URL keys of this form. */
const FORM_KEYS = [
  'n',
  'rho',
  'seed',
  'method',
  'operator',
  'iterations',
  'restarts',
  'model',
  'speed',
  'compare',
  'against',
  'play',
  'replan_every',
  'replan_drift',
  'replan_from',
  'dog_start',
  'dogs',
  'fat_dogs',
  'flight_combine',
];
/** What Strömbom's dog is compared with (URL key `against`, issue 26); the first is the default. */
const AGAINST = ['fat', 'proposed'];
/** The re-planning method's URL keys (the CLI's --replan-every, --replan-drift, --replan-from). */
const REPLAN_KEYS = ['replan_every', 'replan_drift', 'replan_from'];
/** The teaching tools' URL keys: written by the `query` handler (teach.js), which owns them. */
const TEACH_KEYS = ['overlay', 'inspect', 'lesson', 'lesson_step'];
/** URL keys read (and checked: a repeated one is said, as for the form's) by other parts of the page: the teaching
 *  layer and the sweep view's `view`. */
const OTHER_KEYS = [...TEACH_KEYS, 'view', 'lang', 'embed'];

/** This file's messages (www/i18n/<lang>.js, under `ui`). */
const TEXT = {
  nHelp: (c) => msg('ui.nHelp', { max: c.limits.n_max, route: c.limits.route_max_sheep }),
  nSyntax: (c) => msg('ui.nSyntax', { max: c.limits.n_max }),
  rhoSyntax: (d) => msg('ui.rhoSyntax', { d }),
  seedEmpty: msg('ui.seedEmpty'),
  budgetSyntax: (label, max) => msg('ui.budgetSyntax', { label, max }),
  rlsBudget: msg('ui.rlsBudget'),
  restarts: msg('ui.restarts'),
  restartsShort: msg('ui.restartsShort'),
  rlsGroup: msg('ui.rlsGroup'),
  strongGroup: msg('ui.strongGroup'),
  speed: (v) => (v === Infinity ? msg('ui.speedMax') : msg('ui.speed', { v })),
  play: msg('ui.play'),
  pause: msg('ui.pause'),
  preset: (p) => msg('ui.preset', { n: p.n, rho: p.rho }),
  presetHelp: (model) => msg(`ui.presetHelp.${model}`),
  // A value from the link that was refused: the same message as typed, then what runs instead.
  refused: (why, used) => msg('ui.refused', { why, used }),
  used: {
    n: (v) => msg('ui.used.n', { v }),
    rho: (v) => msg('ui.used.rho', { v }),
    seed: (v) => msg('ui.used.seed', { v: new Verbatim(v) }),
    iterations: (v, label) => msg('ui.used.iterations', { v, label }),
    choice: (label) => msg('ui.used.choice', { label }),
    speed: (v) => msg('ui.used.speed', { speed: TEXT.speed(v) }),
    compare: msg('ui.used.compare'),
    dogs: (v) => msg('ui.dogs.used', { v }),
    against: msg('ui.against.used'),
    all: msg('ui.used.all'),
  },
  badSpeed: (raw) => msg('ui.badSpeed', { raw, speeds: SPEEDS.slice(0, -1) }),
  badFlag: (key, raw) => msg('ui.badFlag', { key, raw }),
  badPlay: (raw) => msg('ui.badPlay', { raw }),
  badLang: (raw) =>
    msg('ui.badLang', {
      raw,
      used: msg(`lang.${currentLang()}`),
      langs: LANGS.map((l) => `${l} (${CATALOGUES[l].name})`),
    }),
  twice: (key, values) => msg('ui.twice', { key, count: values.length, values }),
  unknown: (keys) => msg('ui.unknown', { count: keys.length, keys }),
  copied: msg('ui.copied'),
  copyFallback: msg('ui.copyFallback'),
  // The re-planning method's settings and the dog's start.
  methodHelp: {
    fat: msg('ui.methodHelp.fat'),
    proposed: msg('ui.methodHelp.proposed'),
    replan: msg('ui.methodHelp.replan'),
    strombom: msg('ui.methodHelp.strombom'),
  },
  replanTitle: msg('ui.replanTitle'),
  replanEvery: msg('ui.replanEvery'),
  replanEveryHelp: (k, t) => msg('ui.replanEveryHelp', { k, t }),
  replanDrift: msg('ui.replanDrift'),
  replanDriftHelp: (d) => msg('ui.replanDriftHelp', { d }),
  replanFrom: msg('ui.replanFrom'),
  replanFromHelp: msg('ui.replanFromHelp'),
  everySyntax: (t) => msg('ui.everySyntax', { t }),
  driftSyntax: msg('ui.driftSyntax'),
  noTrigger: (k, d) => msg('ui.noTrigger', { k, d }),
  compareHelp: msg('ui.compareHelp'),
  dogStart: msg('ui.dogStart'),
  dogStartHelp: (r) => (r ? msg('ui.dogStartHelpR', { r }) : msg('ui.dogStartHelp')),
  replanOnly: (key) => msg('ui.replanOnly', { key }),
  badAgainst: (raw) => msg('ui.against.bad', { raw }),
  againstOnly: msg('ui.against.only'),
  // Several dogs (issue 25).
  dogs: msg('ui.dogs.label'),
  dogsHelp: (max) => msg('ui.dogs.help', { max }),
  dogsSyntax: (max) => msg('ui.dogs.syntax', { max }),
  teamTitle: msg('ui.dogs.teamTitle'),
  fatDogs: msg('ui.dogs.fatDogs'),
  fatDogsHelp: msg('ui.dogs.fatDogsHelp'),
  flightCombine: msg('ui.dogs.flightCombine'),
  flightCombineHelp: msg('ui.dogs.flightCombineHelp'),
  teamOnly: (key) => msg('ui.dogs.teamOnly', { key }),
  fatOnly: msg('ui.dogs.fatOnly'),
};

/** The page's own starting choices: the speed, and the method (where it differs from the core on purpose). */
const PAGE_START = {
  // The page opens on the method the paper proposes (the CLI's default method is FAT, the baseline).
  method: 'proposed',
  speed: 60,
};

/** Human labels of the core's option names (keys under `ui.label`); a function gets {limits, stepCap}. */
const LABELS = {
  model: {
    paper: msg('ui.label.model.paper'),
    raw: msg('ui.label.model.raw'),
    capped: (c) => msg('ui.label.model.capped', { cap: c.stepCap }),
    'raw-capped': msg('ui.label.model.raw-capped'),
    lab: msg('ui.label.model.lab'),
    'lab-dog': msg('ui.label.model.lab-dog'),
  },
  method: {
    fat: msg('ui.label.method.fat'),
    proposed: msg('ui.label.method.proposed'),
    replan: msg('ui.label.method.replan'),
    strombom: msg('ui.label.method.strombom'),
  },
  replan_from: {
    destination: msg('ui.label.replan_from.destination'),
    dog: msg('ui.label.replan_from.dog'),
  },
  dog_start_mode: {
    fixed: msg('ui.label.dog_start_mode.fixed'),
    random: msg('ui.label.dog_start_mode.random'),
  },
  fat_dogs: {
    shared: msg('ui.dogs.rule.shared'),
    partitioned: msg('ui.dogs.rule.partitioned'),
  },
  flight_combine: {
    sum: msg('ui.dogs.combine.sum'),
    mean: msg('ui.dogs.combine.mean'),
  },
  solver: {
    exchange: msg('ui.label.solver.exchange'),
    jump: msg('ui.label.solver.jump'),
    reverse: msg('ui.label.solver.reverse'),
    exact: (c) => msg('ui.label.solver.exact', { max: c.limits.exact_max_sheep }),
    'two-opt': msg('ui.label.solver.two-opt'),
  },
};

/** The model readings' menu labels by the core's name (the single run's menu and the sweep view's), each name
 *  checked to have one. */
export function modelLabels(core) {
  const names = core.choices().model.names;
  checkLabels('model reading', LABELS.model, names);
  const context = { limits: core.limits(), stepCap: core.model_options('capped').step_cap };
  return Object.fromEntries(names.map((m) => [m, textOf(LABELS.model, m, context)]));
}

/** The help line under the solver menu, by solver name. */
const SOLVER_HELP = {
  exchange: msg('ui.solverHelp.exchange'),
  jump: msg('ui.solverHelp.jump'),
  reverse: msg('ui.solverHelp.reverse'),
  exact: (c) => msg('ui.solverHelp.exact', { max: c.limits.exact_max_sheep }),
  'two-opt': msg('ui.solverHelp.two-opt'),
};

/** The form control that shows an error on a core field (`error.field`); other fields go to the form's line. */
const FORM_FIELD = {
  n: 'n',
  density: 'rho',
  seed: 'seed',
  iterations: 'iterations',
  restarts: 'iterations',
  solver: 'operator',
  operator: 'operator',
  method: 'method',
  model: 'model',
  replan_every: 'replan-every',
  replan_drift: 'replan-drift',
  replan_from: 'replan-from',
  dog_start_mode: 'dog-start',
  dogs: 'dogs',
  fat_dogs: 'fat-dogs',
  flight_combine: 'flight-combine',
};

/** The form field that shows a message about a URL key. */
const FIELD_OF_KEY = {
  n: 'n',
  rho: 'rho',
  seed: 'seed',
  method: 'method',
  operator: 'operator',
  iterations: 'iterations',
  restarts: 'iterations',
  model: 'model',
  speed: 'speed',
  compare: 'compare',
  against: 'against',
  replan_every: 'replan-every',
  replan_drift: 'replan-drift',
  replan_from: 'replan-from',
  dog_start: 'dog-start',
  dogs: 'dogs',
  fat_dogs: 'fat-dogs',
  flight_combine: 'flight-combine',
};
/** The form fields the page shows messages at (each has an element `<field>-msg`). */
const MSG_FIELDS = [
  'n',
  'rho',
  'seed',
  'model',
  'method',
  'operator',
  'iterations',
  'compare',
  'against',
  'speed',
  'replan-every',
  'replan-drift',
  'replan-from',
  'dog-start',
  'dogs',
  'fat-dogs',
  'flight-combine',
];

const INT = /^\s*\+?\d+\s*$/;
/** A typed number as the parsers read it: Unicode NFKC, so full-width digits and signs (３０, ０．００１２, ＋) are
 *  the ASCII ones (the core still checks the value). */
const typed = (el) => el.value.normalize('NFKC');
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
  return TEXT.speed(v);
}

/** A URL flag: true, false, or null (not a flag). */
function flag(text) {
  const t = text.trim().toLowerCase();
  return t === '1' || t === 'true' ? true : t === '0' || t === 'false' ? false : null;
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
export function checkLabels(what, table, names) {
  for (const name of names) if (!(name in table)) console.error(`no label for the ${what} "${name}"`);
  for (const name of Object.keys(table))
    if (!names.includes(name)) console.error(`a label for a ${what} the core does not have: "${name}"`);
}

const RUN_KEYS = [
  'n',
  'rho',
  'seed',
  'method',
  'compare',
  'against',
  'operator',
  'iterations',
  'restarts',
  'model',
  'dogStart',
  'dogs',
  'fatDogs',
  'flightCombine',
  'replanEvery',
  'replanDrift',
  'replanFrom',
];

function sameRun(a, b) {
  return RUN_KEYS.every((k) => a[k] === b[k]);
}

export class Controls {
  /**
   * @param {object} core the wasm module's exports
   * @param {object} handlers {apply(settings) → null | Error, play(), step(), reset(), finish(), speed(v),
   *   camera (the stages' Camera: the view buttons and keys drive it);
   *   query(URLSearchParams)?: adds more keys to the URL}
   */
  constructor(core, handlers) {
    this.core = core;
    this.h = handlers;
    this.limits = core.limits();
    this.choices = core.choices();
    /** Each solver's family (`rls`, `exact`, `two-opt`: the tag of its JSON form), by solver name. */
    this.kinds = Object.fromEntries(this.choices.solver.names.map((s) => [s, core.solver_kind(s)]));
    const table1 = core.default_params();
    // The page opens on the paper's story: the reading under which its headline holds (lab, when the core has it;
    // see the README's "Model readings"). The CLI's default stays the literal reading, `paper`.
    this.pageModel = this.choices.model.names.includes('lab') ? 'lab' : this.choices.model.default;
    this.context = { limits: this.limits, stepCap: core.model_options('capped').step_cap };
    /** The settings a page without a query starts from. */
    this.defaults = Object.freeze({
      n: table1.n,
      rho: table1.density,
      method: PAGE_START.method,
      operator: this.choices.solver.default,
      iterations: this.limits.default_iterations,
      restarts: this.limits.default_restarts,
      seed: '',
      speed: PAGE_START.speed,
      compare: false,
      against: 'fat',
      model: this.pageModel,
      dogStart: this.choices.dog_start_mode.default,
      dogs: 1,
      fatDogs: this.choices.fat_dogs.default,
      flightCombine: this.choices.flight_combine.default,
      replanEvery: this.limits.default_replan_every,
      replanDrift: this.limits.default_replan_drift,
      replanFrom: this.choices.replan_from.default,
    });
    /** T, the censoring time K is checked against (the page runs Table 1's). */
    this.maxSteps = table1.max_steps;
    this.form = document.getElementById('controls');
    this.el = {};
    for (const id of [
      'n',
      'rho',
      'seed',
      'method',
      'model',
      'compare',
      'against',
      'against-box',
      'operator',
      'iterations',
      'speed',
      'speed-out',
      'r-init',
      'play',
      'step',
      'reset',
      'finish',
      'new-seed',
      'preset-paper',
      'preset-help',
      'form-msg',
      'share',
      'share-status',
      'share-url',
      'iterations-label',
      'operator-help',
      'n-help',
      'zoom-in',
      'zoom-out',
      'fit',
      'follow',
      'method-help',
      'replan-box',
      'replan-title',
      'replan-every',
      'replan-drift',
      'replan-from',
      'replan-every-label',
      'replan-drift-label',
      'replan-from-label',
      'replan-every-help',
      'replan-drift-help',
      'replan-from-help',
      'compare-help',
      'dog-start',
      'dog-start-label',
      'dog-start-help',
      'dogs',
      'dogs-label',
      'dogs-help',
      'team-box',
      'team-title',
      'fat-dogs',
      'fat-dogs-box',
      'fat-dogs-label',
      'fat-dogs-help',
      'flight-combine',
      'flight-combine-label',
      'flight-combine-help',
    ]) {
      this.el[id] = document.getElementById(id);
    }
    this.buildMenus();
    this.el.speed.max = String(SPEEDS.length - 1);
    bind(this.el['n-help'], TEXT.nHelp(this.context));
    this.writeReplanTexts();
    // The paper's example (Table 1, section 4): both methods on one flock, RLS Reverse, the default budget, under
    // the model reading that reproduces the paper's success figures best (lab when the core has it).
    const presetModel = this.pageModel === 'lab' ? 'lab' : 'raw-capped';
    this.preset = {
      n: table1.n,
      rho: table1.density,
      compare: true,
      operator: 'reverse',
      iterations: this.limits.default_iterations,
      model: presetModel,
    };
    bind(this.el['preset-paper'], TEXT.preset(this.preset));
    bind(this.el['preset-help'], TEXT.presetHelp(presetModel));
    this.applied = null; // the settings of the run on screen
    this.slots = { rls: String(this.defaults.iterations), 'two-opt': String(this.defaults.restarts) };
    this.wire();
    this.setPlaying(false);
  }

  /** Fills the model, method and solver menus with the core's names and this file's labels. */
  buildMenus() {
    const { choices: c, context } = this;
    checkLabels('model reading', LABELS.model, c.model.names);
    checkLabels('method', LABELS.method, c.method.names);
    checkLabels('solver', LABELS.solver, c.solver.names);
    checkLabels('solver help', SOLVER_HELP, c.solver.names);
    checkLabels('method help', TEXT.methodHelp, c.method.names);
    checkLabels('re-planned path start', LABELS.replan_from, c.replan_from.names);
    checkLabels('dog start', LABELS.dog_start_mode, c.dog_start_mode.names);
    checkLabels('FAT target rule', LABELS.fat_dogs, c.fat_dogs.names);
    checkLabels('flight combination', LABELS.flight_combine, c.flight_combine.names);
    const option = (table, name) => {
      const o = document.createElement('option');
      o.value = name;
      bind(o, textOf(table, name, context) ?? name);
      return o;
    };
    this.el.model.replaceChildren(...c.model.names.map((m) => option(LABELS.model, m)));
    this.el.method.replaceChildren(...c.method.names.map((m) => option(LABELS.method, m)));
    this.el['replan-from'].replaceChildren(...c.replan_from.names.map((m) => option(LABELS.replan_from, m)));
    this.el['dog-start'].replaceChildren(...c.dog_start_mode.names.map((m) => option(LABELS.dog_start_mode, m)));
    this.el['fat-dogs'].replaceChildren(...c.fat_dogs.names.map((m) => option(LABELS.fat_dogs, m)));
    this.el['flight-combine'].replaceChildren(...c.flight_combine.names.map((m) => option(LABELS.flight_combine, m)));
    // The solvers in two groups: the paper's RLS operators, then the stronger solvers.
    const rls = document.createElement('optgroup');
    bind(rls, TEXT.rlsGroup, { attr: 'label' });
    const strong = document.createElement('optgroup');
    bind(strong, TEXT.strongGroup, { attr: 'label' });
    for (const s of c.solver.names) (this.kinds[s] === 'rls' ? rls : strong).append(option(LABELS.solver, s));
    this.el.operator.replaceChildren(rls, strong);
  }

  /** The fixed texts of the re-planning settings and the dog's start (labels with symbols, help lines). */
  writeReplanTexts() {
    const { el, limits: l } = this;
    bind(el['replan-title'], TEXT.replanTitle);
    putRich(el['replan-every-label'], TEXT.replanEvery);
    bind(el['replan-every-help'], TEXT.replanEveryHelp(l.default_replan_every, this.maxSteps));
    putRich(el['replan-drift-label'], TEXT.replanDrift);
    bind(el['replan-drift-help'], TEXT.replanDriftHelp(l.default_replan_drift));
    bind(el['replan-from-label'], TEXT.replanFrom);
    bind(el['replan-from-help'], TEXT.replanFromHelp);
    bind(el['compare-help'], TEXT.compareHelp);
    putRich(el['dog-start-label'], TEXT.dogStart);
    bind(el['dogs-label'], TEXT.dogs);
    bind(el['dogs-help'], TEXT.dogsHelp(l.max_dogs));
    bind(el['team-title'], TEXT.teamTitle);
    bind(el['fat-dogs-label'], TEXT.fatDogs);
    bind(el['fat-dogs-help'], TEXT.fatDogsHelp);
    bind(el['flight-combine-label'], TEXT.flightCombine);
    bind(el['flight-combine-help'], TEXT.flightCombineHelp);
  }

  /** Whether settings `s` run FAT (alone, or beside another method in compare view). */
  fatRuns(s) {
    return s.method === 'fat' || s.compare;
  }

  /** Whether settings `s` run the re-planning method (alone, or beside FAT in compare view). */
  replanning(s) {
    return s.method === 'replan';
  }

  /** The re-planning object of the core (`{every, drift, from}`, a trigger that is off null) for settings `s`. */
  replanOf(s) {
    return {
      every: s.replanEvery === '' ? null : s.replanEvery,
      drift: s.replanDrift === '' ? null : s.replanDrift,
      from: s.replanFrom,
    };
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
    for (const id of ['n', 'rho', 'seed', 'iterations', 'dogs']) {
      el[id].addEventListener('change', apply);
      el[id].addEventListener('input', () => this.live(id));
      // Enter applies (the form has several text fields and no submit button, so no implicit submission).
      el[id].addEventListener('keydown', (e) => {
        if (e.key === 'Enter') {
          e.preventDefault();
          apply();
        }
      });
    }
    for (const id of ['replan-every', 'replan-drift']) {
      el[id].addEventListener('change', apply);
      el[id].addEventListener('keydown', (e) => {
        if (e.key === 'Enter') {
          e.preventDefault();
          apply();
        }
      });
    }
    el['replan-from'].addEventListener('change', apply);
    el['dog-start'].addEventListener('change', apply);
    el['fat-dogs'].addEventListener('change', apply);
    el['flight-combine'].addEventListener('change', apply);
    el.method.addEventListener('change', apply);
    el.model.addEventListener('change', apply);
    el.compare.addEventListener('change', apply);
    el.against.addEventListener('change', apply);
    el.operator.addEventListener('change', () => {
      // The iterations box holds RLS iterations or two-opt restarts: each keeps its own text.
      const prev = this.slotOf(this.previousOperator),
        next = this.slotOf(el.operator.value);
      if (prev) this.slots[prev] = el.iterations.value;
      if (next) el.iterations.value = this.slots[next];
      this.previousOperator = el.operator.value;
      apply();
    });
    this.form.addEventListener('submit', (e) => {
      e.preventDefault();
      apply();
    });
    el['preset-paper'].addEventListener('click', () => {
      const p = this.preset;
      el.n.value = String(p.n);
      el.rho.value = String(p.rho);
      el.compare.checked = p.compare;
      el.operator.value = p.operator;
      this.previousOperator = p.operator;
      this.slots.rls = String(p.iterations);
      el.iterations.value = this.slots.rls;
      el.model.value = p.model;
      apply();
    });
    el['new-seed'].addEventListener('click', () => {
      el.seed.value = this.core.random_seed();
      apply();
    });
    el.speed.addEventListener('input', () => {
      const v = SPEEDS[Number(el.speed.value)];
      bind(el['speed-out'], speedLabel(v));
      bind(el.speed, speedLabel(v), { attr: 'aria-valuetext' });
      this.h.speed(v);
      this.writeUrl();
    });
    el.play.addEventListener('click', () => this.h.play());
    el.step.addEventListener('click', () => this.h.step());
    el.reset.addEventListener('click', () => this.h.reset());
    el.finish.addEventListener('click', () => this.h.finish());
    el.share.addEventListener('click', () => this.share());
    const cam = this.h.camera;
    if (cam) {
      el['zoom-in'].addEventListener('click', () => cam.zoomIn());
      el['zoom-out'].addEventListener('click', () => cam.zoomOut());
      el.fit.addEventListener('click', () => cam.setMode('fit'));
      el.follow.addEventListener('click', () => cam.setMode(cam.mode === 'follow' ? 'fit' : 'follow'));
      cam.onMode((c) => {
        el.fit.setAttribute('aria-pressed', String(c.mode === 'fit'));
        el.follow.setAttribute('aria-pressed', String(c.mode === 'follow'));
      });
    }
    document.addEventListener('keydown', (e) => this.key(e));
  }

  /** Copies the address of the run on screen (no reload); without clipboard access, shows it selected. */
  async share() {
    const url = location.href;
    const { el } = this;
    try {
      await navigator.clipboard.writeText(url);
      el['share-url'].hidden = true;
      bind(el['share-status'], TEXT.copied);
    } catch {
      el['share-url'].value = url;
      el['share-url'].hidden = false;
      el['share-url'].select();
      bind(el['share-status'], TEXT.copyFallback);
    }
    clearTimeout(this.shareTimer);
    this.shareTimer = setTimeout(() => {
      bind(el['share-status'], '');
    }, 4000);
  }

  key(e) {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const t = e.target;
    const tag = t && t.tagName;
    if (tag === 'INPUT' || tag === 'SELECT' || tag === 'TEXTAREA' || (t && t.isContentEditable)) return;
    if (tag === 'BUTTON' && (e.key === ' ' || e.key === 'Enter')) return; // the button handles it
    const cam = this.h.camera;
    const pan = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] }[e.key];
    if (cam && e.shiftKey && pan) {
      e.preventDefault();
      cam.panStep(pan[0], pan[1]);
      return;
    }
    if (cam && (e.key === '+' || e.key === '=')) {
      e.preventDefault();
      cam.zoomIn();
      return;
    }
    if (cam && (e.key === '-' || e.key === '_')) {
      e.preventDefault();
      cam.zoomOut();
      return;
    }
    if (cam && e.key === '0') {
      cam.setMode('fit');
      return;
    }
    if (cam && (e.key === 'f' || e.key === 'F')) {
      cam.setMode(cam.mode === 'follow' ? 'fit' : 'follow');
      return;
    }
    if (e.key === ' ' || e.key === 'k') {
      e.preventDefault();
      this.h.play();
    } else if (e.key === 'ArrowRight' || e.key === '.') {
      e.preventDefault();
      this.h.step();
    } else if (e.key === 'r' || e.key === 'R') {
      this.h.reset();
    } else if (e.key === 'e' || e.key === 'E') {
      this.h.finish();
    }
  }

  /** The label of the iterations box for solver `op` (`short`: its name in messages). */
  budgetLabel(op, short = false) {
    if (this.slotOf(op) !== 'two-opt') return TEXT.rlsBudget;
    return short ? TEXT.restartsShort : TEXT.restarts;
  }

  /** What a core error's message may name besides the error itself: the flock size of the run asked for. */
  errorContext(settings) {
    return { n: settings ? settings.n : this.defaults.n };
  }

  /** The form's general message on screen (a message, or ''). */
  generalMessage() {
    return (this.shown && this.shown._) || '';
  }

  /** The messages on screen, by field. */
  get shownMessages() {
    return { ...(this.shown || {}) };
  }

  syncEnabled() {
    const { el } = this;
    const op = el.operator.value;
    const proposed = el.method.value !== 'fat' || el.compare.checked;
    el.operator.disabled = !proposed;
    el['replan-box'].hidden = el.method.value !== 'replan';
    el['against-box'].hidden = !(el.method.value === 'strombom' && el.compare.checked);
    // Several dogs' settings: shown with two dogs or more (the help under the field says so); the target rule
    // only where FAT runs.
    const m = typed(el.dogs);
    const many = INT.test(m) && parseInt(m, 10) > 1;
    el['team-box'].hidden = !many;
    el['fat-dogs-box'].hidden = !(el.method.value === 'fat' || el.compare.checked);
    bind(el['method-help'], TEXT.methodHelp[el.method.value] ?? '');
    el.iterations.disabled = !proposed || this.slotOf(op) === null;
    bind(el['iterations-label'], this.budgetLabel(op));
    bind(el['operator-help'], textOf(SOLVER_HELP, op, this.context) ?? '');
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
    el.against.value = AGAINST.includes(s.against) ? s.against : d.against;
    el['replan-every'].value = String(s.replanEvery);
    el['replan-drift'].value = String(s.replanDrift);
    el['replan-from'].value = c.replan_from.names.includes(s.replanFrom) ? s.replanFrom : d.replanFrom;
    el['dog-start'].value = c.dog_start_mode.names.includes(s.dogStart) ? s.dogStart : d.dogStart;
    el.dogs.value = String(s.dogs ?? d.dogs);
    el['fat-dogs'].value = c.fat_dogs.names.includes(s.fatDogs) ? s.fatDogs : d.fatDogs;
    el['flight-combine'].value = c.flight_combine.names.includes(s.flightCombine) ? s.flightCombine : d.flightCombine;
    this.writeDogStartHelp();
    const si = nearestSpeedIndex(s.speed);
    el.speed.value = String(si);
    bind(el['speed-out'], speedLabel(SPEEDS[si]));
    bind(el.speed, speedLabel(SPEEDS[si]), { attr: 'aria-valuetext' });
    this.syncEnabled();
  }

  /**
   * Reads settings from a URL query string. Numbers and the seed are kept raw, so that `read()` checks them
   * exactly as typed ones; every other refused value is replaced by its default here and its message (the
   * same as for a typed value, then what runs instead) is returned in `messages`, by form field (`_`: the
   * form's line).
   */
  fromQuery(search) {
    const q = new URLSearchParams(search);
    const s = { ...this.defaults };
    const messages = {};
    const note = (field, text) => {
      messages[field] = messages[field] ? joined(messages[field], text) : text;
    };
    const unknown = [];
    for (const key of new Set(q.keys())) {
      if (!FORM_KEYS.includes(key) && !OTHER_KEYS.includes(key)) unknown.push(key);
      const all = q.getAll(key);
      if (all.length > 1 && (FORM_KEYS.includes(key) || OTHER_KEYS.includes(key)))
        note(FIELD_OF_KEY[key] || '_', TEXT.twice(key, all));
    }
    if (unknown.length) note('_', TEXT.unknown(unknown));
    for (const key of ['n', 'rho', 'seed', 'dogs']) if (q.has(key)) s[key] = q.get(key);
    // Each named setting: [URL key, core field].
    for (const [key, field] of [
      ['method', 'method'],
      ['operator', 'solver'],
      ['model', 'model'],
    ]) {
      if (!q.has(key)) continue;
      try {
        s[key] = this.core.check_choice(field, q.get(key));
      } catch (e) {
        note(key, TEXT.refused(coreError(e), TEXT.used.choice(this.choiceLabel(key, this.defaults[key]))));
      }
    }
    // The two budgets: the one the solver uses is checked by read() as if typed; the other is checked here.
    const active = this.slotOf(s.operator);
    for (const [key, slot] of [
      ['iterations', 'rls'],
      ['restarts', 'two-opt'],
    ]) {
      if (!q.has(key)) continue;
      s[key] = q.get(key).normalize('NFKC');
      if (slot === active && (s.method !== 'fat' || q.has('compare'))) continue;
      const max = slot === 'two-opt' ? this.limits.max_restarts : this.limits.max_iterations;
      const label = slot === 'two-opt' ? TEXT.restartsShort : TEXT.rlsBudget;
      if (!INT.test(s[key]) || Number(s[key]) > max) {
        note('_', TEXT.refused(TEXT.budgetSyntax(label, max), TEXT.used.iterations(this.defaults[key], label)));
        s[key] = this.defaults[key];
      } else s[key] = parseInt(s[key], 10);
    }
    // The dog's start and where a re-planned path starts: named settings, [URL key, core field].
    for (const [key, field, prop] of [
      ['dog_start', 'dog_start_mode', 'dogStart'],
      ['replan_from', 'replan_from', 'replanFrom'],
    ]) {
      if (!q.has(key)) continue;
      if (key === 'replan_from' && s.method !== 'replan') continue;
      try {
        s[prop] = this.core.check_choice(field, q.get(key));
      } catch (e) {
        const table = key === 'dog_start' ? LABELS.dog_start_mode : LABELS.replan_from;
        note(
          FIELD_OF_KEY[key],
          TEXT.refused(coreError(e), TEXT.used.choice(textOf(table, this.defaults[prop], this.context))),
        );
      }
    }
    // Several dogs' settings (issue 25): with two dogs or more; the target rule where FAT runs (alone or in
    // compare view). Elsewhere they change nothing, so a link that sets them is told so.
    const many = INT.test(String(s.dogs).normalize('NFKC')) && parseInt(String(s.dogs).normalize('NFKC'), 10) > 1;
    for (const [key, field, prop] of [
      ['fat_dogs', 'fat_dogs', 'fatDogs'],
      ['flight_combine', 'flight_combine', 'flightCombine'],
    ]) {
      if (!q.has(key)) continue;
      if (!many) {
        note('_', TEXT.teamOnly(key));
        continue;
      }
      if (key === 'fat_dogs' && s.method !== 'fat' && !q.has('compare')) {
        note('_', TEXT.fatOnly);
        continue;
      }
      try {
        s[prop] = this.core.check_choice(field, q.get(key));
      } catch (e) {
        note(
          FIELD_OF_KEY[key],
          TEXT.refused(coreError(e), TEXT.used.choice(textOf(LABELS[field], this.defaults[prop], this.context))),
        );
      }
    }
    // The triggers, kept raw (read() checks them as typed). As the CLI: neither given, both defaults; one
    // given, the other off. Without method=replan they are refused.
    if (s.method === 'replan') {
      if (q.has('replan_every') || q.has('replan_drift')) {
        s.replanEvery = q.has('replan_every') ? q.get('replan_every') : '';
        s.replanDrift = q.has('replan_drift') ? q.get('replan_drift') : '';
      }
    } else {
      for (const key of REPLAN_KEYS) if (q.has(key)) note('_', TEXT.replanOnly(key));
    }
    if (q.has('compare')) {
      const v = flag(q.get('compare'));
      if (v === null) note('compare', TEXT.refused(TEXT.badFlag('compare', q.get('compare')), TEXT.used.compare));
      else s.compare = v;
    }
    // Strömbom's dog in compare view: beside FAT (the default) or the proposed method (issue 26).
    if (q.has('against')) {
      const raw = q.get('against');
      if (s.method !== 'strombom' || !s.compare) note('_', TEXT.againstOnly);
      else if (AGAINST.includes(raw.trim().toLowerCase())) s.against = raw.trim().toLowerCase();
      else note('against', TEXT.refused(TEXT.badAgainst(raw), TEXT.used.against));
    }
    if (q.has('speed')) {
      const raw = q.get('speed').trim();
      const x = raw === 'max' ? Infinity : DEC.test(raw) ? Number(raw) : NaN;
      if (SPEEDS.includes(x)) s.speed = x;
      else note('speed', TEXT.refused(TEXT.badSpeed(q.get('speed')), TEXT.used.speed(this.defaults.speed)));
    }
    if (q.has('lang') && !LANGS.includes(q.get('lang').trim().toLowerCase())) note('_', TEXT.badLang(q.get('lang')));
    let play = false;
    if (q.has('play')) {
      const v = flag(q.get('play'));
      if (v === null) note('_', TEXT.badPlay(q.get('play')));
      else play = v;
    }
    return { settings: s, messages, play };
  }

  /** The human label of a named setting's value (`key`: method, operator, model, replan-from or dog-start). */
  choiceLabel(key, name) {
    const table = {
      method: LABELS.method,
      operator: LABELS.solver,
      model: LABELS.model,
      'replan-from': LABELS.replan_from,
      'dog-start': LABELS.dog_start_mode,
      'fat-dogs': LABELS.fat_dogs,
      'flight-combine': LABELS.flight_combine,
    }[key];
    return textOf(table, name, this.context) ?? name;
  }

  /**
   * Start-up: fills the form from the URL query, builds the run, and reports every refused value at its field
   * (see the top of this file). Returns {play} (whether the URL asked to start playing).
   */
  start(search) {
    const { settings, messages, play } = this.fromQuery(search);
    const note = (field, text) => {
      messages[field] = messages[field] ? joined(messages[field], text) : text;
    };
    let s = settings;
    if (s.seed === '' || s.seed === undefined) s.seed = this.core.random_seed();
    this.fill(s);
    for (let attempt = 0; ; attempt++) {
      const r = this.read();
      let bad = r.errors;
      if (!bad) {
        const err = this.h.apply(r.settings);
        if (!err) {
          this.applied = r.settings;
          break;
        }
        bad = { [FORM_FIELD[err.field] || '_']: coreError(err, this.errorContext(r.settings)) };
      }
      if (attempt >= 8 || bad._) {
        // Not one field's fault (or the defaults would not do either): everything from the defaults.
        const why = joined(...Object.values(bad));
        note('_', TEXT.refused(why, TEXT.used.all));
        s = { ...this.defaults, seed: this.core.random_seed() };
        this.fill(s);
        const again = this.read();
        const err = again.errors
          ? new Error(String(joined(...Object.values(again.errors))))
          : this.h.apply(again.settings);
        if (err) throw err;
        this.applied = again.settings;
        break;
      }
      for (const [field, why] of Object.entries(bad)) note(field, TEXT.refused(why, this.substitute(s, field)));
      this.fill(s);
    }
    this.fill(this.applied);
    this.h.speed(this.applied.speed);
    this.writeUrl();
    this.live();
    this.showMessages(messages, true);
    return { play };
  }

  /** Puts the default of form field `field` into settings `s` (a fresh seed for the seed); returns its text. */
  substitute(s, field) {
    const d = this.defaults;
    switch (field) {
      case 'n':
        s.n = d.n;
        return TEXT.used.n(d.n);
      case 'rho':
        s.rho = d.rho;
        return TEXT.used.rho(d.rho);
      case 'seed':
        s.seed = this.core.random_seed();
        return TEXT.used.seed(s.seed);
      case 'iterations': {
        const key = this.slotOf(s.operator) === 'two-opt' ? 'restarts' : 'iterations';
        s[key] = d[key];
        return TEXT.used.iterations(d[key], this.budgetLabel(s.operator, true));
      }
      case 'replan-every':
      case 'replan-drift': {
        // A refused trigger: both defaults, as a link without triggers.
        s.replanEvery = d.replanEvery;
        s.replanDrift = d.replanDrift;
        return TEXT.used.choice(`K = ${d.replanEvery}, D = ${d.replanDrift}`);
      }
      case 'replan-from':
        s.replanFrom = d.replanFrom;
        return TEXT.used.choice(this.choiceLabel(field, d.replanFrom));
      case 'dog-start':
        s.dogStart = d.dogStart;
        return TEXT.used.choice(this.choiceLabel(field, d.dogStart));
      case 'dogs':
        s.dogs = d.dogs;
        return TEXT.used.dogs(d.dogs);
      case 'fat-dogs':
        s.fatDogs = d.fatDogs;
        return TEXT.used.choice(this.choiceLabel(field, d.fatDogs));
      case 'flight-combine':
        s.flightCombine = d.flightCombine;
        return TEXT.used.choice(this.choiceLabel(field, d.flightCombine));
      default: // method, operator, model
        s[field] = d[field];
        return TEXT.used.choice(this.choiceLabel(field, d[field]));
    }
  }

  /** Parses and validates the form. Returns {settings} or {errors: {field: message}}. */
  read() {
    const { el, core, limits } = this;
    const errors = {};
    const s = { ...this.defaults };
    const tryCore = (f) => {
      try {
        f();
        return null;
      } catch (e) {
        return coreError(e, this.errorContext(s));
      }
    };

    const nText = typed(el.n);
    if (!INT.test(nText)) errors.n = TEXT.nSyntax(this.context);
    else {
      s.n = parseInt(nText, 10);
      const m = tryCore(() => core.check_params({ n: s.n }));
      if (m) errors.n = m;
    }
    const rText = typed(el.rho);
    if (!DEC.test(rText)) errors.rho = TEXT.rhoSyntax(this.defaults.rho);
    else {
      s.rho = Number(rText);
      const m = tryCore(() => core.check_params({ density: s.rho }));
      if (m) errors.rho = m;
    }
    try {
      s.seed = core.check_seed(typed(el.seed));
    } catch (e) {
      errors.seed = typed(el.seed).trim() === '' ? TEXT.seedEmpty : coreError(e);
    }
    s.method = el.method.value;
    s.model = el.model.value;
    s.compare = el.compare.checked;
    s.against = el.against.value;
    s.operator = el.operator.value;
    const slot = this.slotOf(s.operator);
    if (slot) this.slots[slot] = typed(el.iterations);
    const last = this.applied || this.defaults;
    const toInt = (text, fallback) => (INT.test(text) ? parseInt(text, 10) : fallback);
    s.iterations = toInt(this.slots.rls, last.iterations);
    s.restarts = toInt(this.slots['two-opt'], last.restarts);
    if (slot && (s.method !== 'fat' || s.compare)) {
      const max = slot === 'two-opt' ? limits.max_restarts : limits.max_iterations;
      const text = this.slots[slot];
      if (!INT.test(text) || Number(text) > max) {
        errors.iterations = TEXT.budgetSyntax(this.budgetLabel(s.operator, true), max);
      } else {
        const m = tryCore(() => core.check_solver(this.solverOf(s)));
        if (m) errors.iterations = m;
      }
    }
    s.dogStart = el['dog-start'].value;
    const mText = typed(el.dogs);
    if (!INT.test(mText)) errors.dogs = TEXT.dogsSyntax(limits.max_dogs);
    else {
      s.dogs = parseInt(mText, 10);
      const m = tryCore(() => core.check_dogs(s.dogs));
      if (m) errors.dogs = m;
    }
    s.fatDogs = el['fat-dogs'].value;
    s.flightCombine = el['flight-combine'].value;
    s.replanFrom = el['replan-from'].value;
    this.readReplan(s, errors, last);
    s.speed = SPEEDS[Number(el.speed.value)];
    return Object.keys(errors).length ? { errors } : { settings: s };
  }

  /**
   * Reads the triggers K and D into `s` (an empty box: that trigger is off), checked by the core
   * (`check_replan`: the CLI's message on its field) when the re-planning method runs; `last`: the settings to
   * keep when it does not run and a box holds no number.
   */
  readReplan(s, errors, last) {
    const { el } = this;
    const kText = typed(el['replan-every']).trim(),
      dText = typed(el['replan-drift']).trim();
    const kOk = kText === '' || INT.test(kText),
      dOk = dText === '' || DEC.test(dText);
    s.replanEvery = kText === '' ? '' : kOk ? parseInt(kText, 10) : last.replanEvery;
    s.replanDrift = dText === '' ? '' : dOk ? Number(dText) : last.replanDrift;
    if (!this.replanning(s)) return;
    if (!kOk) errors['replan-every'] = TEXT.everySyntax(this.maxSteps);
    if (!dOk) errors['replan-drift'] = TEXT.driftSyntax;
    if (!kOk || !dOk) return;
    if (kText === '' && dText === '') {
      errors['replan-every'] = TEXT.noTrigger(this.defaults.replanEvery, this.defaults.replanDrift);
      return;
    }
    try {
      this.core.check_replan(this.replanOf(s), { max_steps: this.maxSteps });
    } catch (e) {
      errors[FORM_FIELD[e.field] || 'replan-every'] = coreError(e, this.errorContext(s));
    }
  }

  /** The help line under the dog's start, with R_init of the flock in the form when it is valid. */
  writeDogStartHelp() {
    const { el } = this;
    let r = '';
    if (INT.test(typed(el.n)) && DEC.test(typed(el.rho))) {
      try {
        r = this.core.initial_radius({ n: parseInt(typed(el.n), 10), density: Number(typed(el.rho)) }).toFixed(2);
      } catch {
        /* shown on apply */
      }
    }
    putRich(el['dog-start-help'], TEXT.dogStartHelp(r));
  }

  /**
   * Shows `messages` ({field: text}); fields not named are cleared. `refused`: the messages are about link
   * values that were replaced by what runs (the fields hold valid values, so they are not marked invalid).
   */
  showMessages(messages, refused = false) {
    for (const field of MSG_FIELDS) {
      const input = this.el[field];
      const msg = document.getElementById(`${field}-msg`);
      const text = messages[field] || '';
      bind(msg, text);
      codes(msg, text);
      // A refused link value has been replaced by what runs: the field holds a valid value, so it is not
      // marked invalid; its message says what was refused.
      const invalid = !!text && !refused;
      if (invalid) input.setAttribute('aria-invalid', 'true');
      else input.removeAttribute('aria-invalid');
      const box = input.closest('.field, .speed');
      box.classList.toggle('invalid', invalid);
      box.classList.toggle('refused', !!text && refused);
    }
    const general = messages._ || '';
    bind(this.el['form-msg'], general);
    codes(this.el['form-msg'], general);
    this.shown = messages;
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
      const text = coreError(err, this.errorContext(r.settings));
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
    if (INT.test(typed(el.n)) && DEC.test(typed(el.rho))) {
      const params = { n: parseInt(typed(el.n), 10), density: Number(typed(el.rho)) };
      try {
        text = this.core.initial_radius(params).toFixed(2);
      } catch {
        /* shown on apply */
      }
    }
    if (el['r-init'].textContent !== text) el['r-init'].textContent = text;
    this.writeDogStartHelp();
    const m = typed(el.dogs);
    el['team-box'].hidden = !(INT.test(m) && parseInt(m, 10) > 1);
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
    if (s.compare && s.method === 'strombom') q.set('against', s.against);
    if (s.dogStart !== this.defaults.dogStart) q.set('dog_start', s.dogStart);
    if (s.dogs !== this.defaults.dogs) q.set('dogs', String(s.dogs));
    if (s.dogs > 1 && this.fatRuns(s) && s.fatDogs !== this.defaults.fatDogs) q.set('fat_dogs', s.fatDogs);
    if (s.dogs > 1 && s.flightCombine !== this.defaults.flightCombine) q.set('flight_combine', s.flightCombine);
    if (this.replanning(s)) {
      if (s.replanEvery !== '') q.set('replan_every', String(s.replanEvery));
      if (s.replanDrift !== '') q.set('replan_drift', String(s.replanDrift));
      q.set('replan_from', s.replanFrom);
    }
    if (this.h.query) this.h.query(q); // the teaching tools' keys (teach.js): overlay, inspect, lesson
    return '?' + q.toString();
  }

  writeUrl() {
    const q = this.query();
    if (!q) return;
    // Keys of other parts of the page (the teaching layer, the sweep view) stay as they are.
    const keep = new URLSearchParams(location.search);
    const query = new URLSearchParams(q);
    for (const key of OTHER_KEYS) {
      if (this.h.query && TEACH_KEYS.includes(key)) continue; // the handler wrote them (or removed them)
      for (const v of keep.getAll(key)) query.append(key, v);
    }
    const full = '?' + query.toString();
    if (location.search !== full) history.replaceState(history.state, '', location.pathname + full + location.hash);
  }

  setPlaying(playing) {
    const b = this.el.play;
    b.setAttribute('aria-pressed', playing ? 'true' : 'false');
    bind(b, playing ? TEXT.pause : TEXT.play);
  }
}
