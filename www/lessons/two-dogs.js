// Lesson: two dogs (issue 25, an extension beyond the paper): one FAT dog, then two dogs chasing the same sheep,
// then two dogs that share the flock out.
import { lessonText } from './text.js';
import { ENDED } from './ended.js';

const T = lessonText('two-dogs');
const done = [{ metric: 'outcome', op: 'in', value: ENDED }];

export default {
  id: 'two-dogs',
  title: T('title'),
  goal: T('goal'),
  notice: T('notice'),
  minutes: 12,
  settings: {
    n: 30,
    rho: 0.001,
    seed: '3',
    model: 'lab',
    method: 'fat',
    compare: false,
    dogs: 1,
    fatDogs: 'shared',
    flightCombine: 'sum',
    speed: 120,
  },
  view: { overlay: false, inspect: null },
  steps: [
    {
      text: T('s1.text'),
      fill: { k: { metric: 'step' }, J: { metric: 'distance' } },
      task: T('s1.task'),
      do: 'finish',
      until: done,
      question: { prompt: T('s1.prompt'), answer: T('s1.answer') },
      expect: [
        { metric: 'outcome', value: 'success' },
        { metric: 'step', value: '1348' },
        { metric: 'distance', value: '8124.4' },
      ],
    },
    {
      text: T('s2.text'),
      details: T('s2.details'),
      fill: {
        k: { metric: 'step' },
        J: { metric: 'distance' },
        J1: { metric: 'distance-dog-1' },
        J2: { metric: 'distance-dog-2' },
        k1: { metric: 'step', step: 0 },
        Jone: { metric: 'distance', step: 0 },
      },
      set: { dogs: 2, fatDogs: 'shared' },
      task: T('s2.task'),
      do: 'finish',
      until: done,
      question: {
        prompt: T('s2.prompt'),
        choices: [T('s2.choices.c1'), T('s2.choices.c2'), T('s2.choices.c3')],
        correct: 1,
        answer: T('s2.answer'),
      },
      expect: [
        { metric: 'outcome', value: 'success' },
        { metric: 'step', value: '1381' },
        { metric: 'distance', value: '18041.2' },
        { metric: 'distance-dog-1', value: '9001.5' },
        { metric: 'distance-dog-2', value: '9039.7' },
      ],
    },
    {
      text: T('s3.text'),
      details: T('s3.details'),
      fill: {
        k: { metric: 'step' },
        J: { metric: 'distance' },
        J1: { metric: 'distance-dog-1' },
        J2: { metric: 'distance-dog-2' },
        k1: { metric: 'step', step: 0 },
        k2: { metric: 'step', step: 1 },
        Jone: { metric: 'distance', step: 0 },
      },
      set: { fatDogs: 'partitioned' },
      task: T('s3.task'),
      do: 'finish',
      until: done,
      question: {
        prompt: T('s3.prompt'),
        choices: [T('s3.choices.c1'), T('s3.choices.c2'), T('s3.choices.c3')],
        correct: 0,
        answer: T('s3.answer'),
      },
      expect: [
        { metric: 'outcome', value: 'success' },
        { metric: 'step', value: '503' },
        { metric: 'distance', value: '6271.6' },
        { metric: 'distance-dog-1', value: '3300.9' },
        { metric: 'distance-dog-2', value: '2970.7' },
      ],
    },
    {
      text: T('s4.text'),
      details: T('s4.details'),
    },
  ],
};
