// The page in the language under test (LANG_UNDER_TEST=en|ja: the browser's locale asks for it), then the
// language switch. Every expected text comes from the catalogue (harness.mjs' tx), so the same test runs in
// both languages; tests/i18n/check.mjs checks the catalogues themselves.
//
// * every view in the language: <html lang>, the static texts, the run's labels, no text of the other language
//   left on screen (ja: no English words but method names and notation; en: no Japanese but the language menu);
// * the errors the page can meet (typed values, link values, the core's refusals) each have their catalogue
//   message (data-code names it: the core's code and field found a message, the English fallback was not used);
// * the inspector, every lesson's first step, the sweep view and its link messages;
// * the switch: a run keeps going through a change of language (k goes on, nothing is rebuilt), the texts and
//   <html lang> change, the address gets lang=, and a bad lang= value is refused with the page's message.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, LANG, tx, txm, txRe } from './harness.mjs';
import { LESSONS } from '../../www/lessons/index.js';

const t = harness('/classroom/sheepdog/');
const OTHER = LANG === 'ja' ? 'en' : 'ja';

/** Words that stay as they are in Japanese: method and solver names, notation, keys, commands, units. */
const KEPT = new Set([
  'FAT',
  'RLS',
  'TSP',
  'Exchange',
  'Jump',
  'Reverse',
  'Held',
  'Karp',
  'opt',
  'Or',
  'CSV',
  'CLI',
  'paper',
  'raw',
  'capped',
  'lab',
  'sheepdog',
  'simulate',
  'sweep',
  'seed',
  'model',
  'Space',
  'Shift',
  'Esc',
  'Escape',
  'Tab',
  'Ctrl',
  'px',
  'max',
  'dog',
  'English',
  'init',
  'end',
  'forces',
  'off',
  'Operation',
  'wasm',
  'Web',
  'Worker',
  'true',
  'false',
  'view',
  'run',
  'www',
  'figures',
  'runs',
  'csv',
  'lang',
  'en',
  'ja',
  'methods',
  'trials',
  'rho',
  'steps',
  'iterations',
  'switch',
  'nearest',
  // the CLI's flag names and values, quoted in help lines (--dog-start fixed | random, --replan-every …)
  'fixed',
  'random',
  'start',
  'replan',
  'every',
  'drift',
  'from',
  'destination',
  // the sweep's team flags and their values (--dogs, --fat-dogs shared | partitioned, --flight-combine sum | mean)
  'dogs',
  'fat',
  'shared',
  'partitioned',
  'flight',
  'combine',
  'sum',
  'mean',
  // Strömbom, a proper name (the baseline of issue 26), kept in Latin letters as Japanese papers keep authors' names;
  // the pattern splits it at the ö
  'Str',
  'mbom',
]);

/** The visible text of the page, element by element (hidden ones left out), with the words of the other language. */
async function leftovers(page) {
  return page.evaluate((lang) => {
    const out = [];
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const el = n.parentElement;
      if (
        !el ||
        el.closest(
          'script, style, template, noscript, .lang-pick, #sw-command, code, kbd, math, select[id$="model"] option',
        )
      )
        continue;
      if (!el.checkVisibility()) continue;
      const text = n.textContent.trim();
      if (!text) continue;
      const bad =
        lang === 'ja' ? text.match(/[A-Za-z]{2,}/g) || [] : text.match(/[\u3040-\u30ff\u3400-\u9fff]+/g) || [];
      if (bad.length) out.push({ text: text.slice(0, 80), bad });
    }
    return out;
  }, LANG);
}

/** Message element `id` of `page` (opened at `query`) shows the catalogue's `key` (its data-code names it), and in
 *  Japanese no English words of the core's fallback message. */
async function assertCatalogued(page, query, id, key) {
  await page.waitForFunction((i) => document.getElementById(i)?.textContent.length > 0, id);
  const code = (await page.getAttribute(`#${id}`, 'data-code')) || '';
  assert.ok(code.split(' ').includes(key), `${query}: #${id} shows ${key} (data-code "${code}")`);
  if (LANG === 'ja')
    assert.doesNotMatch(await page.textContent(`#${id}`), /invalid|must be|listed/, `${query}: no English`);
}

function assertNoLeftovers(found, where) {
  const real = found.filter((f) => f.bad.some((w) => !KEPT.has(w)));
  assert.deepEqual(real, [], `${where}: text of the other language on screen`);
}

