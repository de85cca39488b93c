// The teachers' guide (?view=guide of the page, built here into index.html's #guide): for each lesson its goal, its length, the link that opens it, what the
// class should notice, and every step with its question and answer; then the URL keys a teacher can set, how to
// use the page offline and how to embed it. Everything is built from the lessons (www/lessons/) and the
// catalogues (www/i18n/<lang>.js), so the guide says what the page says: a placeholder of a lesson's text is
// filled with the value the step's `expect` checks (the page test compares it with the screen), or marked as
// read on screen. Printable: style.css' print rules. A view of the page rather than a page of its own, so that it
// works wherever the page does: on a server, in dist/site/ and inside the single file dist/sheepdog.html.

import { LESSON_IDS, loadLesson } from './lessons/index.js';
import { t, tHtml, onLang, currentLang, Message, formatNumber } from './i18n.js';
import { h, rich } from './text.js';

const KEYS = {
  n: 'n=50',
  rho: 'rho=0.0006',
  seed: 'seed=7',
  model: 'model=lab',
  method: 'method=fat',
  operator: 'operator=reverse',
  iterations: 'iterations=10000',
  compare: 'compare=1',
  against: 'against=proposed',
  dogs: 'dogs=2',
  fat_dogs: 'fat_dogs=partitioned',
  flight_combine: 'flight_combine=mean',
  speed: 'speed=60',
  play: 'play=1',
  overlay: 'overlay=forces',
  inspect: 'inspect=dog',
  lesson: 'lesson=operators',
  lesson_step: 'lesson_step=2',
  lang: 'lang=ja',
  embed: 'embed=1',
  view: 'view=sweep',
};

/** The value a placeholder of step `i` of `lesson` stands for, as the guide can know it. */
function value(lesson, i, spec) {
  if (spec.place) return t(`lesson.place.${spec.place}.side`);
  const step = lesson.steps[spec.step ?? i];
  const e = (step.expect || []).find((x) => x.metric === spec.metric && (x.side || '') === (spec.side || ''));
  if (!e) return t('guide.onScreen');
  if (spec.metric === 'outcome') return t(`main.outcome.${e.value}`);
  return /^-?\d+(\.\d+)?$/.test(e.value)
    ? formatNumber(Number(e.value), { useGrouping: false, minimumFractionDigits: (e.value.split('.')[1] || '').length })
    : e.value;
}

/** Message `m` of step `i` with its placeholders filled for the guide. */
function text(lesson, i, m) {
  if (!(m instanceof Message)) return String(m);
  const params = { ...m.params };
  for (const [name, spec] of Object.entries(lesson.steps[i].fill || {})) params[name] = value(lesson, i, spec);
  return t(m.key, params);
}

