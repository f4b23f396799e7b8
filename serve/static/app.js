// rookie serve's page: a KRK board of any size from 4 x 4 to 16 x 16 over the server's JSON
// endpoints (docs/serve.md). The server knows the rules and the values: /standard gives every
// legal move with its value, /api/explain the relational view, /api/move the engine's reply.
// The page only draws, keeps the game's line, and moves the pieces of a move the server listed.

const FILES = "abcdefghijklmnop";
const MIN_SIZE = 4;
const MAX_SIZE = 16;
const GLYPH = { K: "\u265A", R: "\u265C", k: "\u265A", r: "\u265C" };
const SVG = "http://www.w3.org/2000/svg";
const $ = (id) => document.getElementById(id);

const state = {
  pos: null,          // the position shown (parseFen's form)
  probe: null,        // /standard's answer for it
  explain: null,      // /api/explain's answer, when the rook's side is to move
  flipped: false,
  selected: null,     // the square of the piece picked up
  cursor: null,       // the keyboard's square
  drag: null,         // {from, x, y} while a piece is dragged
  highlight: null,    // the r-action whose moves are drawn as arrows
  hoverMove: null,    // the move table's row under the pointer
  policies: [],       // the served policies' names
  game: null,         // {id, start, moves: [{uci, san}], human, engine, active, result, reason, seen}
  games: 0,           // the last game's id: an engine reply for an older game is dropped
  busy: false,        // rookie is thinking
  pending: false,     // a move is played and its position not yet shown
  strategiesFor: 0,   // the board size the strategy list was made for
  seq: 0,             // answers to an older request than the last are dropped
};

// ---------------------------------------------------------------- positions

function squareName(sq, n) {
  return FILES[sq % n] + (Math.floor(sq / n) + 1);
}

function parseSquare(text, n) {
  const m = /^([a-p])(\d{1,2})$/.exec(text);
  if (!m) return null;
  const file = FILES.indexOf(m[1]);
  const rank = Number(m[2]) - 1;
  return file < n && rank >= 0 && rank < n ? rank * n + file : null;
}

// A FEN of any board size: the placement's ranks give n. Throws an Error naming the problem;
// the server checks legality.
function parseFen(fen) {
  const fields = fen.trim().replace(/_/g, " ").split(/\s+/);
  if (fields.length !== 4 && fields.length !== 6) throw new Error("a FEN has six fields (or four)");
  const ranks = fields[0].split("/");
  const n = ranks.length;
  if (n < MIN_SIZE || n > MAX_SIZE)
    throw new Error(`the FEN has ${n} ranks: the page shows boards from ${MIN_SIZE} x ${MIN_SIZE} to ${MAX_SIZE} x ${MAX_SIZE}`);
  const pieces = new Map();
  ranks.forEach((row, i) => {
    const rank = n - 1 - i;
    let file = 0;
    for (const token of row.match(/\d+|./g) || []) {
      if (/^\d+$/.test(token)) {
        file += Number(token);
      } else if ("KRkr".includes(token)) {
        if (file >= n) throw new Error(`rank ${rank + 1} is longer than ${n} squares`);
        pieces.set(rank * n + file, token);
        file += 1;
      } else {
        throw new Error(`'${token}' is not a piece of KRK (K, R, k, r)`);
      }
    }
    if (file !== n) throw new Error(`rank ${rank + 1} has ${file} squares, not ${n}`);
  });
  if (fields[1] !== "w" && fields[1] !== "b") throw new Error(`side to move '${fields[1]}': expected w or b`);
  const half = fields.length === 6 ? Number(fields[4]) : 0;
  const full = fields.length === 6 ? Number(fields[5]) : 1;
  if (!Number.isInteger(half) || half < 0 || !Number.isInteger(full) || full < 1)
    throw new Error("the move clocks are not whole numbers");
  return { n, pieces, turn: fields[1], half, full };
}

function toFen(pos) {
  const rows = [];
  for (let rank = pos.n - 1; rank >= 0; rank--) {
    let row = "";
    let empty = 0;
    for (let file = 0; file < pos.n; file++) {
      const piece = pos.pieces.get(rank * pos.n + file);
      if (!piece) { empty++; continue; }
      if (empty) row += empty;
      row += piece;
      empty = 0;
    }
    rows.push(row + (empty ? empty : ""));
  }
  return `${rows.join("/")} ${pos.turn} - - ${pos.half} ${pos.full}`;
}

