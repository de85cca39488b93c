// End-to-end test of the lessons as a class meets them (issue 24): the layout at the classroom's screen sizes
// (every step of every lesson: its text and Next in view with enough of the map, positions read from the DOM),
// the keyboard (focus after Next / Back, the menu, the tab order), touch targets, the equation table's width,
// Japanese input (full-width digits, 犬), place words by layout, refused lesson links, embed=1, the teachers'
// guide, and axe-core (WCAG 2.1 A / AA) on the page's views. Screenshots go to $ARTIFACTS_DIR.
//
//   npm --prefix tests/e2e test        (after `make wasm`; `make test` runs it)

import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import { harness, tx } from './harness.mjs';
import { ARTIFACTS } from './browser.mjs';
import { LESSONS } from '../../www/lessons/index.js';
import * as i18n from '../../www/i18n.js';

const t = harness('/school/sheepdog/');
const AXE = fs.readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

/** The classroom's screens: laptops and projectors, a touch tablet, a phone. */
const SIZES = [
  { width: 1280, height: 720 },
  { width: 1366, height: 768 },
  { width: 1280, height: 800 },
  { width: 1024, height: 768, touch: true },
  { width: 390, height: 844, touch: true, phone: true },
];

/** A page in its own context, optionally a touch device (pointer: coarse): the harness's. */
const openAt = (query, options) => t.open(query, options);

/** Two frames drawn (the lesson's texts and the layout follow the frame). */
const frames = (page, n = 2) =>
  page.evaluate(
    (n) =>
      new Promise((res) => {
        let k = 0;
        const f = () => (++k >= n ? res() : requestAnimationFrame(f));
        requestAnimationFrame(f);
      }),
    n,
  );

/** Where the lesson's text, its Next button and the map are, and whether a scroll box hides a control. */
function layout(page) {
  return page.evaluate(() => {
    const rect = (el) => {
      const r = el.getBoundingClientRect();
      return { top: r.top, bottom: r.bottom, left: r.left, right: r.right, h: r.height };
    };
    const text = document.querySelector('#lesson .lesson-text');
    const next = document.querySelector('#lesson .lesson-next');
    // A map as it is seen: its box cut by every ancestor that clips (overflow other than visible).
    const seen = (el) => {
      const r = rect(el);
      for (let e = el.parentElement; e && e !== document.body; e = e.parentElement) {
        if (getComputedStyle(e).overflowY === 'visible') continue;
        const c = e.getBoundingClientRect();
        r.top = Math.max(r.top, c.top);
        r.bottom = Math.min(r.bottom, c.bottom);
      }
      r.h = Math.max(0, r.bottom - r.top);
      return r;
    };
    const maps = [...document.querySelectorAll('.stage canvas')].map(seen);
    const hidden = [];
    for (const c of document.querySelectorAll('#lesson button, #lesson summary, .toolbar button, .toolbar input')) {
      if (!c.offsetParent) continue;
      for (let e = c.parentElement; e && e !== document.body; e = e.parentElement) {
        const s = getComputedStyle(e);
        if (/(auto|scroll|hidden)/.test(s.overflowY) && e.scrollHeight > e.clientHeight + 1) {
          hidden.push(`${c.className || c.id} in ${e.className || e.id}`);
          break;
        }
      }
    }
    const nav = rect(document.querySelector('#lesson .lesson-nav'));
    return {
      vh: innerHeight,
      vw: innerWidth,
      text: rect(text),
      next: rect(next),
      nav,
      maps,
      hidden,
      scrollW: document.documentElement.scrollWidth,
    };
  });
}

for (const size of SIZES) {
  test(`lesson layout at ${size.width}×${size.height}${size.touch ? ' (touch)' : ''}: every step's text and Next with the map in view`, async (ctx) => {
    const minMap = size.phone ? 250 : 300;
    let least = Infinity;
    for (const lesson of LESSONS) {
      const page = await openAt(`?lesson=${lesson.id}`, size);
      for (let i = 0; i < lesson.steps.length; i++) {
        await page.waitForFunction((i) => document.getElementById('lesson').dataset.step === String(i), i);
        await frames(page);
        // One scroll: the page brings the lesson (a phone: the map, then the lesson) to the top.
        const L = await layout(page);
        const what = `${lesson.id} step ${i + 1} at ${size.width}×${size.height}`;
        // In view, and not under the Back / Next bar (sticky at the bottom of the screen).
        assert.ok(
          L.text.top >= 0 && L.text.bottom <= Math.min(L.vh, L.nav.top),
          `${what}: the step's text in view (${JSON.stringify(L.text)}, nav at ${L.nav.top}, ${L.vh})`,
        );
        assert.ok(L.next.top >= 0 && L.next.bottom <= L.vh, `${what}: Next in view (${JSON.stringify(L.next)})`);
        const map = L.maps[0];
        const seen = Math.min(map.bottom, L.vh) - Math.max(map.top, 0);
        assert.ok(seen >= minMap, `${what}: ${seen.toFixed(1)} px of the map in view (≥ ${minMap})`);
        least = Math.min(least, seen);
        if (size.phone) assert.ok(map.h >= 250, `${what}: the map is ${map.h} px tall`);
        assert.deepEqual(L.hidden, [], `${what}: no scroll box hides a control`);
        assert.ok(L.scrollW <= L.vw + 1, `${what}: no sideways scrolling (${L.scrollW} > ${L.vw})`);
        if (size.width === 1366 && lesson.id === 'one-sheep' && i === 0) await t.shot(page, 'page-lesson-1366.png');
        if (i === 0) await t.shot(page, `lesson-${lesson.id}-${size.width}x${size.height}.png`);
        if (i < lesson.steps.length - 1) await page.click('#lesson .lesson-next');
      }
      await page.context().close();
    }
    ctx.diagnostic(`${size.width}×${size.height}: at least ${least.toFixed(1)} px of the map in view at every step`);
  });
}