function lessonSection(lesson) {
  const lang = currentLang();
  const href = `?lesson=${lesson.id}&lang=${lang}`;
  const link = new URL(href, location.href).href;
  const facts = h(
    'dl',
    { class: 'guide-facts' },
    h('dt', { text: t('guide.goal') }),
    h('dd', {}, rich(text(lesson, 0, lesson.goal))),
    h('dt', { text: t('guide.length') }),
    h('dd', { text: t('guide.lengthValue', { steps: lesson.steps.length, minutes: lesson.minutes }) }),
    h('dt', { text: t('guide.link') }),
    h('dd', {}, h('a', { href, text: link })),
    h('dt', { text: t('guide.notice') }),
    h('dd', { text: String(lesson.notice) }),
  );
  const steps = h('ol', { class: 'guide-steps' });
  lesson.steps.forEach((step, i) => {
    const li = h(
      'li',
      {},
      h('h4', { text: t('guide.stepHead', { i: i + 1 }) }),
      h('p', {}, rich(text(lesson, i, step.text))),
    );
    if (step.task) li.append(h('p', {}, h('strong', { text: t('guide.task') }), ' ', rich(text(lesson, i, step.task))));
    const q = step.question;
    if (q) {
      li.append(h('p', {}, h('strong', { text: t('guide.question') }), ' ', rich(text(lesson, i, q.prompt))));
      if (q.choices) {
        const ul = h('ul', { class: 'guide-choices' }, ...q.choices.map((c) => h('li', {}, rich(text(lesson, i, c)))));
        li.append(ul);
        if (q.correct !== undefined)
          li.append(
            h('p', {
              class: 'guide-correct',
              text: t('guide.correct', { choice: text(lesson, i, q.choices[q.correct]) }),
            }),
          );
      }
      li.append(
        h(
          'p',
          { class: 'guide-answer' },
          h('strong', { text: t('guide.answer') }),
          ' ',
          rich(text(lesson, i, q.answer)),
        ),
      );
    }
    if (step.details)
      li.append(
        h(
          'p',
          { class: 'guide-details' },
          h('em', { text: t('lesson.details') }),
          ': ',
          rich(text(lesson, i, step.details)),
        ),
      );
    steps.append(li);
  });
  return h(
    'section',
    { class: 'guide-lesson', id: `lesson-${lesson.id}` },
    h('h3', { text: String(lesson.title) }),
    facts,
    steps,
  );
}

function keysTable() {
  const body = h(
    'tbody',
    {},
    ...Object.entries(KEYS).map(([k, ex]) =>
      h(
        'tr',
        {},
        h('th', { scope: 'row' }, h('code', { text: k })),
        h('td', { text: t(`guide.keys.${k}`) }),
        h('td', {}, h('code', { text: `?${ex}` })),
      ),
    ),
  );
  return h(
    'table',
    { class: 'guide-keys' },
    h(
      'thead',
      {},
      h(
        'tr',
        {},
        h('th', { scope: 'col', text: t('guide.keyCol') }),
        h('th', { scope: 'col', text: t('guide.meaningCol') }),
        h('th', { scope: 'col', text: t('guide.exampleCol') }),
      ),
    ),
    body,
  );
}

function html(key) {
  const p = document.createElement('p');
  p.innerHTML = tHtml(key); // the catalogue's own markup (<code>, <strong>; the catalogue is trusted code)
  return p;
}

function build(root, lessons) {
  const lang = currentLang();
  const print = h('button', { type: 'button', class: 'guide-print', text: t('guide.print') });
  print.addEventListener('click', () => window.print());
  const embedUrl = new URL(`?lesson=one-sheep&embed=1&lang=${lang}`, location.href).href;
  const snippet = `<iframe src="${embedUrl}" title="${t('page.embedFrame')}" width="100%" height="720" style="border:0" allowfullscreen></iframe>`;
  const nav = h('nav', { class: 'guide-nav' }, h('a', { href: `?lang=${lang}`, text: t('guide.back') }), ' · ', print);
  root.replaceChildren(
    nav,
    h('h1', { text: t('guide.title') }),
    h('p', { text: t('guide.intro') }),
    h('h2', { text: t('guide.lessonsHead') }),
    ...lessons.map(lessonSection),
    h('h2', { text: t('guide.keysHead') }),
    h('p', { text: t('guide.keysIntro') }),
    keysTable(),
    h('h2', { text: t('guide.offlineHead') }),
    html('guide.offline.p1'),
    html('guide.offline.p2'),
    html('guide.offline.p3'),
    h('h2', { text: t('guide.embedHead') }),
    h('p', { text: t('guide.embedText') }),
    h('pre', { class: 'guide-code' }, h('code', { text: snippet })),
  );
}

/**
 * Builds the guide into `root` (index.html's #guide) and again whenever the page's language changes (the header's
 * language menu). Every lesson's file is loaded first (the page loads them one by one on demand otherwise).
 */
export async function showGuide(root) {
  const lessons = await Promise.all(LESSON_IDS.map(loadLesson));
  build(root, lessons);
  onLang(() => build(root, lessons));
}
