// The words the page needs before any catalogue has loaded: each language's own name and the language menu's
// label, the loading state and the start-up failure message (www/boot.js shows them in the first paint, and a
// failure can happen before a catalogue arrives: a blocked module script, no WebAssembly).
//
// A classic script (index.html loads it before www/boot.js) that is also imported as a module by www/i18n.js:
// it only sets globalThis.SHEEPDOG_BOOT_TEXT (and, per language, the dog's names the inspector accepts). Each
// language's catalogue (www/i18n/<lang>.js) takes its `boot` block from here (`boot:
// globalThis.SHEEPDOG_BOOT_TEXT.en.boot`), so the two cannot differ; tests/i18n/check.mjs checks its keys and
// placeholders across the languages like any other block's.
// Placeholders: {name} only (no plurals, no number formats: www/boot.js fills them itself).

globalThis.SHEEPDOG_BOOT_TEXT = {
  en: {
    name: 'English',
    languageLabel: 'Language',
    // The dog's names a reader may type in the inspector (www/teach.js reads every language's, whichever
    // catalogue has loaded), '|'-separated; each is read as the core's "dog".
    dogNames: 'dog',
    boot: {
      loading: 'Loading…',
      page: 'Loading the page…',
      core: 'Loading the simulation core (WebAssembly): {kb} kB',
      starting: 'Starting the simulation…',
      failed: 'This page could not start.',
      file: 'It was opened from disk (file://), where the browser blocks its scripts. Open the single-file copy sheepdog.html instead (make dist writes it to dist/), or put the folder on a web server.',
      module:
        'Its scripts did not run (a module script was blocked or failed to load, or the browser is too old for module scripts). Reload the page; if this stays, update the browser or open the single-file copy sheepdog.html.',
      noWasm:
        'This browser has no WebAssembly, which the simulation needs. Update the browser (a current Firefox, Chrome, Edge or Safari).',
      compile:
        'The simulation core (WebAssembly) did not compile in this browser: {why}. Update the browser; if it is up to date, reload the page.',
      fetch: 'The simulation core could not be downloaded: {why}. Check the connection and reload the page.',
      start: 'The simulation could not start: {why}. Reload the page; if this stays, update the browser.',
    },
  },
  ja: {
    name: '日本語',
    languageLabel: '言語',
    dogNames: '犬|牧羊犬|いぬ|イヌ',
    boot: {
      loading: '読み込み中…',
      page: 'ページを読み込んでいます…',
      core: 'シミュレーションの本体（WebAssembly）を読み込んでいます：{kb} kB',
      starting: 'シミュレーションを起動しています…',
      failed: 'このページを起動できませんでした。',
      file: 'ディスクから（file://）開かれたため、ブラウザーがスクリプトを止めています。代わりに 1 ファイル版の sheepdog.html を開いてください（make dist で dist/ に作られます）。またはフォルダーをウェブサーバーに置いてください。',
      module:
        'スクリプトが動きませんでした（モジュールスクリプトが止められたか読み込めなかった、またはブラウザーが古くモジュールスクリプトに対応していません）。ページを再読み込みしてください。直らなければブラウザーを更新するか、1 ファイル版の sheepdog.html を開いてください。',
      noWasm:
        'このブラウザーにはシミュレーションに必要な WebAssembly がありません。ブラウザーを更新してください（最新の Firefox、Chrome、Edge、Safari）。',
      compile:
        'シミュレーションの本体（WebAssembly）がこのブラウザーでコンパイルできませんでした：{why}。ブラウザーを更新してください。最新の場合はページを再読み込みしてください。',
      fetch:
        'シミュレーションの本体をダウンロードできませんでした：{why}。接続を確かめてページを再読み込みしてください。',
      start:
        'シミュレーションを起動できませんでした：{why}。ページを再読み込みしてください。直らなければブラウザーを更新してください。',
    },
  },
};
