#include "cli/app.h"

int main(int argc, char** argv) { return recur::cli::run(argc, argv); }
