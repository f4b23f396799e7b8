#pragma once
// The text forms of the tablebase service's answers (experiments/probe.hpp), as `rookie
// tablebase` prints them on stdout: a build's phases, the figures beside their references
// (docs/reference.md for 8x8; REFERENCE.md, Janicic et al. and OEIS for n x n), a probe's
// line, a verification's reports.

#include <string>

#include "experiments/probe.hpp"

namespace rookie {

/// The figures beside their references; returns how many differ.
int print_stats(const TablebaseStats& s);
int print_stats(const sized::SizedStats& s);

/// The phases of a build, then print_stats; returns how many figures differ.
int print_build(const TablebaseBuild& b);
int print_build(const SizedTablebaseBuild& b);

/// "mate in n" with the best moves in SAN, "draw" or "checkmated" (a bad FEN has no line).
[[nodiscard]] std::string probe_line(const ProbeAnswer& a);

/// Each check's report: positions checked, errors, the first few.
void print_verification(const TablebaseVerification& v);
void print_verification(const SizedVerification& v);

}  // namespace rookie
