#!/usr/bin/python3
"""The page of `rookie serve` (serve/static/) in Debian's chromium, headless, driven over the
DevTools protocol with Python's websocket package (python3-websocket).

It starts `rookie serve` on a scratch database (the 8x8 table and one learned policy), then in
the page: types a FEN, reads the move table and holds it to the server's /standard answer, plays
a game against rookie to mate with the mouse (clicks and drags) and the move field, switches to
10x10, and saves screenshots (desktop and a phone-wide window). It fails on any console error,
uncaught exception or failed request of the page.

    /usr/bin/python3 tests/test_page.py --rookie build/rookie --out build/page

Exit codes: 0 passed, 1 failed, 77 skipped (no chromium or no websocket package; a failure
instead under ROOKIE_FAIL_ON_SKIP, as .ci/run sets it).
"""

import argparse
import base64
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.parse
import urllib.request

SKIP = 77
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"

try:
    import websocket  # python3-websocket (websocket-client)
except ImportError:
    websocket = None


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


class Browser:
    """One headless chromium page, and the errors its console reports."""

    def __init__(self, profile):
        self.proc = subprocess.Popen(
            [CHROMIUM, "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
             "--disable-extensions", "--disable-background-networking", "--remote-debugging-port=0",
             f"--user-data-dir={profile}", "--window-size=1280,1500", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port_file = os.path.join(profile, "DevToolsActivePort")
        deadline = time.time() + 60
        while not os.path.exists(port_file) or not open(port_file).read().strip():
            check(self.proc.poll() is None, "chromium exited at start")
            check(time.time() < deadline, "chromium did not open its DevTools port in 60 s")
            time.sleep(0.1)
        port = open(port_file).read().split()[0]
        targets = json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list"))
        page = next(t for t in targets if t["type"] == "page")
        self.ws = websocket.create_connection(page["webSocketDebuggerUrl"], timeout=60,
                                              suppress_origin=True)
        self.next_id = 0
        self.errors = []
        for domain in ("Runtime", "Log", "Page"):
            self.call(f"{domain}.enable")

    def close(self):
        try:
            self.ws.close()
        finally:
            self.proc.terminate()
            self.proc.wait(timeout=30)

    def _event(self, message):
        method, params = message.get("method"), message.get("params", {})
        if method == "Runtime.exceptionThrown":
            d = params["exceptionDetails"]
            self.errors.append("exception: " + d.get("exception", {}).get("description", d.get("text", "")))
        elif method == "Runtime.consoleAPICalled" and params["type"] in ("error", "assert"):
            self.errors.append("console: " + " ".join(str(a.get("value", a.get("description", "")))
                                                     for a in params["args"]))
        elif method == "Log.entryAdded" and params["entry"]["level"] == "error":
            e = params["entry"]
            self.errors.append(f"log: {e['text']} {e.get('url', '')}")

    def call(self, method, **params):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            message = json.loads(self.ws.recv())
            if message.get("id") == self.next_id:
                check("error" not in message, f"{method}: {message.get('error')}")
                return message["result"]
            self._event(message)

    def js(self, expression):
        """The value of a JavaScript expression in the page (awaited when it is a promise)."""
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        check("exceptionDetails" not in r, f"{expression}: {r.get('exceptionDetails')}")
        return r["result"].get("value")

    def wait(self, expression, what, seconds=60):
        deadline = time.time() + seconds
        while time.time() < deadline:
            value = self.js(expression)
            if value:
                return value
            time.sleep(0.05)
        raise Failure(f"waited {seconds} s for {what}; status: {self.js('$status()')}")

    def mouse(self, kind, x, y):
        self.call("Input.dispatchMouseEvent", type=kind, x=x, y=y, button="left",
                  buttons=1 if kind != "mouseReleased" else 0, clickCount=1)

    def key(self, key, code=None, text=None):
        code = code or key
        self.call("Input.dispatchKeyEvent", type="keyDown", key=key, code=code, text=text or "",
                  windowsVirtualKeyCode={"Enter": 13}.get(key, 0))
        self.call("Input.dispatchKeyEvent", type="keyUp", key=key, code=code)

    def screenshot(self, path):
        data = self.call("Page.captureScreenshot", format="png")["data"]
        with open(path, "wb") as f:
            f.write(base64.b64decode(data))


# Helpers defined in the page for the test (reading the DOM only: the page's own code is used
# through the mouse and the keyboard).
HELPERS = r"""
window.$status = () => document.getElementById('status').textContent;
window.$rows = () => [...document.querySelectorAll('#moves tbody tr')].map(r => ({
  uci: r.dataset.uci, san: r.querySelector('button').textContent, kind: r.className,
  value: r.querySelector('td.value').textContent}));
window.$centre = (name) => { const b = document.querySelector(`rect[data-square="${name}"]`).getBoundingClientRect();
  return [b.left + b.width / 2, b.top + b.height / 2]; };
window.$fen = () => document.getElementById('board').dataset.fen;
window.$sans = () => document.getElementById('pgn').value.split('\n\n')[1].split(/\s+/)
  .filter(t => t && !/^\d+\.(\.\.)?$/.test(t) && !/^(1-0|0-1|1\/2-1\/2|\*)$/.test(t));
true
"""


def probe(base, fen, size=8):
    query = {"fen": fen} | ({"size": size} if size != 8 else {})
    url = f"{base}standard?{urllib.parse.urlencode(query)}"
    return json.load(urllib.request.urlopen(url))


def expected_value(m):
    """The page's value of a move for its mover, from the server's value for the opponent."""
    if m["checkmate"]:
        return "win", "checkmate"
    if m["category"] == "loss":
        return "win", f"mate in {-m['dtm'] // 2 + 1}"
    if m["category"] == "win":
        return "loss", f"mated in {(m['dtm'] + 1) // 2}"
    return "draw", "stalemate" if m["stalemate"] else ("draw: takes the rook" if m["zeroing"] else "draw")


def type_into(browser, element_id, text):
    browser.js(f"document.getElementById('{element_id}').focus(); document.getElementById('{element_id}').select(); true")
    browser.call("Input.insertText", text=text)
    browser.key("Enter", text="\r")


def settled(browser):
    """The page shows a position (the move table filled, or a game's end) and is not thinking."""
    return browser.wait("document.querySelector('#moves tbody tr') !== null || $status().startsWith('Game over')"
                        " ? !$status().includes('thinking') : false", "the page to settle")


def move_table_matches_server(browser, base, fen, size=8):
    rows = browser.js("$rows()")
    answer = probe(base, fen, size)
    check([r["uci"] for r in rows] == [m["uci"] for m in answer["moves"]],
          f"the move table's moves differ from /standard's for {fen}: {[r['uci'] for r in rows]}")
    for r, m in zip(rows, answer["moves"]):
        kind, value = expected_value(m)
        check(r["san"] == m["san"] and r["kind"] == kind and r["value"] == value,
              f"{fen}: row {r} but /standard says {m['san']} {kind} {value}")
    return rows


def explain(base, fen, size=8):
    query = {"fen": fen} | ({"size": size} if size != 8 else {})
    return json.load(urllib.request.urlopen(f"{base}api/explain?{urllib.parse.urlencode(query)}"))


def square_of(name):
    return ord(name[0]) - ord("a"), int(name[1:]) - 1


def play_by_keyboard(browser, uci, flipped):
    """Plays a move with the board's keyboard: arrows to the piece, Enter, arrows, Enter."""
    frm = uci[: 2 if uci[2].isalpha() else 3]
    to = uci[len(frm):]
    browser.js("document.getElementById('board').focus(); true")
    sign = -1 if flipped else 1
    for target in (frm, to):
        cursor = browser.js("document.getElementById('board').dataset.cursor")
        (cf, cr), (tf, tr) = square_of(cursor), square_of(target)
        keys = (["ArrowRight" if (tf - cf) * sign > 0 else "ArrowLeft"] * abs(tf - cf) +
                ["ArrowUp" if (tr - cr) * sign > 0 else "ArrowDown"] * abs(tr - cr))
        for k in keys:
            browser.key(k)
        reached = browser.js("document.getElementById('board').dataset.cursor")
        check(reached == target, f"the arrow keys took the cursor to {reached}, not {target}")
        browser.key("Enter", text="\r")


def play_by_mouse(browser, uci, drag):
    """Plays a move on the board: press and release on each square, or one drag."""
    frm = uci[: 2 if uci[2].isalpha() else 3]
    to = uci[len(frm):]
    (x1, y1), (x2, y2) = browser.js(f"$centre('{frm}')"), browser.js(f"$centre('{to}')")
    browser.mouse("mousePressed", x1, y1)
    if drag:
        for i in range(1, 6):
            browser.mouse("mouseMoved", x1 + (x2 - x1) * i / 5, y1 + (y2 - y1) * i / 5)
        browser.mouse("mouseReleased", x2, y2)
    else:
        browser.mouse("mouseReleased", x1, y1)
        browser.mouse("mousePressed", x2, y2)
        browser.mouse("mouseReleased", x2, y2)


def run(args, work):
    db = os.path.join(work, "page.db")
    for cmd in ([args.rookie, "tablebase", "build", "--db", db],
                [args.rookie, "train", "--db", db, "--name", "p1", "--games", "2000", "--seed", "7"]):
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with open(db, "rb") as f:
        db_bytes = f.read()
    server = subprocess.Popen([args.rookie, "serve", "--db", db, "--port", "0", "--quiet"],
                              stdout=subprocess.PIPE, text=True)
    browser = None
    try:
        line = server.stdout.readline()
        check(line.startswith("rookie serve: listening on "), f"rookie serve said {line!r}")
        base = line.split()[-1]
        browser = Browser(os.path.join(work, "profile"))
        browser.call("Page.navigate", url=base)
        browser.wait("document.readyState === 'complete' && document.querySelector('#moves tbody tr') !== null",
                     "the page's first position")
        browser.js(HELPERS)

        # A FEN typed into the field: the move table holds every legal move with the server's value.
        fen = "8/8/8/8/8/2k5/1R6/K7 w - - 0 1"
        type_into(browser, "fen", fen)
        browser.wait(f"$fen() === '{fen}' && document.querySelectorAll('#moves tbody tr').length > 0",
                     "the typed FEN")
        settled(browser)
        rows = move_table_matches_server(browser, base, fen)
        check(len(rows) == len(probe(base, fen)["moves"]) > 0, "an empty move table")
        check(browser.js("document.getElementById('verdict').textContent") == "White to move mates in 16.",
              "the verdict of the typed FEN")
        check(rows[0]["value"] == "mate in 16" and rows[0]["kind"] == "win",
              f"the best move of a mate in 16 reads {rows[0]}")
        browser.wait("document.querySelectorAll('#relations li').length > 0", "the relational view")
        # The r-action the first policy plays (after the shield) is the one drawn at first.
        plays = explain(base, fen)["policies"][0]["shield"]["plays"]
        pressed = browser.js("document.querySelector('#ractions button[aria-pressed=\"true\"]')?.dataset.raction")
        check(pressed == plays, f"the r-action drawn at first is {pressed}, the policy plays {plays}")
        check(browser.js("document.querySelectorAll('#board line.arrow').length") > 0, "no arrow drawn")
        # An r-action picked in the relational view is drawn as arrows on the board.
        browser.js("document.querySelector('#ractions button[data-raction=\"rook_safe\"]').click(); true")
        check(browser.js("document.querySelectorAll('#board line.arrow').length") == 2,
              "rook_safe's two moves are not drawn as arrows")

        # A game against rookie: it plays the rook (a learned policy under the progress shield),
        # the test plays the lone king's longest resistance from the move table.
        browser.js("document.getElementById('human-side').value = 'lone';"
                   "document.getElementById('human-side').dispatchEvent(new Event('change'));"
                   "document.getElementById('strategy').value = 'learned:progress';"
                   "document.getElementById('strategy').dispatchEvent(new Event('change')); true")
        browser.js("document.getElementById('new-game').click(); true")
        flipped = False
        for ply in range(100):
            status = browser.wait("$status().startsWith('Your move') || $status().startsWith('Game over')"
                                  " ? $status() : ''", "rookie's move")
            if status.startswith("Game over"):
                break
            before, played = browser.js("$fen()"), len(browser.js("$sans()"))
            rows = browser.js("$rows()")
            best = rows[0]
            if ply == 0:
                # The lone king's table: every move loses, the longest resistance first.
                move_table_matches_server(browser, base, before)
                check(all(r["kind"] == "loss" and r["value"].startswith("mated in ") for r in rows),
                      f"the lone king's moves: {rows}")
                type_into(browser, "move-input", best["san"])
            elif ply == 1:
                # On the flipped board, with the keyboard; the mouse moves after it are on it too.
                browser.js("document.getElementById('flip').click(); true")
                flipped = True
                play_by_keyboard(browser, best["uci"], flipped)
            else:
                play_by_mouse(browser, best["uci"], drag=ply % 2 == 0)
            browser.wait(f"$fen() !== {json.dumps(before)}", f"the move {best['san']}")
            sans = browser.js("$sans()")
            check(len(sans) > played and sans[played] == best["san"],
                  f"ply {ply}: the game recorded {sans[played:]} for {best['san']}")
        status = browser.js("$status()")
        check(status == "Game over: checkmate, 1-0.", f"the game ended '{status}', not in mate")
        why = browser.js("document.getElementById('why').textContent")
        check(why.startswith("rookie played ") and "#" in why, f"the last 'why' line: {why!r}")
        pgn = browser.js("document.getElementById('pgn').value")
        check('[Result "1-0"]' in pgn and f'[FEN "{fen}"]' in pgn and pgn.rstrip().endswith("1-0")
              and "#" in pgn, f"the PGN: {pgn}")
        check(browser.js("document.querySelectorAll('#game-moves li').length") >= 2, "no move list")
        check(browser.js("document.getElementById('error').textContent") == "", "an error line after the game")
        browser.screenshot(os.path.join(args.out, "serve-page.png"))

        # 10x10: a board of 100 squares, whose move table is the server's for its FEN.
        browser.js("document.getElementById('size').value = '10';"
                   "document.getElementById('size').dispatchEvent(new Event('change')); true")
        browser.wait("document.querySelectorAll('#board rect.sq').length === 100", "the 10x10 board")
        settled(browser)
        fen10 = browser.js("$fen()")
        check(fen10.count("/") == 9, f"the 10x10 FEN {fen10}")
        move_table_matches_server(browser, base, fen10, 10)
        # Still flipped from the game: the first file label is the last file.
        check(browser.js("document.querySelector('#board text.coord').textContent") == "j",
              "the flipped board's first file is not j")
        browser.wait("document.querySelectorAll('#relations li').length > 0", "the 10x10 relational view")
        check(browser.js("document.getElementById('error').textContent") == "", "an error line on 10x10")
        browser.screenshot(os.path.join(args.out, "serve-page-10x10.png"))

        # A phone-wide window: one column, nothing wider than the screen.
        browser.call("Emulation.setDeviceMetricsOverride", width=390, height=844, deviceScaleFactor=2,
                     mobile=True)
        time.sleep(0.3)
        width = browser.js("document.documentElement.scrollWidth")
        check(width <= 390, f"the page is {width} px wide on a 390 px screen")
        browser.screenshot(os.path.join(args.out, "serve-page-phone.png"))

        check(not browser.errors, "the page's console reported: " + "; ".join(browser.errors))
    finally:
        if browser:
            browser.close()
        server.terminate()
        server.wait(timeout=30)
    with open(db, "rb") as f:
        check(f.read() == db_bytes, "the database changed while the page used it")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rookie", required=True, help="the rookie binary")
    parser.add_argument("--out", required=True, help="where the screenshots go")
    args = parser.parse_args()
    if websocket is None or not os.path.exists(CHROMIUM):
        why = "needs Debian's chromium and python3-websocket (make deps)"
        if os.environ.get("ROOKIE_FAIL_ON_SKIP", "0") not in ("", "0"):
            print(f"FAILED: ROOKIE_FAIL_ON_SKIP is set, so the test may not skip: it {why}")
            return 1
        print(f"skipped: {why}")
        return SKIP
    os.makedirs(args.out, exist_ok=True)
    with tempfile.TemporaryDirectory() as work:
        try:
            run(args, work)
        except (Failure, subprocess.CalledProcessError, OSError) as e:
            print(f"FAILED: {e}")
            return 1
    print(f"passed; screenshots in {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
