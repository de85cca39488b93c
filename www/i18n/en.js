// The page's English messages. Keys: the nested paths (`main.success`); see www/i18n.js for the message
// format ({name} placeholders, {name, big} grouped numbers, {name, or} lists, plural objects on `count`).
// Every key here must exist in every other catalogue with the same placeholders (tests/i18n/check.mjs).

// The start-up messages (loading state, failure message) live in ./boot.js, which the page shows before any
// catalogue has loaded; the catalogue takes them from there (www/i18n.js has loaded it before any catalogue).

export default {
  lang: 'en',
  /** The language's own name, for the language menu. */
  name: 'English',
  /** The language menu's label, in this language (the menu shows every catalogue's, side by side). */
  languageLabel: 'Language',
  /** Between the thousands of a big number (12 345): a thin space, as in SI style. */
  groupSeparator: '\u2009',
  /** How a list of values is joined ("1, 2, 3"): Intl.ListFormat options. */
  list: { type: 'unit', style: 'short' },
  /** Between two sentences of one message. */
  sentenceSeparator: ' ',
  messages: {
    // load: the loading state and the start-up failure message (www/boot.js, www/main.js).
    boot: globalThis.SHEEPDOG_BOOT_TEXT.en.boot,
    page: {
      title: 'Sheepdog route design — TSP + herding demo',
      description:
        'Route design in a sheepdog system: watch a TSP route converge and a dog herd the flock (Rust + WebAssembly).',
      share: 'Copy link',
      shareTitle: 'The page’s address holds every setting and the seed: copy it to share or reproduce the run',
      shareUrl: 'Link to this run',
      // several dogs (issue 25): the legend's line
      legendTeam:
        'several dogs: each dog, its trail and (proposed method) its planned route in its own colour, its number beside it',
      lessons: 'Lessons',
      // Embedding and the teachers' guide (lessons helper, issue 24).
      embed: 'Embed',
      embedTitle:
        'An <iframe> of this run (only the map, its controls and the lesson) for a school’s learning platform',
      embedCode: 'Paste this into your learning platform:',
      embedFrame: 'Sheepdog route design',
      embedBad: 'invalid embed = {v}: must be 1 or 0',
      guide: 'Teachers’ guide',
      views: 'Views',
      viewRun: 'One run',
      viewSweep: 'The sweep (section 4)',
      h1: 'Route design in a sheepdog system',
      settings: 'Simulation settings',
      flock: 'Flock',
      eq27: '(eq. 27)',
      seed: 'Seed',
      newSeed: 'New seed',
      newSeedTitle: 'Draw a fresh random seed',
      model: 'Model reading',
      dog: 'Dog',
      method: 'Method',
      compare: 'Compare FAT and proposed side by side',
      operator: 'Route solver',
      playback: 'Playback',
      playTitle: 'Play / pause (Space)',
      step: 'Step',
      stepTitle: 'One step: one RLS iteration in phase 1, one time step in phase 2 (→)',
      reset: 'Reset',
      resetTitle: 'Back to k = 0 with the same settings (R)',
      finish: 'Run to end',
      finishTitle: 'Run both phases to the end as fast as possible (E)',
      speed: 'Speed',
      view: 'View',
      zoomOut: 'Zoom out',
      zoomOutTitle: 'Zoom out (−)',
      zoomIn: 'Zoom in',
      zoomInTitle: 'Zoom in (+)',
      fit: 'Fit flock',
      fitTitle: 'Show the whole flock, the goal and the trail, and keep them in view (0)',
      follow: 'Follow flock',
      followTitle: 'Keep the bulk of the flock and the dog in view, leaving out sheep thrown far away (F)',
      progress: 'Run to end: progress',
      stages: 'Simulation view',
      canvasHint:
        'Click or tap a sheep or the dog to inspect it. With the map focused: up and down arrows choose the next or previous sheep, D the dog, Escape closes the inspector.',
      side: 'Plots and explanation',
      forceLegend: 'Force arrows',
      plotWLabel: 'Plot of the route cost W against the iteration',
      plotJLabel: 'Plot of the dog’s travelled distance J against the step k',
      legend: 'Legend',
      equations: 'Equations of this run',
      explain: 'What am I looking at?',
      // Model readings and the stage's badge (lessons helper, issue 24).
      modelExplain: 'Model readings: what “lab” and “paper” mean',
      metric: { phase: 'phase', accepted: 'accepted', inGoal: 'in goal', outcome: 'outcome', replans: 're-plans' },
    },
    // Texts with inline markup (<var>, <sub>, <kbd>…), written into their element as HTML.
    html: {
      subtitle:
        'Phase&nbsp;1 plans the order in which the dog visits the sheep (a travelling-salesman path, improved by randomized local search); phase&nbsp;2 herds the flock along it. Compare with the plain <abbr title="Farthest Agent Targeting">FAT</abbr> dog.',
      n: 'Number of sheep <var>N</var>',
      rho: 'Initial density <var>ρ</var>',
      seedHelp: 'Same seed, same flock, same run — as <code>sheepdog simulate --seed</code>',
      modelHelp:
        'how a few details of the sheep’s equations are read (the CLI’s <code>--model</code>). The page opens on “lab”; read literally (“paper”, the CLI’s default), the FAT dog rarely finishes',
      // Model readings and the stage's badge (lessons helper, issue 24).
      modelExplain: {
        p1: 'The paper writes its sheep model as equations, but a few details can be read in more than one way. Read exactly as written (the reading <strong>paper</strong>), groups of sheep keep drifting on their own and the simple FAT dog almost never brings them home: the opposite of the paper’s results.',
        p2: 'So this page opens on the reading <strong>lab</strong>: two small conventions of a public program of the same model (a distance never counts as less than 3, and alignment pushes the other way). With them the dogs bring the flock home about as often as the paper reports. Whether that program is the authors’ own is not known.',
        p3: 'The command line <code>sheepdog</code> keeps the literal reading as its default (<code>--model paper</code>). Choose another reading under “Model reading” in the settings, or follow the lesson <a href="?lesson=literal-fat">Why the FAT dog struggles when the equations are read word for word</a>.',
      },
      plotW: 'Route cost <var>W</var>(π) per iteration (phase 1)',
      plotJ: 'Dog’s travel <var>J</var>[<var>k</var>] per step (phase 2)',
      metricStep: 'step <var>k</var>',
      legend: {
        sheep: 'sheep <var>x</var><sub>i</sub>',
        gathered: 'gathered set <var>I</var> (provisionally guided)',
        dest: 'provisional destination <var>x</var><sub>π<sub>ν</sub></sub>, with radius <var>g</var><sub>r</sub>',
        dog: 'dog <var>x</var><sub>d</sub> and its trail',
        route:
          'planned route S → π → G (dashed); in phase 2 faint: the plan as made at <var>k</var> = 0, on the positions the sheep had then',
        ahead:
          'phase 2: the route still ahead (its next 40 stops at most), from the dog through where those sheep are now',
        replanned:
          're-planning method: after a re-plan that changed the order, the faint route is the new order, on the positions the sheep had at that re-plan',
        num: 'phase 1: a sheep’s position in the route π (not its sheep number)',
        goal: 'goal disk: centre G = <var>x</var><sub>g</sub>, radius <var>g</var><sub>r</sub>',
        start: 'dog’s start S = <var>x</var><sub>d</sub>[0]',
      },
      explain: {
        p1: 'The sheep follow boids rules (separation, alignment, cohesion) and flee the dog (eqs. 1–7). The goal is to bring every sheep inside the green disk (eq. 8) while the dog walks as little as possible: <var>J</var> is the dog’s total path length (eq. 9).',
        p2: '<strong>Phase 1 — route design.</strong> Before moving, the dog plans the order π in which to visit the sheep: the dashed path from its start S through every sheep to the goal G. Its length <var>W</var>(π) (eqs. 17–18) is shortened by randomized local search: a random change (swap two sheep, move one, or reverse a stretch) is kept when it does not make the path longer.',
        p3: '<strong>Phase 2 — herding.</strong> The dog first reaches π<sub>1</sub> (<em>approach</em>), then pushes the gathered sheep <var>I</var> to the next sheep of the route (<em>gather</em>), one by one, and finally drives the whole flock to G (<em>drive</em>). The FAT dog instead always chases the sheep farthest from the goal.',
        p4: '<strong>Forces and inspector.</strong> “Forces” draws the four pushes on every sheep and the three on the dog (the terms of the next step). Click a sheep or the dog, or type its number in “Inspect an agent”, for its numbers. The “Lessons” menu at the top walks a class through guided questions.',
        p5: 'Keys: <kbd>Space</kbd> play/pause, <kbd>→</kbd> step, <kbd>R</kbd> reset, <kbd>E</kbd> run to end; on the map <kbd>↑</kbd>/<kbd>↓</kbd> next/previous sheep, <kbd>D</kbd> the dog, <kbd>Esc</kbd> close the inspector. View: <kbd>+</kbd> / <kbd>−</kbd> zoom, <kbd>Shift</kbd>+<kbd>←</kbd><kbd>↑</kbd><kbd>→</kbd><kbd>↓</kbd> pan, <kbd>0</kbd> fit flock, <kbd>F</kbd> follow flock; or the mouse wheel (or a pinch) to zoom and a drag to pan.',
      },
    },
    main: {
      title: {
        fat: 'FAT — farthest agent targeting',
        proposed: 'Proposed — TSP route, then gather',
        replan: 'Re-planning — proposed, route re-solved while herding',
        // research (issue 26): Strömbom's dog
        strombom: 'Strömbom — collect, then drive (2014)',
      },
      canvas: {
        fat: 'Herding with the FAT method: sheep, dog, goal and the dog’s trail',
        proposed:
          'Route design and herding with the proposed method: sheep, dog, goal, the planned route and the dog’s trail',
        replan:
          'Route design and herding with the re-planning method: sheep, dog, goal, the route as last planned and the dog’s trail',
        // research (issue 26): Strömbom's dog
        strombom: 'Herding with Strömbom’s dog: sheep, dog, goal and the dog’s trail',
      },
      replanNone: 'No re-plan yet',
      replanned: 'Route re-planned at k = {k} (re-plan {count}: a shorter order, redrawn)',
      replanKept: 'Re-plan {count} at k = {k} kept the order (none shorter)',
      replanKeptLast: 'Re-plan {count} at k = {k} kept the order (none shorter); route last re-planned at k = {last}',
      replans: { one: ', {count} re-plan', other: ', {count} re-plans' },
      unit: { 'two-opt': 'round', exact: 'solved', rls: 'iteration' },
      wUnit: { 'two-opt': 'round', exact: 'solve', rls: 'iteration' },
      success: 'All {count} sheep in the goal at k = {k}',
      censored: 'Censored at T = {k}: not all sheep in the goal',
      waiting: 'Waiting for the route design ({who} plans none)',
      kickedSettling:
        'A sheep was thrown {d, big} units beyond the placement disk while the flock settled (before k = 0).',
      kicked: {
        one: 'A sheep was thrown {d, big} units in one step (k = {k}).',
        other: 'A sheep was thrown {d, big} units within {count} steps (k = {k}).',
      },
      kickedWhy:
        'Read literally, the sheep law’s inverse-square terms (separation, eq. 4; flight from the dog, eq. 7) have no cap: at a tiny distance one step throws a sheep far away.',
      kickedFollowing: 'The view follows the flock and leaves it out.',
      kickedFitting: 'The view grows to fit it: “Follow flock” stays on the flock.',
      outside: { one: '{count} sheep outside the view', other: '{count, big} sheep outside the view' },
      speedHelp:
        'herding steps per second; the route search runs {it} RLS iterations or {rounds} two-opt rounds per step',
      wPlotEmpty: 'FAT plans no route',
      jPlotEmpty: 'press Play',
      jX: 'step k',
      wNote: 'W = {w} (start {w0})',
      seriesLabel: { fat: 'FAT', proposed: 'proposed', replan: 're-planning', strombom: 'Strömbom' },
      phase: {
        design: 'design',
        fat: 'fat',
        approach: 'approach',
        gather: 'gather',
        drive: 'drive',
        strombom: 'Strömbom',
      },
      outcome: { designing: 'designing', running: 'running', success: 'success', censored: 'censored' },
      progress: 'k = {k, big} of T = {t, big}',
      progressSeconds: 'k = {k, big} of T = {t, big}, about {s} s left',
      progressMinutes: 'k = {k, big} of T = {t, big}, about {m} min left',
      who: { fat: 'FAT', proposed: 'Proposed', replan: 'Re-planning', strombom: 'Strömbom' },
      lineSuccess: '{who}: success at k = {k}, dog travelled J = {j}',
      lineCensored: '{who}: censored, dog travelled J = {j}',
      saved: 'The route saved {pct} of the FAT dog’s travel.',
      costMore: 'The route cost {pct} of the FAT dog’s travel.',
      fatUnfinished:
        'FAT did not gather the flock within T = {t} steps. At k = {kp}, when the proposed dog was done (J = {jp}), the FAT dog had travelled J = {jf}.',
      stopped: 'Stopped: {why}',
      noStart: 'The simulation could not start: {why}',
      badView: 'The link\'s view = "{v}" is not a view of this page (run, sweep): the single run is shown.',
      // several dogs (issue 25): J per dog, the legend, the result line
      dogJ: 'J (dog {j})',
      legendDog: 'Dog {j}',
      wPlotTeam: 'several dogs: the routes are planned at once, before herding',
      lineDogs: { one: 'J per dog: {list}', other: 'J per dog ({count} dogs): {list}' },
      lineDog: 'dog {j} {d}',
    },
    render: { scale: { one: '{count} unit', other: '{count} units' } },
    plots: { empty: 'no data yet', inset: 'zoom' },
    pool: {
      noWorkers: 'This browser cannot start Web Workers for the wasm module (module workers are needed).',
      workerFailed: 'A background worker failed: {what}',
      noWasm: 'it could not load the wasm module',
    },
    store: {
      unavailable:
        'This browser keeps no data for this page (private mode?): an unfinished sweep will not survive a reload.',
    },
    ui: {
      nHelp: 'a whole number, 1 to {max} (proposed method: up to {route})',
      nSyntax: 'N must be a whole number (1 to {max})',
      rhoSyntax: 'ρ must be a positive decimal number, e.g. {d}',
      seedEmpty: 'a seed is needed: type a whole number or press “New seed”',
      budgetSyntax: '{label} must be a whole number from 0 to {max}',
      rlsBudget: 'RLS iterations',
      restarts: 'Restarts (kicks after the first descent)',
      restartsShort: 'Restarts',
      rlsGroup: 'RLS mutation (the paper)',
      strongGroup: 'Stronger solvers',
      speed: '{v} steps/s',
      speedMax: 'max',
      play: '▶ Play',
      pause: '❚❚ Pause',
      preset: 'Paper example: N = {n}, ρ = {rho}, compare',
      presetHelp: {
        lab: 'Table 1 and section 4: the FAT dog beside the route-planning dog on one flock, with your seed. Model reading “lab”: see “model: lab” on the map.',
        'raw-capped':
          'Table 1 and section 4: FAT beside the proposed method, RLS Reverse, 10 000 iterations; your seed is kept (the paper’s flock was its own draw). Model reading “raw + capped”: read literally, the FAT dog finishes 0 of 50 such runs, the paper reports nearly all; raw + capped gives 50 of 50.',
      },
      refused: '{why} — from the link; {used} runs instead.',
      used: {
        n: 'N = {v} (the default)',
        rho: 'ρ = {v} (the default)',
        seed: 'a fresh random seed ({v})',
        iterations: '{label}: {v} (the default)',
        choice: '“{label}” (the default)',
        speed: '{speed} (the default)',
        compare: 'one method (the default)',
        all: 'the default settings',
      },
      badSpeed: 'speed = “{raw}” is not one of the slider’s speeds ({speeds} steps/s or max)',
      badFlag: '{key} = “{raw}” must be 1 or 0 (true or false)',
      badPlay: 'play = “{raw}” must be 1 or 0 (true or false) — from the link; the page starts paused.',
      badLang: 'lang = “{raw}” is not a language of this page ({langs}) — from the link; the page is shown in {used}.',
      twice: 'the link gives {key} {count} times ({values}); the first is used.',
      unknown: {
        one: 'The link has a setting this page does not know, ignored: {keys}.',
        other: 'The link has settings this page does not know, ignored: {keys}.',
      },
      copied: 'Link copied',
      copyFallback: 'Copy the link below (Ctrl+C)',
      methodHelp: {
        fat: 'the baseline: always chase the sheep farthest from the goal',
        proposed: 'plan the visiting order once (phase 1), then gather the sheep in that order',
        replan:
          'the proposed method, re-solving the order of the sheep not yet gathered while herding (the paper’s future work)',
        // research (issue 26): Strömbom's dog
        strombom:
          'the field’s standard baseline (Strömbom et al. 2014): collect the sheep farthest from the centre while the flock is spread, else drive it from behind; fixed speed, stops near a sheep',
      },
      replanTitle: 'When to re-plan (either trigger, or both)',
      replanEvery: 'Every K steps',
      replanEveryHelp:
        're-plan once K steps have passed since the last plan; 1 to T = {t}; empty: this trigger is off (default {k})',
      replanDrift: 'When a sheep drifts more than D',
      replanDriftHelp:
        're-plan when a sheep not yet gathered is more than D from where it was at the last plan; empty: off (default {d})',
      replanFrom: 'Re-planned path starts at',
      replanFromHelp: 'each re-plan keeps the order only if the new one is not shorter',
      everySyntax: 'K must be a whole number of steps from 1 to T = {t}, or empty (off)',
      driftSyntax: 'D must be a positive distance, e.g. 20, or empty (off)',
      noTrigger: 'give K, D or both: re-planning needs a trigger (the defaults are K = {k} and D = {d})',
      compareHelp: 'FAT beside the proposed method, or beside the re-planning method when that is the method chosen',
      dogStart: 'Dog’s start x_d[0]',
      dogStartHelpR:
        'random: drawn per seed, uniformly on the disk the sheep are placed on (radius R_{init} = {r}, eq. 27)',
      dogStartHelp: 'random: drawn per seed, uniformly on the disk the sheep are placed on (radius R_{init}, eq. 27)',
      replanOnly: '{key} applies to the re-planning method only (method=replan) — from the link; ignored.',
      // several dogs (issue 25): the number of dogs and, with two or more, the team's settings
      dogs: {
        label: 'Number of dogs M',
        help: '1 is the paper’s single dog; 2 to {max} dogs is an extension beyond the paper, with FAT or the proposed method (the sheep are then split among the dogs, one route each). With two or more, how the dogs choose their sheep and how the sheep feel them appear below.',
        syntax: 'M must be a whole number of dogs from 1 to {max}',
        teamTitle: 'Several dogs',
        fatDogs: 'FAT dogs’ targets',
        fatDogsHelp:
          'shared: every dog chases the sheep farthest from the goal (they tend to bunch); partitioned: each dog chases the farthest of the sheep nearest to it',
        flightCombine: 'The sheep flee the dogs',
        flightCombineHelp:
          'sum: each dog pushes as one dog would, so two dogs together push twice as hard; mean: the average over the dogs that act on the sheep',
        rule: { shared: 'shared: all chase the farthest sheep', partitioned: 'partitioned: each its own sheep' },
        combine: { sum: 'sum of every dog’s push', mean: 'mean over the dogs acting' },
        teamOnly: '{key} applies with two dogs or more (dogs=2 … 8) — from the link; ignored.',
        fatOnly: 'fat_dogs applies where FAT runs (method=fat, or compare=1) — from the link; ignored.',
        used: 'M = {v} (the default)',
      },
      // compare view, Strömbom's dog against FAT or the proposed method (issue 26)
      against: {
        label: 'Strömbom’s dog against',
        fat: 'FAT',
        proposed: 'the proposed method',
        bad: 'against = “{raw}” must be fat or proposed',
        used: 'FAT (the default)',
        only: 'against applies to Strömbom’s dog in compare view only (method=strombom&compare=1) — from the link; ignored.',
      },
      label: {
        model: {
          paper: 'paper: eqs. 1–7 literally',
          raw: 'raw: alignment averages raw velocities',
          capped: 'capped: a sheep steps at most {cap}',
          'raw-capped': 'raw + capped',
          lab: 'lab: distance floor 3, alignment reversed (a public program’s conventions)',
          // research (issue 27): the public program's dog
          'lab-dog':
            'lab-dog: lab, and the dog aims 2 behind its sheep and is repelled by the mean of the sheep within 60',
        },
        method: {
          fat: 'FAT: farthest agent targeting',
          proposed: 'Proposed: TSP route, then gather',
          replan: 'Re-planning: proposed, re-solving the route while herding',
          // research (issue 26): Strömbom's dog
          strombom: 'Strömbom: collect and drive (2014)',
        },
        replan_from: {
          destination: 'the provisional destination (kept), then the rest',
          dog: 'the dog (π_ν may change)',
        },
        dog_start_mode: { fixed: 'fixed at (−30, 50), as Table 1', random: 'random, per seed' },
        solver: {
          exchange: 'RLS · Exchange',
          jump: 'RLS · Jump',
          reverse: 'RLS · Reverse',
          exact: 'Exact (Held–Karp, N ≤ {max})',
          'two-opt': '2-opt + Or-opt (iterated local search)',
        },
      },
      solverHelp: {
        exchange: 'swap two sheep in the order',
        jump: 'move one sheep to another place in the order',
        reverse: 'reverse a stretch of the route (the paper’s best)',
        exact: 'the proven optimum (Held–Karp), N ≤ {max}',
        'two-opt': 'a strong heuristic, far beyond the paper’s RLS',
      },
    },
    lang: { en: 'English', ja: 'Japanese (日本語)' },
    // The core's errors (src/wasm/convert.rs: code and field), worded here with the refused value.
    error: {
      out_of_range: {
        n: 'invalid n = {value}: must be an integer in 1..={max}',
        nRoute: 'invalid n = {value}: must be an integer in 1..={route} for the route planner (the proposed method)',
        density: 'invalid density = {value}: must be a number in [{densityMin}, {densityMax}]',
        seed: 'invalid seed = {value}: must be an integer in 0..=18446744073709551615',
        iterations: 'invalid iterations = {value}: must be an integer in 0..={maxIterations}',
        restarts: 'invalid restarts = {value}: must be an integer in 0..={maxRestarts}',
        solver: 'invalid solver = {value}: must be one of {solvers}',
        solverExact:
          'invalid solver = exact: must be two-opt or an RLS operator for N = {n}: the exact solver (Held–Karp) is limited to N ≤ {exact} sheep, its table having N·2^(N−1) entries',
        method: 'invalid method = {value}: must be one of {methods}',
        model: 'invalid model = {value}: must be one of {models}',
        inspect: 'invalid inspect = {value}: must be a sheep number in 1..={n} or "dog"',
        replan_every:
          'invalid replan_every = {value}: must be a whole number of steps in 1..={maxSteps} (T, the censoring time)',
        replan_drift: 'invalid replan_drift = {value}: must be a finite distance in (0, 1e9]',
        dog_start_mode: 'invalid dog_start_mode = {value}: must be one of {starts}',
        // several dogs (issue 25)
        dogs: 'invalid dogs = {value}: must be a whole number of dogs in 1..={maxDogs}',
        dogsMethod:
          'invalid dogs = {value}: the method chosen runs one dog only; several dogs run with FAT or the proposed method',
        fat_dogs: 'invalid fat_dogs = {value}: must be one of {rules}',
        flight_combine: 'invalid flight_combine = {value}: must be one of {combines}',
        inspectDogs: 'invalid inspect = {value}: must be a sheep number in 1..={n} or "dog1" to "dog{dogs}"',
        replan_from: 'invalid replan_from = {value}: must be one of {froms}',
        max_steps: 'invalid max_steps = {value}: must be an integer in 1..=1000000',
      },
      // A value the page's binding refuses before the core sees it ({field}: the setting's name, as in links).
      invalid: {
        whole: 'invalid {field} = {value}: must be a whole number in 0..=4294967295',
        whole_list: 'invalid {field} = {value}: must be whole numbers separated by commas, e.g. 10,20,30',
        // several dogs (issue 25)
        dogs_list: 'invalid {field} = {value}: must be whole numbers in 1..=8 separated by commas, e.g. 1,2,3,4',
        decimal_list: 'invalid {field} = {value}: must be decimal numbers separated by commas, e.g. 0.0006,0.001',
        steps: 'invalid {field} = {value}: must be a whole number of steps ≥ 1 (and at most T)',
        distance: 'invalid {field} = {value}: must be a distance (a positive number)',
        replan_only: '{field} applies to the re-planning methods only, and the method list has no replan-* method',
        empty: 'the {field} list must not be empty',
        twice: '{field} = {value} is listed twice',
        zero: '{field} must be at least 1',
        no_trigger: 'the replan-* methods need a trigger: set replan-every (K) and/or replan-drift (D)',
      },
    },
    teach: {
      forces: 'Forces',
      forcesTitle: 'Draw the pushes on every sheep and the dog: the terms of the next step',
      skip: 'Skip to herding',
      skipTitle:
        'Finish the route search at once (all its iterations, the same route as the command line plans) and start herding',
      overlayBad: 'invalid overlay = {v}: must be forces or off',
      badLesson: 'invalid lesson settings',
      // The dog's names the inspector's box reads as “dog” besides the word itself, | between (lessons helper).
      // The stage's model badge (lessons helper, issue 24).
      model: { badge: 'model: {model}', what: 'what does this mean?' },
      legend: {
        title: 'Force arrows',
        sheep: {
          separation: 'separation K_{s1}·v_{i,1} (eq. 4)',
          alignment: 'alignment K_{s2}·v_{i,2} (eq. 5)',
          cohesion: 'cohesion K_{s3}·v_{i,3} (eq. 6)',
          flight: 'flight from the dog K_{s4}·v_{i,4} (eq. 7)',
        },
        sum: 'their sum v_i: the sheep’s next step (eq. 3)',
        dog: {
          attraction: 'attraction to the target K_{d1}·v_{d1} (eq. 12)',
          repulsion: 'repulsion from the nearest sheep K_{d2}·v_{d2} (eq. 13)',
          push: 'push K_{d3}·v_{d3} (eq. 14; eq. 26 while gathering)',
        },
        dogSum: 'their sum v_d: the dog’s next step (eq. 11)',
        sheepHead: 'On each sheep',
        dogHead: 'On the dog',
        scale:
          'Arrow length is logarithmic: every tenfold in size adds {px} px, so the literal model’s kicks of 10 000 units a step stay on screen next to pushes of 0.5. Sizes in units of distance per step; directions are exact.',
        scaleLabel: 'Arrow scale',
        all: 'Arrows for all {count} sheep.',
        subset:
          'Arrows for {shown} of {n} sheep (sheep 1, {second}, {third}, … every {count}th), so that they stay readable; inspect any sheep to see its own.',
        design: 'The arrows appear when herding starts (phase 2).',
      },
      move: {
        operator: { exchange: 'Exchange', jump: 'Jump', reverse: 'Reverse' },
        what: {
          exchange: 'Exchange swaps the sheep at positions i and j of the route.',
          jump: 'Jump takes the sheep at position i out of the route and puts it back so that it ends at position j.',
          reverse: 'Reverse walks the stretch of the route from position i to position j backwards.',
        },
        line: 'Try {it}: {op} positions i = {i} (sheep {si}) and j = {j} (sheep {sj}).',
        delta: 'ΔW =',
        kept: 'kept: the route is not longer',
        rejected: 'rejected: the route would be longer',
        count: '{kept} of {count} tries kept so far.',
        key: 'red: edges the try removes; green dashed: edges it adds.',
        hint: 'At a speed of {max} steps/s or less, and with Step, every try is drawn on the route.',
      },
      next: {
        label: 'next in route',
        value: '{pi}: sheep {sheep} ({nu} of {n})',
        done: 'all joined',
        tag: 'next: {pi} = sheep {sheep}',
      },
    },
    inspector: {
      title: 'Inspect an agent',
      pickLabel: 'Sheep number (1 to {n}) or “dog”',
      prev: 'Previous sheep',
      next: 'Next sheep',
      dog: 'Dog',
      close: 'Close',
      hint: 'Click or tap a sheep or the dog on the map, or type a sheep number. With the map focused (Tab to it): ↑ / ↓ next or previous sheep, D the dog, Esc closes.',
      numbering:
        'Sheep are numbered 1 to N, as in the paper. The small numbers next to the sheep in phase 1 are something else: each sheep’s position in the planned route π, which changes as the route improves.',
      replansNone: 'Re-plans so far: none (the route is the one planned at k = 0)',
      replans: 'Re-plans so far: {count}, at k = {steps}',
      replansMore: 'Re-plans so far: {count}, at k = {steps}, … ({more} more)',
      sheepTitle: 'Sheep {i}{side}',
      sheepTitleFacts: 'Sheep {i}{side} — {facts}',
      dogTitle: 'The dog{side}',
      // several dogs (issue 25): which dog, and its J
      dogTitleOf: 'Dog {j} of {m}{side}',
      pickLabelDogs: 'Sheep number (1 to {n}) or “dog1” to “dog{m}”',
      resting: 'This dog rests: every sheep of its route is in the goal.',
      dogDistance: 'path so far J of dog {j}',
      side: { fat: ' (FAT run)', proposed: ' (proposed run)', strombom: ' (Strömbom run)' },
      routePos: 'position {p} of {n} in the planned route ({pi} = this sheep)',
      gathered: 'in the gathered group I',
      atStep: 'Next step: from k = {k} to k = {next}. Computed by the model from the state at k.',
      position: 'position x_i[k]',
      dogPosition: 'position x_d[k]',
      neighbours: 'neighbours |S_i| (eq. 1)',
      neighbourList: 'within r_s = {r}: sheep {list}',
      neighbourMore: 'within r_s = {r}: sheep {list}, … ({more} more)',
      neighbourNone: 'within r_s = {r}: none',
      head: { term: 'term', unweighted: 'unweighted', weighted: 'weighted (× gain)' },
      sheepTerms: {
        separation: 'separation',
        alignment: 'alignment',
        cohesion: 'cohesion',
        flight: 'flight from the dog',
      },
      dogTerms: { attraction: 'attraction to the target', repulsion: 'repulsion from the nearest', push: 'push' },
      eq: 'eq. {n}',
      velocity: 'velocity v_i[k], the sum (eq. 3)',
      velocityCapped: 'velocity v_i[k]: the sum (eq. 3), cut to length {cap} at most',
      dogVelocity: 'velocity v_d[k], the sum (eq. 11)',
      size: 'size {s}',
      vectorSize: '{v}  size {s}',
      target: {
        fat: 'sheep {sheep}: t[k], the sheep farthest from the goal (eq. 15)',
        approach: 'sheep {sheep}: π₁, the first sheep of the route (ν = 1)',
        gather: 'sheep {sheep}: t̃[k], the gathered sheep farthest from π_ν (eq. 24)',
        drive: 'sheep {sheep}: t[k], the sheep farthest from the goal (eq. 15)',
        // research (issue 26): Strömbom's dog
        strombom: 'sheep {sheep}: the sheep farthest from the flock’s centre Γ',
      },
      nearest: {
        fat: 'sheep {sheep}: n[k], the sheep nearest the dog (eq. 16)',
        approach: 'sheep {sheep}: ñ[k], the nearest sheep of I, or π₁ while I is empty (eq. 25)',
        gather: 'sheep {sheep}: ñ[k], the gathered sheep nearest the dog (eq. 25)',
        drive: 'sheep {sheep}: n[k], the sheep nearest the dog (eq. 16)',
        // research (issue 26): Strömbom's dog
        strombom: 'sheep {sheep}: the sheep nearest the dog (the stop test)',
      },
      targetLabel: 'target',
      nearestLabel: 'nearest',
      pushLabel: 'push point',
      pushPoint: {
        goal: '{v}: the goal x_g (eq. 14)',
        route: '{v}: x_{πν}, where the next sheep of the route is (eq. 26)',
        strombom: '{v}: the point the dog heads for',
      },
      // research (issue 26): Strömbom's dog
      strombom: {
        collect:
          'Collect: a sheep is farther than f(N) = {f} from the centre Γ, so the dog heads for the point r_a behind it',
        drive:
          'Drive: every sheep is within f(N) = {f} of the centre Γ, so the dog heads for the point r_a·√N behind the centre, away from the goal',
        collectStopped: 'Collect (f(N) = {f}), but the dog is within 3·r_a of a sheep: it does not move in this step',
        driveStopped: 'Drive (f(N) = {f}), but the dog is within 3·r_a of a sheep: it does not move in this step',
      },
      phase: 'phase: {phase}',
      phaseNu: 'phase: {phase}, ν = {nu}',
      phaseAllJoined: 'phase: {phase}, ν = {nu} (all joined)',
      join: {
        none: 'No join test in this step (FAT, or every sheep has joined).',
        capture: 'Capture test (eq. 19): distance from the dog to π₁ = {d}, r_d = {r}: not yet within r_d',
        capturePassed:
          'Capture test (eq. 19): distance from the dog to π₁ = {d}, r_d = {r}: within r_d, so π₁ joins I in this step',
        gather:
          'Gather test (eq. 21): the gathered sheep farthest from π_ν (sheep {who}) is {d} from it, g_r = {r}: not yet within g_r',
        gatherPassed:
          'Gather test (eq. 21): the gathered sheep farthest from π_ν (sheep {who}) is {d} from it, g_r = {r}: all within g_r, so π_ν joins I in this step',
      },
      noForces: 'The forces appear when herding starts (phase 2): in phase 1 nothing moves yet.',
      waitingDog: 'The dog waits at its start S while the route is planned.',
    },
    equations: {
      intro:
        'The paper’s equations for the method on screen (numbers as in the paper). A highlighted row is drawn now: by the force arrows (outlined) or by the inspector (filled).',
      groups: {
        sheep: 'Each sheep (section 2.1)',
        goal: 'Goal and cost (section 2.2)',
        dog: 'The dog’s control law (section 2.3)',
        fat: 'FAT: which sheep the dog looks at',
        route: 'Phase 1: the route (section 3.1)',
        proposed: 'Phase 2: gathering along the route (section 3.2)',
      },
      words: {
        e1: 'the neighbours of sheep i: every other sheep within r_s',
        e2: 'a sheep moves by its velocity',
        e3: 'its velocity: four pushes, each times its gain',
        e4: 'separation: away from close neighbours (1 / distance²)',
        e5: 'alignment: the neighbours’ headings one step ago',
        e6: 'cohesion: towards the neighbours',
        e7: 'flight: away from the dog (1 / distance²)',
        e8: 'success: every sheep within g_r of the goal',
        e9: 'J: the length of the dog’s path',
        e10: 'the dog moves by its velocity',
        e11: 'its velocity: three pulls and pushes, each times its gain',
        e12: 'attraction to the target sheep',
        e13: 'repulsion from the nearest sheep (1 / distance²)',
        e14: 'push: away from the goal, so the sheep are driven towards it',
        e15: 'target: the sheep farthest from the goal',
        e16: 'nearest: the sheep closest to the dog',
        e17: 'W: the length of the planned path S → π₁ → … → π_N → G',
        e19: 'capture test: the dog has reached the first sheep of the route (ν = 1)',
        e21: 'gather test: every gathered sheep is within g_r of the next sheep π_ν',
        e24: 'target while gathering: the gathered sheep farthest from π_ν',
        e25: 'nearest while gathering: the gathered sheep closest to the dog',
        e26: 'push while gathering: away from π_ν, so the group is driven towards it',
      },
      modelNote: {
        alignmentRaw:
          'this run’s model reading: eq. 5 averages the neighbours’ velocities themselves, not their unit vectors',
        stepCap: 'this run’s model reading: a sheep’s step is cut to length {v} at most',
        settleWithoutDog: 'this run’s model reading: the dog does not repel the sheep while they settle before k = 0',
        // The reading lab's two options (lessons helper, issue 24).
        distanceFloor: 'this run’s model reading: a distance counts as {v} at least',
        alignmentSign: 'this run’s model reading: the alignment push times {v} (against the neighbours’ heading)',
        otherKey: 'this run’s model reading: {key} = {value}',
      },
      symbols:
        'Symbols: x_i[k] sheep i at step k; x_d the dog; x_g the goal; π the planned order; I the gathered sheep; ν the route position being gathered (π_ν the sheep there).',
    },
    // Lessons (www/lesson.js, www/lessons/): the runner, then each lesson; placeholders are filled from the page.
    lesson: {
      none: 'Choose a lesson…',
      heading: 'Lesson: {title}',
      count: 'Step {i} of {n}',
      predict: 'Predict first:',
      reveal: 'Show the answer',
      hide: 'Hide the answer',
      task: 'To do:',
      done: 'Done ✓',
      doIt: 'Do it for me',
      waiting: 'waiting…',
      back: '◀ Back',
      next: 'Next ▶',
      finish: 'Finish lesson',
      leave: 'Leave lesson',
      steps: 'Lesson steps',
      correct: 'this was the answer',
      details: 'In the paper’s notation',
      unknown: 'invalid lesson = {name}: must be one of {names}',
      unknownStep: 'invalid lesson_step = {step}: this lesson has steps 1 to {count}',
      overridden: 'the lesson {id} sets {list}: the link’s values for these are not used',
      place: {
        inspector: { side: 'on the right', below: 'further down the page' },
      },
    },
    lessons: {
      'one-sheep': {
        notice:
          'A sheep’s step is the sum of four pushes; separation and cohesion balance in a settled flock; a sheep with no neighbour only flees the dog; the flight push grows fast as the dog comes closer.',
        title: 'How one sheep moves: the four pushes',
        goal: 'See what makes a sheep move: four pushes, added up.',
        s1: {
          text: 'Every sheep moves by adding up four pushes. Separation keeps it from bumping into sheep close by, alignment turns it the way its neighbours are going, cohesion pulls it towards them, and flight drives it away from the dog. The coloured arrows on the map are these pushes (colours in the legend); the thick dark arrow is their sum: the step the sheep takes next. Sheep 2 is ringed on the map; its numbers are in the inspector, {where}.',
          details:
            'The sum of the four terms is eq. 3: separation eq. 4, alignment eq. 5, cohesion eq. 6, flight from the dog eq. 7. A neighbour is a sheep within r_s = 20 (eq. 1).',
          prompt:
            'Sheep 2 has {neighbours} neighbours. Two of its four arrows are almost the same length but point opposite ways. Which two?',
          choices: {
            c1: 'separation and cohesion',
            c2: 'alignment and flight',
            c3: 'cohesion and flight',
          },
          answer:
            'Separation and cohesion: compare their sizes in the inspector’s “weighted” column. Before the dog starts, the flock settles: the sheep spread out until pushing apart and pulling together balance.',
        },
        s2: {
          text: 'Now look at the blue alignment arrows.',
          details:
            'Eq. 5 averages the neighbours’ headings as unit vectors, times the gain K_{s2} = 0.5. This page’s reading, “lab”, also turns the push around (sign −1, as a public program of this model does), so the blue arrow points against the neighbours’ heading.',
          prompt: 'Almost every sheep’s alignment push has the same size (inspector, “weighted”). Why?',
          choices: {
            c1: 'the sheep all move at the same speed',
            c2: 'the model averages only the directions the neighbours head in, not their speed',
            c3: 'it is a coincidence',
          },
          answer:
            'The model averages the directions the neighbours head in, each as an arrow of length 1, then scales the result by a fixed amount. When the neighbours agree, the push always has the same size, however slowly the group moves. The lesson “Why the FAT dog struggles” shows what this does to the herding.',
        },
        s3: {
          text: 'Sheep 1 is now ringed. The dashed circle around it shows how far it “sees” its neighbours.',
          details:
            'The circle has radius r_s = 20 (eq. 1). The averages of eqs. 4–6 over no neighbour at all are taken as zero.',
          prompt: 'Sheep 1 has {neighbours} other sheep inside its circle. Which of the four pushes does it feel?',
          choices: {
            c1: 'all four',
            c2: 'only flight from the dog',
            c3: 'none',
          },
          answer:
            'Only flight. With no neighbour, separation, alignment and cohesion have nobody to react to, so they are zero, and its sum arrow is its flight arrow.',
        },
        s4: {
          text: 'The dog starts at S, above the flock. Watch the pink flight arrows of the sheep closest to it as it comes nearer.',
          details:
            'Eq. 7 divides the gain K_{s4} = 500 by the distance squared: 500 / 10² = 5, 500 / 5² = 20. The reading “lab” never counts a distance as less than 3.',
          task: 'Press Step until k = 40 (or Play, then Pause).',
          prompt: 'When the dog is half as far from a sheep, how much stronger is the flight push?',
          choices: {
            c1: 'twice as strong',
            c2: 'four times as strong',
            c3: 'the same',
          },
          answer:
            'Four times: the push grows like 1 ÷ (distance × distance). A dog 10 units away pushes a sheep 5 units a step; at 5 units away, 20.',
        },
      },
      'literal-fat': {
        notice:
          'The same equations can be read in more than one way, and the reading decides whether the dog succeeds; a model must say how it was read. Under the literal reading alignment keeps groups drifting away.',
        title: 'Why the FAT dog struggles when the equations are read word for word',
        goal: 'See the simple FAT dog fail when the paper’s equations are read exactly as written, find the push that defeats it, and watch it succeed under this page’s usual reading, “lab”.',
        s1: {
          text: 'The FAT dog (“farthest agent targeting”) always runs behind the sheep farthest from the goal and pushes it home. The paper reports that this works almost every time. This run uses the paper’s equations exactly as written (model reading “paper”), with 30 sheep.',
          details: 'FAT is eqs. 11–16. The literal reading is the command line’s default, --model paper.',
          task: 'Press “Run to end”.',
          prompt: 'Will this dog bring all 30 sheep into the green goal disk within the time limit of 10 000 steps?',
          choices: {
            c1: 'yes',
            c2: 'no',
          },
          answer:
            'No. The run stopped at step {k} with {inGoal} of the 30 sheep in the goal. The page marks it “{outcome}”: the time ran out before the job was done. The dog walked J = {J} units.',
        },
        s2: {
          text: 'The run starts again, now with the force arrows on. Look at the blue alignment arrows of groups far from the dog.',
          details:
            'Read literally, eq. 5 averages unit vectors, times K_{s2} = 0.5: a group heading one way pushes itself on by 0.5 units a step, whatever its speed.',
          task: 'Press Step until k = 60.',
          prompt: 'Find a group of sheep far from the dog. Which push keeps it moving, although the dog is far away?',
          choices: {
            c1: 'flight from the dog',
            c2: 'alignment',
            c3: 'cohesion',
          },
          answer:
            'Alignment. Read word for word, the model averages only the directions the neighbours head in, so a group heading one way keeps pushing itself on with the same strength, however far the dog is and however slowly the group moves. Groups drift apart faster than one dog can collect them.',
        },
        s3: {
          text: 'The model reading is now “lab”, the page’s usual one. It changes two details, taken from a public program of this paper’s model: a distance never counts as less than 3 in the pushes, and alignment pushes the other way. Neither is written in the paper’s equations: they are a guess at what its simulations did, so the page always names the reading it uses.',
          details:
            'Reading “lab”: distance floor 3, alignment sign −1 (eq. 5), as argyili/shepherding-public does (whether it is the authors’ code is not known); the command line’s --model lab.',
          task: 'Press “Run to end”.',
          prompt: 'Same flock, same dog. Will FAT bring all 30 sheep home now?',
          choices: {
            c1: 'yes',
            c2: 'no',
          },
          answer:
            'The run ended “{outcome}” at step {k}, with {inGoal} of the 30 sheep in the goal, after J = {J} units of walking. Under the literal reading the dog walked {J1}.',
        },
      },
      operators: {
        notice:
          'A computer can improve a plan by trying small random changes and keeping the good ones; different kinds of change reach different results; one trial is not enough to say which is best.',
        title: 'Reverse, Exchange or Jump: planning the route',
        goal: 'Watch the computer improve the dog’s route one try at a time, then compare three ways of changing a route on one flock: first the route’s length, then how far the dog walks.',
        s1: {
          text: 'Phase 1: before it moves, the dog plans the order in which to visit the sheep: a path from its start S through every sheep to the goal G (dashed). The computer starts from a random order and tries one small random change at a time; a change that does not make the path longer is kept. At this slow speed the page draws every try: thick red lines would be removed, green dashed lines added, and the line above the map says how much the path would change and whether the try was kept.',
          details:
            'The path’s length is W(π) (eqs. 17–18); the search is randomized local search (RLS): a try is kept when its change ΔW ≤ 0.',
          task: 'Press Step until 10 tries have been made.',
          prompt:
            'This run’s change is Exchange: it swaps two sheep in the order. How many of the 10 tries will be kept?',
          choices: {
            c1: 'most of them',
            c2: 'about half',
            c3: 'only a few',
          },
          answer:
            'On your screen: {kept} of {tries} tries kept so far. While the order is still random, many swaps help; the better the route gets, the harder it is for a random change to shorten it. Keep watching the count as the search goes on.',
        },
        s2: {
          text: 'There are three kinds of change: Exchange swaps two sheep; Jump moves one sheep to another place in the order; Reverse walks a stretch of the route backwards. Each gets 10 000 tries on the same flock, from the same random start. This run uses Exchange.',
          details: 'W is eq. 17, on the sheep’s positions at k = 0; J, the dog’s walk, is eq. 9.',
          task: 'Press “Run to end” and write down W (the route’s length, phase 1) and J (how far the dog walked, phase 2).',
          prompt: 'Which of the three changes will plan the shortest route? Write your prediction down.',
          choices: {
            c1: 'Exchange',
            c2: 'Jump',
            c3: 'Reverse',
          },
          answer:
            'Exchange: its route is W = {W} long, and the dog walked J = {J}. The next two steps try the others; the last one shows how your prediction did.',
        },
        s3: {
          text: 'The same flock, now planned with Jump.',
          task: 'Press “Run to end”.',
          prompt: 'Will Jump’s route be shorter or longer than Exchange’s (W = {W1})?',
          choices: {
            c1: 'shorter',
            c2: 'longer',
          },
          answer: 'Jump’s route: W = {W}, against Exchange’s {W1}. The dog walked J = {J}.',
        },
        s4: {
          text: 'And with Reverse.',
          details:
            'The paper’s example (its eqs. 28–30) found Reverse’s route the shortest. One flock is one trial: the paper’s figures average many.',
          task: 'Press “Run to end”.',
          prompt: 'Was your prediction right? Which change planned the shortest route on this flock?',
          answer:
            'On this flock: Exchange W = {W1}, Jump W = {W2}, Reverse W = {W} (the dog walked J = {J}). Reversing a stretch removes two lines of the route and adds two, so one try can untangle two crossing lines; a swap changes up to four lines at once. On another flock another change can win: that is why the paper tries many flocks.',
        },
      },
      gathering: {
        notice:
          'The planning dog collects the sheep one by one along its route, always behind the straggler of its group, and drives the whole flock home at the end.',
        title: 'Gathering step by step: the dog’s group and its route',
        goal: 'Follow the route-planning dog: catch the first sheep, bring the group to each next sheep of the route, then drive everyone home.',
        s1: {
          text: 'This dog follows a planned route through the 10 sheep. Phase 1, the planning, would take a while at this slow speed.',
          details: 'The proposed method of section 3.2: a route π planned first (phase 1), then followed (phase 2).',
          task: 'Press “Skip to herding”: the planning runs all its tries at once and herding starts.',
        },
        s2: {
          text: 'First the dog runs to the first sheep of its route (purple ring; the dashed purple circle around it is the dog’s catching distance). The inspector, {where}, shows the dog’s numbers, among them how far it still is from that sheep.',
          details:
            'ν = 1, the approach: the dog runs to π₁. The capture test is eq. 19: the distance from the dog to π₁ against r_d = 30.',
          task: 'Press Step until the dog’s group has 1 sheep (|I| = 1 above the map).',
          prompt: 'What happens when the dog comes close enough to that first sheep?',
          choices: {
            c1: 'the dog stops',
            c2: 'the sheep joins the dog’s group, and the dog moves on to the next sheep of the route',
            c3: 'the run ends',
          },
          answer:
            'The sheep joins the dog’s group (it turns yellow): the group now has {gathered} sheep, and the next meeting point is {next} (“next in route”, above the map).',
        },
        s3: {
          text: 'Now the dog pushes its whole group towards the next sheep of the route. When every sheep of the group is close enough to that sheep, it joins the group too, and the dog moves on to the next one. The inspector shows how far the group’s straggler is from the meeting point.',
          details:
            'Gathering: the dog drives the gathered set I towards π_ν (its push points away from π_ν, eq. 26). The gather test, eq. 21: every sheep of I within g_r = 20 of π_ν. The dog runs behind t̃[k] (eq. 24), the inspector’s “target”.',
          task: 'Press Step until the group has 3 sheep (|I| = 3).',
          prompt: 'While gathering, which sheep does the dog run behind?',
          choices: {
            c1: 'the sheep farthest from the goal',
            c2: 'the sheep of its group farthest from the meeting point',
            c3: 'the sheep nearest to the dog',
          },
          answer:
            'The sheep of its group farthest from the meeting point: the inspector calls it the “target”. So the group is pushed together towards the next sheep of the route, not yet towards the goal.',
        },
        s4: {
          text: 'The rest of the route works the same way, one sheep after the other.',
          details: 'The drive phase is plain FAT, eqs. 14–16.',
          task: 'Press “Run to end”.',
          prompt: 'When all 10 sheep are in the group, what does the dog do?',
          choices: {
            c1: 'it stops',
            c2: 'it drives the whole flock to the goal, like the FAT dog',
            c3: 'it plans a new route',
          },
          answer:
            'It drives the whole flock to the goal, like the FAT dog (phase “drive”). Here the run ended “{outcome}” at step {k}, after the dog walked J = {J}.',
        },
      },
      'flock-size': {
        notice: 'Planning pays more the bigger and the more spread out the flock is.',
        title: 'Flock size and spread: when does planning pay?',
        goal: 'Compare the FAT dog and the route-planning dog on a small, close flock and on a large, spread-out one.',
        s1: {
          text: 'Two panels, the same flock of 10 sheep, packed closely (they start scattered in a disk of radius {r}): the FAT dog in one panel, the route-planning dog in the other.',
          details: 'Density ρ = 0.0014; the disk’s radius is R_init = √(N / πρ) (eq. 27).',
          task: 'Press “Run to end”.',
          prompt: 'Which dog walks less?',
          choices: {
            c1: 'FAT',
            c2: 'the route-planning dog',
            c3: 'about the same',
          },
          answer: 'On your screen: the route-planning dog walked J = {Jp}, the FAT dog J = {Jf}.',
        },
        s2: {
          text: 'Now 50 sheep, spread thinly (a disk of radius {r}).',
          details: 'N = 50, ρ = 0.0006 (eq. 27).',
          task: 'Press “Run to end”.',
          prompt: 'About how many times farther will each dog walk than with the 10 close sheep?',
          answer:
            'FAT walked J = {Jf} (with 10 sheep: {Jf1}); the route-planning dog J = {Jp} (with 10 sheep: {Jp1}). Divide to find each factor: the bigger and sparser the flock, the more the plan saves.',
        },
      },
      // several dogs (issue 25): the lesson "Two dogs"
      'two-dogs': {
        notice:
          'A second dog helps only when the dogs share the work: chasing the same sheep, they bunch and walk much farther; each with its own sheep, the flock is home sooner.',
        title: 'Two dogs: do they help?',
        goal: 'Compare one FAT dog with two, first chasing the same sheep, then sharing the flock out (an extension beyond the paper, which has one dog).',
        s1: {
          text: 'One FAT dog and 30 sheep. The dog always chases the sheep farthest from the goal.',
          task: 'Press “Run to end”.',
          prompt: 'How many steps will the dog need to bring every sheep home?',
          answer: 'On your screen: every sheep was home at k = {k}; the dog walked J = {J}.',
        },
        s2: {
          text: 'The same flock with two dogs, each in its own colour and with its number on the map. Both follow the same rule: chase the sheep farthest from the goal, so both chase the same sheep.',
          details:
            'Settings: “Number of dogs M” = 2, “FAT dogs’ targets” = shared. J is the two dogs’ paths added up; “J (dog 1)” and “J (dog 2)” are each dog’s.',
          task: 'Press “Run to end”, and watch where the two dogs go.',
          prompt: 'With two dogs, will the flock be home in about half the steps?',
          choices: {
            c1: 'yes, in about half the steps',
            c2: 'no: about as long as one dog, or longer',
            c3: 'the flock never gets home',
          },
          answer:
            'Two dogs needed k = {k} steps (one dog: {k1}). Dog 1 walked {J1}, dog 2 {J2}: together J = {J} (one dog alone: {Jone}). Chasing the same sheep, the dogs bunch together, so the second dog adds walking, not speed.',
        },
        s3: {
          text: 'A new rule for the two dogs: each dog takes the sheep nearer to it than to the other dog, and chases the farthest of those. The dogs share the flock out.',
          details:
            'Settings: “FAT dogs’ targets” = partitioned (the command line’s --fat-dogs partitioned). A dog that has no sheep of its own chases the farthest sheep of all.',
          task: 'Press “Run to end”.',
          prompt: 'Will sharing the flock out help?',
          choices: { c1: 'yes: the flock is home sooner', c2: 'it makes no difference', c3: 'it is worse' },
          answer:
            'Home at k = {k} (both chasing the same sheep: {k2}; one dog: {k1}). Dog 1 walked {J1}, dog 2 {J2}: together J = {J} (one dog alone: {Jone}).',
        },
        s4: {
          text: 'Teacher tip: ask the class why sharing the flock out works better than both dogs chasing the same sheep, then let them try three dogs (“Number of dogs M” = 3) with each rule, or another seed.',
          details:
            'The paper has one dog; several dogs are this page’s extension (docs/several-dogs.md). The proposed method can run several dogs too: it splits the sheep into one planned route per dog.',
        },
      },
    },
    // The teachers' guide, ?view=guide: www/guide.js (issue 24).
    guide: {
      title: 'Sheepdog route design: a guide for teachers',
      intro:
        'Six short lessons on the page, each a few steps: the class predicts, then runs the model and reads the answer off the screen. Every number below is the one the page shows (the page test checks them); “(on screen)” marks a number the class reads itself.',
      print: 'Print this guide',
      back: 'Back to the page',
      lessonsHead: 'The lessons',
      goal: 'Goal',
      length: 'Length',
      lengthValue: '{steps} steps, about {minutes} minutes',
      link: 'Link',
      notice: 'What students should notice',
      stepHead: 'Step {i}',
      task: 'To do:',
      question: 'Question:',
      correct: 'correct: {choice}',
      answer: 'Answer:',
      onScreen: '(on screen)',
      keysHead: 'Settings a teacher can put in the link',
      keysIntro:
        'The page’s address holds every setting; “Copy link” copies it. A bad value is refused with a message on the page, never silently replaced. Keys:',
      keyCol: 'Key',
      meaningCol: 'Meaning',
      exampleCol: 'Example',
      keys: {
        n: 'number of sheep N',
        rho: 'initial density ρ (how spread out the flock starts)',
        seed: 'the random flock: the same seed gives the same flock and the same run',
        model:
          'model reading: lab (the page’s default), paper (the literal equations, the command line’s default), raw, capped, raw-capped',
        method: 'the dog: fat, proposed (route planning) or replan',
        operator: 'how the route is planned: reverse, exchange, jump, and stronger solvers',
        iterations: 'tries of the route search (10 000 in the paper)',
        compare: '1: FAT and the route-planning dog side by side',
        // the compare view's against (issue 26) and several dogs (issue 25)
        against: 'with method=strombom&compare=1: what Strömbom’s dog runs beside, fat (the default) or proposed',
        dogs: 'the number of dogs M, 1 to 8 (1: the paper’s one dog; more: this page’s extension, with FAT or the proposed method)',
        fat_dogs:
          'with two dogs or more, where FAT runs: shared (every dog chases the farthest sheep) or partitioned (each dog its own sheep)',
        flight_combine: 'with two dogs or more: how the sheep feel the dogs, sum (the default) or mean',
        speed: 'steps per second, or max',
        play: '1: start playing at once',
        overlay: 'forces: draw the force arrows',
        inspect: 'a sheep’s number, or dog: open the inspector on it',
        lesson: 'start a lesson: one-sheep, literal-fat, operators, gathering, flock-size, two-dogs',
        lesson_step: 'start the lesson at this step (1, 2, …)',
        lang: 'en or ja',
        embed: '1: only the map, its controls and the lesson (for a learning platform)',
        view: 'sweep: the paper’s evaluation (Figures 12 and 13)',
      },
      offlineHead: 'Using the page offline',
      offline: {
        p1: 'The page needs no network once it is on the computer: everything it loads comes from its own folder.',
        p2: '<strong>One file:</strong> <code>make dist</code> builds <code>dist/sheepdog.html</code>, a single file that opens from disk (double-click it, or copy it to a USB stick).',
        p3: '<strong>A folder:</strong> <code>make dist</code> also builds <code>dist/site/</code>: copy it to a school web server or open it with any local web server (<code>make serve</code> serves this folder on http://127.0.0.1:8000/).',
      },
      embedHead: 'Embedding in a learning platform',
      embedText:
        'The page’s “Embed” button gives an <iframe> of the run on screen with embed=1: the map, its controls and the lesson, without the rest of the page. For example:',
    },
    sweep: {
      title: 'The paper’s evaluation: the N × ρ sweep',
      intro:
        'Every cell (N, ρ) runs each method on the same trial flocks, as in section 4 of the paper and the command line’s sheepdog sweep. The runs happen in background workers; the maps fill in cell by cell.',
      settings: 'Cells, methods and trials',
      fields: {
        n: { label: 'Flock sizes N', help: 'comma-separated, e.g. 10,20,30 (the CLI’s --n)' },
        rho: { label: 'Initial densities ρ', help: 'comma-separated, e.g. 0.0006,0.001 (--rho)' },
        trials: {
          label: 'Trials per cell and method',
          help: 'trial t uses the same flock for every method (--trials)',
        },
        seed: { label: 'Base seed', help: 'the trial seeds derive from it (--seed)' },
        model: {
          label: 'Model reading',
          help: 'how eqs. 1–7 are read (--model); this page uses lab, under which the paper’s figures hold; the CLI’s default is paper, the literal reading',
        },
        'max-steps': { label: 'T: censoring time', help: 'steps before a run counts as failed (--max-steps)' },
        iterations: { label: 'RLS iterations', help: 'for Reverse, Exchange and Jump (--iterations)' },
        switch: { label: 'Switch rule', help: 'when Operation B starts (--switch)' },
        nearest: { label: 'Nearest-sheep scope', help: 'over which sheep “nearest” ranges in Operation A (--nearest)' },
        // several dogs (issue 25): the sweep's team keys (src/experiment/settings.rs)
        dogs: { label: 'Numbers of dogs M', help: 'comma-separated, each 1 to 8, e.g. 1,2,3,4 (--dogs)' },
        'fat-dogs': {
          label: 'FAT dogs’ targets',
          help: 'where M > 1: shared, partitioned or both, comma-separated (--fat-dogs)',
        },
        'flight-combine': { label: 'The sheep flee the dogs', help: 'where M > 1: sum or mean (--flight-combine)' },
        'dog-start': {
          label: 'Dog’s start',
          help: 'fixed: Table 1’s (−30, 50); random: drawn per trial, uniformly on the disk the sheep are placed on (--dog-start)',
        },
        'replan-every': {
          label: 'Re-plan every K steps',
          help: 'empty: this trigger off; both empty: K = 100 and D = 20 (--replan-every)',
        },
        'replan-drift': {
          label: 'Re-plan when a sheep drifts more than D',
          help: 'empty: this trigger off (--replan-drift)',
        },
        'replan-from': {
          label: 'Re-planned path starts at',
          help: 'the provisional destination (kept) or the dog (--replan-from)',
        },
        workers: {
          label: 'Workers',
          help: 'background threads running the sweep: this computer reports {cores} cores; 1 to {max}',
        },
      },
      methodsLegend: 'Methods (--methods)',
      methods: {
        fat: 'FAT (farthest agent targeting)',
        reverse: 'Proposed, RLS Reverse',
        exchange: 'Proposed, RLS Exchange',
        jump: 'Proposed, RLS Jump',
        'two-opt': 'Proposed, 2-opt + Or-opt',
        exact: 'Proposed, exact (Held–Karp, N ≤ 20)',
        'replan-reverse': 'Re-planning, RLS Reverse',
        'replan-exchange': 'Re-planning, RLS Exchange',
        'replan-jump': 'Re-planning, RLS Jump',
        'replan-two-opt': 'Re-planning, 2-opt + Or-opt',
        'replan-exact': 'Re-planning, exact (N ≤ 20)',
        // research (issue 26): Strömbom's dog
        strombom: 'Strömbom (collect and drive)',
      },
      replanLegend: 'Re-planning (for the re-planning methods)',
      dogStart: { fixed: 'fixed (−30, 50), Table 1', random: 'random per trial' },
      replanFrom: { destination: 'the provisional destination', dog: 'the dog' },
      more: 'More settings',
      // several dogs (issue 25): the group of the grammar's other keys
      otherKeys: 'Several dogs',
      newSeed: 'New seed',
      run: 'Run sweep',
      resume: { one: 'Continue ({count} run left)', other: 'Continue ({count} runs left)' },
      finished: 'Sweep finished',
      cancel: 'Cancel',
      clear: 'Start over',
      clearTitle: 'Forget the finished runs of these settings and start from nothing',
      download: 'Download CSV',
      downloadTitle:
        'The rows the command sheepdog sweep writes for these settings; before the end, those of the finished cells (the CLI can resume from the file)',
      open: 'Open CSV…',
      openTitle: 'Draw the heatmaps of any runs CSV, e.g. one written by the command sheepdog sweep',
      published: 'Published results',
      publishedColon: 'Published results:',
      publishedOpen: 'Show',
      // The sweep in the paper's terms (issue 24 item 4)
      figures: 'The paper’s figures',
      figuresHelp:
        'Figures 12 (success rate) and 13 (distance J) as heatmaps, from the committed runs of the {model} reading ({path}).',
      back: 'Back to this sweep',
      mapsSweep: 'Heatmaps of this sweep',
      mapsFile: 'Heatmaps of {name}: {count} runs ({describe})',
      command: 'The same rows from the command line:',
      progress: 'Progress',
      status: {
        idle: { one: '{count} run to do. Press “Run sweep”.', other: '{count} runs to do. Press “Run sweep”.' },
        invalid: 'Fix the settings above to see this sweep.',
        running: '{done} of {count} runs done',
        stopped: 'Stopped: {done} of {count} runs done. “Continue” runs the rest.',
        done: 'Done: all {count} runs.',
        doneIn: 'Done: all {count} runs in {s}.',
        restoring: 'Reading the saved runs… {k} of {n}',
      },
      left: ', about {s} left',
      rate: ' · {r} runs/s ({per} per worker)',
      written: { one: ' · {count} row in the CSV so far', other: ' · {count} rows in the CSV so far' },
      resumed: 'Resumed after the reload: {kept} of {count} runs were already done and are not run again.',
      kept: {
        one: '{count} finished run of these settings was kept from before.',
        other: '{count} finished runs of these settings were kept from before.',
      },
      discarded: 'Runs saved by another version of this page were discarded.',
      badSaved: 'The saved runs could not be read and were discarded: {why}',
      skippedCell: '{method} at N = {n}, ρ = {rho}',
      skipped: 'Not run (Held–Karp is limited to N ≤ 20): {list}.',
      failed: 'The sweep stopped: {why}',
      fileFailed: '{name} was not opened: {why}',
      reading: 'Reading {name}…',
      link: {
        unknown: {
          one: 'The link has a setting the sweep does not know, ignored: {keys}.',
          other: 'The link has settings the sweep does not know, ignored: {keys}.',
        },
        twice: 'The link gives {key} {count} times ({values}); the first is used.',
        refused: 'From the link: {why}; “{used}” is used instead.',
        replanOnly: 'From the link: {key} applies to the replan-* methods only, and none is chosen; ignored.',
      },
      seconds: '{s} s',
      minutes: '{m} min {s} s',
    },
    heatmap: {
      titles: {
        success: 'Success rate (%)',
        distance: 'Mean distance J of the dog, over the successful runs',
        'k-end': 'Mean time to gather k_end, over the successful runs',
      },
      short: { success: 'success', distance: 'mean J', 'k-end': 'mean k_end' },
      methods: {
        fat: 'FAT',
        reverse: 'proposed (Reverse)',
        exchange: 'proposed (Exchange)',
        jump: 'proposed (Jump)',
        'two-opt': 'proposed (2-opt)',
        exact: 'proposed (exact)',
        'replan-reverse': 're-planning (Reverse)',
        'replan-exchange': 're-planning (Exchange)',
        'replan-jump': 're-planning (Jump)',
        'replan-two-opt': 're-planning (2-opt)',
        'replan-exact': 're-planning (exact)',
        // research (issue 26): Strömbom's dog
        strombom: 'Strömbom',
      },
      // The sweep in the paper's terms (issue 24 item 4): the paper's figure each map is, and which way is better
      figure: { success: 'Figure 12', distance: 'Figure 13' },
      figureTitle: '{figure} of the paper: {title}',
      better: {
        success: 'Brighter (yellow) = more runs succeed: better. Dark purple = fewer: worse.',
        distance:
          'Brighter (yellow) = the dog walks farther: worse. Dark purple = a shorter walk: better. Only the successful runs count.',
        'k-end':
          'Brighter (yellow) = the flock takes longer to gather: worse. Dark purple = sooner: better. Only the successful runs count.',
      },
      scaleLog: 'Colour scale of “{title}”: logarithmic, from {lo} (dark purple) to {hi} (yellow)',
      scale: 'Colour scale of “{title}”: from 0 % (dark purple) to 100 % (yellow)',
      panel: '{title}: {method}',
      grid: '{panel}. Arrow keys move between its cells (N upwards, ρ to the right); each cell’s summary is read out.',
      where: '{method}, N = {n}, ρ = {rho}',
      cell: '{where}: {what}',
      twoParts: '{a}; {b}',
      notRun: 'not run (Held–Karp takes N ≤ 20 only)',
      waiting: 'no run yet',
      running: '{done} of {count} runs done',
      runs: { one: '{count} run, {ok} successful ({pct} %)', other: '{count} runs, {ok} successful ({pct} %)' },
      mean: {
        one: '{name} = {mean} ± {sd} over the {count} successful run',
        other: '{name} = {mean} ± {sd} over the {count} successful runs',
      },
      meanNoSd: {
        one: '{name} = {mean} over the {count} successful run',
        other: '{name} = {mean} over the {count} successful runs',
      },
      noMean: 'no {name}: no successful run',
      tableSummary: 'Every number of the heatmaps as a table',
      tableHead: {
        method: 'method',
        n: 'N',
        rho: 'ρ',
        runs: 'runs',
        successful: 'successful',
        success: 'success (%)',
        distance: 'mean J ± sd',
        kEnd: 'mean k_end ± sd',
      },
    },
  },
};