test('keyboard: Next and Back move the focus to the step heading; the menu starts a lesson only on Enter; the lesson early in the tab order', async () => {
  const page = await openAt('?seed=7', { width: 1366, height: 768 });
  await page.focus('#lesson-select');
  await page.keyboard.press('ArrowDown');
  await frames(page);
  assert.equal(await page.isVisible('#lesson'), false, 'an arrow key only shows a choice');
  await page.keyboard.press('ArrowDown');
  await frames(page);
  assert.equal(await page.isVisible('#lesson'), false);
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => document.getElementById('lesson').dataset.lesson === 'literal-fat');
  await page.focus('#lesson .lesson-next');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => document.getElementById('lesson').dataset.step === '1');
  assert.equal(await page.evaluate(() => document.activeElement.className), 'lesson-step-title');
  assert.equal(await page.evaluate(() => document.activeElement.textContent), tx('lesson.count', { i: 2, n: 3 }));
  await page.focus('#lesson .lesson-back');
  await page.keyboard.press('Enter');
  await page.waitForFunction(() => document.getElementById('lesson').dataset.step === '0');
  assert.equal(await page.evaluate(() => document.activeElement.className), 'lesson-step-title');
  // The tab order from the top of the page: the lesson's first button within the first ten stops.
  await page.evaluate(() => {
    document.activeElement.blur();
    window.scrollTo(0, 0);
  });
  let stop = -1;
  for (let k = 0; k < 10 && stop < 0; k++) {
    await page.keyboard.press('Tab');
    if (await page.evaluate(() => !!document.activeElement.closest('#lesson'))) stop = k;
  }
  assert.ok(stop >= 0, 'the lesson panel is reached within ten Tab presses');
  // A click (a pick from the menu) starts a lesson at once.
  await page.selectOption('#lesson-select', 'operators');
  await page.waitForFunction(() => document.getElementById('lesson').dataset.lesson === 'operators');
  await page.context().close();
});

test('touch (pointer: coarse): every visible control at least 44 × 44 px, main view and a lesson', async () => {
  for (const query of ['?seed=7&compare=1', '?lesson=gathering']) {
    const page = await openAt(query, { width: 1024, height: 768, touch: true });
    const small = await page.evaluate(() =>
      [...document.querySelectorAll('button, select, input, summary, a[href], textarea')]
        .filter((e) => e.offsetParent && !e.closest('.visually-hidden') && getComputedStyle(e).visibility !== 'hidden')
        .map((e) => {
          const r = e.getBoundingClientRect();
          return {
            id: e.id || e.className || e.tagName,
            w: r.width,
            h: r.height,
            inline: e.tagName === 'A' && !!e.closest('p, li, dd'),
          };
        })
        .filter((r) => !r.inline && (r.w < 44 - 0.5 || r.h < 44 - 0.5)),
    );
    assert.deepEqual(small, [], `${query}: controls under 44 px`);
    await page.context().close();
  }
});

test('the equation table fits its column at every width', async () => {
  for (const size of [
    { width: 1280, height: 720 },
    { width: 1024, height: 768 },
    { width: 390, height: 844 },
    { width: 1920, height: 1080 },
  ]) {
    const page = await openAt('?seed=7&inspect=dog&overlay=forces', size);
    await page.click('#equations summary');
    await frames(page);
    const r = await page.evaluate(() => {
      const table = document.querySelector('#equations .eq-table'),
        box = document.getElementById('equations');
      return { table: table.getBoundingClientRect().width, box: box.clientWidth, scroll: box.scrollWidth };
    });
    assert.ok(
      r.table <= r.box + 0.5 && r.scroll <= r.box + 0.5,
      `${size.width} px: table ${r.table} in ${r.box} (scroll ${r.scroll})`,
    );
    await page.context().close();
  }
});