test(`the page in ${LANG}: every view, no words of the other language`, async () => {
  const page = await t.open('?n=20&seed=7&method=proposed&compare=1&overlay=forces&inspect=2');
  assert.equal(await page.getAttribute('html', 'lang'), LANG);
  assert.equal(await page.textContent('h1'), tx('page.h1'));
  assert.equal(await page.title(), tx('page.title'));
  assert.equal(await page.inputValue('#lang-select'), LANG);
  // The switch is labelled in every language at once.
  assert.match(await page.textContent('#lang-label'), /Language/);
  assert.match(await page.textContent('#lang-label'), /言語/);
  assert.equal(await page.getAttribute('#step', 'title'), tx('page.stepTitle'));
  assert.equal(await page.textContent('[data-side="fat"] .stage-title'), tx('main.title.fat'));
  assert.equal(await page.textContent('#play'), tx('ui.play'));
  assert.equal(await page.textContent('#inspector-title'), tx('inspector.title'));
  // Run to the end: banners, verdict, metrics in the language; phases and outcomes keep their core name.
  await page.click('#finish');
  await t.waitMetric(page, 'outcome', 'ne', 'running', 'proposed');
  await page.waitForFunction(() => document.body.dataset.state === 'done', null, { timeout: 120_000 });
  const outcome = await t.metric(page, 'outcome', 'proposed');
  assert.equal(outcome.text, tx(`main.outcome.${outcome.name}`));
  assert.match(await page.textContent('#verdict'), new RegExp(tx('main.who.proposed')));
  await page.click('#equations summary');
  assert.equal(await page.textContent('#equations h3 >> nth=0'), tx('equations.groups.sheep'));
  assertNoLeftovers(await leftovers(page), 'the single run');
  t.assertClean();
});

test(`the re-planning method in ${LANG}: its settings, stage line and counter`, async () => {
  const page = await t.open('?n=20&seed=7&method=replan&replan_every=50&speed=max&play=1');
  assert.equal(await page.textContent('#replan-title'), tx('ui.replanTitle'));
  assert.equal(await page.textContent('.stage-title'), tx('main.title.replan'));
  await page.waitForFunction(() => document.body.dataset.state === 'done', null, { timeout: 120_000 });
  assert.equal(await page.textContent('.m-replan dt'), tx('page.metric.replans'));
  assertNoLeftovers(await leftovers(page), 'the re-planning method');
  const bad = await t.open('?n=20&seed=7&method=replan&replan_every=0');
  await bad.waitForFunction(() => document.getElementById('replan-every-msg').textContent.length > 0);
  assert.match(await bad.getAttribute('#replan-every-msg', 'data-code'), /error\.out_of_range\.replan_every/);
  t.assertClean();
});

test(`errors in ${LANG}: each refusal the page can meet has its catalogue message`, async () => {
  // [query, message element, catalogue key]: a refused link value (the core's code + field, or the page's own).
  const cases = [
    ['?n=0', 'n-msg', 'error.out_of_range.n'],
    ['?rho=2', 'rho-msg', 'error.out_of_range.density'],
    ['?seed=-1', 'seed-msg', 'error.out_of_range.seed'],
    ['?operator=swap', 'operator-msg', 'error.out_of_range.solver'],
    ['?operator=exact&n=30', 'operator-msg', 'error.out_of_range.solverExact'],
    ['?method=sheep', 'method-msg', 'error.out_of_range.method'],
    ['?model=literal', 'model-msg', 'error.out_of_range.model'],
    ['?iterations=100000001', 'iterations-msg', 'ui.budgetSyntax'],
    ['?operator=two-opt&restarts=1000000000', 'iterations-msg', 'ui.budgetSyntax'],
    ['?inspect=99', 'inspect-msg', 'error.out_of_range.inspect'],
    ['?speed=7', 'speed-msg', 'ui.badSpeed'],
    ['?lang=fr', 'form-msg', 'ui.badLang'],
    ['?overlay=arrows', 'overlay-msg', 'teach.overlayBad'],
    ['?lesson=sheep-101', 'lesson-msg', 'lesson.unknown'],
  ];
  for (const [query, id, key] of cases) {
    const page = await t.open(query);
    await assertCatalogued(page, query, id, key);
    await page.context().close();
  }
  // Typed values: the page's own syntax messages and the core's range message, in the language.
  const page = await t.open('?seed=7');
  await t.setField(page, 'n', 'x');
  assert.equal(await page.textContent('#n-msg'), tx('ui.nSyntax', { max: 20000 }));
  await t.setField(page, 'n', '0');
  assert.match(await page.getAttribute('#n-msg', 'data-code'), /error\.out_of_range\.n/);
  await t.setField(page, 'rho', 'abc');
  assert.equal(await page.textContent('#rho-msg'), tx('ui.rhoSyntax', { d: 0.0012 }));
  t.assertClean();
});

