#pragma once
// The documented tables of a domain's relational view: its relations and r-actions, each a
// name, a one-line meaning and (KRK) an exact definition, as `rookie explain --list` prints
// them and as the generated pages docs/relations.md (krk), docs/grid.md and docs/taxi.md hold
// them (tests keep each page equal to the output). Built from the domain's own tables, so
// explain, reports and docs print the same names.
//
// Numbering: a relation by its bit in the r-state (from 0); an r-action by its place in the
// order the domain tries them (from 1, as the paper numbers its r-actions).

#include <string>

#include "experiments/environment.hpp"

namespace rookie {

enum class DocFormat { Text, Markdown };

/// Each domain's relation and r-action tables: Text for a terminal, Markdown for its docs
/// page. The registry's specs hold them (DomainSpec::tables).
[[nodiscard]] std::string krk_tables(DocFormat format);
[[nodiscard]] std::string grid_tables(DocFormat format);
[[nodiscard]] std::string taxi_tables(DocFormat format);

}  // namespace rookie
