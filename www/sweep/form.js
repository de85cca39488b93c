// The sweep view's form: its settings under `sheepdog sweep`'s flag names, the link's settings (the URL) and
// what the form cannot show of them, the fields' error messages, the number of workers and the run buttons.
// It holds no run: www/sweep.js reads it (read()), builds the core's SweepRun from that and writes back what
// the core normalised (showTriggers()) and the URL (urlOf()).

import { MAX_WORKERS, defaultWorkers } from '../pool.js';
import { el } from '../heatmap.js';
import { checkLabels, modelLabels } from '../ui.js';
import { bind, joined, LANGS, keysUnder, has, Verbatim } from '../i18n.js';
import { coreError, codes } from '../core-errors.js';
import { TEXT } from './text.js';

/**
 * The settings keys: the core's grammar of a sweep's settings (src/experiment/settings.rs), which are the CLI's
 * flag names, the URL's keys and the core's settings object's keys. Set from the core when the form is built.
 */
export let KEYS = [];
/** The re-planning keys: given only when a replan-* method is chosen (`sheepdog sweep` refuses them otherwise). */
let REPLAN_KEYS = [];
/** Keys always written into the URL; the others only when they differ from the CLI's defaults. */
const URL_ALWAYS = ['n', 'rho', 'methods', 'trials', 'seed', 'model'];
/** The settings under "More settings" (opened when one of them is set or wrong). */
const MORE_KEYS = ['max-steps', 'iterations', 'switch', 'nearest'];
/** The selects: the core's names of each choice. */
const CHOICES = ['model', 'switch', 'nearest', 'dog-start', 'replan-from'];
/**
 * The model reading the page's sweep uses when neither the link nor a saved sweep names one: `lab`, under which
 * the paper's headline holds (Figures 12 and 13: the proposed method succeeds where FAT does too, with a
 * shorter J). The CLI's default stays `paper` (the literal reading, under which FAT fails at N ≥ 20); the
 * command shown under the progress bar says --model lab.
 */
export const PAGE_MODEL = 'lab';

/** The sweep's settings form (see the file comment). */
export class SweepForm {
  /** Builds the form in `parent`; `core` is the wasm module (its defaults and names). */
  constructor(core, parent) {
    this.core = core;
    KEYS = core.sweep_setting_keys();
    REPLAN_KEYS = core.sweep_replan_keys();
    const choices = core.choices();
    this.methodNames = core.sweep_method_names();
    this.choiceNames = {
      model: choices.model.names,
      switch: choices.switch.names,
      nearest: choices.nearest.names,
      'dog-start': choices.dog_start_mode.names,
      'replan-from': choices.replan_from.names,
    };
    /** The CLI's defaults, but the page's model reading (PAGE_MODEL, if the core has it). */
    this.defaults = { ...core.sweep_defaults() };
    if (this.choiceNames.model.includes(PAGE_MODEL)) this.defaults.model = PAGE_MODEL;
    /** A select's value when the settings leave it unset (the core's default). */
    this.choiceDefaults = { 'replan-from': choices.replan_from.default };
    this.build(parent);
  }