test(`the inspector and the lessons in ${LANG}`, async () => {
  const page = await t.open('?n=20&seed=7&method=fat&inspect=1');
  await page.waitForFunction(() => document.querySelector('.inspect-who')?.textContent);
  assert.equal(await page.textContent('.inspect-who'), tx('inspector.sheepTitle', { i: 1, side: '' }));
  assert.equal(await page.textContent('#inspect-label'), tx('inspector.pickLabel', { n: 20 }));
  await page.click('#step');
  await page.waitForFunction(() => document.querySelector('[data-metric="inspect-k"]')?.dataset.value === '1');
  assert.equal(await page.textContent('[data-metric="inspect-k"]'), tx('inspector.atStep', { k: 1, next: 2 }));
  const options = await page.$$eval('#lesson-select option', (os) => os.map((o) => o.textContent));
  assert.deepEqual(options, [tx('lesson.none'), ...LESSONS.map((l) => txm(l.title))]);
  for (const lesson of LESSONS) {
    await page.selectOption('#lesson-select', lesson.id);
    await page.waitForFunction((id) => document.getElementById('lesson').dataset.lesson === id, lesson.id);
    assert.equal(await page.textContent('#lesson-title'), tx('lesson.heading', { title: txm(lesson.title) }));
    // Placeholders are filled from the page (www/lesson.js): match the message with any value in them.
    assert.match(await page.textContent('#lesson .lesson-text'), txRe(lesson.steps[0].text.key));
    assert.doesNotMatch(await page.textContent('#lesson'), /(?<!_)\{\w+\}/, 'no placeholder left unfilled');
    assert.equal(await page.textContent('#lesson .lesson-goal'), txm(lesson.goal));
  }
  assertNoLeftovers(await leftovers(page), 'the lessons');
  t.assertClean();
});

test(`the sweep view in ${LANG}`, async () => {
  const page = await t.open('?view=sweep&n=10&rho=0.001&methods=fat&trials=1&model=lab2&rhos=1');
  await page.waitForFunction(() => document.getElementById('sw-status')?.textContent);
  assert.equal(await page.getAttribute('html', 'lang'), LANG);
  assert.equal(await page.textContent('.sweep-view h2 >> nth=0'), tx('sweep.title'));
  assert.equal(await page.textContent('#sw-status'), tx('sweep.status.idle', { count: 1 }));
  assert.match(await page.getAttribute('#sw-model-msg', 'data-code'), /sweep\.link\.refused/);
  assert.equal(await page.textContent('#sw-msg'), tx('sweep.link.unknown', { count: 1, keys: ['rhos'] }));
  await page.click('#sw-run');
  await page.waitForFunction(() => window.__sheepdog?.sweep.state().status === 'done', null, { timeout: 120_000 });
  assert.match(await page.textContent('#sw-status'), new RegExp(tx('sweep.status.done', { count: 1 }).slice(0, 3)));
  assertNoLeftovers(
    (await leftovers(page)).filter((f) => !/^(sheepdog|--)/.test(f.text)),
    'the sweep view',
  );
  t.assertClean();
});

