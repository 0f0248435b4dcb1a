// eldyn view MODEL [--run RUN.csv] [--out view.html] [--package NAME=DIR]... [--no-meshes]: one
// self-contained HTML page showing the robot (its visual geometry at the poses eldyn's forward
// kinematics gives), and a run with its curves (viewer/, docs/view.md).
#include "view.hpp"

#include <eldyn/io/xacro.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "view_command.hpp"

namespace eldyn::cli {
namespace {

struct ViewOptions {
  ModelOptions model;
  std::string run, out = "view.html";
  bool no_meshes = false;
};

// the page's file: written whole, or an error naming it
void write_file(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
  if (!file) throw std::invalid_argument("--out " + path + ": cannot write the page");
}

}  // namespace

void write_view(const ModelOptions& opts, const Model& model, const std::string& run_csv,
                const std::string& out, bool meshes) {
  if (!view::available()) throw std::invalid_argument(view::unavailable_reason());
  // where meshes are found; an .xacro's expanded URDF holds its visuals
  const XacroOptions x = parse_xacro_options(opts.packages, opts.xacro_args);
  view::Options vo;
  vo.packages = x.packages, vo.meshes = meshes;
  if (std::filesystem::path(opts.path).extension() == ".xacro")
    vo.urdf_text = expand_xacro(opts.path, x);
  const std::optional<view::Run> run =
      run_csv.empty() ? std::nullopt : std::optional(view::read_run(run_csv, model));
  write_file(out, view::page(model, opts.path, vo, run ? &*run : nullptr));
}

void add_view(CLI::App& app, int& status) {
  auto o = std::make_shared<ViewOptions>();
  CLI::App* sub = app.add_subcommand(
      "view", "write one self-contained HTML page showing the robot (and a run) in a browser");
  add_model_options(*sub, o->model);
  // --package also finds a URDF's package://NAME/... meshes
  sub->get_option("--package")
      ->description(
          "package://NAME/... meshes (and $(find NAME) of a .xacro) are in DIR "
          "(repeatable; default: the nearest directory above the file named NAME or "
          "whose package.xml names it)");
  sub->add_option("--run", o->run,
                  "a run CSV (simulate --out, or any CSV with t and q_<joint> columns): play it, "
                  "with its curves")
      ->type_name("RUN.csv");
  sub->add_option("--out", o->out, "the page (default view.html)")->type_name("FILE");
  sub->add_flag("--no-meshes", o->no_meshes,
                "leave the mesh visuals out (primitives kept; the links drawn when none is left)");
  sub->callback([o, &status] {
    // a build without the viewer says so before it reads anything
    if (!view::available()) throw std::invalid_argument(view::unavailable_reason());
    const Model model = load(o->model);
    write_view(o->model, model, o->run, o->out, !o->no_meshes);
    std::cout << "wrote " << o->out << " (" << std::filesystem::file_size(o->out) << " bytes)\n";
    status = 0;
  });
}

}  // namespace eldyn::cli