function squaresOf(uci, n) {
  const m = /^([a-p]\d{1,2})([a-p]\d{1,2})$/.exec(uci);
  return m ? [parseSquare(m[1], n), parseSquare(m[2], n)] : [null, null];
}

// The position after a move the server listed as legal (KRK has no castling, en passant or
// promotion: a move is a piece going to a square, maybe taking the rook).
function afterMove(pos, uci) {
  const [from, to] = squaresOf(uci, pos.n);
  const pieces = new Map(pos.pieces);
  const capture = pieces.has(to);
  pieces.set(to, pieces.get(from));
  pieces.delete(from);
  return {
    n: pos.n, pieces, turn: pos.turn === "w" ? "b" : "w",
    half: capture ? 0 : pos.half + 1, full: pos.turn === "b" ? pos.full + 1 : pos.full,
  };
}

const pieceAt = (pos, sq) => pos.pieces.get(sq);
const colourOf = (piece) => (piece === piece.toUpperCase() ? "w" : "b");
const hasRook = (pos) => [...pos.pieces.values()].some((p) => p === "R" || p === "r");
const rookSide = (pos) => ([...pos.pieces.values()].includes("r") ? "b" : "w");
const sideName = (side) => (side === "w" ? "White" : "Black");

function startFen(n) {
  // White: king a1, rook b2; the lone king near the far corner.
  const pieces = new Map([[0, "K"], [n + 1, "R"], [(n - 2) * n + (n - 2), "k"]]);
  return toFen({ n, pieces, turn: "w", half: 0, full: 1 });
}

// A random legal KRK position, white's rook, white to move: kings apart, and the lone king not
// in check (only the white king can stand in the rook's line).
function randomFen(n) {
  const cells = n * n;
  for (;;) {
    const [wk, wr, bk] = [0, 1, 2].map(() => Math.floor(Math.random() * cells));
    if (wk === wr || wk === bk || wr === bk) continue;
    const fx = (s) => s % n;
    const fy = (s) => Math.floor(s / n);
    if (Math.abs(fx(wk) - fx(bk)) <= 1 && Math.abs(fy(wk) - fy(bk)) <= 1) continue;
    if (rookAttacks(wr, bk, wk, n)) continue;
    return toFen({ n, pieces: new Map([[wk, "K"], [wr, "R"], [bk, "k"]]), turn: "w", half: 0, full: 1 });
  }
}

function rookAttacks(rook, target, blocker, n) {
  const [rx, ry, tx, ty, bx, by] = [rook % n, Math.floor(rook / n), target % n, Math.floor(target / n),
    blocker % n, Math.floor(blocker / n)];
  if (rx !== tx && ry !== ty) return false;
  const between = (a, b, c) => (a < c && c < b) || (b < c && c < a);
  if (rx === tx) return !(bx === rx && between(ry, ty, by));
  return !(by === ry && between(rx, tx, bx));
}

// ---------------------------------------------------------------- the server

// A request's parameters for a position: its FEN, and its size unless 8x8.
function positionParams(pos) {
  return { fen: toFen(pos), ...(pos.n !== 8 ? { size: pos.n } : {}) };
}

async function get(path, params = {}) {
  const query = new URLSearchParams(params).toString();
  const res = await fetch(query ? `${path}?${query}` : path);
  const body = await res.json();
  if (!res.ok) throw new Error(body.error || `${res.status} ${res.statusText}`);
  return body;
}

function showError(message) {
  $("error").textContent = message || "";
}

// ---------------------------------------------------------------- values

// A move's value for its mover, from /standard's value for the opponent after it.
function moveValue(m) {
  if (m.checkmate) return { kind: "win", text: "checkmate" };
  if (m.category === "loss") return { kind: "win", text: `mate in ${-m.dtm / 2 + 1}` };
  if (m.category === "win") return { kind: "loss", text: `mated in ${(m.dtm + 1) / 2}` };
  if (m.stalemate) return { kind: "draw", text: "stalemate" };
  if (m.zeroing) return { kind: "draw", text: "draw: takes the rook" };
  return { kind: "draw", text: "draw" };
}

