// Lesson: the proposed guidance step by step: ν, the gathered set I, the capture and gather tests.
import { ENDED } from './ended.js';

export default {
  id: 'gathering',
  title: 'Gathering step by step: ν, the group I and the join tests',
  goal: 'Follow the proposed dog through its route: catch the first sheep, gather the group at each next sheep, then drive everyone home (section 3.2).',
  settings: { n: 10, rho: 0.0012, seed: '2', model: 'raw-capped', method: 'proposed', operator: 'reverse', iterations: 10000, compare: false, speed: 2 },
  view: { overlay: true, inspect: 'dog' },
  steps: [
    {
      text: 'This dog follows a planned route through the 10 sheep. Phase 1, the planning, could take a while at this speed.',
      task: 'Press “Skip to herding”: the search runs all its tries at once and herding starts.',
      do: 'skip',
      until: [{ metric: 'phase', op: 'ne', value: 'design' }],
    },
    {
      text: 'ν = 1, the approach: the dog runs to π₁, the first sheep of the route (purple ring; the dashed purple circle has radius r_d = 30). The inspector (the dog is selected) shows the capture test, eq. 19: the distance from the dog to π₁ against r_d.',
      task: 'Press Step until the gathered group I has 1 sheep (|I| = 1 above the map).',
      do: 'step',
      until: [{ metric: 'gathered', op: 'gte', value: 1 }],
      question: {
        prompt: 'What happens when the dog is within 30 units of π₁?',
        choices: ['the dog stops', 'π₁ joins the gathered group I and the next sheep of the route becomes the meeting point', 'the run ends'],
        correct: 1,
        answer: 'π₁ joins the gathered group I (eq. 20; it turns yellow), and ν becomes 2: the next sheep of the route, π₂, is the provisional destination, where the group is to be brought.',
      },
    },
    {
      text: 'Gathering: the dog drives the group I towards π_ν (its push now points away from π_ν, eq. 26). The gather test, eq. 21: when every sheep of I is within g_r = 20 of π_ν, π_ν joins I and ν moves on. The inspector shows the distance of the farthest sheep of I.',
      task: 'Press Step until |I| = 3.',
      do: 'step',
      until: [{ metric: 'gathered', op: 'gte', value: 3 }],
      question: {
        prompt: 'While gathering, which sheep does the dog run behind (its target)?',
        choices: ['the sheep farthest from the goal', 'the sheep of I farthest from π_ν', 'the sheep nearest to the dog'],
        correct: 1,
        answer: 'The sheep of I farthest from π_ν: t̃[k] (eq. 24), the inspector’s “target”. So the group is pushed together towards the next sheep of the route, not yet towards the goal.',
      },
    },
    {
      text: 'The rest of the route works the same way, one sheep after the other.',
      task: 'Press “Run to end”.',
      do: 'finish',
      until: [{ metric: 'outcome', op: 'in', value: ENDED }],
      question: {
        prompt: 'When all 10 sheep have joined I, what does the dog do?',
        choices: ['it stops', 'it drives the whole flock to the goal, like the FAT dog', 'it plans a new route'],
        correct: 1,
        answer: 'It drives the whole flock to the goal with plain FAT (phase “drive”, eqs. 14–16). Here every sheep is home at k = 98, after J = 402.3 units.',
      },
      expect: [{ metric: 'outcome', value: 'success' }, { metric: 'step', value: '98' }, { metric: 'distance', value: '402.3' }],
    },
  ],
};
