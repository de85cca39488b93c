// Lesson: flock size and density, FAT against the proposed method side by side.
import { lessonText } from './text.js';
import { ENDED } from './ended.js';

const T = lessonText('flock-size');

export default {
  id: 'flock-size',
  title: T('title'),
  goal: T('goal'),
  settings: { n: 10, rho: 0.0014, seed: '4', model: 'raw-capped', method: 'proposed', operator: 'reverse', iterations: 10000, compare: true, speed: 240 },
  view: { overlay: false, inspect: null },
  steps: [
    {
      text: T('s1.text'),
      task: T('s1.task'),
      do: 'finish',
      until: [{ metric: 'outcome', op: 'in', value: ENDED, side: 'fat' }, { metric: 'outcome', op: 'in', value: ENDED, side: 'proposed' }],
      question: {
        prompt: T('s1.prompt'),
        choices: [T('s1.choices.c1'), T('s1.choices.c2'), T('s1.choices.c3')],
        correct: 1,
        answer: T('s1.answer'),
      },
      expect: [{ metric: 'distance', side: 'fat', value: '647.3' }, { metric: 'distance', side: 'proposed', value: '334.9' }],
    },
    {
      text: T('s2.text'),
      set: { n: 50, rho: 0.0006 },
      task: T('s2.task'),
      do: 'finish',
      until: [{ metric: 'outcome', op: 'in', value: ENDED, side: 'fat' }, { metric: 'outcome', op: 'in', value: ENDED, side: 'proposed' }],
      question: {
        prompt: T('s2.prompt'),
        answer: T('s2.answer'),
      },
      expect: [{ metric: 'distance', side: 'fat', value: '15758.8' }, { metric: 'distance', side: 'proposed', value: '3446.5' }],
    },
  ],
};