function verdictOf(probe, pos) {
  const mover = sideName(pos.turn);
  if (probe.checkmate) return { kind: "loss", text: `${mover} is checkmated.` };
  if (probe.stalemate) return { kind: "draw", text: `${mover} is stalemated: a draw.` };
  if (probe.category === "win") return { kind: "win", text: `${mover} to move mates in ${(probe.dtm + 1) / 2}.` };
  if (probe.category === "loss") return { kind: "loss", text: `${mover} to move is mated in ${-probe.dtm / 2}.` };
  return { kind: "draw", text: `${mover} to move: a draw with best play.` };
}

// ---------------------------------------------------------------- the board

function el(name, attrs = {}, parent = null) {
  const node = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  if (parent) parent.appendChild(node);
  return node;
}

function cell(sq, n) {
  const file = sq % n;
  const rank = Math.floor(sq / n);
  return state.flipped ? [n - 1 - file, rank] : [file, n - 1 - rank];
}

// The square under a pointer event, or null off the board.
function squareAt(event) {
  const n = state.pos.n;
  const [x, y] = svgPoint(event).map(Math.floor);
  if (x < 0 || y < 0 || x >= n || y >= n) return null;
  const file = state.flipped ? n - 1 - x : x;
  const rank = state.flipped ? y : n - 1 - y;
  return rank * n + file;
}

function movesFrom(sq) {
  if (!canMove() || sq === null) return [];
  const name = squareName(sq, state.pos.n);
  return state.probe.moves.filter((m) => m.uci.startsWith(name) && squaresOf(m.uci, state.pos.n)[0] === sq);
}

function arrowsToDraw() {
  if (state.hoverMove) return [{ uci: state.hoverMove, chosen: true }];
  if (!state.explain || !state.highlight) return [];
  const ra = state.explain.ractions.find((r) => r.name === state.highlight);
  return ra ? ra.moves.map((m) => ({ uci: m.uci, chosen: false })) : [];
}

function drawBoard() {
  const svg = $("board");
  const pos = state.pos;
  const n = pos.n;
  svg.replaceChildren();
  svg.setAttribute("viewBox", `0 0 ${n} ${n}`);
  svg.dataset.fen = toFen(pos);
  const defs = el("defs", {}, svg);
  const marker = el("marker", { id: "arrowhead", viewBox: "0 0 4 4", refX: "2", refY: "2",
    markerWidth: "2.2", markerHeight: "2.2", orient: "auto-start-reverse" }, defs);
  el("path", { d: "M0,0 L4,2 L0,4 z", fill: "#e36209" }, marker);
  const last = state.game && state.game.moves.length ? state.game.moves.at(-1).uci : null;
  const lastSquares = last ? squaresOf(last, n) : [];
  const targets = new Set(movesFrom(state.selected).map((m) => squaresOf(m.uci, n)[1]));
  for (let sq = 0; sq < n * n; sq++) {
    const [x, y] = cell(sq, n);
    const dark = (sq % n + Math.floor(sq / n)) % 2 === 0;
    el("rect", { x, y, width: 1, height: 1, class: `sq ${dark ? "dark" : "light"}`,
      "data-square": squareName(sq, n) }, svg);
    if (lastSquares.includes(sq)) el("rect", { x, y, width: 1, height: 1, class: "last" }, svg);
    if (sq === state.selected) el("rect", { x, y, width: 1, height: 1, class: "selected" }, svg);
    if (targets.has(sq)) el("circle", { cx: x + 0.5, cy: y + 0.5, r: 0.16, class: "target" }, svg);
  }
  for (let i = 0; i < n; i++) {
    const file = state.flipped ? n - 1 - i : i;
    const rank = state.flipped ? i + 1 : n - i;
    el("text", { x: i + 0.04, y: n - 0.05, class: "coord" }, svg).textContent = FILES[file];
    el("text", { x: n - 0.3, y: i + 0.24, class: "coord" }, svg).textContent = rank;
  }
  for (const a of arrowsToDraw()) {
    const [from, to] = squaresOf(a.uci, n);
    const [x1, y1] = cell(from, n);
    const [x2, y2] = cell(to, n);
    const len = Math.hypot(x2 - x1, y2 - y1);
    const shorten = 0.3 / len;
    el("line", { x1: x1 + 0.5, y1: y1 + 0.5, x2: x2 + 0.5 - (x2 - x1) * shorten, y2: y2 + 0.5 - (y2 - y1) * shorten,
      class: `arrow${a.chosen ? " chosen" : ""}` }, svg);
  }
  for (const [sq, piece] of pos.pieces) {
    const [x, y] = cell(sq, n);
    const white = colourOf(piece) === "w";
    const dragging = state.drag && state.drag.from === sq && state.drag.moved;
    const t = el("text", { x: x + 0.5, y: y + 0.55, class: `piece${dragging ? " dragging" : ""}`,
      fill: white ? "#ffffff" : "#1f2328", stroke: white ? "#1f2328" : "#ffffff",
      "stroke-width": 0.03, "paint-order": "stroke", "data-piece": piece }, svg);
    t.textContent = GLYPH[piece];
  }
  if (state.drag && state.drag.moved) {
    const piece = pieceAt(pos, state.drag.from);
    const white = colourOf(piece) === "w";
    el("text", { x: state.drag.x, y: state.drag.y, class: "piece", "pointer-events": "none",
      fill: white ? "#ffffff" : "#1f2328", stroke: white ? "#1f2328" : "#ffffff",
      "stroke-width": 0.03, "paint-order": "stroke" }, svg).textContent = GLYPH[piece];
  }
  if (state.cursor !== null) svg.dataset.cursor = squareName(state.cursor, n);
  if (state.cursor !== null && document.activeElement === svg) {
    const [x, y] = cell(state.cursor, n);
    el("rect", { x: x + 0.04, y: y + 0.04, width: 0.92, height: 0.92, class: "cursor" }, svg);
  }
}

