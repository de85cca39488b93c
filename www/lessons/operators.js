// Lesson: Exchange, Jump and Reverse on one flock: the planned route W, then the dog's walk J.
import { ENDED } from './ended.js';

export default {
  id: 'operators',
  title: 'Reverse, Exchange or Jump: planning the route',
  goal: 'Watch randomized local search improve the route one try at a time, then compare its three moves on one flock: first the route length W, then the dog’s walk J.',
  settings: { n: 20, rho: 0.0012, seed: '2', model: 'raw-capped', method: 'proposed', operator: 'exchange', iterations: 10000, compare: false, speed: 2 },
  view: { overlay: false, inspect: null },
  steps: [
    {
      text: 'Phase 1: before moving, the dog plans the order π in which to visit the sheep: a path from its start S through every sheep to the goal G (dashed). Its length is W (eq. 17). Randomized local search starts from a random order and tries one random change at a time; a change that does not make the path longer is kept. At this slow speed the page draws every try: thick red edges would be removed, green dashed edges added, and the line above the map gives the change in length ΔW and whether the try was kept.',
      task: 'Press Step until 10 tries have been made.',
      do: 'step',
      until: [{ metric: 'iteration', op: 'gte', value: 10 }],
      question: {
        prompt: 'Exchange swaps two sheep in the order. Most of its tries are rejected. Why?',
        choices: ['the route is already short', 'a random swap usually makes a route longer', 'the computer is slow'],
        correct: 1,
        answer: 'A random swap usually makes the route longer (ΔW > 0), so it is rejected and the route stays as it was. Only tries with ΔW ≤ 0 are kept; the “kept” count grows much more slowly than the tries.',
      },
    },
    {
      text: 'Exchange swaps two sheep; Jump moves one sheep to another place in the order; Reverse walks a stretch of the route backwards. Each gets 10 000 tries on the same flock, from the same random start.',
      task: 'Press “Run to end” and note W (phase 1) and J (the dog’s walk in phase 2).',
      do: 'finish',
      until: [{ metric: 'outcome', op: 'in', value: ENDED }],
      question: {
        prompt: 'Which of the three moves will plan the shortest route? Write your prediction down.',
        choices: ['Exchange', 'Jump', 'Reverse'],
        correct: 2,
        answer: 'Exchange first: its route is W = 588.4, and the dog walks J = 998.5. Now the others.',
      },
      expect: [{ metric: 'cost', value: '588.37' }, { metric: 'distance', value: '998.5' }],
    },
    {
      text: 'The same flock, now planned with Jump.',
      set: { operator: 'jump' },
      task: 'Press “Run to end”.',
      do: 'finish',
      until: [{ metric: 'outcome', op: 'in', value: ENDED }],
      question: {
        prompt: 'Will Jump’s route be shorter or longer than Exchange’s (W = 588.4)?',
        choices: ['shorter', 'longer'],
        correct: 0,
        answer: 'Shorter: W = 519.2, and the dog walks J = 742.8.',
      },
      expect: [{ metric: 'cost', value: '519.15' }, { metric: 'distance', value: '742.8' }],
    },
    {
      text: 'And with Reverse.',
      set: { operator: 'reverse' },
      task: 'Press “Run to end”.',
      do: 'finish',
      until: [{ metric: 'outcome', op: 'in', value: ENDED }],
      question: {
        prompt: 'Was your prediction right? Why might Reverse do best?',
        answer: 'Reverse plans the shortest route, W = 445.2 (Jump 519.2, Exchange 588.4), and its dog walks least, J = 582.8. Reversing a stretch removes two edges of the route and adds two, so one try can untangle two crossing edges; a swap changes up to four edges at once and a jump three, so on a good route they almost always make it longer. The paper found the same order on its example.',
      },
      expect: [{ metric: 'cost', value: '445.25' }, { metric: 'distance', value: '582.8' }],
    },
  ],
};
