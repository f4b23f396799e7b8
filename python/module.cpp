// rookie._rookie: the C++ side of the Python module (docs/python.md). The Python package
// (python/rookie/) wraps these in Gymnasium's API; everything that computes is here or below.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "board/fen.hpp"
#include "board/movegen.hpp"
#include "board/notation.hpp"
#include "board/sized_notation.hpp"
#include "domains/krk/defender.hpp"
#include "domains/krk/optimize.hpp"
#include "domains/krk/policies.hpp"
#include "experiments/evaluation_json.hpp"
#include "experiments/registry.hpp"
#include "experiments/tablebase_source.hpp"
#include "python/batch.hpp"
#include "python/krk_context.hpp"
#include "python/krk_game.hpp"
#include "ractions/ractions.hpp"
#include "relations/relations.hpp"
#include "store/baseline_table.hpp"
#include "store/rookie_db.hpp"
#include "tablebase/evaluate.hpp"
#include "tablebase/retrograde.hpp"
#include "tablebase/sized_tablebase.hpp"

namespace py = pybind11;

namespace rookie::py_module {

using rookie::python::Batch;
using rookie::python::krk_context;
using rookie::python::KrkContext;

// ---- Batches ----------------------------------------------------------------------------------

py::array bytes_array(const std::vector<std::uint8_t>& data, std::vector<long> shape,
                      bool as_int8) {
    std::vector<py::ssize_t> s(shape.begin(), shape.end());
    if (as_int8)
        return py::array_t<std::int8_t>(s, reinterpret_cast<const std::int8_t*>(data.data()));
    return py::array_t<std::uint8_t>(s, data.data());
}

template <class T>
py::array_t<T> vector_array(const std::vector<T>& data) {
    return py::array_t<T>(py::ssize_t(data.size()), data.data());
}

py::array observation(const Batch& b, bool final) {
    if (b.obs_kind() == python::ObsKind::Discrete)
        return vector_array(final ? b.final_obs_id : b.obs_id);
    std::vector<long> shape{b.num_envs()};
    shape.insert(shape.end(), b.obs_shape().begin(), b.obs_shape().end());
    return bytes_array(final ? b.final_obs : b.obs, shape, b.obs_kind() == python::ObsKind::Bits);
}

// The N x A mask: int8 (Gymnasium's action_mask, for Discrete.sample(mask=...)) or bool.
py::array action_mask(const Batch& b, bool as_int8) {
    const std::vector<py::ssize_t> shape{py::ssize_t(b.num_envs()), py::ssize_t(b.action_count())};
    if (as_int8)
        return py::array_t<std::int8_t>(shape, reinterpret_cast<const std::int8_t*>(b.mask.data()));
    py::array_t<bool> out(shape);
    std::copy(b.mask.begin(), b.mask.end(), static_cast<bool*>(out.mutable_data()));
    return out;
}

python::Autoreset autoreset_of(const std::string& name) {
    if (name == "off") return python::Autoreset::Off;
    if (name == "same_step") return python::Autoreset::SameStep;
    if (name == "next_step") return python::Autoreset::NextStep;
    throw py::value_error(
        fmt::format("autoreset='{}': expected 'off', 'same_step' or 'next_step'", name));
}

python::IllegalAction illegal_action_of(const std::string& name) {
    if (name == "raise") return python::IllegalAction::Raise;
    if (name == "penalty") return python::IllegalAction::Penalty;
    if (name == "terminate") return python::IllegalAction::Terminate;
    throw py::value_error(
        fmt::format("illegal_action='{}': expected one of 'penalty', 'terminate', 'raise'", name));
}

py::array bool_array(const std::vector<std::uint8_t>& v) {
    py::array_t<bool> out(py::ssize_t(v.size()));
    std::copy(v.begin(), v.end(), static_cast<bool*>(out.mutable_data()));
    return out;
}

std::string kind_name(python::ObsKind k) {
    switch (k) {
        case python::ObsKind::Bits:
            return "bits";
        case python::ObsKind::Discrete:
            return "discrete";
        case python::ObsKind::Planes:
            return "planes";
    }
    return "";
}

void check_index(const Batch& b, int i) {
    if (i < 0 || i >= b.num_envs())
        throw py::index_error(
            fmt::format("environment {} out of range 0..{}", i, b.num_envs() - 1));
}

void bind_batch(py::module_& m) {
    py::class_<Batch>(m, "Batch", "N copies of one environment, stepped together in C++.")
        .def_property_readonly("num_envs", &Batch::num_envs)
        .def_property_readonly("action_count", &Batch::action_count)
        .def_property_readonly("obs_kind", [](const Batch& b) { return kind_name(b.obs_kind()); })
        .def_property_readonly("obs_shape", &Batch::obs_shape)
        .def_property_readonly("obs_count", &Batch::obs_count)
        .def_property_readonly("max_steps", &Batch::max_steps)
        .def(
            "seed",
            [](Batch& b, int i, std::uint64_t s) {
                check_index(b, i);
                b.seed(i, s);
            },
            py::arg("i"), py::arg("seed"))
        .def(
            "reset",
            [](Batch& b, int i) {
                check_index(b, i);
                b.reset(i);
            },
            py::arg("i"))
        .def(
            "reset_to",
            [](Batch& b, int i, const std::string& start) {
                check_index(b, i);
                try {
                    b.reset_to(i, start);
                } catch (const std::invalid_argument& e) {
                    throw py::value_error(e.what());
                }
            },
            py::arg("i"), py::arg("start"))
        .def(
            "step",
            [](Batch& b, py::array_t<std::int64_t, py::array::c_style | py::array::forcecast> a,
               const std::string& autoreset_name) {
                const python::Autoreset autoreset = autoreset_of(autoreset_name);
                if (a.ndim() != 1 || a.shape(0) != b.num_envs())
                    throw py::value_error(fmt::format(
                        "expected {} actions, got an array of shape "
                        "({})",
                        b.num_envs(),
                        a.ndim() == 1 ? std::to_string(a.shape(0)) : "not one-dimensional"));
                try {
                    b.step(a.data(), autoreset);
                } catch (const std::invalid_argument& e) {
                    throw py::value_error(e.what());
                }
            },
            py::arg("actions"), py::arg("autoreset"))
        .def("observation", [](const Batch& b) { return observation(b, false); })
        .def("final_observation", [](const Batch& b) { return observation(b, true); })
        .def("action_mask", &action_mask, py::arg("as_int8") = false)
        .def_property(
            "illegal_action",
            [](const Batch& b) {
                switch (b.illegal_action()) {
                    case python::IllegalAction::Penalty:
                        return std::string("penalty");
                    case python::IllegalAction::Terminate:
                        return std::string("terminate");
                    case python::IllegalAction::Raise:
                        break;
                }
                return std::string("raise");
            },
            [](Batch& b, const std::string& name) {
                b.set_illegal_action(illegal_action_of(name));
            })
        .def_property_readonly("illegal_reward", &Batch::illegal_reward)
        .def("illegal", [](const Batch& b) { return bool_array(b.illegal); })
        .def("snapshot",
             [](const Batch& b, int i) {
                 check_index(b, i);
                 return b.snapshot(i);
             })
        .def("restore",
             [](Batch& b, int i, const std::string& text) {
                 check_index(b, i);
                 try {
                     b.restore(i, text);
                 } catch (const std::invalid_argument& e) {
                     throw py::value_error(e.what());
                 }
             })
        .def("reward", [](const Batch& b) { return vector_array(b.reward); })
        .def("terminated", [](const Batch& b) { return bool_array(b.terminated); })
        .def("truncated", [](const Batch& b) { return bool_array(b.truncated); })
        .def("success", [](const Batch& b) { return bool_array(b.success); })
        .def("steps", [](const Batch& b) { return vector_array(b.steps); })
        .def("keys",
             [](const Batch& b) {
                 py::array_t<std::uint64_t> out(b.num_envs());
                 auto* d = static_cast<std::uint64_t*>(out.mutable_data());
                 for (int i = 0; i < b.num_envs(); ++i) d[i] = b.key(i);
                 return out;
             })
        .def("render", [](const Batch& b, int i) {
            check_index(b, i);
            return b.render(i);
        });

    m.def(
        "make_krk",
        [](int n, const std::string& observation, const std::string& defender, int size,
           bool tables) {
            if (observation != "relational" && observation != "board")
                throw py::value_error(
                    fmt::format("observation='{}': expected 'relational' or 'board'", observation));
            if (defender != "random" && defender != "optimal")
                throw py::value_error(
                    fmt::format("defender='{}': expected 'random' or 'optimal'", defender));
            try {
                return python::make_krk(
                    n, {observation == "board", defender == "optimal", size, tables});
            } catch (const std::invalid_argument& e) {
                throw py::value_error(e.what());
            }
        },
        py::arg("num_envs"), py::arg("observation"), py::arg("defender"), py::arg("size") = 8,
        py::arg("tables") = true,
        "KRK-v0's batch on the n x n board; tables=False plays 8x8 through the n x n code (the "
        "tests' oracle)");
    m.def(
        "make_grid",
        [](int n, int w, int h, bool relational) {
            try {
                return python::make_grid(n, w, h, relational);
            } catch (const std::invalid_argument& e) {
                throw py::value_error(e.what());
            }
        },
        py::arg("num_envs"), py::arg("width"), py::arg("height"), py::arg("relational"));
    m.def(
        "make_taxi",
        [](int n, const std::string& variant, bool relational) {
            try {
                return python::make_taxi(n, variant, relational);
            } catch (const std::invalid_argument& e) {
                throw py::value_error(e.what());
            }
        },
        py::arg("num_envs"), py::arg("variant"), py::arg("relational"));
}

// ---- The two-agent game (rookie.aec) ----------------------------------------------------------

int agent_of(int agent) {
    if (agent != python::WhiteAgent && agent != python::BlackAgent)
        throw py::value_error(fmt::format("agent {}: expected 0 (white) or 1 (black)", agent));
    return agent;
}

// An agent's observation: int8 relation bits (MultiBinary) or uint8 planes (Box).
py::array game_observation(const python::KrkGame& g, int agent) {
    const auto shape = g.obs_shape(agent_of(agent));
    std::vector<std::uint8_t> data(std::size_t(g.obs_size(agent)));
    g.observe(agent, data.data());
    return bytes_array(data, shape, !g.board());
}

py::array game_mask(const python::KrkGame& g, int agent) {
    std::vector<std::uint8_t> data(std::size_t(g.action_count(agent_of(agent))));
    g.mask(agent, data.data());
    return bytes_array(data, {long(data.size())}, true);
}

void bind_krk_game(py::module_& m) {
    using python::KrkGame;
    py::class_<KrkGame>(m, "KrkGame", "KRK with two agents moving in turn (python/krk_game.hpp).")
        .def(py::init([](int size, const std::string& observation) {
                 if (observation != "relational" && observation != "board")
                     throw py::value_error(fmt::format(
                         "observation='{}': expected 'relational' or 'board'", observation));
                 return KrkGame(size, observation == "board");
             }),
             py::arg("size"), py::arg("observation"))
        .def_property_readonly("size", &KrkGame::size)
        .def("action_count", [](const KrkGame& g, int a) { return g.action_count(agent_of(a)); })
        .def("obs_shape", [](const KrkGame& g, int a) { return g.obs_shape(agent_of(a)); })
        .def("seed", &KrkGame::seed, py::arg("seed"))
        .def("reset", &KrkGame::reset)
        .def("reset_to", &KrkGame::reset_to, py::arg("fen"))  // std::invalid_argument: ValueError
        .def_property_readonly("to_move", &KrkGame::to_move)
        .def_property_readonly("ending",
                               [](const KrkGame& g) { return std::string(to_string(g.ending())); })
        .def_property_readonly("white_moves", &KrkGame::white_moves)
        .def("observe", &game_observation, py::arg("agent"))
        .def("mask", &game_mask, py::arg("agent"))
        .def("key", [](const KrkGame& g, int a) { return g.key(agent_of(a)); })
        .def("step", &KrkGame::step, py::arg("action"))
        .def("render", &KrkGame::render);
}

// ---- The tablebase, in the Lichess API's shape -----------------------------------------------

struct Value {
    std::string category;
    std::optional<int> dtm;  // signed plies, side to move's view
    bool checkmate = false, stalemate = false, insufficient = false;
};

// The value of p for its side to move, from the table's probe (white's DTM in white moves).
template <class P, class Probe>
Value value_of(const P& p, const Probe& probe, bool checkmate, bool stalemate) {
    Value v;
    v.insufficient = !p.has_rook();
    v.checkmate = checkmate;
    v.stalemate = stalemate;
    if (checkmate) {
        v.category = "loss";
        v.dtm = 0;
    } else if (probe.outcome == Outcome::Win && probe.dtm) {
        const int d = *probe.dtm;
        const bool white = p.side_to_move == Color::White;
        v.category = white ? "win" : "loss";
        v.dtm = white ? 2 * d - 1 : -2 * d;
    } else {
        v.category = "draw";
    }
    return v;
}

py::dict to_dict(const Value& v) {
    py::dict d;
    d["category"] = v.category;
    d["dtm"] = v.dtm ? py::object(py::int_(*v.dtm)) : py::object(py::none());
    d["checkmate"] = v.checkmate;
    d["stalemate"] = v.stalemate;
    d["insufficient_material"] = v.insufficient;
    return d;
}

// How good a move is for the mover, given its value for the opponent: smaller is better.
std::pair<int, int> rank_for_mover(const Value& after) {
    if (after.category == "loss") return {0, after.checkmate ? -1 : -*after.dtm};
    if (after.category == "draw") return {1, 0};
    return {2, -(after.dtm ? *after.dtm : 0)};
}

struct MoveRow {
    std::string uci, san;
    Value value;
    bool zeroing = false;
};

py::dict answer(const Value& v, std::vector<MoveRow> rows) {
    std::stable_sort(rows.begin(), rows.end(), [](const MoveRow& a, const MoveRow& b) {
        const auto ra = rank_for_mover(a.value), rb = rank_for_mover(b.value);
        return ra != rb ? ra < rb : a.uci < b.uci;
    });
    py::dict d = to_dict(v);
    py::list moves;
    for (const MoveRow& r : rows) {
        py::dict m = to_dict(r.value);
        m["uci"] = r.uci;
        m["san"] = r.san;
        m["zeroing"] = r.zeroing;
        moves.append(m);
    }
    d["moves"] = moves;
    return d;
}

class PyTablebase {
  public:
    PyTablebase(int size, std::optional<std::string> db) : size_(size) {
        if (size < 3 || size > 16)
            throw py::value_error(fmt::format("size={}: expected 3 to 16", size));
        try {
            if (size == 8) {
                tb_ = db ? load_tablebase(*db, true) : build_tablebase();
            } else {
                sized_ =
                    db ? load_sized_tablebase(*db, size, true) : sized::build_sized_tablebase(size);
            }
        } catch (const std::exception& e) {
            throw py::value_error(e.what());
        }
    }