// The user may move when no game runs (analysis: both sides) or when it is their turn.
function canMove() {
  if (!state.probe || state.busy || state.pending) return false;
  const g = state.game;
  if (g && g.result) return false;
  return !g || !g.active || g.human === state.pos.turn;
}

// A press on a square: pick up a piece of the side to move, or drop the picked one there.
function pressSquare(sq) {
  if (sq === null || !canMove()) return false;
  if (state.selected !== null) {
    const move = movesFrom(state.selected).find((m) => squaresOf(m.uci, state.pos.n)[1] === sq);
    if (move) { playUserMove(move.uci); return true; }
  }
  const piece = pieceAt(state.pos, sq);
  state.selected = piece && colourOf(piece) === state.pos.turn && movesFrom(sq).length ? sq : null;
  drawBoard();
  return state.selected !== null;
}

function svgPoint(event) {
  const box = $("board").getBoundingClientRect();
  const n = state.pos.n;
  return [((event.clientX - box.left) / box.width) * n, ((event.clientY - box.top) / box.height) * n];
}

function setUpBoardInput() {
  const svg = $("board");
  svg.addEventListener("pointerdown", (event) => {
    if (!state.pos) return;
    const sq = squareAt(event);
    state.cursor = sq;
    const picked = pressSquare(sq);
    if (picked && state.selected === sq) {
      const [x, y] = svgPoint(event);
      state.drag = { from: sq, x, y, moved: false };
      svg.setPointerCapture(event.pointerId);
    }
  });
  svg.addEventListener("pointermove", (event) => {
    if (!state.drag) return;
    const [x, y] = svgPoint(event);
    state.drag.moved = state.drag.moved || Math.hypot(x - state.drag.x, y - state.drag.y) > 0.2;
    state.drag.x = x;
    state.drag.y = y;
    if (state.drag.moved) drawBoard();
  });
  svg.addEventListener("pointerup", (event) => {
    if (!state.drag) return;
    const { from, moved } = state.drag;
    state.drag = null;
    const sq = squareAt(event);
    if (moved && sq !== from) pressSquare(sq);
    drawBoard();
  });
  svg.addEventListener("pointercancel", () => { state.drag = null; drawBoard(); });
  svg.addEventListener("focus", () => {
    if (state.cursor === null && state.pos) {
      const own = [...state.pos.pieces].find(([, p]) => colourOf(p) === state.pos.turn);
      state.cursor = own ? own[0] : 0;
    }
    drawBoard();
  });
  svg.addEventListener("blur", () => drawBoard());
  svg.addEventListener("keydown", (event) => {
    if (!state.pos) return;
    const n = state.pos.n;
    const sign = state.flipped ? -1 : 1;
    const step = { ArrowLeft: [-sign, 0], ArrowRight: [sign, 0], ArrowUp: [0, sign], ArrowDown: [0, -sign] }[event.key];
    if (step) {
      const c = state.cursor ?? 0;
      const file = Math.min(n - 1, Math.max(0, (c % n) + step[0]));
      const rank = Math.min(n - 1, Math.max(0, Math.floor(c / n) + step[1]));
      state.cursor = rank * n + file;
      drawBoard();
    } else if (event.key === "Enter" || event.key === " ") {
      pressSquare(state.cursor);
    } else if (event.key === "Escape") {
      state.selected = null;
      drawBoard();
    } else if (event.key === "f" || event.key === "F") {
      flip();
    } else {
      return;
    }
    event.preventDefault();
  });
}

