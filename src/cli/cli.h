// The kao command line: subcommands, options, exit codes (0 all frames written, 1 a frame
// failed, 2 bad input).
#pragma once

namespace kao {

int run_cli(int argc, char** argv);

}  // namespace kao