    [[nodiscard]] int size() const { return size_; }

    py::dict probe(const std::string& fen) const {
        return size_ == 8 ? probe8(fen) : probe_sized(fen);
    }

  private:
    py::dict probe8(const std::string& fen) const {
        const auto parsed = parse_fen_oriented(fen);
        if (!parsed) throw py::value_error(fmt::format("bad FEN '{}': {}", fen, parsed.error()));
        const Position& p = parsed->position;
        const Value v = value_of(p, tb_.probe(p), is_checkmate(p), is_stalemate(p));
        std::vector<MoveRow> rows;
        for (Move m : legal_moves(p)) {
            const Position q = make_move(p, m);
            rows.push_back({to_uci(parsed->to_original(m)), to_san(*parsed, m),
                            value_of(q, tb_.probe(q), is_checkmate(q), is_stalemate(q)),
                            p.has_rook() && q.white_rook == Square::None});
        }
        return answer(v, std::move(rows));
    }

    py::dict probe_sized(const std::string& fen) const {
        const auto parsed = sized::parse_fen(fen, size_);
        if (!parsed) throw py::value_error(fmt::format("bad FEN '{}': {}", fen, parsed.error()));
        const sized::Position& p = *parsed;
        const Value v =
            value_of(p, sized_.probe(p), sized::is_checkmate(p), sized::is_stalemate(p));
        std::vector<MoveRow> rows;
        for (sized::Move m : sized::legal_moves(p)) {
            const sized::Position q = sized::make_move(p, m);
            rows.push_back(
                {sized::to_uci(m), sized::to_san(p, m),
                 value_of(q, sized_.probe(q), sized::is_checkmate(q), sized::is_stalemate(q)),
                 p.has_rook() && !q.has_rook()});
        }
        return answer(v, std::move(rows));
    }