function flip() {
  state.flipped = !state.flipped;
  drawBoard();
}

// ---------------------------------------------------------------- the panels

function rActionsOf(uci) {
  if (!state.explain) return [];
  return state.explain.ractions.filter((r) => r.moves.some((m) => m.uci === uci)).map((r) => r.name);
}

function drawMoves() {
  const body = $("moves").querySelector("tbody");
  body.replaceChildren();
  const v = verdictOf(state.probe, state.pos);
  $("verdict").textContent = v.text;
  $("verdict").className = v.kind;
  for (const m of state.probe.moves) {
    const value = moveValue(m);
    const row = document.createElement("tr");
    row.className = value.kind;
    row.dataset.uci = m.uci;
    const button = document.createElement("button");
    button.className = "move";
    button.type = "button";
    button.textContent = m.san;
    button.title = `${m.uci}: ${value.text}`;
    button.disabled = !canMove();
    button.addEventListener("click", () => playUserMove(m.uci));
    const td = (content, cls) => {
      const cellNode = document.createElement("td");
      if (cls) cellNode.className = cls;
      if (typeof content === "string") cellNode.textContent = content; else cellNode.appendChild(content);
      return cellNode;
    };
    row.append(td(button), td(value.text, "value"), td(rActionsOf(m.uci).join(", "), "ractions"));
    const show = (uci) => () => { state.hoverMove = uci; drawBoard(); };
    row.addEventListener("mouseenter", show(m.uci));
    row.addEventListener("mouseleave", show(null));
    button.addEventListener("focus", show(m.uci));
    button.addEventListener("blur", show(null));
    body.appendChild(row);
  }
}

function drawExplain() {
  const x = state.explain;
  const pos = state.pos;
  const explaining = !x && hasRook(pos) && pos.turn === rookSide(pos) && state.probe.moves.length > 0;
  $("explain").hidden = !x;
  if (!x) {
    const over = state.probe && state.probe.moves.length === 0;
    $("explain-note").textContent = explaining ? "Computing the relational view…"
      : over ? "The game is over here."
        : "The lone king is to move: the relations and r-actions describe the rook's side's positions.";
    return;
  }
  $("explain-note").textContent = "";
  $("rstate").textContent = x.rstate;
  $("manual").textContent = x.manual;
  const policies = $("policies").querySelector("tbody");
  policies.replaceChildren();
  if (!x.policies.length) {
    const row = policies.insertRow();
    row.insertCell().textContent = "no stored policy (rookie train --name P)";
    row.insertCell();
    row.insertCell();
  }
  for (const p of x.policies) {
    const row = policies.insertRow();
    row.insertCell().textContent = p.policy;
    const choice = document.createElement("button");
    choice.type = "button";
    choice.textContent = p.choice;
    choice.addEventListener("click", () => setHighlight(p.choice));
    row.insertCell().appendChild(choice);
    row.insertCell().textContent = p.shield.allows ? "lets it play" : `plays ${p.shield.plays} instead`;
  }
  const chosen = new Set(x.policies.map((p) => p.shield.plays));
  const list = $("ractions");
  list.replaceChildren();
  for (const r of x.ractions.filter((r) => r.applicable)) {
    const item = document.createElement("li");
    const button = document.createElement("button");
    button.type = "button";
    button.textContent = `${r.name} (${r.moves.length})`;
    button.title = r.moves.map((m) => `${m.san} (${m.dtm === null ? "draw" : `mate in ${m.dtm + 1}`})`).join(", ");
    button.dataset.raction = r.name;
    button.setAttribute("aria-pressed", String(state.highlight === r.name));
    if (r.name === x.manual) button.classList.add("manual");
    if (chosen.has(r.name)) button.classList.add("chosen");
    button.addEventListener("click", () => setHighlight(state.highlight === r.name ? null : r.name));
    item.appendChild(button);
    list.appendChild(item);
  }
  const relations = $("relations");
  relations.replaceChildren();
  for (const r of x.relations.filter((r) => r.holds)) {
    const item = document.createElement("li");
    item.textContent = r.name;
    relations.appendChild(item);
  }
}

