"""rookie.Tablebase().probe: the Lichess API's shape, checked against rookie's command line on
random 8x8 positions and against an independent solver written here on 4x4 and 5x5."""

import unittest

import numpy as np

import rookie
from support import FILES, fen_from, rookie_json


def fen_of(n, wk, wr, bk, stm):
    """A FEN on the n x n board; squares are (file, rank) pairs, wr may be None."""
    name = lambda sq: f"{FILES[sq[0]]}{sq[1] + 1}"
    pieces = {name(wk): "K", name(bk): "k"}
    if wr is not None:
        pieces[name(wr)] = "R"
    return fen_from(n, pieces, stm)


def king_steps(sq, n):
    f, r = sq
    return [(f + df, r + dr) for df in (-1, 0, 1) for dr in (-1, 0, 1)
            if (df or dr) and 0 <= f + df < n and 0 <= r + dr < n]


def rook_attacks(wr, blockers, n):
    out = []
    for df, dr in ((1, 0), (-1, 0), (0, 1), (0, -1)):
        f, r = wr
        while True:
            f, r = f + df, r + dr
            if not (0 <= f < n and 0 <= r < n):
                break
            out.append((f, r))
            if (f, r) in blockers:
                break
    return out


def solve(n):
    """Depth to mate in white moves of every legal KRK position, by plain retrograde rounds:
    {(wk, wr, bk, stm): dtm}, draws absent. Written from the rules, sharing nothing with rookie."""
    squares = [(f, r) for f in range(n) for r in range(n)]

    def attacked(wk, wr, sq, without):  # by white, the black king lifted from `without`
        return sq in king_steps(wk, n) or (wr is not None and sq != wr
                                           and sq in rook_attacks(wr, {wk} - {without}, n))

    def legal(wk, wr, bk, stm):
        if len({wk, wr, bk}) < 3 or bk in king_steps(wk, n):
            return False
        return stm == "b" or not (bk in rook_attacks(wr, {wk}, n))

    def black_moves(wk, wr, bk):
        return [to for to in king_steps(bk, n)
                if to != wk and not (to == wr and wr in king_steps(wk, n))
                and not attacked(wk, wr if to != wr else None, to, bk)]

    def white_moves(wk, wr, bk):
        out = [(to, wr) for to in king_steps(wk, n) if to not in (wr, bk)
               and to not in king_steps(bk, n)]
        out += [(wk, to) for to in rook_attacks(wr, {wk, bk}, n) if to not in (wk, bk)]
        return out

    positions = [(wk, wr, bk, stm) for wk in squares for wr in squares for bk in squares
                 for stm in "wb" if legal(wk, wr, bk, stm)]
    dtm = {}
    succ = {}
    for p in positions:
        wk, wr, bk, stm = p
        if stm == "b":
            moves = black_moves(wk, wr, bk)
            succ[p] = None if any(m == wr for m in moves) else [(wk, wr, m, "w") for m in moves]
            in_check = bk in rook_attacks(wr, {wk}, n)
            if not moves and in_check:
                dtm[p] = 0
            elif not moves:
                succ[p] = None  # stalemate
        else:
            succ[p] = [(k, r, bk, "b") for k, r in white_moves(wk, wr, bk)]
    d = 0
    while True:
        new_w = [p for p in positions if p[3] == "w" and p not in dtm
                 and any(dtm.get(q) == d for q in succ[p])]
        for p in new_w:
            dtm[p] = d + 1
        new_b = [p for p in positions if p[3] == "b" and p not in dtm and succ[p]
                 and all(q in dtm for q in succ[p]) and max(dtm[q] for q in succ[p]) == d + 1]
        for p in new_b:
            dtm[p] = d + 1
        if not new_w and not new_b:
            return positions, dtm
        d += 1


