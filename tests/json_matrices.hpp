// The JSON of the command-line tool read back into Eigen (tests of --json outputs): a list of
// rows as a matrix, a list as a vector.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace eldyn::testing {

/// A JSON list of rows (each a list of numbers) as a matrix.
inline Eigen::MatrixXd json_matrix(const nlohmann::json& rows) {
  Eigen::MatrixXd m(rows.size(), rows[0].size());
  for (size_t i = 0; i < rows.size(); ++i)
    for (size_t j = 0; j < rows[i].size(); ++j)
      m(Eigen::Index(i), Eigen::Index(j)) = rows[i][j].get<double>();
  return m;
}

/// A JSON list of numbers as a vector.
inline Eigen::VectorXd json_vector(const nlohmann::json& list) {
  Eigen::VectorXd v(list.size());
  for (size_t i = 0; i < list.size(); ++i) v(Eigen::Index(i)) = list[i].get<double>();
  return v;
}

}  // namespace eldyn::testing