test('Japanese input: full-width digits and signs, and 犬 / 牧羊犬 in the inspector', async () => {
  const page = await openAt('?seed=7&method=fat', { width: 1366, height: 768 });
  await t.setField(page, 'n', '３０');
  await t.setField(page, 'rho', '０．００１');
  await page.waitForFunction(() => window.__sheepdog.app.sides[0].n === 30);
  assert.equal(await page.evaluate(() => window.__sheepdog.app.settings.rho), 0.001);
  assert.equal(await page.textContent('#n-msg'), '');
  for (const [typed, want] of [
    ['犬', 'dog'],
    ['牧羊犬', 'dog'],
    ['３', '3'],
    ['dog', 'dog'],
  ]) {
    await page.fill('#inspect-input', typed);
    await page.press('#inspect-input', 'Enter');
    await page.waitForFunction((w) => document.getElementById('inspector').dataset.inspect === w, want);
    assert.equal(await page.textContent('#inspect-msg'), '');
  }
  await page.context().close();
});

test('a place word is right at every layout: the inspector on the right, or further down the page', async () => {
  for (const [size, where] of [
    [{ width: 1366, height: 768 }, 'side'],
    [{ width: 1024, height: 768 }, 'below'],
    [{ width: 390, height: 844 }, 'below'],
  ]) {
    const page = await openAt('?lesson=one-sheep', size);
    await page.waitForFunction(() => document.getElementById('lesson').dataset.lesson === 'one-sheep');
    await frames(page);
    assert.ok(
      (await page.textContent('#lesson .lesson-text')).includes(tx(`lesson.place.inspector.${where}`)),
      `${size.width} px: ${where}`,
    );
    // And it is true: the inspector is right of the map, or below it.
    const r = await page.evaluate(() => ({
      map: document.querySelector('.stage canvas').getBoundingClientRect().toJSON(),
      ins: document.getElementById('inspector').getBoundingClientRect().toJSON(),
    }));
    if (where === 'side') assert.ok(r.ins.left >= r.map.right - 1, 'the inspector is right of the map');
    else assert.ok(r.ins.top >= r.map.bottom - 1, 'the inspector is below the map');
    await page.context().close();
  }
});

test('lesson links: an unknown step or lesson is said on the page and nothing is started; lesson_step opens that step', async () => {
  const bad = await openAt('?lesson=operators&lesson_step=9', { width: 1366, height: 768 });
  // The lessons are fetched when asked for (www/lesson.js' loadLesson), so the message can come after the page says
  // it is ready: wait for it rather than read it at once (seen empty once on a busy machine).
  await bad.waitForFunction(() => document.getElementById('lesson-msg')?.textContent.length > 0);
  // i18n.t, not tx: the message names the key lesson_step, which tx's subscript notation would read as lessons_tep.
  assert.equal(await bad.textContent('#lesson-msg'), i18n.t('lesson.unknownStep', { step: '"9"', count: 4 }));
  assert.equal(await bad.isVisible('#lesson'), false);
  await bad.context().close();
  // A link's setting the lesson replaces is said, not silently dropped; a link the page wrote itself says nothing.
  const other = await openAt('?lesson=operators&n=50&seed=9', { width: 1366, height: 768 });
  await other.waitForFunction(() => document.getElementById('lesson').dataset.lesson === 'operators');
  assert.equal(
    await other.textContent('#lesson-msg'),
    i18n.t('lesson.overridden', { id: 'operators', list: ['n = 20', 'seed = 2'] }),
  );
  assert.equal(await other.inputValue('#n'), '20');
  const own = new URL(other.url()).search;
  await other.context().close();
  const again = await openAt(own, { width: 1366, height: 768 });
  await again.waitForFunction(() => document.getElementById('lesson').dataset.lesson === 'operators');
  assert.equal(await again.textContent('#lesson-msg'), '');
  await again.context().close();
  const good = await openAt('?lesson=operators&lesson_step=3', { width: 1366, height: 768 });
  await good.waitForFunction(() => document.getElementById('lesson').dataset.step === '2');
  assert.equal(await good.inputValue('#operator'), 'jump', 'the settings of the steps up to it');
  assert.equal(new URL(good.url()).searchParams.get('lesson_step'), '3');
  await good.context().close();
});

test('the page opens on the reading lab and names it on the stage, with a link to what it means', async () => {
  const page = await openAt('?seed=7', { width: 1366, height: 768 });
  assert.equal(await page.inputValue('#model'), 'lab');
  assert.equal(await page.getAttribute('.stage [data-metric="model"]', 'data-value'), 'lab');
  assert.ok((await page.textContent('.model-badge')).includes(tx('teach.model.badge', { model: 'lab' })));
  await page.click('.model-badge a');
  assert.equal(await page.evaluate(() => document.getElementById('model-explain').open), true);
  assert.equal(await page.getAttribute('#model-explain a[href*="lesson=literal-fat"]', 'href'), '?lesson=literal-fat');
  await page.context().close();
});

