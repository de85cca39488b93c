// Several dogs on the page (issue 25 item 5): `dogs` in the URL and the form, the team's settings, the legend, J per
// dog, the inspector on dog j, and the page's run equal to the CLI's bit for bit (FAT with M = 2, partitioned).
//
//   cd tests/e2e && SHEEPDOG_ROOT=… SHEEPDOG_BIN=… node --test dogs.test.mjs     (after `make wasm`)

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { harness, tx, txRe, sel } from './harness.mjs';

const t = harness('/classroom/sheepdog/');
const { open, metric, waitMetric, setField } = t;

/** The exact "x y" of a vector as the inspector writes it (JavaScript's shortest round-trip form). */
const exact = ([x, y]) => `${x} ${y}`;

test('two dogs, partitioned: the page runs the CLI’s run, J per dog included', async () => {
  const query = '?n=30&rho=0.001&method=fat&seed=3&speed=max&dogs=2&fat_dogs=partitioned';
  const page = await open(query);
  assert.equal(await page.inputValue('#dogs'), '2');
  assert.equal(await page.inputValue('#fat-dogs'), 'partitioned');
  assert.equal(await page.isVisible('#team-box'), true);
  await page.click('#finish');
  await waitMetric(page, 'outcome', 'ne', 'running');
  const cli = t.json([
    'simulate',
    '--model',
    'lab',
    '--method',
    'fat',
    '--n',
    '30',
    '--rho',
    '0.001',
    '--seed',
    '3',
    '--dogs',
    '2',
    '--fat-dogs',
    'partitioned',
    '--json',
  ]);
  assert.equal(cli.dogs, 2);
  assert.equal((await metric(page, 'outcome')).name, cli.success ? 'success' : 'censored');
  assert.equal(Number((await metric(page, 'step')).text), cli.steps, 'k_end = CLI steps');
  assert.equal(Number((await metric(page, 'distance')).value), cli.distance, 'J = Σ_j J_j, bit for bit');
  for (let j = 1; j <= 2; j++) {
    const m = await metric(page, `distance-dog-${j}`);
    assert.equal(Number(m.value), cli.dog_distances[j - 1], `J of dog ${j}, bit for bit`);
    assert.equal(m.text, cli.dog_distances[j - 1].toFixed(1));
  }
  // The legend names each dog, the result line gives J per dog.
  const legend = await page.$$eval('#legend-dogs li', (els) => els.map((e) => [e.dataset.dog, e.textContent.trim()]));
  assert.deepEqual(legend, [
    ['1', tx('main.legendDog', { j: 1 })],
    ['2', tx('main.legendDog', { j: 2 })],
  ]);
  assert.equal(await page.isVisible('#legend-team'), true);
  assert.match(await page.textContent('#verdict'), new RegExp(tx('main.lineDog', { j: 2, d: '' }).trim()));
  // The address keeps the team's settings; a page from it runs the same.
  const q = new URL(page.url()).searchParams;
  assert.deepEqual([q.get('dogs'), q.get('fat_dogs')], ['2', 'partitioned']);
  await page.context().close();
  t.assertClean();
});

test('the proposed method with two dogs: the CLI’s split, routes and run; compare shows two dogs a side', async () => {
  const page = await open('?n=20&rho=0.0012&method=proposed&operator=reverse&iterations=10000&seed=7&dogs=2&speed=max');
  await page.click('#finish');
  await waitMetric(page, 'outcome', 'ne', 'running');
  const cli = t.json([
    'simulate',
    '--model',
    'lab',
    '--method',
    'proposed',
    '--operator',
    'reverse',
    '--n',
    '20',
    '--rho',
    '0.0012',
    '--seed',
    '7',
    '--dogs',
    '2',
    '--json',
  ]);
  assert.equal(Number((await metric(page, 'step')).text), cli.steps, 'k_end = CLI steps');
  assert.equal(Number((await metric(page, 'distance')).value), cli.distance, 'J, bit for bit');
  for (let j = 1; j <= 2; j++)
    assert.equal(Number((await metric(page, `distance-dog-${j}`)).value), cli.dog_distances[j - 1], `J of dog ${j}`);
  const routes = await page.evaluate(() => window.__sheepdog.app.sides[0].sim.summary().routes);
  assert.deepEqual(routes, cli.routes, 'each dog’s route = the CLI’s routes');
  await page.context().close();
  // Compare: FAT and the proposed method, two dogs on each side, each with J per dog.
  const both = await open('?n=20&rho=0.0012&method=proposed&seed=7&dogs=2&compare=1&speed=max');
  for (const side of ['fat', 'proposed']) {
    assert.ok(await both.$(sel('distance-dog-2', side)), `${side}: J of dog 2`);
  }
  await both.context().close();
  t.assertClean();
});

