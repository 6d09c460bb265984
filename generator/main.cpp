// mpcgen: generates a fixed-size, allocation-free C++ MPC solver from a problem description.
#include <CLI/CLI.hpp>

#include <iostream>

#include "diagnostics.h"
#include "generate.h"
#include "version.h"

int main(int argc, char** argv) {
  CLI::App app{"mpcgen: generate an allocation-free C++ LTV-MPC solver from a problem description (YAML)"};
  std::string description;
  std::string output;
  bool check = false;
  // An empty name used to fail after the generation, in a file-system message that named no flag.
  const auto non_empty = [](const std::string& what) {
    return CLI::Validator([what](std::string& text) { return text.empty() ? "'' is not " + what : std::string(); },
                          "");  // (no description: --help shows "TEXT" alone)
  };
  app.add_option("description", description, "problem description (YAML), see docs/problem-format.md")
      ->required()
      ->check(non_empty("a file name"));
  app.add_option("-o,--output", output, "folder to write <name>.h, <name>.cpp and <name>.json into")
      ->required()
      ->check(non_empty("a folder name"));
  app.add_flag("--check", check, "write nothing; exit 1 if the folder differs from what would be generated");
  app.set_version_flag("--version", std::string("mpcgen ") + mpcgen::kMpcgenVersion);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;  // (--help and --version are 0; every usage error is 1, as a bad description)
  }

  try {
    const mpcgen::OutputSink sink = mpcgen::generate_from_file(description);
    if (check) {
      const auto differing = sink.differences_with(output);
      for (const auto& name : differing) std::cerr << output << "/" << name << ": differs from a fresh generation\n";
      if (!differing.empty()) {
        std::cerr << "regenerate with: mpcgen " << description << " -o " << output << "\n";
        return 1;
      }
      return 0;
    }
    sink.write_to(output);
  } catch (const mpcgen::DescriptionError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "mpcgen: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
