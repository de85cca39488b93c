// Lesson: flock size and density, FAT against the proposed method side by side.
import { ENDED } from './ended.js';

export default {
  id: 'flock-size',
  title: 'Flock size and density: when does planning pay?',
  goal: 'Compare the FAT dog and the route-planning dog on a small, close flock and on a large, spread-out one.',
  settings: { n: 10, rho: 0.0014, seed: '4', model: 'raw-capped', method: 'proposed', operator: 'reverse', iterations: 10000, compare: true, speed: 240 },
  view: { overlay: false, inspect: null },
  steps: [
    {
      text: 'Side by side, the same flock of 10 sheep, packed closely (density ρ = 0.0014: scattered in a disk of radius 47.7 before settling): FAT on the left, the route-planning dog on the right.',
      task: 'Press “Run to end”.',
      do: 'finish',
      until: [{ metric: 'outcome', op: 'in', value: ENDED, side: 'fat' }, { metric: 'outcome', op: 'in', value: ENDED, side: 'proposed' }],
      question: {
        prompt: 'Which dog walks less?',
        choices: ['FAT', 'the route-planning dog', 'about the same'],
        correct: 1,
        answer: 'The route-planning dog: J = 334.9, against FAT’s J = 647.3.',
      },
      expect: [{ metric: 'distance', side: 'fat', value: '647.3' }, { metric: 'distance', side: 'proposed', value: '334.9' }],
    },
    {
      text: 'Now 50 sheep, spread thinly (ρ = 0.0006: a disk of radius 162.9).',
      set: { n: 50, rho: 0.0006 },
      task: 'Press “Run to end”.',
      do: 'finish',
      until: [{ metric: 'outcome', op: 'in', value: ENDED, side: 'fat' }, { metric: 'outcome', op: 'in', value: ENDED, side: 'proposed' }],
      question: {
        prompt: 'Predict: about how many times farther will each dog walk than with the 10 close sheep?',
        answer: 'FAT walks J = 15 758.8, 24 times as far as before; the route-planning dog J = 3 446.5, 10 times as far. The bigger and sparser the flock, the more the plan pays off: here FAT walks 4.6 times as far as the planning dog.',
      },
      expect: [{ metric: 'distance', side: 'fat', value: '15758.8' }, { metric: 'distance', side: 'proposed', value: '3446.5' }],
    },
  ],
};