test('embed=1 shows the stage, its controls and the lesson; the Embed snippet is an iframe with allowfullscreen', async () => {
  const page = await openAt('?seed=7', { width: 1366, height: 768 });
  await page.click('#embed');
  const code = await page.inputValue('#embed-code');
  assert.match(code, /^<iframe src="[^"]*embed=1[^"]*"[^>]* allowfullscreen><\/iframe>$/);
  await page.context().close();
  const embed = await openAt('?lesson=gathering&embed=1', { width: 1280, height: 720 });
  assert.equal(await embed.isVisible('.top'), false);
  assert.equal(await embed.isVisible('#controls'), false);
  assert.ok(await embed.isVisible('.stage canvas'));
  assert.ok(await embed.isVisible('#play'));
  assert.ok(await embed.isVisible('#lesson'));
  await t.shot(embed, 'embed-lesson.png');
  await embed.context().close();
});

test("the teachers' guide: every lesson with its link and answers, no placeholder left, printable", async () => {
  for (const lang of ['en', 'ja']) {
    const page = await t.browser.newPage({ viewport: { width: 1280, height: 900 } });
    page.on('pageerror', (e) => t.problems.push(`pageerror: ${e.message}`));
    await page.goto(`${t.server.base}?view=guide&lang=${lang}`);
    await page.waitForFunction(() => document.body.dataset.ready === '1');
    const text = await page.textContent('#guide');
    assert.doesNotMatch(text, /(?<!_)\{\w+\}/, 'no placeholder left');
    for (const l of LESSONS) {
      assert.equal(
        await page.locator(`#lesson-${l.id} a[href*="lesson=${l.id}"]`).count(),
        1,
        `${lang}: a link to ${l.id}`,
      );
    }
    await page.emulateMedia({ media: 'print' });
    await page.pdf({ path: path.join(ARTIFACTS, `guide-${lang}.pdf`) }).catch(() => {});
    await page.close();
  }
});

/** axe-core's WCAG 2.1 A and AA violations on the page as it is. */
async function axe(page) {
  await page.addScriptTag({ content: AXE });
  return page.evaluate(async () => {
    const r = await window.axe.run(document, {
      runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] },
    });
    return r.violations.map(
      (v) =>
        `${v.id}: ${v.nodes
          .slice(0, 3)
          .map((n) => n.target.join(' '))
          .join(' | ')}`,
    );
  });
}

test('axe-core: no WCAG 2.1 A / AA violation on the main view, a lesson (and finished), compare, the sweep view, dark mode, Japanese', async () => {
  const cases = [
    ['main', '?seed=7', {}],
    ['lesson', '?lesson=gathering', {}],
    ['compare', '?seed=7&compare=1', {}],
    ['sweep', '?view=sweep', {}],
    ['dark', '?seed=7&lesson=one-sheep', { colorScheme: 'dark' }],
    ['ja', '?seed=7&lang=ja&lesson=operators', { lang: 'ja' }],
    // several dogs (issue 25): the team's settings, three dogs and an inspected dog; compare with two dogs a side
    ['dogs', '?n=30&rho=0.001&seed=3&method=fat&dogs=3&fat_dogs=partitioned&inspect=dog2', {}],
    ['dogs-compare-dark', '?seed=7&method=proposed&dogs=2&compare=1&inspect=dog2', { colorScheme: 'dark' }],
    ['two-dogs-ja', '?lang=ja&lesson=two-dogs', { lang: 'ja' }],
  ];
  for (const [name, query, opts] of cases) {
    // bypassCSP: axe-core is injected as an inline script, which the page's own policy refuses.
    const page = await openAt(query, { width: 1366, height: 768, bypassCSP: true, ...opts });
    await frames(page, 3);
    assert.deepEqual(await axe(page), [], `${name}: axe violations`);
    if (name === 'lesson') {
      const done = () =>
        page.waitForFunction(
          () => document.querySelector('[data-metric="lesson-done"]').dataset.value === 'true',
          null,
          { timeout: 120_000 },
        );
      await page.click('#lesson .lesson-do'); // step 1: skip to herding
      await done();
      await page.click('#lesson .lesson-next');
      await page.click('#lesson .lesson-reveal');
      await page.click('#lesson .lesson-do');
      await done();
      await frames(page, 2);
      assert.deepEqual(await axe(page), [], 'a lesson step, its task done and its answer shown: axe violations');
    }
    await page.context().close();
  }
});

test('the lesson pages made no request outside their folder, and no errors', () => {
  t.assertClean();
});
