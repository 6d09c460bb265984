// `mpcsim tune` (docs/simulator.md "Tuning"): takes the command line from the subcommand's name
// on (argv[0] == "tune") and the whole command as typed, for the outputs' headers. Exit status:
// 0 tuned and written, 1 usage, spec or run error.
#pragma once

#include <string>

int tune_command(int argc, char** argv, const std::string& command);