  build(parent) {
    const form = el('form', { id: 'sweep-form', class: 'sweep-form', novalidate: '', 'aria-label': TEXT.settings });
    this.form = form;
    const settings = el('fieldset', { id: 'sw-settings' });
    settings.append(el('legend', {}, TEXT.settings));
    this.settingsBox = settings;
    this.inputs = {};
    const field = (key, control, help) => {
      const f = el('div', { class: 'field', 'data-field': key });
      const id = `sw-${key}`;
      f.append(
        // A key the catalogue has no label for yet (one the core added later) is labelled by its name.
        el('label', { for: id }, has(`sweep.fields.${key}.label`) ? TEXT.field(key) : new Verbatim(key)),
        control,
        el('small', { id: `${id}-help`, class: 'help' }, help),
        el('p', { id: `${id}-msg`, class: 'msg', role: 'alert', 'aria-live': 'polite' }),
      );
      this.inputs[key] = control;
      return f;
    };
    const text = (key, mode) =>
      field(
        key,
        el('input', {
          id: `sw-${key}`,
          name: key,
          type: 'text',
          inputmode: mode,
          autocomplete: 'off',
          spellcheck: 'false',
          'aria-describedby': `sw-${key}-msg sw-${key}-help`,
        }),
        key === 'workers' || !has(`sweep.fields.${key}.help`) ? '' : TEXT.help(key),
      );
    const select = (key, names, labels) => {
      const s = el('select', { id: `sw-${key}`, name: key, 'aria-describedby': `sw-${key}-msg sw-${key}-help` });
      for (const n of names) s.append(el('option', { value: n }, labels ? (labels[n] ?? n) : n));
      return field(key, s, TEXT.help(key));
    };
    settings.append(text('n', 'numeric'), text('rho', 'decimal'));
    checkLabels('sweep method', Object.fromEntries(keysUnder('sweep.methods').map((m) => [m, m])), this.methodNames);
    const methods = el('fieldset', {
      class: 'field methods',
      id: 'sw-methods',
      'data-field': 'methods',
      'aria-describedby': 'sw-methods-msg',
    });
    methods.append(el('legend', {}, TEXT.methodsLegend));
    this.methodBoxes = {};
    for (const m of this.methodNames) {
      const id = `sw-method-${m}`;
      const row = el('div', { class: 'check' });
      const box = el('input', { id, type: 'checkbox', value: m, name: 'methods' });
      this.methodBoxes[m] = box;
      row.append(box, el('label', { for: id }, TEXT.method(m)));
      methods.append(row);
    }
    methods.append(el('p', { id: 'sw-methods-msg', class: 'msg', role: 'alert', 'aria-live': 'polite' }));
    const replan = el('fieldset', { class: 'field methods', id: 'sw-replan' });
    replan.append(
      el('legend', {}, TEXT.replanLegend),
      text('replan-every', 'numeric'),
      text('replan-drift', 'decimal'),
      select('replan-from', this.choiceNames['replan-from'], TEXT.replanFrom),
    );
    this.replanBox = replan;
    settings.append(methods, replan, text('trials', 'numeric'));
    const seed = text('seed', 'numeric');
    this.newSeed = el('button', { type: 'button', id: 'sw-new-seed' }, TEXT.newSeed);
    seed.querySelector('input').after(this.newSeed);
    settings.append(
      seed,
      select('model', this.choiceNames.model, modelLabels(this.core)),
      select('dog-start', this.choiceNames['dog-start'], TEXT.dogStart),
    );
    const more = el('details', { class: 'more' });
    more.append(
      el('summary', {}, TEXT.more),
      text('max-steps', 'numeric'),
      text('iterations', 'numeric'),
      select('switch', this.choiceNames.switch),
      select('nearest', this.choiceNames.nearest),
    );
    this.more = more;
    // Every other key of the core's grammar (the team of dogs, issue 25: dogs, fat-dogs, flight-combine; any key
    // added later): a text field holding the CLI's text for it (a single value or a comma-separated list), read
    // and checked by the core like the others.
    const generic = KEYS.filter((k) => k !== 'methods' && !(k in this.inputs));
    if (generic.length) {
      const team = el('fieldset', { class: 'field methods', id: 'sw-more-keys' });
      team.append(el('legend', {}, TEXT.otherKeys));
      for (const k of generic) team.append(text(k, 'text'));
      settings.append(team);
    }
    settings.append(more);
    form.append(settings);

    const cores = Number(navigator.hardwareConcurrency) || 0;
    const workers = text('workers', 'numeric');
    this.workersInput = workers.querySelector('input');
    delete this.inputs.workers;
    this.workersInput.type = 'number';
    this.workersInput.min = '1';
    this.workersInput.max = String(MAX_WORKERS);
    this.workersInput.value = String(defaultWorkers());
    bind(workers.querySelector('small'), TEXT.workersHelp(cores || '?', MAX_WORKERS));
    form.append(workers);

    const buttons = el('div', { class: 'sweep-buttons' });
    this.runButton = el('button', { type: 'button', id: 'sw-run', class: 'primary' }, TEXT.run);
    this.cancelButton = el('button', { type: 'button', id: 'sw-cancel' }, TEXT.cancel);
    this.clearButton = el('button', { type: 'button', id: 'sw-clear', title: TEXT.clearTitle }, TEXT.clear);
    buttons.append(this.runButton, this.cancelButton, this.clearButton);
    form.append(buttons, el('p', { id: 'sw-msg', class: 'msg', role: 'alert', 'aria-live': 'polite' }));
    parent.append(form);
  }

