// ページの日本語メッセージ（The page's Japanese messages）。キーと {name} のプレースホルダーは en.js と同じでなければ
// なりません（tests/i18n/check.mjs が確かめます）。用語は論文の訳語に合わせています：羊、牧羊犬、群れ、
// 分離・整列・結合、逃避、ゴール、経路設計、巡回セールスマン問題（TSP）、ランダム局所探索（RLS）、反復、誘導。
// 手法名（FAT、RLS、2-opt、Or-opt、Held–Karp）、式番号と記号はそのままです。

// The start-up messages (loading state, failure message) live in ./boot.js, which the page shows before any
// catalogue has loaded; the catalogue takes them from there (www/i18n.js has loaded it before any catalogue).

export default {
  lang: 'ja',
  name: '日本語',
  languageLabel: '言語',
  /** 大きな数の桁区切り：Intl.NumberFormat の既定（12,345）。 */
  groupSeparator: undefined,
  list: { type: 'conjunction', style: 'long' },
  sentenceSeparator: '',
  messages: {
    // load: the loading state and the start-up failure message (www/boot.js, www/main.js).
    boot: globalThis.SHEEPDOG_BOOT_TEXT.ja.boot,
    page: {
      title: '牧羊犬システムの経路設計 — TSP と誘導のデモ',
      description:
        '牧羊犬システムの経路設計：TSP の経路が改善されていく様子と、牧羊犬が羊の群れを誘導する様子を見られます（Rust + WebAssembly）。',
      share: 'リンクをコピー',
      shareTitle:
        'このページのアドレスには、すべての設定とシードが入っています。コピーすれば、同じ実行を共有・再現できます',
      shareUrl: 'この実行へのリンク',
      // 複数の牧羊犬（issue 25）：凡例の行
      legendTeam: '複数の犬：犬とその軌跡をそれぞれの色で描き、番号をそばに示します',
      lessons: 'レッスン',
      // Embedding and the teachers' guide (lessons helper, issue 24).
      embed: '埋め込み',
      embedTitle: 'この実行の <iframe>（地図とその操作、レッスンだけ）。学校の学習サイトに貼り付けられます',
      embedCode: '学習サイトに次のコードを貼り付けてください：',
      embedFrame: '牧羊犬の経路設計',
      embedBad: 'embed = {v} は使えません：1 か 0 を指定してください',
      guide: '先生向けガイド',
      views: '表示の切り替え',
      viewRun: '1 回の実行',
      viewSweep: 'スイープ（4 章）',
      h1: '牧羊犬システムの経路設計',
      settings: 'シミュレーションの設定',
      flock: '群れ',
      eq27: '（式 27）',
      seed: 'シード',
      newSeed: '新しいシード',
      newSeedTitle: '新しい乱数シードを引きます',
      model: 'モデルの解釈',
      dog: '牧羊犬',
      method: '手法',
      compare: 'FAT と提案手法を並べて比べる',
      operator: '経路の解法',
      playback: '再生',
      playTitle: '再生／一時停止（Space）',
      step: '1 ステップ',
      stepTitle: '1 ステップ進めます：フェーズ 1 では RLS を 1 反復、フェーズ 2 では時間を 1 ステップ（→）',
      reset: 'リセット',
      resetTitle: '同じ設定のまま k = 0 に戻します（R）',
      finish: '最後まで実行',
      finishTitle: '両方のフェーズをできるだけ速く最後まで実行します（E）',
      speed: '速さ',
      view: '表示',
      zoomOut: '縮小',
      zoomOutTitle: '縮小（−）',
      zoomIn: '拡大',
      zoomInTitle: '拡大（+）',
      fit: '群れ全体',
      fitTitle: '群れ全体とゴール、軌跡がすべて収まるように表示し続けます（0）',
      follow: '群れを追う',
      followTitle: '群れの中心部と牧羊犬を追って表示します。遠くへはじき飛ばされた羊は外れます（F）',
      progress: '最後まで実行：進み具合',
      stages: 'シミュレーションの画面',
      canvasHint:
        '羊か牧羊犬をクリック（タップ）すると、その詳細を調べられます。地図にフォーカスがあるときは、上下の矢印キーで次／前の羊、D で牧羊犬を選び、Escape で詳細表示を閉じます。',
      side: 'グラフと説明',
      forceLegend: '力の矢印',
      plotWLabel: '経路コスト W を反復回数に対して描いたグラフ',
      plotJLabel: '牧羊犬の移動距離 J をステップ k に対して描いたグラフ',
      legend: '凡例',
      equations: 'この実行の式',
      explain: '何が表示されているの？',
      // Model readings and the stage's badge (lessons helper, issue 24).
      modelExplain: 'モデルの解釈：「lab」と「paper」の意味',
      metric: { phase: 'フェーズ', accepted: '採用', inGoal: 'ゴール内', outcome: '結果', replans: '再計画' },
    },
    html: {
      subtitle:
        'フェーズ&nbsp;1 では、牧羊犬が羊を回る順番を計画します（巡回セールスマン問題の経路を、ランダム局所探索で改善します）。フェーズ&nbsp;2 では、その経路に沿って群れを誘導します。単純な <abbr title="Farthest Agent Targeting：最も遠い個体をねらう">FAT</abbr> の牧羊犬と比べてみましょう。',
      n: '羊の数 <var>N</var>',
      rho: '初期密度 <var>ρ</var>',
      seedHelp: '同じシードなら、同じ群れ・同じ実行になります（<code>sheepdog simulate --seed</code> と同じ）',
      modelHelp:
        '羊の式のいくつかの細部をどう読むか（CLI の <code>--model</code>）。ページは「lab」で始まります。文字どおりに読むと（「paper」、CLI の既定）、FAT の牧羊犬はほとんど誘導を終えられません',
      // Model readings and the stage's badge (lessons helper, issue 24).
      modelExplain: {
        p1: '論文は羊のモデルを式で書いていますが、いくつかの細部は複数の読み方ができます。書かれたとおりに読むと（解釈 <strong>paper</strong>）、羊の群れは勝手に漂い続け、単純な FAT の牧羊犬はほとんど群れをゴールに入れられません。論文の結果とは逆です。',
        p2: 'そこでこのページは解釈 <strong>lab</strong> で始まります。同じモデルの公開プログラムにある 2 つの小さな約束ごと（距離を 3 より小さくは数えない、整列が反対向きに押す）を使います。これで牧羊犬は、論文の報告とほぼ同じ割合で群れをゴールに入れます。そのプログラムが著者自身のものかどうかはわかっていません。',
        p3: 'コマンドライン <code>sheepdog</code> の既定は、文字どおりの解釈のままです（<code>--model paper</code>）。設定の「モデルの解釈」で別の解釈を選ぶか、レッスン<a href="?lesson=literal-fat">「式を文字どおりに読むと FAT の牧羊犬が苦戦するわけ」</a>を試してください。',
      },
      plotW: '経路コスト <var>W</var>(π)（反復ごと、フェーズ 1）',
      plotJ: '牧羊犬の移動距離 <var>J</var>[<var>k</var>]（ステップごと、フェーズ 2）',
      metricStep: 'ステップ <var>k</var>',
      legend: {
        sheep: '羊 <var>x</var><sub>i</sub>',
        gathered: '集めた羊の集合 <var>I</var>（暫定的に誘導中）',
        dest: '暫定の目標地点 <var>x</var><sub>π<sub>ν</sub></sub>（半径 <var>g</var><sub>r</sub>）',
        dog: '牧羊犬 <var>x</var><sub>d</sub> とその軌跡',
        route:
          '計画した経路 S → π → G（破線）。フェーズ 2 では薄く表示：<var>k</var> = 0 の時点の羊の位置で立てた計画です',
        ahead: 'フェーズ 2：これから回る経路（最大で次の 40 匹まで。牧羊犬から、その羊たちの今の位置を通る）',
        replanned:
          '再計画する手法：再計画で順番が変わったあとは、薄い経路はその新しい順番を、その再計画の時点の羊の位置で示します',
        num: 'フェーズ 1：経路 π の中での羊の順番（羊の番号ではありません）',
        goal: 'ゴールの円：中心 G = <var>x</var><sub>g</sub>、半径 <var>g</var><sub>r</sub>',
        start: '牧羊犬の出発点 S = <var>x</var><sub>d</sub>[0]',
      },
      explain: {
        p1: '羊はボイドの規則（分離・整列・結合）に従って動き、牧羊犬から逃げます（式 1〜7）。目標は、牧羊犬の移動をできるだけ少なくして、すべての羊を緑の円の中へ入れることです（式 8）。<var>J</var> は牧羊犬が歩いた道のりの合計です（式 9）。',
        p2: '<strong>フェーズ 1 — 経路設計。</strong>動き出す前に、牧羊犬は羊を回る順番 π を計画します。出発点 S からすべての羊を通ってゴール G へ向かう破線の経路です。その長さ <var>W</var>(π)（式 17・18）を、ランダム局所探索で短くしていきます。ランダムな変更（2 匹の入れ替え、1 匹の移動、区間の反転）を試し、経路が長くならなければ採用します。',
        p3: '<strong>フェーズ 2 — 誘導。</strong>牧羊犬はまず π<sub>1</sub> に近づき（<em>接近</em>）、次に集めた羊 <var>I</var> を経路の次の羊のところへ 1 匹ずつ押していき（<em>収集</em>）、最後に群れ全体を G へ追い込みます（<em>追い込み</em>）。FAT の牧羊犬は、常にゴールから最も遠い羊を追います。',
        p4: '<strong>力と詳細表示。</strong>「力」ボタンを押すと、各羊にはたらく 4 つの力と牧羊犬にはたらく 3 つの力（次のステップの各項）が描かれます。羊か牧羊犬をクリックするか、「個体を調べる」に番号を入力すると、その数値が表示されます。上の「レッスン」メニューでは、問いに答えながら順に学べます。',
        p5: 'キー操作：<kbd>Space</kbd> 再生／一時停止、<kbd>→</kbd> 1 ステップ、<kbd>R</kbd> リセット、<kbd>E</kbd> 最後まで実行。地図の上では <kbd>↑</kbd>／<kbd>↓</kbd> 次／前の羊、<kbd>D</kbd> 牧羊犬、<kbd>Esc</kbd> 詳細表示を閉じる。表示：<kbd>+</kbd>／<kbd>−</kbd> 拡大・縮小、<kbd>Shift</kbd>+<kbd>←</kbd><kbd>↑</kbd><kbd>→</kbd><kbd>↓</kbd> 移動、<kbd>0</kbd> 群れ全体、<kbd>F</kbd> 群れを追う。マウスホイール（またはピンチ）で拡大・縮小、ドラッグで移動もできます。',
      },
    },
    main: {
      title: {
        fat: 'FAT — 最も遠い羊をねらう',
        proposed: '提案手法 — TSP の経路、そして収集',
        replan: '再計画 — 提案手法で、誘導しながら経路を解き直す',
        // research (issue 26): Strömbom's dog
        strombom: 'Strömbom — 集めて追い込む（2014）',
      },
      canvas: {
        fat: 'FAT 手法による誘導：羊、牧羊犬、ゴール、牧羊犬の軌跡',
        proposed: '提案手法による経路設計と誘導：羊、牧羊犬、ゴール、計画した経路、牧羊犬の軌跡',
        replan: '再計画する手法による経路設計と誘導：羊、牧羊犬、ゴール、最後に計画した経路、牧羊犬の軌跡',
        // research (issue 26): Strömbom's dog
        strombom: 'Strömbom の犬による誘導：羊、牧羊犬、ゴール、牧羊犬の軌跡',
      },
      replanNone: 'まだ再計画していません',
      replanned: 'k = {k} で経路を再計画しました（{count} 回目の再計画：より短い順番を描き直しました）',
      replanKept: 'k = {k} の {count} 回目の再計画では順番を変えませんでした（より短い順番がありません）',
      replanKeptLast:
        'k = {k} の {count} 回目の再計画では順番を変えませんでした（より短い順番がありません）。最後に経路を再計画したのは k = {last} です',
      replans: { other: '、再計画 {count} 回' },
      unit: { 'two-opt': 'ラウンド', exact: '求解', rls: '反復' },
      wUnit: { 'two-opt': 'ラウンド', exact: '求解', rls: '反復' },
      success: 'k = {k} で {count} 匹すべてがゴールに入りました',
      censored: 'T = {k} で打ち切り：ゴールに入っていない羊がいます',
      waiting: '経路設計を待っています（{who} は経路を計画しません）',
      kickedSettling:
        '群れが落ち着くまでの間（k = 0 より前）に、羊が 1 匹、配置円の外へ {d, big} 単位はじき飛ばされました。',
      kicked: {
        other: '羊が 1 匹、{count} ステップのうちに {d, big} 単位はじき飛ばされました（k = {k}）。',
      },
      kickedWhy:
        '文字どおりに読むと、羊の運動則の距離の 2 乗に反比例する項（分離の式 4、牧羊犬からの逃避の式 7）には上限がありません。距離がごく近いと、1 ステップで羊が遠くへ飛ばされます。',
      kickedFollowing: '表示は群れを追っているので、その羊は画面から外れています。',
      kickedFitting: '表示はその羊も収まるように広がります。「群れを追う」にすると群れに合わせた表示になります。',
      outside: { other: '表示範囲の外に羊が {count, big} 匹います' },
      speedHelp:
        '1 秒あたりの誘導ステップ数。経路探索は 1 ステップあたり RLS を {it} 反復、または 2-opt を {rounds} ラウンド進めます',
      wPlotEmpty: 'FAT は経路を計画しません',
      jPlotEmpty: '「再生」を押してください',
      jX: 'ステップ k',
      wNote: 'W = {w}（初期 {w0}）',
      seriesLabel: { fat: 'FAT', proposed: '提案手法', replan: '再計画', strombom: 'Strömbom' },
      phase: {
        design: '経路設計',
        fat: 'FAT',
        approach: '接近',
        gather: '収集',
        drive: '追い込み',
        strombom: 'Strömbom',
      },
      outcome: { designing: '設計中', running: '実行中', success: '成功', censored: '打ち切り' },
      progress: 'k = {k, big} / T = {t, big}',
      progressSeconds: 'k = {k, big} / T = {t, big}、残り約 {s} 秒',
      progressMinutes: 'k = {k, big} / T = {t, big}、残り約 {m} 分',
      who: { fat: 'FAT', proposed: '提案手法', replan: '再計画する手法', strombom: 'Strömbom' },
      lineSuccess: '{who}：k = {k} で成功、牧羊犬の移動距離 J = {j}',
      lineCensored: '{who}：打ち切り、牧羊犬の移動距離 J = {j}',
      saved: '経路を計画したことで、FAT の牧羊犬の移動距離を {pct} 減らしました。',
      costMore: '経路を計画したことで、FAT の牧羊犬より移動距離が {pct} 増えました。',
      fatUnfinished:
        'FAT は T = {t} ステップ以内に群れを集められませんでした。提案手法の牧羊犬が終えた k = {kp} の時点（J = {jp}）で、FAT の牧羊犬はすでに J = {jf} 移動していました。',
      stopped: '停止しました：{why}',
      noStart: 'シミュレーションを開始できませんでした：{why}',
      badView: 'リンクの view = "{v}" はこのページの表示（run、sweep）ではありません。1 回の実行を表示します。',
      // 複数の牧羊犬（issue 25）：犬ごとの J、凡例、結果の行
      dogJ: 'J（犬 {j}）',
      legendDog: '犬 {j}',
      lineDogs: { other: '犬ごとの J（{count} 頭）：{list}' },
      lineDog: '犬 {j} {d}',
    },
    render: { scale: { other: '{count} 単位' } },
    plots: { empty: 'まだデータがありません', inset: '拡大' },
    pool: {
      noWorkers: 'このブラウザーでは、wasm モジュール用の Web Worker（モジュールワーカー）を起動できません。',
      workerFailed: 'バックグラウンドのワーカーが失敗しました：{what}',
      noWasm: 'wasm モジュールを読み込めませんでした',
    },
    store: {
      unavailable:
        'このブラウザーはこのページのデータを保存しません（プライベートモードでしょうか）。途中のスイープは再読み込みすると失われます。',
    },
    ui: {
      nHelp: '整数で 1〜{max}（提案手法は {route} まで）',
      nSyntax: 'N は整数で入力してください（1〜{max}）',
      rhoSyntax: 'ρ は正の小数で入力してください（例：{d}）',
      seedEmpty: 'シードが必要です。整数を入力するか、「新しいシード」を押してください',
      budgetSyntax: '{label}は 0〜{max} の整数で入力してください',
      rlsBudget: 'RLS の反復回数',
      restarts: 'リスタート回数（最初の降下のあとのキック）',
      restartsShort: 'リスタート回数',
      rlsGroup: 'RLS の変異（論文の手法）',
      strongGroup: 'より強力な解法',
      speed: '毎秒 {v} ステップ',
      speedMax: '最大',
      play: '▶ 再生',
      pause: '❚❚ 一時停止',
      preset: '論文の例：N = {n}、ρ = {rho}、比較',
      presetHelp: {
        lab: '表 1 と 4 章の設定です：1 つの群れで、FAT の牧羊犬と経路を計画する牧羊犬を並べます（シードはそのまま）。モデルの解釈は「lab」です。地図の「モデル：lab」を見てください。',
        'raw-capped':
          '表 1 と 4 章の設定です：FAT と提案手法を並べ、RLS の Reverse で 10 000 反復。シードはそのまま使います（論文の群れは論文自身の乱数によるものです）。モデルの解釈は「raw + capped」です。文字どおりに読むと、FAT の牧羊犬はこうした実行 50 回のうち 0 回しか誘導を終えられませんが、論文ではほぼすべて成功と報告されています。raw + capped では 50 回中 50 回成功します。',
      },
      refused: '{why} — リンクの値のため、代わりに {used}で実行します。',
      used: {
        n: '既定値の N = {v} ',
        rho: '既定値の ρ = {v} ',
        seed: '新しい乱数シード（{v}）',
        iterations: '既定値の{label} {v} ',
        choice: '既定値の「{label}」',
        speed: '既定値の{speed}',
        compare: '既定の 1 手法',
        all: '既定の設定',
      },
      badSpeed: 'speed = 「{raw}」はスライダーの速さ（毎秒 {speeds} ステップ、または max）のどれでもありません',
      badFlag: '{key} = 「{raw}」は 1 か 0（true か false）で指定してください',
      badPlay:
        'play = 「{raw}」は 1 か 0（true か false）で指定してください — リンクの値のため、一時停止の状態で始めます。',
      badLang: 'lang = 「{raw}」はこのページの言語（{langs}）ではありません — リンクの値のため、{used}で表示します。',
      twice: 'リンクで {key} が {count} 回指定されています（{values}）。最初の値を使います。',
      unknown: { other: 'リンクに、このページが知らない設定があります。無視します：{keys}。' },
      copied: 'リンクをコピーしました',
      copyFallback: '下のリンクをコピーしてください（Ctrl+C）',
      methodHelp: {
        fat: '比較の基準：常にゴールから最も遠い羊を追います',
        proposed: '回る順番を一度だけ計画し（フェーズ 1）、その順番で羊を集めます',
        replan: '提案手法で、誘導しながら、まだ集めていない羊の順番を解き直します（論文の今後の課題）',
        // research (issue 26): Strömbom's dog
        strombom:
          'この分野の標準的な比較手法（Strömbom ら 2014）：群れが広がっているあいだは重心から最も遠い羊を集め、そうでなければ後ろから追い込む。速さは一定で、羊の近くでは止まる',
      },
      replanTitle: '再計画するタイミング（どちらか一方、または両方）',
      replanEvery: 'K ステップごと',
      replanEveryHelp:
        '前回の計画から K ステップたつと再計画します。1〜T = {t}。空欄ならこの条件は使いません（既定値 {k}）',
      replanDrift: '羊が D より遠くへ動いたとき',
      replanDriftHelp:
        'まだ集めていない羊が、前回の計画のときの位置から D より遠くへ動くと再計画します。空欄なら使いません（既定値 {d}）',
      replanFrom: '再計画した経路の出発点',
      replanFromHelp: '再計画では、新しい順番のほうが短いときだけ順番を変えます',
      everySyntax: 'K は 1〜T = {t} の整数のステップ数か、空欄（使わない）にしてください',
      driftSyntax: 'D は正の距離（例：20）か、空欄（使わない）にしてください',
      noTrigger: 'K か D、または両方を指定してください。再計画にはきっかけが必要です（既定値は K = {k}、D = {d}）',
      compareHelp: 'FAT を提案手法と並べます。手法に再計画を選んでいるときは、再計画する手法と並べます',
      dogStart: '牧羊犬の出発点 x_d[0]',
      dogStartHelpR: 'ランダム：シードごとに、羊を配置する円（半径 R_{init} = {r}、式 27）の中から一様に選びます',
      dogStartHelp: 'ランダム：シードごとに、羊を配置する円（半径 R_{init}、式 27）の中から一様に選びます',
      replanOnly: '{key} は再計画する手法（method=replan）にだけ使えます — リンクの値のため、無視します。',
      // 複数の牧羊犬（issue 25）：犬の数と、2 頭以上のときのチームの設定
      dogs: {
        label: '牧羊犬の数 M',
        help: '1 は論文どおりの 1 頭です。2〜{max} 頭は論文を越えた拡張です（複数の犬は今のところ FAT だけ）。2 頭以上にすると、犬が羊を選ぶ方法と、羊が犬を感じる方法の設定が下に出ます。',
        syntax: 'M は 1〜{max} の整数（犬の数）で指定してください',
        teamTitle: '複数の牧羊犬',
        fatDogs: 'FAT の犬のねらい',
        fatDogsHelp:
          '共有：どの犬もゴールからいちばん遠い羊を追います（犬どうしが固まりがちです）。分担：それぞれの犬が、自分にいちばん近い羊たちのうち、いちばん遠い羊を追います',
        flightCombine: '羊が犬から逃げる力',
        flightCombineHelp:
          '和：犬 1 頭ずつが 1 頭のときと同じ強さで押すので、2 頭がそろうと 2 倍の強さになります。平均：その羊に効いている犬たちの平均です',
        rule: { shared: '共有：全員がいちばん遠い羊を追う', partitioned: '分担：それぞれ自分の羊を追う' },
        combine: { sum: 'すべての犬の押す力の和', mean: '効いている犬の平均' },
        teamOnly: '{key} は犬が 2 頭以上（dogs=2〜8）のときだけ使えます — リンクの値のため、無視します。',
        fatOnly:
          'fat_dogs は FAT が走るとき（method=fat、または compare=1）だけ使えます — リンクの値のため、無視します。',
        used: '既定値の M = {v} ',
      },
      // compare view, Strömbom's dog against FAT or the proposed method (issue 26)
      against: {
        label: 'Strömbom の犬と並べる手法',
        fat: 'FAT',
        proposed: '提案手法',
        bad: 'against =「{raw}」は fat か proposed にしてください',
        used: 'FAT（既定）',
        only: 'against は比較表示の Strömbom の犬（method=strombom&compare=1）にだけ使えます — リンクの値のため、無視します。',
      },
      label: {
        model: {
          paper: 'paper：式 1〜7 を文字どおりに',
          raw: 'raw：整列で速度そのものを平均',
          capped: 'capped：羊の 1 ステップは最大 {cap}',
          'raw-capped': 'raw + capped',
          lab: 'lab：距離の下限 3、整列を反転（公開プログラムの慣習）',
          // research (issue 27): the public program's dog
          'lab-dog': 'lab-dog：lab に加え、牧羊犬は羊の 2 だけ後ろを狙い、60 以内の羊の平均から反発する',
        },
        method: {
          fat: 'FAT：最も遠い羊をねらう',
          proposed: '提案手法：TSP の経路、そして収集',
          replan: '再計画：提案手法で、誘導しながら経路を解き直す',
          // research (issue 26): Strömbom's dog
          strombom: 'Strömbom：集めて追い込む（2014）',
        },
        replan_from: {
          destination: '暫定の目標地点（そのまま）、続けて残りの羊',
          dog: '牧羊犬（π_ν が変わることがあります）',
        },
        dog_start_mode: { fixed: '(−30, 50) に固定（表 1 のとおり）', random: 'ランダム（シードごと）' },
        solver: {
          exchange: 'RLS · Exchange',
          jump: 'RLS · Jump',
          reverse: 'RLS · Reverse',
          exact: '厳密解（Held–Karp、N ≤ {max}）',
          'two-opt': '2-opt + Or-opt（反復局所探索）',
        },
      },
      solverHelp: {
        exchange: '順番の中の 2 匹を入れ替えます',
        jump: '1 匹を順番の別の位置へ移します',
        reverse: '経路の一区間を逆向きにします（論文で最も良かった方法）',
        exact: '証明つきの最適解（Held–Karp）、N ≤ {max}',
        'two-opt': '論文の RLS をはるかに上回る強力なヒューリスティック',
      },
    },
    lang: { en: '英語（English）', ja: '日本語' },
    error: {
      out_of_range: {
        n: 'n = {value} は使えません：1〜{max} の整数で指定してください',
        nRoute: 'n = {value} は使えません：経路計画（提案手法）では 1〜{route} の整数で指定してください',
        density: 'density = {value} は使えません：{densityMin}〜{densityMax} の数で指定してください',
        seed: 'seed = {value} は使えません：0〜18446744073709551615 の整数で指定してください',
        iterations: 'iterations = {value} は使えません：0〜{maxIterations} の整数で指定してください',
        restarts: 'restarts = {value} は使えません：0〜{maxRestarts} の整数で指定してください',
        solver: 'solver = {value} は使えません：{solvers} のいずれかを指定してください',
        solverExact:
          'solver = exact は使えません：N = {n} では two-opt か RLS の操作を選んでください。厳密解法（Held–Karp）は表の大きさが N·2^(N−1) になるため、羊 {exact} 匹までです',
        method: 'method = {value} は使えません：{methods} のいずれかを指定してください',
        model: 'model = {value} は使えません：{models} のいずれかを指定してください',
        inspect: 'inspect = {value} は使えません：1〜{n} の羊の番号か "dog" を指定してください',
        replan_every:
          'replan_every = {value} は使えません：1〜{maxSteps} の整数のステップ数で指定してください（T は打ち切り時間）',
        replan_drift: 'replan_drift = {value} は使えません：0 より大きく 1e9 以下の距離で指定してください',
        dog_start_mode: 'dog_start_mode = {value} は使えません：{starts} のいずれかを指定してください',
        // 複数の牧羊犬（issue 25）
        dogs: 'dogs = {value} は使えません：1〜{maxDogs} の整数（犬の数）で指定してください',
        dogsMethod: 'dogs = {value} は使えません：選んだ手法は犬 1 頭だけで走ります。複数の犬は FAT で走ります',
        fat_dogs: 'fat_dogs = {value} は使えません：{rules} のいずれかを指定してください',
        flight_combine: 'flight_combine = {value} は使えません：{combines} のいずれかを指定してください',
        inspectDogs: 'inspect = {value} は使えません：1〜{n} の羊の番号か "dog1"〜"dog{dogs}" を指定してください',
        replan_from: 'replan_from = {value} は使えません：{froms} のいずれかを指定してください',
        max_steps: 'max_steps = {value} は使えません：1〜1000000 の整数で指定してください',
      },
      // 項目名 {field} はリンクと同じ英語の名前のままです。
      invalid: {
        whole: '{field} = {value} は使えません：0〜4294967295 の整数で指定してください',
        whole_list: '{field} = {value} は使えません：整数をカンマで区切って指定してください（例：10,20,30）',
        decimal_list: '{field} = {value} は使えません：小数をカンマで区切って指定してください（例：0.0006,0.001）',
        steps: '{field} = {value} は使えません：1 以上（T 以下）の整数のステップ数で指定してください',
        distance: '{field} = {value} は使えません：正の数の距離で指定してください',
        replan_only: '{field} は再計画の手法（replan-*）にだけ使えますが、手法の一覧にありません',
        empty: '{field} の一覧を空にすることはできません',
        twice: '{field} = {value} が二回指定されています',
        zero: '{field} は 1 以上にしてください',
        no_trigger:
          'replan-* の手法にはきっかけが必要です：replan-every（K）か replan-drift（D）、または両方を指定してください',
      },
    },
    teach: {
      forces: '力',
      forcesTitle: 'すべての羊と牧羊犬にはたらく力（次のステップの各項）を描きます',
      skip: '誘導へ進む',
      skipTitle: '経路探索をすぐに終え（全反復を実行し、コマンドラインと同じ経路になります）、誘導を始めます',
      overlayBad: 'overlay = {v} は使えません：forces か off を指定してください',
      // The dog's names the inspector's box reads as “dog” besides the word itself, | between (lessons helper).
      // The stage's model badge (lessons helper, issue 24).
      model: { badge: 'モデル：{model}', what: 'これはどういう意味？' },
      badLesson: 'レッスンの設定が正しくありません',
      legend: {
        title: '力の矢印',
        sheep: {
          separation: '分離 K_{s1}·v_{i,1}（式 4）',
          alignment: '整列 K_{s2}·v_{i,2}（式 5）',
          cohesion: '結合 K_{s3}·v_{i,3}（式 6）',
          flight: '牧羊犬からの逃避 K_{s4}·v_{i,4}（式 7）',
        },
        sum: 'その合計 v_i：羊の次の一歩（式 3）',
        dog: {
          attraction: '目標の羊への引力 K_{d1}·v_{d1}（式 12）',
          repulsion: '最も近い羊からの斥力 K_{d2}·v_{d2}（式 13）',
          push: '押し出し K_{d3}·v_{d3}（式 14、収集中は式 26）',
        },
        dogSum: 'その合計 v_d：牧羊犬の次の一歩（式 11）',
        sheepHead: '各羊にはたらく力',
        dogHead: '牧羊犬にはたらく力',
        scale:
          '矢印の長さは対数目盛りです。大きさが 10 倍になるごとに {px} px 伸びるので、文字どおりのモデルで生じる 1 ステップ 10 000 単位のはじき飛ばしも、0.5 の押しと並べて画面に収まります。大きさの単位は 1 ステップあたりの距離で、向きは正確です。',
        scaleLabel: '矢印の目盛り',
        all: '{count} 匹すべての羊に矢印を描いています。',
        subset:
          '見やすさのため、{n} 匹のうち {shown} 匹（羊 1、{second}、{third}、… と {count} 匹ごと）に矢印を描いています。どの羊でも、調べればその羊の矢印が見られます。',
        design: '矢印は誘導が始まると（フェーズ 2）表示されます。',
      },
      move: {
        operator: { exchange: 'Exchange', jump: 'Jump', reverse: 'Reverse' },
        what: {
          exchange: 'Exchange は経路の位置 i と j の羊を入れ替えます。',
          jump: 'Jump は位置 i の羊を経路から取り出し、位置 j に来るように入れ直します。',
          reverse: 'Reverse は位置 i から位置 j までの区間を逆向きにたどります。',
        },
        line: '試行 {it}：{op}、位置 i = {i}（羊 {si}）と j = {j}（羊 {sj}）。',
        delta: 'ΔW =',
        kept: '採用：経路は長くなりません',
        rejected: '不採用：経路が長くなります',
        count: 'これまでに {count} 回のうち {kept} 回を採用しました。',
        key: '赤：この試行で消える辺、緑の破線：加わる辺。',
        hint: '速さが毎秒 {max} ステップ以下のときと「1 ステップ」のときは、試行が 1 回ずつ経路の上に描かれます。',
      },
      next: {
        label: '経路の次',
        value: '{pi}：羊 {sheep}（{n} 匹中 {nu} 番目）',
        done: '全員合流',
        tag: '次：{pi} = 羊 {sheep}',
      },
    },
    inspector: {
      title: '個体を調べる',
      pickLabel: '羊の番号（1〜{n}）または「犬」（dog）',
      prev: '前の羊',
      next: '次の羊',
      dog: '牧羊犬',
      close: '閉じる',
      hint: '地図の上の羊か牧羊犬をクリック（タップ）するか、羊の番号を入力してください。地図にフォーカスがあるとき（Tab で移動）：↑／↓ で次／前の羊、D で牧羊犬、Esc で閉じます。',
      numbering:
        '羊には論文と同じく 1〜N の番号がついています。フェーズ 1 で羊の横に出る小さな数字は別のもので、計画中の経路 π の中での順番です。経路が良くなるにつれて変わります。',
      replansNone: 'これまでの再計画：なし（経路は k = 0 で計画したままです）',
      replans: 'これまでの再計画：{count} 回（k = {steps}）',
      replansMore: 'これまでの再計画：{count} 回（k = {steps}、…ほか {more} 回）',
      sheepTitle: '羊 {i}{side}',
      sheepTitleFacts: '羊 {i}{side} — {facts}',
      dogTitle: '牧羊犬{side}',
      // 複数の牧羊犬（issue 25）：どの犬か、その J
      dogTitleOf: '犬 {j}（{m} 頭のうち）{side}',
      dogDistance: '犬 {j} のここまでの移動距離 J',
      side: { fat: '（FAT の実行）', proposed: '（提案手法の実行）', strombom: '（Strömbom の実行）' },
      routePos: '計画した経路の {n} 匹中 {p} 番目（{pi} = この羊）',
      gathered: '集めた群れ I に入っています',
      atStep: '次のステップ：k = {k} から k = {next} へ。k の時点の状態からモデルが計算した値です。',
      position: '位置 x_i[k]',
      dogPosition: '位置 x_d[k]',
      neighbours: '近傍 |S_i|（式 1）',
      neighbourList: 'r_s = {r} 以内：羊 {list}',
      neighbourMore: 'r_s = {r} 以内：羊 {list}、…（ほか {more} 匹）',
      neighbourNone: 'r_s = {r} 以内：なし',
      head: { term: '項', unweighted: '重みなし', weighted: '重みつき（× ゲイン）' },
      sheepTerms: { separation: '分離', alignment: '整列', cohesion: '結合', flight: '牧羊犬からの逃避' },
      dogTerms: { attraction: '目標への引力', repulsion: '最も近い羊からの斥力', push: '押し出し' },
      eq: '式 {n}',
      velocity: '速度 v_i[k]：合計（式 3）',
      velocityCapped: '速度 v_i[k]：合計（式 3）を長さ {cap} までに制限',
      dogVelocity: '速度 v_d[k]：合計（式 11）',
      size: '大きさ {s}',
      vectorSize: '{v}  大きさ {s}',
      target: {
        fat: '羊 {sheep}：t[k]、ゴールから最も遠い羊（式 15）',
        approach: '羊 {sheep}：π₁、経路の最初の羊（ν = 1）',
        gather: '羊 {sheep}：t̃[k]、集めた羊のうち π_ν から最も遠い羊（式 24）',
        drive: '羊 {sheep}：t[k]、ゴールから最も遠い羊（式 15）',
        // research (issue 26): Strömbom's dog
        strombom: '羊 {sheep}：群れの重心 Γ から最も遠い羊',
      },
      nearest: {
        fat: '羊 {sheep}：n[k]、牧羊犬に最も近い羊（式 16）',
        approach: '羊 {sheep}：ñ[k]、I の中で最も近い羊（I が空のあいだは π₁）（式 25）',
        gather: '羊 {sheep}：ñ[k]、集めた羊のうち牧羊犬に最も近い羊（式 25）',
        drive: '羊 {sheep}：n[k]、牧羊犬に最も近い羊（式 16）',
        // research (issue 26): Strömbom's dog
        strombom: '羊 {sheep}：犬に最も近い羊（停止の判定）',
      },
      targetLabel: '目標',
      nearestLabel: '最も近い羊',
      pushLabel: '押し出しの基準点',
      pushPoint: {
        goal: '{v}：ゴール x_g（式 14）',
        route: '{v}：x_{πν}、経路の次の羊の位置（式 26）',
        strombom: '{v}：犬が向かう点',
      },
      // research (issue 26): Strömbom's dog
      strombom: {
        collect: '集める：重心 Γ から f(N) = {f} より遠い羊がいるので、犬はその羊の r_a 後ろの点へ向かう',
        drive:
          '追い込む：すべての羊が重心 Γ から f(N) = {f} 以内なので、犬はゴールと反対側、重心の r_a·√N 後ろの点へ向かう',
        collectStopped: '集める（f(N) = {f}）が、犬が羊から 3·r_a 以内にいるので、このステップでは動かない',
        driveStopped: '追い込む（f(N) = {f}）が、犬が羊から 3·r_a 以内にいるので、このステップでは動かない',
      },
      phase: 'フェーズ：{phase}',
      phaseNu: 'フェーズ：{phase}、ν = {nu}',
      phaseAllJoined: 'フェーズ：{phase}、ν = {nu}（全員合流）',
      join: {
        none: 'このステップでは合流判定はありません（FAT、またはすべての羊が合流済み）。',
        capture: '捕捉判定（式 19）：牧羊犬から π₁ までの距離 = {d}、r_d = {r}：まだ r_d 以内ではありません',
        capturePassed:
          '捕捉判定（式 19）：牧羊犬から π₁ までの距離 = {d}、r_d = {r}：r_d 以内なので、このステップで π₁ が I に加わります',
        gather:
          '収集判定（式 21）：集めた羊のうち π_ν から最も遠い羊（羊 {who}）までの距離は {d}、g_r = {r}：まだ全員が g_r 以内ではありません',
        gatherPassed:
          '収集判定（式 21）：集めた羊のうち π_ν から最も遠い羊（羊 {who}）までの距離は {d}、g_r = {r}：全員が g_r 以内なので、このステップで π_ν が I に加わります',
      },
      noForces: '力は誘導が始まると（フェーズ 2）表示されます。フェーズ 1 ではまだ何も動きません。',
      waitingDog: '経路を計画しているあいだ、牧羊犬は出発点 S で待っています。',
    },
    equations: {
      intro:
        '画面の手法に対応する論文の式です（番号は論文どおり）。いま描かれている行が強調されます：力の矢印の行は枠線、詳細表示の行は塗りつぶしです。',
      groups: {
        sheep: '各羊（2.1 節）',
        goal: 'ゴールとコスト（2.2 節）',
        dog: '牧羊犬の制御則（2.3 節）',
        fat: 'FAT：牧羊犬がどの羊を見るか',
        route: 'フェーズ 1：経路（3.1 節）',
        proposed: 'フェーズ 2：経路に沿った収集（3.2 節）',
      },
      words: {
        e1: '羊 i の近傍：r_s 以内にいるほかのすべての羊',
        e2: '羊は自分の速度の分だけ進みます',
        e3: 'その速度：4 つの力にそれぞれのゲインを掛けたもの',
        e4: '分離：近くの仲間から離れる（1 / 距離²）',
        e5: '整列：1 ステップ前の仲間の進行方向にそろえる',
        e6: '結合：仲間の方へ寄る',
        e7: '逃避：牧羊犬から離れる（1 / 距離²）',
        e8: '成功：すべての羊がゴールから g_r 以内',
        e9: 'J：牧羊犬が歩いた道のりの長さ',
        e10: '牧羊犬は自分の速度の分だけ進みます',
        e11: 'その速度：3 つの引力と斥力にそれぞれのゲインを掛けたもの',
        e12: '目標の羊への引力',
        e13: '最も近い羊からの斥力（1 / 距離²）',
        e14: '押し出し：ゴールと反対側へ回り、羊をゴールへ追い込む',
        e15: '目標：ゴールから最も遠い羊',
        e16: '最も近い羊：牧羊犬にいちばん近い羊',
        e17: 'W：計画した経路 S → π₁ → … → π_N → G の長さ',
        e19: '捕捉判定：牧羊犬が経路の最初の羊に着いた（ν = 1）',
        e21: '収集判定：集めた羊がすべて経路の次の羊 π_ν から g_r 以内にいる',
        e24: '収集中の目標：集めた羊のうち π_ν から最も遠い羊',
        e25: '収集中の最も近い羊：集めた羊のうち牧羊犬にいちばん近い羊',
        e26: '収集中の押し出し：π_ν と反対側へ回り、群れを π_ν へ追い込む',
      },
      modelNote: {
        alignmentRaw: 'この実行のモデル解釈：式 5 では、単位ベクトルではなく仲間の速度そのものを平均します',
        stepCap: 'この実行のモデル解釈：羊の 1 ステップの長さは最大 {v} に制限されます',
        settleWithoutDog: 'この実行のモデル解釈：k = 0 より前に群れが落ち着くあいだ、牧羊犬は羊を追い払いません',
        // The reading lab's two options (lessons helper, issue 24).
        distanceFloor: 'この実行のモデル解釈：距離は最小でも {v} として数えます',
        alignmentSign: 'この実行のモデル解釈：整列の力に {v} を掛けます（仲間の進む向きと反対）',
        otherKey: 'この実行のモデル解釈：{key} = {value}',
      },
      symbols:
        '記号：x_i[k] はステップ k の羊 i、x_d は牧羊犬、x_g はゴール、π は計画した順番、I は集めた羊、ν はいま集めている経路上の位置（π_ν はそこにいる羊）です。',
    },
    // Lessons (www/lesson.js, www/lessons/): the runner, then each lesson; placeholders are filled from the page.
    lesson: {
      none: 'レッスンを選んでください…',
      heading: 'レッスン：{title}',
      count: 'ステップ {i} / {n}',
      predict: 'まず予想しましょう：',
      reveal: '答えを見る',
      hide: '答えを隠す',
      task: 'やること：',
      done: 'できました ✓',
      doIt: '代わりにやって',
      waiting: '待っています…',
      back: '◀ 戻る',
      next: '次へ ▶',
      finish: 'レッスンを終える',
      leave: 'レッスンをやめる',
      steps: 'レッスンのステップ',
      correct: 'これが正解です',
      details: '論文の記号で',
      unknown: 'lesson = {name} は使えません：{names} のいずれかを指定してください',
      unknownStep: 'lesson_step = {step} は使えません：このレッスンのステップは 1〜{count} です',
      overridden: 'レッスン {id} は {list} を使います：リンクのこれらの値は使いません',
      place: {
        inspector: { side: '右側', below: 'ページの下の方' },
      },
    },
    lessons: {
      'one-sheep': {
        notice:
          '羊の一歩は 4 つの力の和であること。落ち着いた群れでは分離と結合がつり合うこと。仲間のいない羊は牧羊犬から逃げるだけであること。牧羊犬が近づくと逃避の力が急に大きくなること。',
        title: '1 匹の羊の動き方：4 つの力',
        goal: '羊を動かすもの、つまり 4 つの力の足し算を見てみましょう。',
        s1: {
          text: 'どの羊も、4 つの力を足し合わせた分だけ動きます。分離は近くの仲間とぶつからないようにし、整列は仲間が進む向きにそろえ、結合は仲間の方へ引き寄せ、逃避は牧羊犬から遠ざけます。地図の色つきの矢印がこの力です（色は凡例を見てください）。太い濃い矢印はその合計で、羊が次に進む一歩です。羊 2 は地図上で輪に囲まれています。その数値は{where}の詳細表示に出ています。',
          details:
            '4 つの項の和が式 3 です：分離は式 4、整列は式 5、結合は式 6、牧羊犬からの逃避は式 7。近傍の仲間とは、r_s = 20 以内にいる羊です（式 1）。',
          prompt:
            '羊 2 の近傍の仲間は {neighbours} 匹です。4 本の矢印のうち 2 本は、長さがほぼ同じで向きが反対です。どの 2 本でしょうか。',
          choices: {
            c1: '分離と結合',
            c2: '整列と逃避',
            c3: '結合と逃避',
          },
          answer:
            '分離と結合です。詳細表示の「重みつき」の列で大きさを比べてみてください。牧羊犬が動き出す前に群れは落ち着きます。羊は、離れようとする力と集まろうとする力がつり合うまで広がります。',
        },
        s2: {
          text: '次に、青い整列の矢印を見てください。',
          details:
            '式 5 は仲間の進行方向を単位ベクトルとして平均し、ゲイン K_{s2} = 0.5 を掛けます。このページの解釈「lab」では、さらに力の向きを反対にします（符号 −1。このモデルの公開プログラムと同じ）。そのため青い矢印は仲間の進む向きと反対を指します。',
          prompt: 'ほとんどの羊で、整列の力の大きさは同じです（詳細表示の「重みつき」）。なぜでしょうか。',
          choices: {
            c1: '羊がみな同じ速さで動いているから',
            c2: 'モデルは仲間の進む向きだけを平均し、速さは見ないから',
            c3: '偶然',
          },
          answer:
            'モデルは仲間の進む向きを、それぞれ長さ 1 の矢印として平均し、決まった量を掛けます。向きがそろっていれば、群れがどんなにゆっくり動いていても、力の大きさはいつも同じです。それが誘導にどう響くかは、レッスン「FAT の牧羊犬が苦戦するわけ」で見られます。',
        },
        s3: {
          text: '今度は羊 1 が輪で囲まれています。まわりの破線の円は、羊 1 が仲間を「見る」ことのできる範囲です。',
          details: '円の半径は r_s = 20 です（式 1）。仲間がいないときの式 4〜6 の平均はゼロとして扱います。',
          prompt: '羊 1 の円の中には、ほかの羊が {neighbours} 匹います。4 つの力のうち、どれを受けているでしょうか。',
          choices: {
            c1: '4 つすべて',
            c2: '牧羊犬からの逃避だけ',
            c3: 'どれも受けない',
          },
          answer:
            '逃避だけです。近くに仲間がいないので、分離・整列・結合は反応する相手がなく、ゼロになります。そのため、合計の矢印は逃避の矢印と同じです。',
        },
        s4: {
          text: '牧羊犬は群れの上にある S から出発します。牧羊犬が近づいてくるにつれて、いちばん近い羊たちのピンク色の逃避の矢印がどう変わるか見てください。',
          details:
            '式 7 はゲイン K_{s4} = 500 を距離の 2 乗で割ります：500 / 10² = 5、500 / 5² = 20。解釈「lab」では、距離を 3 より小さくは数えません。',
          task: 'k = 40 になるまで「1 ステップ」を押してください（「再生」してから「一時停止」でもかまいません）。',
          prompt: '牧羊犬と羊の距離が半分になると、逃避の力は何倍になるでしょうか。',
          choices: {
            c1: '2 倍',
            c2: '4 倍',
            c3: '変わらない',
          },
          answer:
            '4 倍です。力は 1 ÷（距離 × 距離）のように大きくなります。10 単位離れた牧羊犬は羊を 1 ステップあたり 5 単位押し、5 単位まで近づくと 20 単位押します。',
        },
      },
      'literal-fat': {
        notice:
          '同じ式でも読み方が複数あり、読み方によって牧羊犬が成功するかどうかが変わること。モデルはどう読んだかを明示する必要があること。文字どおりに読むと、整列のせいで群れが離れていくこと。',
        title: '式を文字どおりに読むと FAT の牧羊犬が苦戦するわけ',
        goal: '論文の式を書かれたとおりに読むと単純な FAT の牧羊犬が失敗することを確かめ、その原因となる力を見つけ、このページのふだんの解釈「lab」では成功することを見てみましょう。',
        s1: {
          text: 'FAT（farthest agent targeting：最も遠い個体をねらう）の牧羊犬は、常にゴールから最も遠い羊の後ろに回り込み、ゴールへ押し戻します。論文では、これでほぼ毎回うまくいくと報告されています。この実行では論文の式を書かれたとおりに使い（モデルの解釈「paper」）、羊は 30 匹です。',
          details: 'FAT は式 11〜16 です。文字どおりの解釈は、コマンドラインの既定 --model paper です。',
          task: '「最後まで実行」を押してください。',
          prompt: 'この牧羊犬は、制限時間の 10 000 ステップ以内に 30 匹すべてを緑のゴールの円に入れられるでしょうか。',
          choices: {
            c1: 'はい',
            c2: 'いいえ',
          },
          answer:
            'いいえ。実行はステップ {k} で止まり、ゴールに入った羊は 30 匹中 {inGoal} 匹でした。ページは「{outcome}」と表示します。仕事が終わる前に時間切れになったという意味です。牧羊犬は J = {J} 単位歩きました。',
        },
        s2: {
          text: '今度は力の矢印を表示して、もう一度実行します。牧羊犬から遠く離れた群れの、青い整列の矢印を見てください。',
          details:
            '文字どおりに読むと、式 5 は単位ベクトルを平均して K_{s2} = 0.5 を掛けます。同じ向きに進む群れは、速さに関係なく 1 ステップあたり 0.5 単位ずつ自分で進みます。',
          task: 'k = 60 になるまで「1 ステップ」を押してください。',
          prompt:
            '牧羊犬から遠い羊の群れを探してください。牧羊犬が遠くにいるのに、どの力が群れを動かし続けているのでしょうか。',
          choices: {
            c1: '牧羊犬からの逃避',
            c2: '整列',
            c3: '結合',
          },
          answer:
            '整列です。文字どおりに読むと、モデルは仲間の進む向きだけを平均します。そのため、同じ向きに進む群れは、牧羊犬がどれだけ遠くても、どれだけゆっくり動いていても、同じ強さで自分を押し続けます。群れどうしが離れていく速さに、1 匹の牧羊犬では集めるのが追いつきません。',
        },
        s3: {
          text: 'モデルの解釈を、このページのふだんの解釈「lab」にしました。このモデルの公開プログラムにならって、2 か所を変えています。力の計算で距離を 3 より小さくは数えないことと、整列が反対向きに押すことです。どちらも論文の式には書かれていません。論文のシミュレーションがしていたことの推測なので、ページはいつも使っている解釈の名前を表示します。',
          details:
            '解釈「lab」：距離の下限 3、整列の符号 −1（式 5）。argyili/shepherding-public と同じです（著者のコードかどうかはわかっていません）。コマンドラインでは --model lab。',
          task: '「最後まで実行」を押してください。',
          prompt: '同じ群れ、同じ牧羊犬です。今度は FAT で 30 匹すべてをゴールに入れられるでしょうか。',
          choices: {
            c1: 'はい',
            c2: 'いいえ',
          },
          answer:
            '実行はステップ {k} で「{outcome}」となり、ゴールに入った羊は 30 匹中 {inGoal} 匹、牧羊犬が歩いたのは J = {J} 単位でした。文字どおりの解釈では {J1} 歩きました。',
        },
      },
      operators: {
        notice:
          'コンピュータは小さなランダムな変更を試し、良いものだけを残すことで計画を改善できること。変更の種類によって結果が違うこと。1 回の試行だけではどれが最良かは言えないこと。',
        title: 'Reverse、Exchange、Jump：経路の計画',
        goal: 'コンピュータが 1 回の試行ごとに牧羊犬の経路を良くしていく様子を見てから、経路を変える 3 つの方法を同じ群れで比べましょう。まず経路の長さ、次に牧羊犬が歩く距離です。',
        s1: {
          text: 'フェーズ 1：動き出す前に、牧羊犬は羊を回る順番を計画します。出発点 S からすべての羊を通ってゴール G に至る経路（破線）です。コンピュータはでたらめな順番から始めて、小さなランダムな変更を 1 回ずつ試します。経路が長くならない変更は採用されます。この遅い速さでは、ページが試行を 1 回ずつ描きます。太い赤い線は取り除かれる線、緑の破線は加わる線で、地図の上の行には経路がどれだけ変わるかと、その試行が採用されたかどうかが出ます。',
          details:
            '経路の長さは W(π) です（式 17〜18）。探索はランダム局所探索（RLS）で、変化 ΔW ≤ 0 の試行が採用されます。',
          task: '試行が 10 回になるまで「1 ステップ」を押してください。',
          prompt:
            'この実行の変更は Exchange で、順番の中の 2 匹を入れ替えます。10 回の試行のうち、いくつが採用されるでしょうか。',
          choices: {
            c1: 'ほとんど',
            c2: '半分くらい',
            c3: 'ほんの少し',
          },
          answer:
            'あなたの画面では、ここまでの {tries} 回のうち {kept} 回が採用されました。順番がまだでたらめなうちは、多くの入れ替えが役に立ちます。経路が良くなるほど、ランダムな変更で短くするのは難しくなります。探索が進むにつれて数がどう増えるか、見続けてください。',
        },
        s2: {
          text: '変更には 3 種類あります。Exchange は 2 匹を入れ替え、Jump は 1 匹を順番の別の位置へ移し、Reverse は経路の一区間を逆向きにします。どれも同じ群れ、同じでたらめな初めの順番から 10 000 回試します。この実行は Exchange です。',
          details: 'W は k = 0 の羊の位置での式 17、牧羊犬の移動距離 J は式 9 です。',
          task: '「最後まで実行」を押して、W（経路の長さ、フェーズ 1）と J（牧羊犬が歩いた距離、フェーズ 2）をメモしてください。',
          prompt: '3 つの変更のうち、どれがいちばん短い経路を計画するでしょうか。予想を書いておきましょう。',
          choices: {
            c1: 'Exchange',
            c2: 'Jump',
            c3: 'Reverse',
          },
          answer:
            'Exchange の経路は W = {W}、牧羊犬が歩いたのは J = {J} でした。次の 2 つのステップでほかの変更を試し、最後のステップで予想と比べます。',
        },
        s3: {
          text: '同じ群れを、今度は Jump で計画します。',
          task: '「最後まで実行」を押してください。',
          prompt: 'Jump の経路は、Exchange（W = {W1}）より短いでしょうか、長いでしょうか。',
          choices: {
            c1: '短い',
            c2: '長い',
          },
          answer: 'Jump の経路は W = {W}、Exchange は {W1} でした。牧羊犬が歩いたのは J = {J} です。',
        },
        s4: {
          text: '最後に Reverse です。',
          details:
            '論文の例（式 28〜30）では Reverse の経路がいちばん短くなりました。1 つの群れは 1 回の試行にすぎません。論文の図は多くの試行の平均です。',
          task: '「最後まで実行」を押してください。',
          prompt: '予想は当たりましたか。この群れでいちばん短い経路を計画したのはどの変更でしょうか。',
          answer:
            'この群れでは、Exchange が W = {W1}、Jump が W = {W2}、Reverse が W = {W} でした（牧羊犬が歩いたのは J = {J}）。区間を逆向きにすると経路の線が 2 本消えて 2 本加わるので、1 回の試行で交差した 2 本の線をほどけます。入れ替えでは一度に最大 4 本の線が変わります。別の群れでは別の変更が勝つこともあります。だから論文は多くの群れで試しています。',
        },
      },
      gathering: {
        notice:
          '経路を計画する牧羊犬は、経路に沿って羊を 1 匹ずつ集め、いつも群れのいちばん遅れた羊の後ろに回り、最後に群れ全体をゴールへ追い込むこと。',
        title: '一歩ずつ見る収集：牧羊犬の群れと経路',
        goal: '経路を計画する牧羊犬を追いましょう。最初の羊を捕まえ、経路の次の羊のところへ群れを連れていき、最後に全員をゴールへ追い込みます。',
        s1: {
          text: 'この牧羊犬は、10 匹の羊を回る計画した経路に従います。この遅い速さでは、フェーズ 1 の計画にしばらく時間がかかります。',
          details: '3.2 節の提案手法：まず経路 π を計画し（フェーズ 1）、次にそれをたどります（フェーズ 2）。',
          task: '「誘導へ進む」を押してください。計画がすべての試行を一度に終え、誘導が始まります。',
        },
        s2: {
          text: '牧羊犬はまず経路の最初の羊へ走ります（紫の輪。まわりの紫の破線の円は、牧羊犬が捕まえられる距離です）。{where}の詳細表示には牧羊犬の数値が出ていて、その羊まであとどれだけ離れているかもわかります。',
          details:
            'ν = 1、接近：牧羊犬は π₁ へ走ります。捕捉判定は式 19 で、牧羊犬から π₁ までの距離を r_d = 30 と比べます。',
          task: '牧羊犬の群れが 1 匹になるまで（地図の上に |I| = 1）「1 ステップ」を押してください。',
          prompt: '牧羊犬がその最初の羊に十分近づくと、どうなるでしょうか。',
          choices: {
            c1: '牧羊犬が止まる',
            c2: 'その羊が牧羊犬の群れに加わり、牧羊犬は経路の次の羊へ向かう',
            c3: '実行が終わる',
          },
          answer:
            'その羊が牧羊犬の群れに加わります（黄色に変わります）。群れはいま {gathered} 匹で、次の集合場所は {next} です（地図の上の「経路の次」）。',
        },
        s3: {
          text: '今度は牧羊犬が群れ全体を経路の次の羊の方へ押していきます。群れのすべての羊がその羊に十分近づくと、その羊も群れに加わり、牧羊犬はさらに次へ向かいます。詳細表示には、群れのいちばん遅れた羊が集合場所からどれだけ離れているかが出ています。',
          details:
            '収集：牧羊犬は集めた群れ I を π_ν の方へ追い込みます（押し出しは π_ν と反対側から。式 26）。収集判定は式 21：I のすべての羊が π_ν から g_r = 20 以内。牧羊犬は t̃[k]（式 24、詳細表示の「目標」）の後ろに回ります。',
          task: '群れが 3 匹になるまで（|I| = 3）「1 ステップ」を押してください。',
          prompt: '収集中、牧羊犬はどの羊の後ろに回り込むでしょうか。',
          choices: {
            c1: 'ゴールから最も遠い羊',
            c2: '群れの中で集合場所から最も遠い羊',
            c3: '牧羊犬にいちばん近い羊',
          },
          answer:
            '群れの中で集合場所から最も遠い羊です。詳細表示ではこれを「目標」と呼んでいます。こうして群れは、まだゴールではなく経路の次の羊の方へまとめて押されます。',
        },
        s4: {
          text: '残りの経路も同じように、1 匹ずつ進みます。',
          details: '追い込みのフェーズは単純な FAT です（式 14〜16）。',
          task: '「最後まで実行」を押してください。',
          prompt: '10 匹すべてが群れに加わると、牧羊犬はどうするでしょうか。',
          choices: {
            c1: '止まる',
            c2: 'FAT の牧羊犬のように、群れ全体をゴールへ追い込む',
            c3: '新しい経路を計画する',
          },
          answer:
            'FAT の牧羊犬のように、群れ全体をゴールへ追い込みます（フェーズ「追い込み」）。この実行はステップ {k} で「{outcome}」となり、牧羊犬が歩いたのは J = {J} でした。',
        },
      },
      'flock-size': {
        notice: '群れが大きく、広く散らばっているほど、計画の効果が大きいこと。',
        title: '群れの大きさと広がり：経路の計画が役立つのはいつ？',
        goal: '小さく密集した群れと、大きく散らばった群れで、FAT の牧羊犬と経路を計画する牧羊犬を比べましょう。',
        s1: {
          text: '2 つの画面に同じ 10 匹の群れを表示しています。羊は密集しています（はじめは半径 {r} の円の中に散らばっています）。一方の画面は FAT の牧羊犬、もう一方は経路を計画する牧羊犬です。',
          details: '密度 ρ = 0.0014。円の半径は R_init = √(N / πρ) です（式 27）。',
          task: '「最後まで実行」を押してください。',
          prompt: 'どちらの牧羊犬の移動距離が短いでしょうか。',
          choices: {
            c1: 'FAT',
            c2: '経路を計画する牧羊犬',
            c3: 'だいたい同じ',
          },
          answer: 'あなたの画面では、経路を計画する牧羊犬が J = {Jp}、FAT の牧羊犬が J = {Jf} 歩きました。',
        },
        s2: {
          text: '今度は 50 匹が薄く散らばっています（半径 {r} の円）。',
          details: 'N = 50、ρ = 0.0006（式 27）。',
          task: '「最後まで実行」を押してください。',
          prompt: 'それぞれの牧羊犬は、密集した 10 匹のときの何倍くらい歩くでしょうか。',
          answer:
            'FAT は J = {Jf}（10 匹のとき {Jf1}）、経路を計画する牧羊犬は J = {Jp}（10 匹のとき {Jp1}）でした。割り算でそれぞれ何倍かを求めてみましょう。群れが大きく、まばらなほど、計画で節約できる距離は大きくなります。',
        },
      },
    },
    // The teachers' guide, ?view=guide: www/guide.js (issue 24).
    guide: {
      title: '牧羊犬の経路設計：先生向けガイド',
      intro:
        'ページには短いレッスンが 5 つあり、それぞれ数ステップです。生徒はまず予想し、モデルを動かして、答えを画面から読み取ります。下の数値はすべてページが表示する値です（ページのテストで確かめています）。「（画面で）」は生徒が自分で読み取る数値です。',
      print: 'このガイドを印刷',
      back: 'ページに戻る',
      lessonsHead: 'レッスン',
      goal: 'ねらい',
      length: '長さ',
      lengthValue: '{steps} ステップ、約 {minutes} 分',
      link: 'リンク',
      notice: '生徒に気づいてほしいこと',
      stepHead: 'ステップ {i}',
      task: 'やること：',
      question: '問い：',
      correct: '正解：{choice}',
      answer: '答え：',
      onScreen: '（画面で）',
      keysHead: '先生がリンクに入れられる設定',
      keysIntro:
        'ページのアドレスにはすべての設定が入っています。「リンクをコピー」でコピーできます。使えない値はページ上のメッセージで知らせ、黙って置き換えることはありません。キー：',
      keyCol: 'キー',
      meaningCol: '意味',
      exampleCol: '例',
      keys: {
        n: '羊の数 N',
        rho: '初期密度 ρ（はじめの群れの広がり方）',
        seed: 'ランダムな群れ：同じシードなら同じ群れ・同じ実行になります',
        model:
          'モデルの解釈：lab（ページの既定）、paper（式を文字どおりに。コマンドラインの既定）、raw、capped、raw-capped',
        method: '牧羊犬：fat、proposed（経路を計画する）、replan',
        operator: '経路の計画のしかた：reverse、exchange、jump と、より強い解法',
        iterations: '経路探索の試行回数（論文では 10 000）',
        compare: '1：FAT と経路を計画する牧羊犬を並べて表示',
        speed: '1 秒あたりのステップ数、または max',
        play: '1：すぐに再生を始める',
        overlay: 'forces：力の矢印を描く',
        inspect: '羊の番号、または dog：その個体の詳細表示を開く',
        lesson: 'レッスンを始める：one-sheep、literal-fat、operators、gathering、flock-size',
        lesson_step: 'レッスンをこのステップから始める（1、2、…）',
        lang: 'en または ja',
        embed: '1：地図とその操作、レッスンだけを表示（学習サイト向け）',
        view: 'sweep：論文の評価（図 12 と図 13）',
      },
      offlineHead: 'ネットワークなしで使う',
      offline: {
        p1: 'ページはコンピュータに入っていればネットワークを使いません。読み込むものはすべて自分のフォルダにあります。',
        p2: '<strong>1 つのファイルで：</strong><code>make dist</code> で <code>dist/sheepdog.html</code> ができます。ディスクから直接開ける 1 つのファイルです（ダブルクリックするか、USB メモリにコピーします）。',
        p3: '<strong>フォルダで：</strong><code>make dist</code> では <code>dist/site/</code> もできます。学校のウェブサーバーにコピーするか、ローカルのウェブサーバーで開きます（<code>make serve</code> はこのフォルダを http://127.0.0.1:8000/ で配信します）。',
      },
      embedHead: '学習サイトへの埋め込み',
      embedText:
        'ページの「埋め込み」ボタンで、画面の実行の <iframe>（embed=1）が得られます。地図とその操作、レッスンだけで、ページのほかの部分は表示しません。例：',
    },
    sweep: {
      title: '論文の評価：N × ρ のスイープ',
      intro:
        '各セル（N, ρ）で、論文の 4 章やコマンドラインの sheepdog sweep と同じく、すべての手法を同じ試行の群れで実行します。実行はバックグラウンドのワーカーで行われ、マップはセルごとに埋まっていきます。',
      settings: 'セル、手法、試行',
      fields: {
        n: { label: '群れの大きさ N', help: 'カンマ区切り、例：10,20,30（CLI の --n）' },
        rho: { label: '初期密度 ρ', help: 'カンマ区切り、例：0.0006,0.001（--rho）' },
        trials: { label: 'セル・手法ごとの試行回数', help: '試行 t では、どの手法も同じ群れを使います（--trials）' },
        seed: { label: '基本シード', help: '各試行のシードはここから導かれます（--seed）' },
        model: {
          label: 'モデルの解釈',
          help: '式 1〜7 をどう読むか（--model）。このページは論文の図が成り立つ lab を使います。CLI の既定は文字どおりの解釈 paper です',
        },
        'max-steps': {
          label: 'T：打ち切り時間',
          help: 'このステップ数で終わらない実行は失敗とみなします（--max-steps）',
        },
        iterations: { label: 'RLS の反復回数', help: 'Reverse、Exchange、Jump に使います（--iterations）' },
        switch: { label: '切り替えの規則', help: 'Operation B を始めるタイミング（--switch）' },
        nearest: { label: '最も近い羊の範囲', help: 'Operation A の「最も近い羊」をどの羊から選ぶか（--nearest）' },
        'dog-start': {
          label: '牧羊犬の出発点',
          help: 'fixed：表 1 の (−30, 50)。random：試行ごとに、羊を配置する円の中から一様に選びます（--dog-start）',
        },
        'replan-every': {
          label: 'K ステップごとに再計画',
          help: '空欄ならこの条件は使いません。両方空欄なら K = 100、D = 20 です（--replan-every）',
        },
        'replan-drift': {
          label: '羊が D より遠くへ動いたら再計画',
          help: '空欄ならこの条件は使いません（--replan-drift）',
        },
        'replan-from': { label: '再計画した経路の出発点', help: '暫定の目標地点（そのまま）か牧羊犬（--replan-from）' },
        workers: {
          label: 'ワーカー数',
          help: 'スイープを実行するバックグラウンドのスレッド数。このコンピューターのコア数は {cores}、1〜{max} で指定します',
        },
      },
      methodsLegend: '手法（--methods）',
      methods: {
        fat: 'FAT（最も遠い羊をねらう）',
        reverse: '提案手法、RLS Reverse',
        exchange: '提案手法、RLS Exchange',
        jump: '提案手法、RLS Jump',
        'two-opt': '提案手法、2-opt + Or-opt',
        exact: '提案手法、厳密解（Held–Karp、N ≤ 20）',
        'replan-reverse': '再計画、RLS Reverse',
        'replan-exchange': '再計画、RLS Exchange',
        'replan-jump': '再計画、RLS Jump',
        'replan-two-opt': '再計画、2-opt + Or-opt',
        'replan-exact': '再計画、厳密解（N ≤ 20）',
        // research (issue 26): Strömbom's dog
        strombom: 'Strömbom（集めて追い込む）',
      },
      replanLegend: '再計画（再計画する手法のとき）',
      dogStart: { fixed: '固定 (−30, 50)、表 1', random: '試行ごとにランダム' },
      replanFrom: { destination: '暫定の目標地点', dog: '牧羊犬' },
      more: 'そのほかの設定',
      newSeed: '新しいシード',
      run: 'スイープを実行',
      resume: { other: '続ける（残り {count} 回）' },
      finished: 'スイープ完了',
      cancel: '中止',
      clear: '最初からやり直す',
      clearTitle: 'この設定で終わった実行を捨てて、何もない状態から始めます',
      download: 'CSV をダウンロード',
      downloadTitle:
        'この設定でコマンド sheepdog sweep が書き出す行です。終わる前は、完了したセルの行だけです（CLI はこのファイルから再開できます）',
      open: 'CSV を開く…',
      openTitle: '任意の実行 CSV（たとえばコマンド sheepdog sweep が書き出したもの）のヒートマップを描きます',
      published: '公開済みの結果',
      publishedColon: '公開済みの結果：',
      publishedOpen: '表示',
      // The sweep in the paper's terms (issue 24 item 4)
      figures: '論文の図',
      figuresHelp:
        '図 12（成功率）と図 13（移動距離 J）のヒートマップ。{model} 解釈で実行済みの結果（{path}）から描きます。',
      back: 'このスイープに戻る',
      mapsSweep: 'このスイープのヒートマップ',
      mapsFile: '{name} のヒートマップ：{count} 回の実行（{describe}）',
      command: 'コマンドラインで同じ行を得るには：',
      progress: '進み具合',
      status: {
        idle: { other: '実行するのは {count} 回です。「スイープを実行」を押してください。' },
        invalid: '上の設定を直すと、このスイープが表示されます。',
        running: '{count} 回中 {done} 回が完了',
        stopped: '停止中：{count} 回中 {done} 回が完了しています。「続ける」で残りを実行します。',
        done: '完了：{count} 回すべて実行しました。',
        doneIn: '完了：{count} 回すべてを {s}で実行しました。',
        restoring: '保存された実行を読み込んでいます… {n} 件中 {k} 件',
      },
      left: '、残り約 {s}',
      rate: ' · 毎秒 {r} 回（ワーカーあたり {per} 回）',
      written: { other: ' · これまでに CSV に {count} 行' },
      resumed:
        '再読み込みのあとで再開しました：{count} 回中 {kept} 回はすでに完了しているので、もう一度は実行しません。',
      kept: { other: 'この設定で以前に終わった実行 {count} 回をそのまま使います。' },
      discarded: '別のバージョンのページが保存した実行は破棄しました。',
      badSaved: '保存された実行を読み込めなかったので破棄しました：{why}',
      skippedCell: '{method}（N = {n}、ρ = {rho}）',
      skipped: '実行しません（Held–Karp は N ≤ 20 まで）：{list}。',
      failed: 'スイープが止まりました：{why}',
      fileFailed: '{name} を開けませんでした：{why}',
      reading: '{name} を読み込んでいます…',
      link: {
        unknown: { other: 'リンクに、スイープが知らない設定があります。無視します：{keys}。' },
        twice: 'リンクで {key} が {count} 回指定されています（{values}）。最初の値を使います。',
        refused: 'リンクの値：{why}。代わりに「{used}」を使います。',
        replanOnly: 'リンクの値：{key} は replan-* の手法にだけ使えますが、どれも選ばれていないので無視します。',
      },
      seconds: '{s} 秒',
      minutes: '{m} 分 {s} 秒',
    },
    heatmap: {
      titles: {
        success: '成功率（%）',
        distance: '牧羊犬の平均移動距離 J（成功した実行の平均）',
        'k-end': '集め終えるまでの平均時間 k_end（成功した実行の平均）',
      },
      short: { success: '成功', distance: '平均 J', 'k-end': '平均 k_end' },
      methods: {
        fat: 'FAT',
        reverse: '提案手法（Reverse）',
        exchange: '提案手法（Exchange）',
        jump: '提案手法（Jump）',
        'two-opt': '提案手法（2-opt）',
        exact: '提案手法（厳密解）',
        'replan-reverse': '再計画（Reverse）',
        'replan-exchange': '再計画（Exchange）',
        'replan-jump': '再計画（Jump）',
        'replan-two-opt': '再計画（2-opt）',
        'replan-exact': '再計画（厳密解）',
        // research (issue 26): Strömbom's dog
        strombom: 'Strömbom',
      },
      // The sweep in the paper's terms (issue 24 item 4): the paper's figure each map is, and which way is better
      figure: { success: '図 12', distance: '図 13' },
      figureTitle: '論文の{figure}：{title}',
      better: {
        success: '明るい（黄色）ほど成功した試行が多い：良い。濃い紫ほど少ない：悪い。',
        distance: '明るい（黄色）ほど犬の移動距離が長い：悪い。濃い紫ほど短い：良い。成功した試行だけを数えます。',
        'k-end':
          '明るい（黄色）ほど群れが集まるまで時間がかかる：悪い。濃い紫ほど早い：良い。成功した試行だけを数えます。',
      },
      scaleLog: '「{title}」の色の目盛り：対数目盛りで、{lo}（濃い紫）から {hi}（黄色）まで',
      scale: '「{title}」の色の目盛り：0 %（濃い紫）から 100 %（黄色）まで',
      panel: '{title}：{method}',
      grid: '{panel}。矢印キーでセルを移動できます（N は上向き、ρ は右向き）。セルの内容が読み上げられます。',
      where: '{method}、N = {n}、ρ = {rho}',
      cell: '{where}：{what}',
      twoParts: '{a}、{b}',
      notRun: '実行しません（Held–Karp は N ≤ 20 のみ）',
      waiting: 'まだ実行していません',
      running: '{count} 回中 {done} 回が完了',
      runs: { other: '{count} 回実行、{ok} 回成功（{pct} %）' },
      mean: { other: '{name} = {mean} ± {sd}（成功した {count} 回の平均）' },
      meanNoSd: { other: '{name} = {mean}（成功した {count} 回の平均）' },
      noMean: '{name} なし：成功した実行がありません',
      tableSummary: 'ヒートマップのすべての数値を表で見る',
      tableHead: {
        method: '手法',
        n: 'N',
        rho: 'ρ',
        runs: '実行回数',
        successful: '成功回数',
        success: '成功率（%）',
        distance: '平均 J ± 標準偏差',
        kEnd: '平均 k_end ± 標準偏差',
      },
    },
  },
};
