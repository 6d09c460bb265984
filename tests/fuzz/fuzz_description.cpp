// Fuzz target: a problem description (YAML) through the whole generator, in memory:
// read -> check -> lower (GiNaC: parse, discretise, differentiate) -> emit header, source and
// manifest. Every rejected input must give a DescriptionError located at file:line:column.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "diagnostics.h"
#include "fuzz_check.h"
#include "generate.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string file = "fuzz.yaml";
  try {
    const mpcgen::OutputSink sink = mpcgen::generate_from_text(text, file);
    if (sink.files().size() != 3) mpcgen_fuzz::finding("a generation without exactly three files");
    for (const auto& entry : sink.files()) {
      if (entry.second.empty()) mpcgen_fuzz::finding("an empty emitted file: " + entry.first);
    }
  } catch (const mpcgen::DescriptionError& e) {
    if (!mpcgen_fuzz::is_located(e.what(), file, true)) mpcgen_fuzz::finding(std::string("unlocated error: ") + e.what());
  } catch (const std::exception& e) {
    mpcgen_fuzz::finding(std::string("exception that is not a located description error: ") + e.what());
  }
  return 0;
}