class Shape(unittest.TestCase):
    def test_lichess_fields_and_signs(self):
        tb = rookie.Tablebase()
        w = tb.probe("8/8/8/8/8/2k5/1R6/K7 w - - 0 1")
        self.assertEqual((w["category"], w["dtm"]), ("win", 31))  # mate in 16: 2 * 16 - 1
        self.assertEqual(set(w["moves"][0]), {"uci", "san", "category", "dtm", "checkmate",
                                              "stalemate", "insufficient_material", "zeroing"})
        b = tb.probe("8/8/8/8/8/2k5/1R6/K7 b - - 0 1")
        self.assertEqual((b["category"], b["dtm"]), ("loss", -32))  # mated after 16 moves
        mated = tb.probe("k6R/8/1K6/8/8/8/8/8 b - - 0 1")
        self.assertEqual((mated["category"], mated["dtm"], mated["checkmate"]), ("loss", 0, True))
        self.assertEqual(mated["moves"], [])
        mate_in_one = tb.probe("k7/8/1K6/8/8/8/8/7R w - - 0 1")
        self.assertEqual(mate_in_one["dtm"], 1)
        self.assertEqual(mate_in_one["moves"][0]["uci"], "h1h8")
        self.assertTrue(mate_in_one["moves"][0]["checkmate"])
        stalemate = tb.probe("k7/8/K7/8/8/8/8/1R6 b - - 0 1")
        self.assertEqual((stalemate["category"], stalemate["dtm"], stalemate["stalemate"]),
                         ("draw", None, True))
        take = tb.probe("8/8/8/8/8/8/1kR5/7K b - - 0 1")
        self.assertEqual(take["category"], "draw")
        self.assertEqual(take["moves"][0]["uci"], "b2c2")  # the capture draws: best first
        self.assertTrue(take["moves"][0]["insufficient_material"])
        self.assertTrue(take["moves"][0]["zeroing"])
        bare = tb.probe("8/8/8/8/8/2k5/8/K7 w - - 0 1")
        self.assertEqual((bare["category"], bare["insufficient_material"]), ("draw", True))
        black_rook = tb.probe("8/8/8/8/8/2K5/1r6/k7 b - - 0 1")  # colours flipped back
        self.assertEqual((black_rook["category"], black_rook["dtm"]), ("win", 31))
        self.assertTrue(black_rook["moves"][0]["uci"][0] in "ab")

    def test_bad_input(self):
        tb = rookie.Tablebase()
        with self.assertRaisesRegex(ValueError, "bad FEN 'nonsense'"):
            tb.probe("nonsense")
        with self.assertRaisesRegex(ValueError, "size=2"):
            rookie.Tablebase(size=2)
        with self.assertRaisesRegex(ValueError, "bad FEN"):
            rookie.Tablebase(size=5).probe("8/8/8/8/8/2k5/1R6/K7 w - - 0 1")


class Agreement(unittest.TestCase):
    def agree_with_the_command_line(self, n, count, seed):
        """probe on `count` random legal n x n positions equals `rookie tablebase probe --size n
        --json`: the value, and the set of best moves."""
        rng = np.random.default_rng(seed)
        tb = rookie.Tablebase(size=n)
        fens = []
        while len(fens) < count:
            wk, wr, bk = (tuple(rng.integers(0, n, 2)) for _ in range(3))
            fen = fen_of(n, wk, wr, bk, "wb"[int(rng.integers(2))])
            try:
                tb.probe(fen)
            except ValueError:
                continue  # illegal placement
            fens.append(fen)
        answers = rookie_json("tablebase", "probe", "--size", str(n), "--quiet",
                              stdin="\n".join(fens) + "\n")
        self.assertEqual(len(answers), count)
        for fen, cli in zip(fens, answers):
            self.assertEqual(cli["fen"], fen)
            got = tb.probe(fen)
            white = fen.split()[1] == "w"
            if cli["result"] == "draw":
                expected = ("draw", None)
            elif cli["result"] == "mated":
                expected = ("loss", 0)
            else:
                expected = ("win", 2 * cli["dtm"] - 1) if white else ("loss", -2 * cli["dtm"])
            self.assertEqual((got["category"], got["dtm"]), expected, fen)
            top = [m for m in got["moves"] if (m["category"], m["dtm"], m["checkmate"]) ==
                   (got["moves"][0]["category"], got["moves"][0]["dtm"],
                    got["moves"][0]["checkmate"])] if got["moves"] else []
            if cli["result"] != "draw" or not white:
                self.assertEqual(sorted(m["uci"] for m in top), sorted(cli["best"]), fen)
            # Lichess's move values: the position's DTM is one ply more than its best move's.
            if got["dtm"] and got["category"] == "win":
                self.assertEqual(got["dtm"], 1 - got["moves"][0]["dtm"], fen)
            if got["category"] == "loss" and not got["checkmate"]:
                self.assertEqual(got["dtm"], -got["moves"][0]["dtm"] - 1, fen)

    def test_against_the_command_line_on_random_positions(self):
        self.agree_with_the_command_line(8, 300, 2026)

    def test_against_the_command_line_on_n_x_n_boards(self):
        for n in (3, 5, 12, 16):
            with self.subTest(n=n):
                self.agree_with_the_command_line(n, 40, 2026 + n)

    def test_every_position_against_an_independent_solver(self):
        for n in (4, 5):
            with self.subTest(n=n):
                positions, dtm = solve(n)
                tb = rookie.Tablebase(size=n)
                for p in positions:
                    wk, wr, bk, stm = p
                    got = tb.probe(fen_of(n, wk, wr, bk, stm))
                    if p not in dtm:
                        self.assertEqual(got["category"], "draw", p)
                    elif stm == "w":
                        self.assertEqual((got["category"], got["dtm"]), ("win", 2 * dtm[p] - 1), p)
                    else:
                        self.assertEqual((got["category"], got["dtm"]), ("loss", -2 * dtm[p]), p)
                self.assertGreater(len(dtm), len(positions) // 2)


if __name__ == "__main__":
    unittest.main()
