// Screenshots of the page with several dogs (issue 25), for a look: 1366×768 light and 390 px dark, in English and
// Japanese, FAT with two dogs (partitioned) after some steps, dog 2 inspected.
//
//   node tests/e2e/bench/shots-dogs.mjs [OUT_DIR]      (default target/e2e/dogs/)

import fs from 'node:fs';
import path from 'node:path';
import { serve } from '../server.mjs';
import { launch, ROOT } from '../browser.mjs';

const OUT = process.argv[2] || path.join(ROOT, 'target/e2e/dogs');
const QUERY = '?n=30&rho=0.001&method=fat&seed=3&model=lab&speed=60&dogs=3&fat_dogs=partitioned&inspect=dog2';
fs.mkdirSync(OUT, { recursive: true });
const server = await serve(ROOT, '/');
const browser = await launch();
try {
  for (const lang of ['en', 'ja']) {
    for (const [width, height, scheme, suffix] of [
      [1366, 768, 'light', '1366'],
      [1366, 768, 'dark', '1366-dark'],
      [390, 1400, 'dark', '390-dark'],
      [390, 1400, 'light', '390'],
    ]) {
      const context = await browser.newContext({
        viewport: { width, height },
        deviceScaleFactor: 1,
        colorScheme: scheme,
      });
      const page = await context.newPage();
      page.on('console', (m) => m.type() === 'error' && console.error(m.text()));
      page.on('pageerror', (e) => console.error(e.message));
      await page.goto(`${server.base}${process.env.QUERY || QUERY}&lang=${lang}`);
      await page.waitForFunction(() => document.body.dataset.ready === '1');
      for (let i = 0; i < 120; i++) await page.click('#step');
      if (process.env.FINISH) {
        await page.click('#finish');
        await page.waitForFunction(() => document.body.dataset.state === 'done', null, { timeout: 120_000 });
      }
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      const file = path.join(OUT, `dogs-${lang}-${suffix}.png`);
      await page.screenshot({ path: file });
      console.log(`wrote ${file}`);
      // The parts with several dogs, one by one (a phone's page is long).
      for (const [name, selector] of [
        ['stage', '#stages'],
        ['dogs-form', 'fieldset:nth-of-type(2)'],
        ['legend', '.legend:not(.force-legend)'],
        ['inspector', '#inspector'],
        ['verdict', '#verdict'],
      ]) {
        const el = await page.$(selector);
        if (el && (await el.isVisible())) await el.screenshot({ path: file.replace('.png', `-${name}.png`) });
      }
      await context.close();
    }
  }
} finally {
  await browser.close();
  await server.close();
}