test(`the sweep view's refusals in ${LANG}: each has its catalogue message`, async () => {
  // [link, message element, catalogue key]: what the sweep's binding refuses (a list or number that does not
  // parse, an empty or repeated list, zero trials) and what the core refuses on a sweep's control.
  const cases = [
    ['n=10,abc', 'sw-n-msg', 'error.invalid.whole_list'],
    ['rho=0.001,x', 'sw-rho-msg', 'error.invalid.decimal_list'],
    ['trials=abc', 'sw-trials-msg', 'error.invalid.whole'],
    ['max-steps=-1', 'sw-max-steps-msg', 'error.invalid.whole'],
    ['max-steps=0', 'sw-max-steps-msg', 'error.out_of_range.max_steps'],
    ['trials=0', 'sw-trials-msg', 'error.invalid.zero'],
    ['n=', 'sw-n-msg', 'error.invalid.empty'],
    ['n=10,10', 'sw-n-msg', 'error.invalid.twice'],
    ['n=100000', 'sw-n-msg', 'error.out_of_range.n'],
    ['rho=5', 'sw-rho-msg', 'error.out_of_range.density'],
    ['seed=abc', 'sw-seed-msg', 'error.out_of_range.seed'],
    ['methods=replan-reverse&replan-every=abc', 'sw-replan-every-msg', 'error.invalid.steps'],
    ['methods=replan-reverse&replan-drift=x', 'sw-replan-drift-msg', 'error.invalid.distance'],
    ['methods=replan-reverse&replan-drift=-3', 'sw-replan-drift-msg', 'error.out_of_range.replan_drift'],
  ];
  const page = await t.open('?view=sweep');
  for (const [query, id, key] of cases) {
    await page.goto(`${t.server.base}?view=sweep&${query}`);
    await page.waitForFunction(() => document.body.dataset.ready === '1');
    await assertCatalogued(page, query, id, key);
  }
  // A typed list that does not parse gets the same message, and the run button does nothing with it.
  await page.goto(`${t.server.base}?view=sweep&n=10&rho=0.001&methods=fat&trials=1`);
  await page.waitForFunction(() => document.getElementById('sw-status')?.textContent);
  await t.setField(page, 'sw-n', '10,2x');
  await page.waitForFunction(() => document.getElementById('sw-n-msg').textContent.length > 0);
  assert.equal(await page.getAttribute('#sw-n-msg', 'data-code'), 'error.invalid.whole_list');
  assert.equal(await page.textContent('#sw-n-msg'), tx('error.invalid.whole_list', { field: 'n', value: '10,2x' }));
  t.assertClean();
});

test('the language switch keeps the run, changes the words, <html lang> and the address', async () => {
  const page = await t.open('?n=20&seed=7&method=fat&speed=30');
  await page.click('#play');
  await t.waitMetric(page, 'step', 'gte', 10);
  const before = Number(await page.textContent('[data-metric="step"]'));
  await page.evaluate(() => {
    window.__runBefore = window.__sheepdog.app.sides[0].sim;
  });
  await page.selectOption('#lang-select', OTHER);
  // The other language's catalogue is fetched on the first switch to it.
  await page.waitForFunction((l) => document.documentElement.lang === l, OTHER);
  assert.equal(await page.getAttribute('html', 'lang'), OTHER);
  assert.match(await page.evaluate(() => location.search), new RegExp(`lang=${OTHER}`));
  assert.match(await page.evaluate(() => location.search), /seed=7/);
  // The same run goes on: k keeps growing from where it was (a rebuilt run would start again at 0).
  await page.waitForFunction((k) => Number(document.querySelector('[data-metric="step"]').textContent) > k + 5, before);
  assert.equal(
    await page.evaluate(() => window.__sheepdog.app.sides[0].sim === window.__runBefore),
    true,
    'the same Simulation object',
  );
  const i18n = await import('../../www/i18n.js');
  const { plain } = await import('../../www/text.js');
  const other = (key, p) => {
    i18n.useLang(OTHER);
    const s = plain(i18n.t(key, p));
    i18n.useLang(LANG);
    return s;
  };
  assert.equal(await page.textContent('h1'), other('page.h1'));
  assert.equal(await page.textContent('#play'), other('ui.pause'));
  assert.equal(await page.textContent('[data-side="fat"] .stage-title'), other('main.title.fat'));
  assert.equal(await page.getAttribute('#step', 'title'), other('page.stepTitle'));
  assert.equal(await page.textContent('[data-metric="phase"]'), other('main.phase.fat'));
  // And back: the original words again, the run still going.
  await page.selectOption('#lang-select', LANG);
  assert.equal(await page.textContent('h1'), tx('page.h1'));
  assert.equal(await page.getAttribute('html', 'lang'), LANG);
  const k = Number(await page.textContent('[data-metric="step"]'));
  assert.ok(k > before, `k went on (${before} → ${k})`);
  // A link with the other language opens in it.
  const linked = await t.open(`?seed=7&lang=${OTHER}`);
  assert.equal(await linked.getAttribute('html', 'lang'), OTHER);
  assert.equal(await linked.inputValue('#lang-select'), OTHER);
  t.assertClean();
});