  /** Calls `on.apply()` when a setting changes (a field's change, Enter, a method box, a new seed, the form's
   *  submit) and `on.workers(n)` when the number of workers does. */
  wire(on) {
    const apply = () => on.apply();
    for (const input of Object.values(this.inputs)) {
      input.addEventListener('change', apply);
      if (input.tagName === 'INPUT') {
        input.addEventListener('keydown', (e) => {
          if (e.key === 'Enter') {
            e.preventDefault();
            apply();
          }
        });
      }
    }
    for (const box of Object.values(this.methodBoxes))
      box.addEventListener('change', () => {
        this.syncReplan();
        apply();
      });
    this.newSeed.addEventListener('click', () => {
      this.inputs.seed.value = this.core.random_seed();
      apply();
    });
    this.form.addEventListener('submit', (e) => {
      e.preventDefault();
      apply();
    });
    this.workersInput.addEventListener('change', () => {
      const n = this.workers();
      this.workersInput.value = String(n);
      on.workers(n);
    });
  }

  /** The number of workers asked for (1 to MAX_WORKERS). */
  workers() {
    const n = Math.round(Number(this.workersInput.value));
    return Number.isFinite(n) ? Math.max(1, Math.min(MAX_WORKERS, n)) : defaultWorkers();
  }

  /** Locks the settings (while runs are made or restored: what runs is always what the form shows). */
  lock(locked) {
    if (this.settingsBox.disabled !== locked) this.settingsBox.disabled = locked;
  }

  /** Whether a replan-* method is chosen. */
  replanning() {
    return this.methodNames.some((m) => m.startsWith('replan-') && this.methodBoxes[m].checked);
  }

  /** The re-planning settings are shown only with a replan-* method. */
  syncReplan() {
    const hide = !this.replanning();
    if (this.replanBox.hidden !== hide) this.replanBox.hidden = hide;
  }

  /** The settings in the form: the core's settings object (text values, NFKC; the re-planning ones only with a
   *  replan-* method, as the CLI takes them). */
  read() {
    const s = {};
    const replanning = this.replanning();
    for (const k of KEYS) {
      if (k === 'methods') s.methods = this.methodNames.filter((m) => this.methodBoxes[m].checked).join(',');
      else if (REPLAN_KEYS.includes(k) && !replanning) s[k] = '';
      // A key the form has no field for yet (the team's, issue 25 item 4) is left to the core's default.
      else if (!this.inputs[k]) continue;
      // Unicode NFKC: full-width digits and signs typed on a Japanese keyboard (３０，４０) are the ASCII the
      // core reads (the core still checks the result).
      else s[k] = this.inputs[k].value.normalize('NFKC');
    }
    return s;
  }

  /** Shows the settings `s` (a key not given: its default). */
  fill(s) {
    for (const k of KEYS) {
      if (k !== 'methods' && !this.inputs[k]) continue;
      const v = s[k] ?? this.defaults[k];
      if (k === 'methods') {
        const on = new Set(
          String(v)
            .split(',')
            .map((x) => x.trim()),
        );
        for (const m of this.methodNames) this.methodBoxes[m].checked = on.has(m);
      } else if (this.inputs[k].tagName === 'SELECT') {
        this.inputs[k].value = this.choiceNames[k].includes(v) ? v : (this.defaults[k] ?? this.choiceDefaults[k]);
      } else {
        this.inputs[k].value = v === null || v === undefined ? '' : String(v);
      }
    }
    this.syncReplan();
    this.more.open = MORE_KEYS.some((k) => s[k] !== undefined && s[k] !== this.defaults[k]);
  }

  /** With a replan-* method, the triggers that run (`normal`: the core's settings; both defaults when neither
   *  was given). */
  showTriggers(normal) {
    if (!this.replanning()) return;
    for (const k of ['replan-every', 'replan-drift']) this.inputs[k].value = normal[k] ?? '';
  }

