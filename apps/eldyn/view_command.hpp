// `eldyn view` for the other subcommands (view.cpp): its registration, and the page that
// `simulate --view` writes for its run.
#pragma once

#include <string>

#include "common.hpp"

namespace eldyn::cli {

/// Registers `eldyn view` (view.cpp).
void add_view(CLI::App& app, int& status);

/// Writes the page of `eldyn view` for `model` (read with `opts`) to `out`: the model, and the
/// run of `run_csv` when it is not empty; mesh visuals unless `meshes` is false. Throws
/// std::invalid_argument "<file>: <problem>" (a mesh, a package, the run's columns) and, in a
/// build without the viewer, the one line saying why.
void write_view(const ModelOptions& opts, const Model& model, const std::string& run_csv,
                const std::string& out, bool meshes = true);

}  // namespace eldyn::cli
