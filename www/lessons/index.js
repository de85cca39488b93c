// The lessons, in the order the page lists them. Each is data (www/lessons/<id>.js): the runner
// (www/lesson.js) interprets every lesson alike.
//
// A lesson: {id, title, goal, notice, minutes, settings, view, steps} (notice: what students should notice, and
// minutes: about how long it takes, for the teachers’ guide, ?view=guide).
// * settings: the run it starts from (any of n, rho, seed, model, method, operator, iterations, compare,
//   speed: the page's URL keys); view: {overlay: true|false, inspect: "7" | "dog" | null}.
// * title, goal and every step's text, task, question prompt, choices and answer are catalogue messages
//   (`T('s1.text')`, www/lessons/text.js: the words are in www/i18n/<lang>.js under `lessons.<id>`).
// * steps: [{text, details?, fill?, task?, set?, view?, reset?, until?, question?, expect?}]
//   details: the paper's notation (π_ν, t̃, equation numbers) behind a "details" disclosure: the first layer is
//   plain words; fill: {name: {metric, side?} | {metric, side?, step: i} | {place: 'inspector'}} — the values of
//   the step's placeholders `{name}`: a metric on screen (live), the one step i showed when its task was done,
//   or a place word for the layout on screen. A text never states a number about the screen except through a
//   fill or an `expect`;
//   text: what to look at (plain classroom wording); task: what to do ("Press Step until k = 40"), and do: the
//   same as an action ('step' | 'finish' | 'skip'), which the runner's "Do it for me" button performs;
//   set: run settings changed on entering the step (the run is rebuilt); reset: rebuild the run even if no
//   setting changed; view: overlay / inspector changes on entering;
//   until: [{metric, op: 'eq'|'ne'|'gte'|'in', value, side?}] — the task is done when every condition holds
//   (metrics are the page's data-metric elements: step, iteration, accepted, phase, outcome, gathered, …);
//   question: {prompt, choices?: [...], correct?: index, answer} — asked before the task, answer shown on request;
//   expect: [{metric, value, side?}] — what the answer says the page will show once the task is done (the page
//   test checks it, so an answer can never quietly go wrong). Conditions and expectations on the phase or the
//   outcome compare the core's name (data-name: `design`, `gather`, `success`, …), the same in every language.

//
// The page's first view needs only the menu (the ids; each title is the catalogue's `lessons.<id>.title`): a
// lesson's file is fetched when it is opened (loadLesson).

/** Each lesson's file, by id, in the order the menu lists them (string literals: .ci/dist.mjs inlines them). */
const FILES = {
  'one-sheep': () => import('./one-sheep.js'),
  'literal-fat': () => import('./literal-fat.js'),
  operators: () => import('./operators.js'),
  gathering: () => import('./gathering.js'),
  'flock-size': () => import('./flock-size.js'),
  // several dogs (issue 25): an extension beyond the paper
  'two-dogs': () => import('./two-dogs.js'),
};

/** The lessons' ids, in menu order. */
export const LESSON_IDS = Object.keys(FILES);

/** The lesson `id` (one of LESSON_IDS), its file fetched on first use. */
export async function loadLesson(id) {
  return (await FILES[id]()).default;
}

/** Every lesson, loaded: for node scripts and tests (no document); null in the page, which loads them one by one. */
export const LESSONS = typeof document === 'undefined' ? await Promise.all(LESSON_IDS.map(loadLesson)) : null;
