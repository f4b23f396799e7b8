#pragma once
// The SQL of each schema version (internal to store/).

#include <string>
#include <string_view>
#include <vector>

namespace rookie::store::detail {

/// migrations()[v] brings a database from schema version v to v + 1 (v = 0: a new file).
[[nodiscard]] const std::vector<std::string>& migrations();

// Schema 3 kept a policy's environment in `defender` (KRK's defender, the grid's size or the
// taxi's variant) and grouped runs by name only. These expressions over a schema-3 row give
// the schema-4 columns; migration 3 -> 4 applies them, and readers of older files select them.
// The experiment is the name without a trailing run number ("demo-visits-s2" -> "demo-visits",
// "demo-grid-7" -> "demo-grid"), as rookie 0.1 grouped runs.
inline constexpr const char* DefenderFromV3 =
    "(CASE WHEN domain IN ('grid', 'taxi') THEN '' ELSE defender END)";
inline constexpr const char* GridSizeFromV3 =
    "(CASE WHEN domain = 'grid' THEN defender ELSE '' END)";
inline constexpr const char* TaxiVariantFromV3 =
    "(CASE WHEN domain = 'taxi' THEN defender ELSE '' END)";
inline constexpr const char* ExperimentFromV3 =
    "(CASE WHEN rtrim(name, '0123456789') IN (name, '') THEN name "
    "WHEN rtrim(name, '0123456789') GLOB '*-s' "
    "THEN substr(name, 1, length(rtrim(name, '0123456789')) - 2) "
    "WHEN rtrim(name, '0123456789') GLOB '*-' "
    "THEN substr(name, 1, length(rtrim(name, '0123456789')) - 1) "
    "ELSE name END)";

// Schema 4 had no method and prior columns: every run was Q(lambda) (traces = 1) or one-step
// rQ-learning, with the r-actions' own order as the prior (or found by policy iteration).
inline constexpr const char* MethodFromV4 =
    "(CASE WHEN schedule = 'policy-iteration' THEN 'policy-iteration' "
    "WHEN traces THEN 'qlambda' ELSE 'q' END)";
inline constexpr const char* PriorFromV4 = "'handmade'";

// Schema 9 keeps a policy's environment in one column, a JSON object of the domain's options
// as strings ({"defender": "random", "size": "8"}, {"size": "5x5"}, {"variant": "classic"}),
// where schemas 4 to 8 had a column per option. This expression over the old columns (or the
// expressions above, and 8 where there was no board_size) gives it: migration 8 -> 9 applies it
// and readers of older files select it.
[[nodiscard]] std::string environment_from(std::string_view defender, std::string_view grid_size,
                                           std::string_view taxi_variant,
                                           std::string_view board_size);

}  // namespace rookie::store::detail