function setHighlight(name) {
  state.highlight = name;
  for (const b of $("ractions").querySelectorAll("button"))
    b.setAttribute("aria-pressed", String(b.dataset.raction === name));
  drawBoard();
}

function drawStatus() {
  const g = state.game;
  let text;
  if (g && g.result) text = `Game over: ${g.reason}, ${g.result}.`;
  else if (state.busy) text = "rookie is thinking…";
  else if (g && g.active) text = g.human === state.pos.turn ? `Your move (${sideName(state.pos.turn)}).`
    : `rookie to move (${sideName(state.pos.turn)}).`;
  else text = `${sideName(state.pos.turn)} to move. Analysis: you move both sides.`;
  $("status").textContent = text;
  $("stop-game").disabled = !(g && g.active && !g.result);
  $("engine-move").disabled = state.busy || !state.probe || !state.probe.moves.length || Boolean(g && g.result);
}

function drawGame() {
  const g = state.game;
  const list = $("game-moves");
  list.replaceChildren();
  let pos = parseFen(g.start);
  let item = null;
  g.moves.forEach((m, i) => {
    if (pos.turn === "w" || i === 0) {
      item = document.createElement("li");
      item.textContent = `${pos.full}.${pos.turn === "b" ? ".." : ""}`;
      list.appendChild(item);
    }
    item.textContent += ` ${m.san}`;
    pos = afterMove(pos, m.uci);
  });
  $("pgn").value = pgnOf(g);
}

function pgnOf(g) {
  const start = parseFen(g.start);
  const date = new Date().toISOString().slice(0, 10).replace(/-/g, ".");
  const names = { w: "?", b: "?" };
  if (g.human) {
    names[g.human] = "You";
    names[g.human === "w" ? "b" : "w"] = `rookie (${g.engine.name})`;
  }
  const result = g.result || "*";
  const tag = (k, v) => `[${k} "${String(v).replace(/[\\"]/g, "\\$&")}"]\n`;
  let out = tag("Event", "rookie serve") + tag("Site", location.host) + tag("Date", date) + tag("Round", "-") +
    tag("White", names.w) + tag("Black", names.b) + tag("Result", result);
  if (start.n !== 8) out += tag("Variant", `${start.n}x${start.n}+0_fairy`);
  out += tag("SetUp", "1") + tag("FEN", g.start) + "\n";
  const tokens = [];
  let pos = start;
  g.moves.forEach((m, i) => {
    if (pos.turn === "w") tokens.push(`${pos.full}.`);
    else if (i === 0) tokens.push(`${pos.full}...`);
    tokens.push(m.san);
    pos = afterMove(pos, m.uci);
  });
  tokens.push(result);
  let line = "";
  for (const t of tokens) {
    if (line && line.length + 1 + t.length >= 80) { out += `${line}\n`; line = ""; }
    line = line ? `${line} ${t}` : t;
  }
  return `${out}${line}\n`;
}

// How rookie plays the rook, as the game controls say now: strategy, policy, shield and a name.
function engineSettings() {
  const [strategy, shield] = $("strategy").value.split(":");
  const policy = strategy === "learned" ? $("policy").value : "";
  const name = strategy === "learned" ? `policy ${policy}, ${shield === "none" ? "no shield" : `${shield} shield`}`
    : $("strategy").selectedOptions[0]?.textContent || strategy;
  return { strategy, shield, policy, name };
}

// ---------------------------------------------------------------- the game

