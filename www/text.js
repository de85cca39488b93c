// Symbols in the page's words: a light notation for subscripts, so that message texts stay plain strings (one
// place per module, easy to translate) and still read as the paper writes them.
//
//   "K_{s1}·v_{i,1}"  →  K<sub>s1</sub>·v<sub>i,1</sub>        "r_s = 20"  →  r<sub>s</sub> = 20
//
// `_{…}` subscripts what the braces hold; `_c` subscripts the one character c.
//
// Also the teaching modules' two DOM helpers: h() builds an element, put() writes one only when it changed.

const SUB = /_\{([^}]*)\}|_(.)/gu;

/** The text as it reads, without the notation ("K_{s1}" → "Ks1"): what textContent holds. */
export function plain(text) {
  return text.replace(SUB, (_, a, b) => a ?? b);
}

/** The text as DOM nodes, subscripts as <sub>. */
export function rich(text) {
  const frag = document.createDocumentFragment();
  let last = 0;
  for (const m of text.matchAll(SUB)) {
    if (m.index > last) frag.append(text.slice(last, m.index));
    const sub = document.createElement('sub');
    sub.textContent = m[1] ?? m[2];
    frag.append(sub);
    last = m.index + m[0].length;
  }
  if (last < text.length) frag.append(text.slice(last));
  return frag;
}

/** The text as HTML (for templates): escaped, subscripts as <sub>. */
export function richHtml(text) {
  const esc = (s) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
  let out = '', last = 0;
  for (const m of text.matchAll(SUB)) {
    out += esc(text.slice(last, m.index)) + `<sub>${esc(m[1] ?? m[2])}</sub>`;
    last = m.index + m[0].length;
  }
  return out + esc(text.slice(last));
}

/** Sets an element's content to `text` with subscripts, only when it changed. */
export function putRich(el, text) {
  if (el.richText === text) return;
  el.richText = text;
  el.replaceChildren(rich(text));
}

/** An element: `props` are attributes, except `class`, `text` (its textContent) and `metric` (data-metric). */
export function h(tag, props = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) {
    if (k === 'class') el.className = v;
    else if (k === 'metric') el.dataset.metric = v;
    else if (k === 'text') el.textContent = v;
    else el.setAttribute(k, v);
  }
  el.append(...children);
  return el;
}

/** Writes an element's text, data-value and other data attributes (`extra`) only when they change. */
export function put(el, text, value, extra) {
  if (el.textContent !== text) el.textContent = text;
  if (value !== undefined && el.dataset.value !== value) el.dataset.value = value;
  if (extra) for (const k in extra) if (el.dataset[k] !== extra[k]) el.dataset[k] = extra[k];
}
