// The lessons' words live in the catalogue (www/i18n/<lang>.js, under `lessons.<id>`): a lesson names them by
// key, `T('s2.prompt')` for `lessons.<id>.s2.prompt` (steps are s1, s2, … in order; choices c1, c2, …).

import { msg } from '../i18n.js';

/** The message maker of lesson `id`: key → Message. */
export function lessonText(id) {
  return (key) => msg(`lessons.${id}.${key}`);
}