// A new line from a position: a game when the user takes a role ("rook" or "lone" king: the
// colour follows the FEN's rook), else analysis. rookie's strategy is fixed for the game.
function newLine(fen, role = null) {
  const pos = parseFen(fen);
  const rook = rookSide(pos);
  const human = role === null ? null : role === "rook" ? rook : rook === "w" ? "b" : "w";
  const engine = role === "rook" ? { strategy: "", name: "the tablebase's longest resistance" } : engineSettings();
  state.game = { id: ++state.games, start: fen, moves: [], human, engine, active: Boolean(human), result: null,
    reason: "", seen: new Map() };
}

// The end of a game: mate, stalemate, the rook taken, fifty moves, or a threefold repetition.
// Analysis has no end: the verdict says mate or stalemate, and any position may follow.
function checkEnd() {
  const g = state.game;
  if (!g.active) return;
  const pos = state.pos;
  const key = toFen(pos).split(" ").slice(0, 2).join(" ");
  g.seen.set(key, (g.seen.get(key) || 0) + 1);
  const rookWins = rookSide(pos) === "w" ? "1-0" : "0-1";
  if (!hasRook(pos)) [g.result, g.reason] = ["1/2-1/2", "the rook is taken"];
  else if (state.probe.checkmate) [g.result, g.reason] = [rookWins, "checkmate"];
  else if (state.probe.stalemate) [g.result, g.reason] = ["1/2-1/2", "stalemate"];
  else if (pos.half >= 100) [g.result, g.reason] = ["1/2-1/2", "the fifty-move rule"];
  else if (g.seen.get(key) >= 3) [g.result, g.reason] = ["1/2-1/2", "threefold repetition"];
}

// Shows a position, after `move` when it continues the line (else a new line of analysis starts
// there): asks the server for its values, shows them, lets rookie move if it is rookie's turn, and meanwhile asks for the relational view when the rook's side is to move (the
// first one on a large board waits for the shield's proof: seconds).
async function show(fen, { continues = false, move = null } = {}) {
  const seq = ++state.seq;
  let pos;
  try {
    pos = parseFen(fen);
  } catch (e) {
    showError(`FEN: ${e.message}`);
    return;
  }
  const params = positionParams(pos);
  let probe = { moves: [], checkmate: false, stalemate: false, category: "draw" };
  if (hasRook(pos) || !continues) {
    try {
      probe = await get("/standard", params);
    } catch (e) {
      if (seq === state.seq) {
        state.pending = false;
        showError(e.message);
        drawMoves();
      }
      return;
    }
  }
  if (seq !== state.seq) return;
  if (move) state.game.moves.push(move);
  if (!continues) {
    newLine(toFen(pos));
    $("why").textContent = "";
  }
  Object.assign(state, { pos, probe, explain: null, selected: null, hoverMove: null, highlight: null });
  showError("");
  finishShow();
  if (!hasRook(pos) || pos.turn !== rookSide(pos) || probe.moves.length === 0) return;
  try {
    const explain = await get("/api/explain", params);
    if (seq !== state.seq) return;
    state.explain = explain;
    state.highlight = explain.policies[0]?.shield.plays ?? explain.manual;
    drawExplain();
    drawMoves();
    drawBoard();
  } catch (e) {
    if (seq === state.seq) showError(e.message);
  }
}

function finishShow() {
  state.pending = false;
  $("fen").value = toFen(state.pos);
  $("size").value = String(state.pos.n);
  if (state.strategiesFor !== state.pos.n) fillStrategies(state.pos.n);
  const g = state.game;
  checkEnd();
  drawBoard();
  drawMoves();
  drawExplain();
  drawGame();
  drawStatus();
  if (g.active && !g.result && g.human !== state.pos.turn) engineMove();
}

function playUserMove(uci) {
  if (!canMove()) return;
  const move = state.probe.moves.find((m) => m.uci === uci);
  if (!move) return;
  state.pending = true;
  $("why").textContent = "";
  show(toFen(afterMove(state.pos, uci)), { continues: true, move: { uci, san: move.san } });
}

