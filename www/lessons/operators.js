// Lesson: Exchange, Jump and Reverse on one flock: the planned route W, then the dog's walk J.
import { lessonText } from './text.js';
import { ENDED } from './ended.js';

const T = lessonText('operators');

export default {
  id: 'operators',
  title: T('title'),
  goal: T('goal'),
  settings: { n: 20, rho: 0.0012, seed: '2', model: 'raw-capped', method: 'proposed', operator: 'exchange', iterations: 10000, compare: false, speed: 2 },
  view: { overlay: false, inspect: null },
  steps: [
    {
      text: T('s1.text'),
      task: T('s1.task'),
      do: 'step',
      until: [{ metric: 'iteration', op: 'gte', value: 10 }],
      question: {
        prompt: T('s1.prompt'),
        choices: [T('s1.choices.c1'), T('s1.choices.c2'), T('s1.choices.c3')],
        correct: 1,
        answer: T('s1.answer'),
      },
    },
    {
      text: T('s2.text'),
      task: T('s2.task'),
      do: 'finish',
      until: [{ metric: 'outcome', op: 'in', value: ENDED }],
      question: {
        prompt: T('s2.prompt'),
        choices: [T('s2.choices.c1'), T('s2.choices.c2'), T('s2.choices.c3')],
        correct: 2,
        answer: T('s2.answer'),
      },
      expect: [{ metric: 'cost', value: '588.37' }, { metric: 'distance', value: '998.5' }],
    },
    {
      text: T('s3.text'),
      set: { operator: 'jump' },
      task: T('s3.task'),
      do: 'finish',
      until: [{ metric: 'outcome', op: 'in', value: ENDED }],
      question: {
        prompt: T('s3.prompt'),
        choices: [T('s3.choices.c1'), T('s3.choices.c2')],
        correct: 0,
        answer: T('s3.answer'),
      },
      expect: [{ metric: 'cost', value: '519.15' }, { metric: 'distance', value: '742.8' }],
    },
    {
      text: T('s4.text'),
      set: { operator: 'reverse' },
      task: T('s4.task'),
      do: 'finish',
      until: [{ metric: 'outcome', op: 'in', value: ENDED }],
      question: {
        prompt: T('s4.prompt'),
        answer: T('s4.answer'),
      },
      expect: [{ metric: 'cost', value: '445.25' }, { metric: 'distance', value: '582.8' }],
    },
  ],
};