  /** The settings in a URL query (its known keys only; values as given). */
  static fromQuery(search) {
    const q = new URLSearchParams(search);
    const s = {};
    for (const k of KEYS) if (q.has(k)) s[k] = q.get(k).normalize('NFKC');
    return s;
  }

  /** The page's address for the settings `s` (the core's), keeping the page's language. */
  urlOf(s) {
    const q = new URLSearchParams();
    q.set('view', 'sweep');
    const lang = new URLSearchParams(location.search).get('lang'); // the page's language (www/i18n.js) stays
    if (lang !== null) q.set('lang', lang);
    for (const k of KEYS)
      if (s[k] !== undefined && (URL_ALWAYS.includes(k) || s[k] !== this.defaults[k])) q.set(k, s[k]);
    return `${location.pathname}?${q.toString().replaceAll('%2C', ',')}${location.hash}`;
  }

  /**
   * What the form cannot show of the link's settings `fromUrl` (from `search`), by field ('_': not one
   * field's): a key the sweep does not know or given twice, a choice or method the core refuses (the form
   * shows the default there instead: said so, never silently). Text fields keep the link's text and get the
   * core's message when the sweep is built.
   */
  linkProblems(fromUrl, search) {
    const q = new URLSearchParams(search);
    const problems = {};
    const add = (field, text) => {
      problems[field] = problems[field] ? joined(problems[field], text) : text;
    };
    const unknown = [...new Set([...q.keys()].filter((k) => k !== 'view' && k !== 'lang' && !KEYS.includes(k)))];
    if (q.has('lang') && !LANGS.includes(q.get('lang').trim().toLowerCase()))
      add('_', TEXT.link.badLang(q.get('lang')));
    if (unknown.length) add('_', TEXT.link.unknown(unknown));
    for (const k of new Set(q.keys())) {
      const all = q.getAll(k);
      if (KEYS.includes(k) && all.length > 1) add(k, TEXT.link.twice(k, all));
    }
    const refused = (k, v) => {
      try {
        this.core.check_sweep({ [k]: v });
        return null;
      } catch (e) {
        return coreError(e);
      }
    };
    for (const k of CHOICES) {
      if (fromUrl[k] !== undefined && !this.choiceNames[k].includes(fromUrl[k])) {
        add(k, TEXT.link.refused(refused(k, fromUrl[k]) ?? fromUrl[k], this.defaults[k] ?? this.choiceDefaults[k]));
      }
    }
    const chosen = String(fromUrl.methods ?? this.defaults.methods)
      .split(',')
      .map((x) => x.trim());
    if (!chosen.some((m) => m.startsWith('replan-'))) {
      for (const k of REPLAN_KEYS)
        if (fromUrl[k] !== undefined && fromUrl[k].trim() !== '') add('_', TEXT.link.replanOnly(k));
    }
    if (fromUrl.methods !== undefined) {
      const names = String(fromUrl.methods)
        .split(',')
        .map((x) => x.trim());
      if (names.some((m) => !this.methodNames.includes(m))) {
        const kept = names.filter((m) => this.methodNames.includes(m));
        add(
          'methods',
          TEXT.link.refused(
            refused('methods', fromUrl.methods) ?? fromUrl.methods,
            kept.length ? kept.join(',') : this.defaults.methods,
          ),
        );
        if (!kept.length) fromUrl.methods = this.defaults.methods;
      }
    }
    return problems;
  }

  /** Shows `errors` (by key; '_': the form's general message), clearing the others. */
  showErrors(errors) {
    for (const k of KEYS) {
      const msg = document.getElementById(`sw-${k}-msg`);
      if (!msg) continue; // a key the form has no field for yet (the team's, issue 25 item 4)
      const text = errors[k] || '';
      bind(msg, text);
      codes(msg, text);
      const control = k === 'methods' ? document.getElementById('sw-methods') : this.inputs[k];
      if (text) control.setAttribute('aria-invalid', 'true');
      else control.removeAttribute('aria-invalid');
      control.closest('.field').classList.toggle('invalid', !!text);
      if (text && MORE_KEYS.includes(k)) this.more.open = true;
    }
    const general = errors._ || '';
    const m = document.getElementById('sw-msg');
    bind(m, general);
    codes(m, general);
  }
}
