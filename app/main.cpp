// `rookie`: everything is in the app library (app/cli.hpp); tests and fuzzers link it too.

#include "app/cli.hpp"

int main(int argc, char** argv) {
    return rookie::run_cli(argc, argv);
}
