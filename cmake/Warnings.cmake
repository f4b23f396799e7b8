# rookie::warnings: the project's warning set, linked PRIVATE by every target.
add_library(rookie_warnings INTERFACE)
add_library(rookie::warnings ALIAS rookie_warnings)
target_compile_options(rookie_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough
  # GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC PR 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  # Options structs are written with designated initialisers that leave the defaulted members
  # out on purpose; -Wextra would report each of them.
  -Wno-missing-field-initializers
  $<$<BOOL:${ROOKIE_WERROR}>:-Werror>)
