// Lesson: FAT under the literal reading (censored) and under raw-capped (success), on one flock of 30 sheep.
import { ENDED } from './ended.js';

export default {
  id: 'literal-fat',
  title: 'Why the FAT dog struggles, and what another reading of the model changes',
  goal: 'See the plain FAT dog fail under the paper’s equations read literally, find the push that defeats it, and try a reading under which it succeeds.',
  settings: { n: 30, rho: 0.001, seed: '3', model: 'paper', method: 'fat', compare: false, speed: 240 },
  view: { overlay: false, inspect: null },
  steps: [
    {
      text: 'FAT (“farthest agent targeting”): the dog always runs behind the sheep farthest from the goal and pushes it home (eqs. 11–16). The paper reports that FAT brings the flock home almost every time. This run uses the paper’s equations exactly as written (model reading “paper”), with 30 sheep.',
      task: 'Press “Run to end”.',
      do: 'finish',
      until: [{ metric: 'outcome', op: 'in', value: ENDED }],
      question: {
        prompt: 'Will this dog bring all 30 sheep into the green goal disk within the time limit of T = 10 000 steps?',
        choices: ['yes', 'no'],
        correct: 1,
        answer: 'No. After 10 000 steps some sheep are still outside the goal. The page stops the run at the time limit and marks it “censored”: ended by the limit, not by success. The dog walked J ≈ 81 638 units.',
      },
      expect: [{ metric: 'outcome', value: 'censored' }, { metric: 'step', value: '10000' }],
    },
    {
      text: 'The run starts again, now with the force arrows on. Look at the blue alignment arrows of the groups far from the dog.',
      reset: true,
      view: { overlay: true },
      task: 'Press Step until k = 60.',
      do: 'step',
      until: [{ metric: 'step', op: 'gte', value: 60 }],
      question: {
        prompt: 'A group of sheep far from the dog keeps drifting away. Which push keeps it moving?',
        choices: ['flight from the dog', 'alignment', 'cohesion'],
        correct: 1,
        answer: 'Alignment. Read literally, eq. 5 averages directions (arrows of length 1), so a group whose sheep head the same way pushes itself on at 0.5 units a step, however far the dog is and however slowly it moves. Groups drift apart faster than one dog can collect them.',
      },
    },
    {
      text: 'The model reading is now “raw + capped”: alignment averages the neighbours’ real velocities (slow neighbours hardly push), and no sheep moves more than 10 units in one step. These two changes are not in the paper’s equations: they are a guess at what its simulation did, so the page names the reading of every run.',
      set: { model: 'raw-capped' },
      view: { overlay: false },
      task: 'Press “Run to end”.',
      do: 'finish',
      until: [{ metric: 'outcome', op: 'in', value: ENDED }],
      question: {
        prompt: 'Same flock, same dog. Will FAT bring all 30 sheep home now?',
        choices: ['yes', 'no'],
        correct: 0,
        answer: 'Yes: all 30 sheep are in the goal at k = 515, after J ≈ 3 090 units of walking, 26 times less than before.',
      },
      expect: [{ metric: 'outcome', value: 'success' }, { metric: 'step', value: '515' }],
    },
  ],
};