// rookie plays the side to move: the rook with the chosen strategy, the lone king with the
// tablebase's longest resistance.
async function engineMove() {
  if (state.busy || !state.probe.moves.length) return;
  const params = positionParams(state.pos);
  const g = state.game;
  if (state.pos.turn === rookSide(state.pos)) {
    const e = g.active ? g.engine : engineSettings();
    params.strategy = e.strategy;
    if (e.strategy === "learned") Object.assign(params, { policy: e.policy, shield: e.shield });
  }
  state.busy = true;
  drawStatus();
  drawMoves();
  const seq = state.seq;
  try {
    const reply = await get("/api/move", params);
    state.busy = false;
    if (seq !== state.seq || g !== state.game) {
      drawStatus();
      drawMoves();
      return;
    }
    $("why").textContent = `rookie played ${reply.san}: ${reply.why}.`;
    state.pending = true;
    show(toFen(afterMove(state.pos, reply.uci)), { continues: true, move: { uci: reply.uci, san: reply.san } });
  } catch (e) {
    state.busy = false;
    showError(e.message);
    drawStatus();
    drawMoves();
  }
}

function playTypedMove(text) {
  const t = text.trim();
  const plain = (s) => s.replace(/[+#]$/, "");
  const move = state.probe && state.probe.moves.find((m) => m.uci === t || plain(m.san) === plain(t));
  if (!move) { showError(`'${t}' is not a legal move here`); return; }
  if (!canMove()) { showError("it is not your move"); return; }
  $("move-input").value = "";
  playUserMove(move.uci);
}

// ---------------------------------------------------------------- set-up

function fillStrategies(size) {
  const select = $("strategy");
  const previous = select.value;
  const options = [];
  if (state.policies.length) {
    options.push(["learned:progress", "a learned policy under the progress shield"]);
    if (size === 8) options.push(["learned:budget", "a learned policy under the budget shield"]);
    options.push(["learned:none", "a learned policy, no shield"]);
  }
  options.push(["tablebase", "the tablebase (DTM-optimal)"], ["manual", "the hand-made strategy"]);
  select.replaceChildren(...options.map(([value, text]) => new Option(text, value)));
  if (options.some(([value]) => value === previous)) select.value = previous;
  state.strategiesFor = size;
  updateGameControls();
}

function updateGameControls() {
  const learned = $("strategy").value.startsWith("learned");
  $("policy-label").hidden = !learned;
  $("strategy").disabled = $("human-side").value === "rook";
}

async function start() {
  const sizes = $("size");
  for (let n = MIN_SIZE; n <= MAX_SIZE; n++) sizes.add(new Option(`${n} x ${n}`, String(n)));
  sizes.value = "8";
  try {
    const { policies } = await get("/api/policies");
    state.policies = policies.filter((p) => p.served).map((p) => p.name);
  } catch (e) {
    showError(e.message);
  }
  $("policy").replaceChildren(...state.policies.map((name) => new Option(name, name)));
  fillStrategies(8);
  setUpBoardInput();
  sizes.addEventListener("change", () => show(startFen(Number(sizes.value))));
  $("flip").addEventListener("click", flip);
  $("random").addEventListener("click", () => show(randomFen(state.pos.n)));
  $("start").addEventListener("click", () => show(startFen(state.pos.n)));
  $("fen-form").addEventListener("submit", (event) => {
    event.preventDefault();
    show($("fen").value);
  });
  $("move-form").addEventListener("submit", (event) => {
    event.preventDefault();
    playTypedMove($("move-input").value);
  });
  $("strategy").addEventListener("change", updateGameControls);
  $("human-side").addEventListener("change", updateGameControls);
  $("new-game").addEventListener("click", () => {
    newLine(toFen(state.pos), $("human-side").value);
    $("why").textContent = "";
    finishShow();
  });
  $("stop-game").addEventListener("click", () => {
    // The game's line stays, as analysis (you move both sides); a reply still coming is dropped.
    const { start, moves } = state.game;
    newLine(start);
    state.game.moves = moves;
    finishShow();
  });
  $("engine-move").addEventListener("click", () => engineMove());
  $("copy-pgn").addEventListener("click", async () => {
    $("pgn").select();
    try {
      await navigator.clipboard.writeText($("pgn").value);
    } catch {
      document.execCommand("copy");
    }
  });
  const fromUrl = new URLSearchParams(location.search).get("fen");
  await show(fromUrl || startFen(8));
  if (!state.pos) {
    // A bad ?fen=: the start position, and the reason it was refused.
    const why = $("error").textContent;
    await show(startFen(8));
    showError(why);
  }
}

start();
