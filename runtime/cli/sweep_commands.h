// `mpcsim sweep` and `mpcsim merge` (docs/simulator.md "Sweeps"). Each takes the command line
// from its subcommand's name on (argv[0] == "sweep" / "merge") and the whole command as typed,
// for the reports. Exit status: 0 done, 1 usage, spec or job error.
#pragma once

#include <string>

int sweep_command(int argc, char** argv, const std::string& command);
int merge_command(int argc, char** argv, const std::string& command);