    int size_;
    Tablebase tb_;
    sized::SizedTablebase sized_;
};

// ---- Exact evaluation -------------------------------------------------------------------------

std::optional<Defender> defender_of(const std::string& name) {
    return parse_defender(name);
}

// eval --json's form (experiments/evaluation_json.hpp) as a dict; the policy plays bare, as
// given, so its shield is None.
py::dict eval_dict(const std::string& strategy, const ExactEvaluation& e, double seconds) {
    auto j = evaluation_json(strategy, e, seconds);
    j["shield"] = nullptr;
    return py::module_::import("json").attr("loads")(j.dump()).cast<py::dict>();
}

Defender require_defender(const std::string& name) {
    const auto d = defender_of(name);
    if (!d)
        throw py::value_error(fmt::format("defender='{}': expected 'random' or 'optimal'", name));
    return *d;
}

double since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

py::dict evaluate_rspace(const py::dict& actions, const std::string& defender_name) {
    const Defender defender = require_defender(defender_name);
    krk::RSpacePolicy policy;
    for (auto [k, v] : actions) {
        const auto key = k.cast<long long>();
        const auto a = v.cast<long long>();
        if (key < 0 || key >= (1LL << krk::RelationCount))
            throw py::value_error(
                fmt::format("r-state {} is not a {}-bit relation set", key, krk::RelationCount));
        if (a < 0 || a >= krk::RActionCount)
            throw py::value_error(fmt::format("r-state {}: r-action {} is out of range 0..{}", key,
                                              a, krk::RActionCount - 1));
        policy[krk::RState(key)] = int(a);
    }
    const KrkContext& c = krk_context();
    long fallback = 0;
    for (std::uint32_t w = 0; w < c.graph.white_count(); ++w) {
        const auto it = policy.find(c.tables.rstate(w));
        if (it == policy.end() || !c.tables.moves(w, it->second)) ++fallback;
    }
    const auto start = std::chrono::steady_clock::now();
    ExactEvaluation e;
    {
        py::gil_scoped_release release;
        e = evaluate_exact(c.graph, krk::rspace_move_policy(c.tables, policy), defender);
    }
    py::dict d = eval_dict("rspace", e, since(start));
    d["fallback_starts"] = fallback;
    return d;
}

// A white policy given per start (graph id order): one action or a row of weights each.
py::dict evaluate_positions(const py::array& moves, const std::string& defender_name) {
    const Defender defender = require_defender(defender_name);
    const KrkContext& c = krk_context();
    const auto n = py::ssize_t(c.graph.white_count());
    const bool weights = moves.ndim() == 2;
    if (!(moves.ndim() == 1 && moves.shape(0) == n) &&
        !(weights && moves.shape(0) == n && moves.shape(1) == python::BoardActions))
        throw py::value_error(fmt::format(
            "moves must have shape ({},) (one action per position) or ({}, {}) (weights), not {}",
            n, n, python::BoardActions,
            moves.ndim() == 1   ? fmt::format("({},)", moves.shape(0))
            : moves.ndim() == 2 ? fmt::format("({}, {})", moves.shape(0), moves.shape(1))
                                : fmt::format("{} dimensions", moves.ndim())));
    // One distribution per start, checked before the evaluation.
    std::vector<MoveDistribution> policy(static_cast<std::size_t>(n));
    auto fail = [&](std::uint32_t w, const std::string& why) {
        throw py::value_error(
            fmt::format("position {} ({}): {}", w, to_fen(c.graph.white_position(w)), why));
    };
    if (weights) {
        const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>(moves);
        const double* row = a.data();
        for (std::uint32_t w = 0; w < std::uint32_t(n); ++w, row += python::BoardActions) {
            const Position& p = c.graph.white_position(w);
            std::array<bool, python::BoardActions> legal{};
            for (Move m : c.graph.white_moves(w)) {
                const int k = python::encode_move(p, m);
                legal[std::size_t(k)] = true;
                if (row[k] > 0) policy[w].add(m, row[k]);
            }
            for (int k = 0; k < python::BoardActions; ++k) {
                if (!(row[k] >= 0) || !std::isfinite(row[k]))
                    fail(w, fmt::format("weight {} of action {} is not a finite non-negative "
                                        "number",
                                        row[k], k));
                if (row[k] > 0 && !legal[std::size_t(k)])
                    fail(w, fmt::format("action {} has weight {} but is not a legal move (multiply "
                                        "by the action mask)",
                                        k, row[k]));
            }
            if (policy[w].empty()) fail(w, "no legal move has a positive weight");
        }
    } else {
        const auto a = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>(moves);
        for (std::uint32_t w = 0; w < std::uint32_t(n); ++w) {
            const Position& p = c.graph.white_position(w);
            for (Move m : c.graph.white_moves(w))
                if (python::encode_move(p, m) == a.data()[w]) policy[w].add(m);
            if (policy[w].empty())
                fail(w, fmt::format("action {} is not a legal move", a.data()[w]));
        }
    }
    const auto start = std::chrono::steady_clock::now();
    ExactEvaluation e;
    {
        py::gil_scoped_release release;
        e = evaluate_exact(
            c.graph, [&](const Position& p, MoveDistribution& out) { out = policy[c.graph.id(p)]; },
            defender);
    }
    return eval_dict("positions", e, since(start));
}

py::dict positions() {
    const KrkContext& c = krk_context();
    const auto n = py::ssize_t(c.graph.white_count());
    py::array_t<std::uint8_t> obs(
        {n, py::ssize_t(python::BoardPlanes), py::ssize_t(8), py::ssize_t(8)});
    py::array_t<bool> mask({n, py::ssize_t(python::BoardActions)});
    py::array_t<std::int8_t> bits({n, py::ssize_t(krk::RelationCount)});
    py::array_t<bool> offered({n, py::ssize_t(krk::RActionCount)});
    py::array_t<std::uint32_t> keys(n);
    py::list fens;
    auto* o = static_cast<std::uint8_t*>(obs.mutable_data());
    auto* mk = static_cast<bool*>(mask.mutable_data());
    auto* bt = static_cast<std::int8_t*>(bits.mutable_data());
    auto* of = static_cast<bool*>(offered.mutable_data());
    auto* ky = static_cast<std::uint32_t*>(keys.mutable_data());
    std::fill(mk, mk + n * python::BoardActions, false);
    for (std::uint32_t w = 0; w < std::uint32_t(n); ++w) {
        const Position& p = c.graph.white_position(w);
        python::write_planes(p, o + std::size_t(w) * python::BoardPlanes * 64);
        for (Move m : c.graph.white_moves(w))
            mk[std::size_t(w) * python::BoardActions + std::size_t(python::encode_move(p, m))] =
                true;
        const krk::RState st = c.tables.rstate(w);
        ky[w] = st;
        for (int r = 0; r < krk::RelationCount; ++r)
            bt[std::size_t(w) * krk::RelationCount + std::size_t(r)] = std::int8_t(st >> r & 1);
        const learn::ActionMask am = c.tables.applicable(w);
        for (int a = 0; a < krk::RActionCount; ++a)
            of[std::size_t(w) * krk::RActionCount + std::size_t(a)] = am >> a & 1;
        fens.append(to_fen(p));
    }
    py::dict d;
    d["fen"] = fens;
    d["observation"] = obs;
    d["action_mask"] = mask;
    d["relations"] = bits;
    d["rstate"] = keys;
    d["raction_mask"] = offered;
    return d;
}

py::list relation_names() {
    py::list out;
    for (const auto& r : krk::relation_table()) out.append(std::string(r.name));
    return out;
}

// Black's relations in the two-agent game's relational view (domains/krk/defender.hpp).
py::list black_relation_names() {
    py::list out;
    for (const auto& r : krk::black_relations()) out.append(r.name());
    return out;
}

py::list raction_names() {
    py::list out;
    for (const auto& r : krk::raction_table()) out.append(std::string(r.name));
    return out;
}

// Whether each r-action's precondition holds in r-state `key`.
py::list preconditions(std::uint64_t key) {
    if (key >= (std::uint64_t{1} << krk::RelationCount))
        throw py::value_error(
            fmt::format("r-state {} is not a {}-bit relation set", key, krk::RelationCount));
    py::list out;
    for (const auto& r : krk::raction_table()) out.append(krk::applicable(r, krk::RState(key)));
    return out;
}

// Calls f with the position of a FEN on any board: the 8x8 parser for eight ranks (as the
// module always read them), the n x n one otherwise.
template <class F>
auto with_position(const std::string& fen, F&& f) {
    const std::string placement = fen.substr(0, fen.find(' '));
    if (std::count(placement.begin(), placement.end(), '/') == 7) {
        const auto p = parse_fen(fen);
        if (!p) throw py::value_error(fmt::format("bad FEN '{}': {}", fen, p.error()));
        return f(*p);
    }
    const auto p = sized::parse_fen(fen);
    if (!p) throw py::value_error(fmt::format("bad FEN '{}': {}", fen, p.error()));
    return f(*p);
}

int move_action(const std::string& fen, const std::string& move) {
    return with_position(fen, [&](const auto& p) {
        if (p.side_to_move != Color::White || !p.has_rook())
            throw py::value_error(
                "the board encoding is for white to move with the rook on the board");
        const auto m = parse_move(p, move);
        if (!m) throw py::value_error(fmt::format("move '{}': {}", move, m.error()));
        return python::encode_move(p, *m);
    });
}

std::string action_move(const std::string& fen, int action) {
    return with_position(fen, [&](const auto& p) {
        for (const auto m : legal_moves(p))
            if (p.side_to_move == Color::White && python::encode_move(p, m) == action)
                return to_uci(m);
        throw py::value_error(fmt::format("action {} is not a legal move in '{}'", action, fen));
    });
}

// ---- The store: baseline runs for the report --------------------------------------------------

void save_baseline(const std::string& db, const py::dict& run) {
    store::BaselineRun r;
    r.name = run["name"].cast<std::string>();
    r.method = run["method"].cast<std::string>();
    r.defender = run["defender"].cast<std::string>();
    r.seed = run["seed"].cast<long long>();
    r.games = run["games"].cast<long long>();
    r.seconds = run["seconds"].cast<double>();
    r.settings = run["settings"].cast<std::string>();
    for (auto point : run["curve"].cast<py::list>()) {
        const auto p = point.cast<py::dict>();
        store::BaselinePoint q;
        q.games = p["games"].cast<long long>();
        q.mean_white_moves = p["exact_mean_white_moves"].is_none()
                                 ? std::nan("")
                                 : p["exact_mean_white_moves"].cast<double>();
        q.draw_probability = p["draw_probability"].cast<double>();
        q.seconds = p["seconds"].cast<double>();
        q.mates = p["mates"].cast<long long>();
        q.forced_draws = p["forced_draw_starts"].cast<long long>();
        r.curve.push_back(q);
    }
    try {
        store::Database database = store::open_for_writing(db);
        store::save_baseline(database, r);
    } catch (const std::exception& e) {
        throw py::value_error(e.what());
    }
}

// Every domain of the registry with its environment options as data (experiments/registry.hpp):
// envs.py builds its environments' keyword arguments, defaults and choices from these.
py::list domains() {
    py::list out;
    for (const DomainSpec& d : rookie::domains()) {
        py::list parameters;
        for (const Parameter& p : d.parameters) {
            py::list choices;
            for (const auto c : p.choices) choices.append(std::string(c));
            py::dict e;
            e["name"] = std::string(p.name);
            e["default"] = std::string(p.default_value);
            e["help"] = std::string(p.help);
            e["choices"] = choices;
            parameters.append(e);
        }
        py::dict e;
        e["name"] = std::string(d.name);
        e["gym_id"] = std::string(d.gym_id);
        e["description"] = std::string(d.description);
        e["parameters"] = parameters;
        out.append(e);
    }
    return out;
}

}  // namespace rookie::py_module

PYBIND11_MODULE(_rookie, m) {
    using namespace rookie::py_module;
    m.doc() = "rookie's C++ core: environments, the KRK tablebase, exact evaluation";
    bind_batch(m);
    bind_krk_game(m);
    py::class_<PyTablebase>(m, "Tablebase")
        .def(py::init<int, std::optional<std::string>>(), py::arg("size") = 8,
             py::arg("db") = py::none())
        .def_property_readonly("size", &PyTablebase::size)
        .def("probe", &PyTablebase::probe, py::arg("fen"));
    m.def("evaluate_rspace", &evaluate_rspace, py::arg("actions"), py::arg("defender"));
    m.def("evaluate_positions", &evaluate_positions, py::arg("moves"), py::arg("defender"));
    m.def("positions", &positions);
    m.def("domains", &domains);
    m.def("relation_names", &relation_names);
    m.def("raction_names", &raction_names);
    m.def("black_relation_names", &black_relation_names);
    m.def("preconditions", &preconditions, py::arg("rstate"));
    m.def("move_action", &move_action, py::arg("fen"), py::arg("move"));
    m.def("action_move", &action_move, py::arg("fen"), py::arg("action"));
    m.def("save_baseline", &save_baseline, py::arg("db"), py::arg("run"));
}
