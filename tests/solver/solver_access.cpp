#include "solver_access.h"

#include <fstream>

namespace solver_access {

nlohmann::json manifest(const std::string& name) {
  std::ifstream in(std::string(MPCGEN_GENERATED_DIR) + "/" + name + "/" + name + ".json");
  return nlohmann::json::parse(in);
}

Eigen::MatrixXd matrix(const nlohmann::json& rows) {
  Eigen::MatrixXd m(rows.size(), rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < rows.size(); ++c) m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c].get<double>();
  }
  return m;
}

}  // namespace solver_access