test('one dog: no team settings, no per-dog J, the legend without dogs', async () => {
  const page = await open('?n=20&rho=0.0012&method=fat&seed=7&speed=max');
  assert.equal(await page.inputValue('#dogs'), '1');
  assert.equal(await page.isVisible('#team-box'), false);
  assert.equal(await page.isVisible('#legend-team'), false);
  assert.equal(await page.$(sel('distance-dog-1')), null);
  assert.equal(new URL(page.url()).searchParams.has('dogs'), false, 'one dog is not written');
  // Typing 2 shows the team's settings, and the run then has two dogs.
  await setField(page, 'dogs', 2);
  await page.waitForSelector(sel('distance-dog-2'));
  assert.equal(await page.isVisible('#team-box'), true);
  assert.equal(new URL(page.url()).searchParams.get('dogs'), '2');
  await page.context().close();
  t.assertClean();
});

test('the inspector shows the chosen dog’s terms, as `sheepdog step --terms` for that dog', async () => {
  const page = await open('?n=30&rho=0.001&method=fat&seed=3&dogs=2&inspect=dog2');
  await page.waitForFunction(() => document.getElementById('inspector').dataset.inspect === 'dog2');
  const placed = t.run(['placement', '--model', 'lab', '--n', '30', '--rho', '0.001', '--seed', '3', '--dogs', '2']);
  const step = t.json(['step', '--terms'], placed);
  const dog2 = step.terms.dogs[1];
  assert.equal((await metric(page, 'dog-attraction')).value, exact(dog2.attraction));
  assert.equal((await metric(page, 'dog-repulsion')).value, exact(dog2.repulsion));
  assert.equal((await metric(page, 'dog-push')).value, exact(dog2.push));
  assert.equal((await metric(page, 'target')).value, String(dog2.target + 1));
  assert.equal((await metric(page, 'nearest')).value, String(dog2.nearest + 1));
  assert.equal((await metric(page, 'dog-distance')).value, '0');
  // D on the map goes to the next dog (dog 1 after the last); the address follows.
  await page.focus('canvas');
  await page.keyboard.press('d');
  await page.waitForFunction(() => document.getElementById('inspector').dataset.inspect === 'dog1');
  assert.equal(new URL(page.url()).searchParams.get('inspect'), 'dog1');
  const dog1 = step.terms.dogs[0];
  assert.equal((await metric(page, 'dog-attraction')).value, exact(dog1.attraction));
  await page.keyboard.press('d');
  await page.waitForFunction(() => document.getElementById('inspector').dataset.inspect === 'dog2');
  // A dog that is not there is refused at the box.
  await setField(page, 'inspect-input', 'dog3');
  await page.waitForFunction(() => document.getElementById('inspect-msg').textContent.length > 0);
  assert.match(
    await page.textContent('#inspect-msg'),
    new RegExp(tx('error.out_of_range.inspectDogs', { value: '"dog3"', n: 30, dogs: 2 }).slice(0, 20)),
  );
  await page.context().close();
  t.assertClean();
});

test('bad numbers of dogs and team settings are refused with a message, never replaced silently', async () => {
  // Out of range in the link: the message at the field, then one dog runs.
  let page = await open('?n=20&method=fat&seed=7&dogs=9');
  let text = await page.textContent('#dogs-msg');
  assert.ok(text.includes(tx('error.out_of_range.dogs', { value: '9', maxDogs: 8 })), text);
  assert.ok(text.includes(tx('ui.dogs.used', { v: 1 })), text);
  assert.equal(await page.inputValue('#dogs'), '1');
  await page.context().close();
  // Not a number.
  page = await open('?n=20&method=fat&seed=7&dogs=two');
  text = await page.textContent('#dogs-msg');
  assert.ok(text.includes(tx('ui.dogs.syntax', { max: 8 })), text);
  await page.context().close();
  // A method that runs one dog only.
  page = await open('?n=20&method=strombom&seed=7&dogs=2');
  text = await page.textContent('#dogs-msg');
  assert.ok(text.includes(tx('error.out_of_range.dogsMethod', { value: '2' })), text);
  await page.context().close();
  // The team's settings with one dog, and an unknown rule.
  page = await open('?n=20&method=fat&seed=7&fat_dogs=partitioned');
  assert.match(await page.textContent('#form-msg'), txRe('ui.dogs.teamOnly'));
  assert.match(await page.textContent('#form-msg'), /fat_dogs/);
  await page.context().close();
  page = await open('?n=20&method=fat&seed=7&dogs=2&fat_dogs=split');
  text = await page.textContent('#fat-dogs-msg');
  assert.match(text, /fat_dogs = split/);
  assert.match(text, /shared/);
  assert.equal(await page.inputValue('#fat-dogs'), 'shared');
  // Typed: the refused value stays in the field with its message, the run on screen stays.
  await setField(page, 'dogs', 0);
  await page.waitForFunction(() => document.getElementById('dogs-msg').textContent.length > 0);
  assert.equal(await page.getAttribute('#dogs', 'aria-invalid'), 'true');
  assert.equal(await page.inputValue('#dogs'), '0');
  assert.ok(await page.$(sel('distance-dog-2')), 'the two-dog run stays on screen');
  await page.context().close();
  t.assertClean();
});
