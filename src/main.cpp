// kao: offline renderer for broadcast character animation of faces.
#include "cli/cli.h"

int main(int argc, char** argv) { return kao::run_cli(argc, argv); }
