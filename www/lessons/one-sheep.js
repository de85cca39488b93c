// Lesson: the four terms of one sheep (eqs. 1–7), on the paper's example flock under the literal reading.
export default {
  id: 'one-sheep',
  title: 'How one sheep moves: the four pushes',
  goal: 'See what moves a sheep: separation, alignment, cohesion and flight from the dog (eqs. 3–7).',
  settings: { n: 20, rho: 0.0012, seed: '7', model: 'paper', method: 'fat', compare: false, speed: 5 },
  view: { overlay: true, inspect: '2' },
  steps: [
    {
      text: 'Every sheep moves by adding up four pushes (eq. 3). Separation keeps it from bumping into close neighbours, alignment turns it the way its neighbours were heading, cohesion pulls it towards them, and flight drives it away from the dog. The coloured arrows on the map show the four pushes of every sheep (colours in the legend), and the thick dark arrow is their sum: the step the sheep takes next. The inspector on the right gives the numbers for sheep 2, ringed on the map with its neighbourhood.',
      question: {
        prompt: 'Sheep 2 sits in a settled group: it has 6 neighbours. Two of its four arrows are almost the same length but point in opposite directions. Which two?',
        choices: ['separation and cohesion', 'alignment and flight', 'cohesion and flight'],
        correct: 0,
        answer: 'Separation and cohesion: about 1.6 each (see the inspector’s “weighted” column). Before the dog starts, the flock settles for 50 steps; the sheep spread out until pushing apart (100 / distance², eq. 4) and pulling together (eq. 6) balance, with neighbours about 7 units apart.',
      },
      expect: [{ metric: 'neighbours', value: '6' }],
    },
    {
      text: 'Now look at the blue alignment arrows.',
      question: {
        prompt: 'Almost every sheep’s alignment push has the same size, 0.5 (inspector, “weighted”). Why?',
        choices: ['the sheep all move at the same speed', 'eq. 5 averages directions only, whatever the speed', 'it is a coincidence'],
        correct: 1,
        answer: 'Eq. 5 averages the neighbours’ headings as arrows of length 1 (unit vectors): when they agree, the average has length 1, times the gain K_{s2} = 0.5. However slowly a group drifts, alignment pushes it on at 0.5 units a step. That is the paper’s equation read literally; the lesson “Why the FAT dog struggles” shows what it does to the herding.',
      },
    },
    {
      text: 'Sheep 1 is now inspected (ringed). The dashed circle is its neighbourhood: radius r_s = 20 (eq. 1).',
      view: { inspect: '1' },
      question: {
        prompt: 'Sheep 1 has no other sheep inside its circle. Which of the four pushes does it feel?',
        choices: ['all four', 'only flight from the dog', 'none'],
        correct: 1,
        answer: 'Only flight. With no neighbour, separation, alignment and cohesion are averages over nobody, which the model takes as zero; so its sum arrow is its flight arrow.',
      },
      expect: [{ metric: 'neighbours', value: '0' }],
    },
    {
      text: 'The dog starts at S, above the flock. Watch the pink flight arrows of the sheep closest to it as it comes nearer.',
      task: 'Press Step until k = 40 (or Play, then Pause).',
      do: 'step',
      until: [{ metric: 'step', op: 'gte', value: 40 }],
      question: {
        prompt: 'When the dog is half as far from a sheep, how much stronger is the flight push?',
        choices: ['twice as strong', 'four times as strong', 'the same'],
        correct: 1,
        answer: 'Four times: eq. 7 divides by the distance squared. With the gain K_{s4} = 500, a dog 10 units away pushes a sheep 5 units a step; at 5 units away, 20.',
      },
    },
  ],
};
