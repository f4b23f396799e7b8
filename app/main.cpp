// `rookie`: everything is in the app library (app/cli.hpp), which the fuzzers link too.

#include "app/cli.hpp"

int main(int argc, char** argv) {
    return rookie::run_cli(argc, argv);
}
