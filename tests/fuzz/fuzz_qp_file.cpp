// Fuzz target: the QP file reader of mpcbench (docs/qp-format.md). A malformed file must give a
// QpFileError "FILE:LINE: ..."; an accepted one must be consistent (sizes, bounds ordered,
// numbers finite except bounds at +-1e20).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <sstream>
#include <string>

#include "fuzz_check.h"
#include "mpcbench/qp_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::istringstream in(text);
  try {
    const mpcbench::QpData qp = mpcbench::read_qp(in, "fuzz.qp");
    const std::size_t n = static_cast<std::size_t>(qp.n), m = static_cast<std::size_t>(qp.m);
    if (qp.H.size() != n * n || qp.f.size() != n || qp.A.size() != m * n || qp.lb.size() != n || qp.ub.size() != n ||
        qp.lbA.size() != m || qp.ubA.size() != m)
      mpcgen_fuzz::finding("accepted QP with inconsistent sizes");
    for (double h : qp.H)
      if (!std::isfinite(h)) mpcgen_fuzz::finding("accepted a non-finite H");
    for (std::size_t i = 0; i < n; ++i)
      if (!(qp.lb[i] <= qp.ub[i])) mpcgen_fuzz::finding("accepted lb > ub");
  } catch (const mpcbench::QpFileError& e) {
    if (!mpcgen_fuzz::is_located(e.what(), "fuzz.qp", false)) mpcgen_fuzz::finding(std::string("unlocated error: ") + e.what());
  } catch (const std::exception& e) {
    mpcgen_fuzz::finding(std::string("exception that is not a QpFileError: ") + e.what());
  }
  return 0;
}
