#!/usr/bin/env bash
# rookie's learned strategy against Stockfish in xboard, the way a user plays it: xboard runs
# `rookie uci` through polyglot (-fUCI) on a virtual display (Xvfb), one match game per start,
# saved as PGN. It prints one line per game and a summary; exit 1 if a saved game is not a mate
# within the fifty-move rule.
#
#   bench/xboard-match.sh [GAMES] [SEED] [SHIELD]     (defaults: 20 games, seed 1, progress)
#
# The policy is trained afresh (`rookie train --episodes 5000 --seed SEED`), the starts are the
# paper's protocol's random starts for SEED. Needs build/rookie and the Debian packages xboard,
# xvfb, polyglot and stockfish (apt-get install xboard xvfb polyglot stockfish). Debian's xboard
# 4.9.1 stays up after a match (it is stopped once the game is saved) and, started many times
# in a row, now and then dies inside GTK before saving a game: such a game is replayed (at most
# twice) and its crashes counted apart; a start that never gets a saved game is reported and
# makes the exit status 1 (nothing was shown for it).
set -euo pipefail
cd "$(dirname "$0")/.."
games=${1:-20}
seed=${2:-1}
shield=${3:-progress}
rookie=$PWD/build/rookie
for program in /usr/games/xboard /usr/bin/Xvfb /usr/games/polyglot /usr/games/stockfish "$rookie"; do
    [[ -x $program ]] || { echo "xboard-match: $program is missing" >&2; exit 2; }
done
work=$(mktemp -d)
trap 'kill "$xvfb" 2>/dev/null || true; rm -rf "$work"' EXIT
"$rookie" train --episodes 5000 --seed "$seed" --name p --db "$work/p.db" --quiet >/dev/null
"$rookie" eval --strategy manual --positions "$games" --repeat 1 --seed "$seed" \
    --pgn "$work/starts.pgn" --db "$work/p.db" --quiet >/dev/null
grep -o '^\[FEN "[^"]*"\]' "$work/starts.pgn" | sed 's/^\[FEN "\(.*\)"\]$/\1/' >"$work/starts.fen"

exec 3< <(Xvfb -displayfd 1 -nolisten tcp -screen 0 800x600x24 2>/dev/null)
xvfb=$!
read -r display <&3
export DISPLAY=:$display PATH=/usr/games:$PATH

# One match game from the position in $1, saved to $2; returns once the game is saved or
# xboard has ended (120 s at most).
play() {
    /usr/games/xboard -fcp "$rookie uci" -fUCI -fd "$work" \
        -firstOptions "Strategy=learned,Policy=p,Shield=$shield,Database=$work/p.db" \
        -scp /usr/games/stockfish -sUCI -sd "$work" -mm -lpf "$1" -lpi 1 -sgf "$2" \
        -tc 0:10 -inc 0.1 -xponder -saveSettingsOnExit false -settingsFile "$work/xboard.conf" \
        </dev/null >"$2.log" 2>&1 &
    local gui=$! waited=0
    while kill -0 "$gui" 2>/dev/null && ((waited < 600)); do
        grep -qE '\} (1-0|0-1|1/2-1/2|\*)' "$2" 2>/dev/null && break
        sleep 0.2
        waited=$((waited + 1))
    done
    kill "$gui" 2>/dev/null || true
    sleep 0.5
    kill -9 "$gui" 2>/dev/null || true
    wait "$gui" 2>/dev/null || true
}

n=0 mates=0 longest=0 total=0 failures=0 bad=0
while read -r fen; do
    n=$((n + 1))
    echo "$fen" >"$work/start.fen"
    pgn=""
    for attempt in 1 2 3; do
        rm -f "$work/game.pgn"
        play "$work/start.fen" "$work/game.pgn"
        if grep -qE '\} (1-0|0-1|1/2-1/2|\*)' "$work/game.pgn" 2>/dev/null; then
            pgn=$(cat "$work/game.pgn")
            break
        fi
        failures=$((failures + 1))
    done
    if [[ -z $pgn ]]; then
        echo "game $n: xboard saved no game in 3 attempts ($fen)"
        bad=$((bad + 1))
        continue
    fi
    # White moves: the number of the last move (the games start with white to move).
    moves=$(grep -oE '(^|[ ])[0-9]+\. ' <<<"$pgn" | tr -dc '0-9\n' | sort -n | tail -1 || true)
    moves=${moves:-0}
    if grep -q '{Xboard adjudication: Checkmate} 1-0' <<<"$pgn" && ((moves > 0 && moves <= 50)); then
        mates=$((mates + 1))
        total=$((total + moves))
        ((moves > longest)) && longest=$moves
        echo "game $n: mate in $moves ($fen)"
    else
        echo "game $n: NOT MATED within 50 moves: $(grep -oE '\} (1-0|0-1|1/2-1/2|\*)$' <<<"$pgn" | tail -1) ($fen)"
        bad=$((bad + 1))
    fi
done <"$work/starts.fen"
echo "xboard-match: $mates of $n games mated within the fifty-move rule (shield $shield, seed $seed);" \
    "mean $(awk -v t="$total" -v m="$mates" 'BEGIN { printf "%.2f", m ? t / m : 0 }') white moves," \
    "longest $longest; xboard died before saving $failures time(s)"
((bad == 0))
