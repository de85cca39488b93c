// The core's errors in the page's words.
//
// The wasm layer throws a JS Error with the core's English `message` and, for the page, `code` (its kind:
// out_of_range, input, shape, invalid, general), `field` (the field at fault), `value` (the refused value
// as given) and `reason` (which message of the code applies, where the field does not say it); see
// src/wasm/convert.rs. coreError() turns one into the catalogue's message `error.<code>.<reason or field>`
// (www/i18n/<lang>.js, under `error`), filled with the value and the core's limits, so it reads in the
// language on screen. An error whose code and field the catalogue does not know keeps the core's English
// message (tests/e2e/i18n.test.mjs lists the errors the page can meet and checks that each has its message).

import { msg, has, Verbatim, Message, Joined } from './i18n.js';

let context = {};

/** The core's limits and choices, for the messages' ranges and lists (main.js sets them once). */
export function setErrorContext(core) {
  const limits = core.limits(),
    choices = core.choices();
  context = {
    max: limits.n_max,
    route: limits.route_max_sheep,
    exact: limits.exact_max_sheep,
    densityMin: limits.density_min,
    densityMax: limits.density_max,
    maxIterations: limits.max_iterations,
    maxRestarts: limits.max_restarts,
    models: choices.model.names,
    methods: choices.method.names,
    solvers: choices.solver.names,
    starts: choices.dog_start_mode ? choices.dog_start_mode.names : [],
    froms: choices.replan_from ? choices.replan_from.names : [],
    maxSteps: core.default_params().max_steps,
    // several dogs (issue 25)
    maxDogs: limits.max_dogs,
    rules: choices.fat_dogs ? choices.fat_dogs.names : [],
    combines: choices.flight_combine ? choices.flight_combine.names : [],
  };
}

/** The catalogue key of a core error, or null if the catalogue has none. */
export function errorKey(e, extra = {}) {
  if (!e || typeof e !== 'object' || !e.code || !e.field) return null;
  // The reason, where the error has one, picks the message: what is wrong for an `invalid` value (a sweep's
  // list that does not parse, an empty or repeated list…), the core's own field for an error shown on another
  // control (the sweep's rho for the core's density).
  const base = e.reason || e.field;
  // The exact solver refused for a flock too big for it (the other solver errors: an unknown name); a flock size
  // the parameters take but the route planner does not (the other n errors: outside 1..=n_max).
  const n = Number(e.value);
  const field =
    base === 'solver' && e.value === 'exact'
      ? 'solverExact'
      : base === 'n' && e.code === 'out_of_range' && n >= 1 && n <= context.max
        ? 'nRoute'
        : // A number of dogs the parameters take but the method does not (one dog only); several dogs to inspect.
          base === 'dogs' && e.code === 'out_of_range' && n >= 1 && n <= context.maxDogs
          ? 'dogsMethod'
          : base === 'inspect' && extra.dogs > 1
            ? 'inspectDogs'
            : base;
  const key = `error.${e.code}.${field}`;
  return has(key) ? key : null;
}

/**
 * The message of core error `e` (a Message in the catalogue's words, or the core's own English text when the
 * catalogue does not know it); `extra`: parameters the page knows and the error does not (the flock size `n`).
 */
export function coreError(e, extra = {}) {
  if (e instanceof Message || e instanceof Joined || e instanceof Verbatim) return e;
  const key = errorKey(e, extra);
  if (key)
    return msg(key, { ...context, n: '', ...extra, field: new Verbatim(e.field), value: new Verbatim(e.value ?? '') });
  return new Verbatim(String((e && e.message) || e));
}

/** The keys of the messages in `m` (a Message, a Joined list, a string), for an element's data-code. */
export function keysOf(m) {
  if (m instanceof Message) return [m.key, ...Object.values(m.params).flatMap(keysOf)];
  if (m instanceof Joined) return m.parts.flatMap(keysOf);
  return [];
}

/** Marks `el` with the keys of the message it shows (data-code: what tests check in any language). */
export function codes(el, m) {
  const c = keysOf(m).join(' ');
  if (c) el.dataset.code = c;
  else delete el.dataset.code;
}
