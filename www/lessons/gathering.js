// Lesson: the proposed guidance step by step: ν, the gathered set I, the capture and gather tests.
import { lessonText } from './text.js';
import { ENDED } from './ended.js';

const T = lessonText('gathering');

export default {
  id: 'gathering',
  title: T('title'),
  goal: T('goal'),
  settings: { n: 10, rho: 0.0012, seed: '2', model: 'raw-capped', method: 'proposed', operator: 'reverse', iterations: 10000, compare: false, speed: 2 },
  view: { overlay: true, inspect: 'dog' },
  steps: [
    {
      text: T('s1.text'),
      task: T('s1.task'),
      do: 'skip',
      until: [{ metric: 'phase', op: 'ne', value: 'design' }],
    },
    {
      text: T('s2.text'),
      task: T('s2.task'),
      do: 'step',
      until: [{ metric: 'gathered', op: 'gte', value: 1 }],
      question: {
        prompt: T('s2.prompt'),
        choices: [T('s2.choices.c1'), T('s2.choices.c2'), T('s2.choices.c3')],
        correct: 1,
        answer: T('s2.answer'),
      },
    },
    {
      text: T('s3.text'),
      task: T('s3.task'),
      do: 'step',
      until: [{ metric: 'gathered', op: 'gte', value: 3 }],
      question: {
        prompt: T('s3.prompt'),
        choices: [T('s3.choices.c1'), T('s3.choices.c2'), T('s3.choices.c3')],
        correct: 1,
        answer: T('s3.answer'),
      },
    },
    {
      text: T('s4.text'),
      task: T('s4.task'),
      do: 'finish',
      until: [{ metric: 'outcome', op: 'in', value: ENDED }],
      question: {
        prompt: T('s4.prompt'),
        choices: [T('s4.choices.c1'), T('s4.choices.c2'), T('s4.choices.c3')],
        correct: 1,
        answer: T('s4.answer'),
      },
      expect: [{ metric: 'outcome', value: 'success' }, { metric: 'step', value: '98' }, { metric: 'distance', value: '402.3' }],
    },
  ],
};
