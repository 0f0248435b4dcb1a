// Converts a URDF to MJCF with MuJoCo itself (the test data of tests/data/mjcf/, made by
// scripts/urdf-to-mjcf):
//
//   eldyn_urdf_to_mjcf IN.urdf OUT.xml LABEL [balanceinertia]
//
// MuJoCo 2.2.2 reads URDF: mj_loadXML compiles it, with
//   <mujoco><compiler discardvisual="true" fusestatic="false" [balanceinertia="true"]/></mujoco>
// inserted after <robot ...> (fusestatic="false" keeps every link as a body, so every URDF link
// is a frame of the MJCF model too; balanceinertia makes MuJoCo accept an inertia that violates
// the triangle inequality, changing it); mj_saveLastXML then writes the compiled model as MJCF,
// with 17 significant digits (MuJoCo's exported test hook _mjPRIVATE__set_xml_precision; its
// default of 6 digits would change the model by ~1e-6). A comment naming LABEL (the URDF's
// path in the repository) and how the file was made is put before <mujoco>.
#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

extern "C" {
int _mjPRIVATE__get_xml_precision();
void _mjPRIVATE__set_xml_precision(int precision);
}

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The URDF with MuJoCo's compiler options inserted after the opening <robot ...> tag.
std::string with_compiler_options(std::string urdf, const std::string& compiler) {
  if (urdf.find("<mujoco") != std::string::npos)
    throw std::runtime_error("the URDF has a <mujoco> element already");
  const size_t robot = urdf.find("<robot");
  const size_t end = robot == std::string::npos ? robot : urdf.find('>', robot);
  if (end == std::string::npos) throw std::runtime_error("no <robot> element");
  urdf.insert(end + 1, "\n  <mujoco><compiler " + compiler + "/></mujoco>");
  return urdf;
}

// MuJoCo's compiled model of the text, from a virtual file system holding it alone.
mjModel* compile(const std::string& text) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "model.urdf";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(text.size())) != 0)
    throw std::runtime_error("mj_makeEmptyFileVFS failed");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], text.data(), text.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("mj_loadXML: ") + error);
  if (error[0]) std::cerr << "MuJoCo warning: " << error << "\n";
  return m;
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc < 4 || argc > 5 || (argc == 5 && std::string(argv[4]) != "balanceinertia")) {
    std::cerr << "usage: eldyn_urdf_to_mjcf IN.urdf OUT.xml LABEL [balanceinertia]\n";
    return 2;
  }
  const std::string in = argv[1], out = argv[2], label = argv[3];
  const std::string compiler = std::string("discardvisual=\"true\" fusestatic=\"false\"") +
                               (argc == 5 ? " balanceinertia=\"true\"" : "");
  mjModel* m = compile(with_compiler_options(slurp(in), compiler));
  // the compiled model as MJCF, full precision
  _mjPRIVATE__set_xml_precision(17);
  char error[1024] = "";
  const int saved = mj_saveLastXML(out.c_str(), m, error, sizeof error);
  mj_deleteModel(m);
  if (!saved) throw std::runtime_error(std::string("mj_saveLastXML: ") + error);
  // the comment saying where it comes from, before <mujoco>
  const std::string mjcf = slurp(out);
  std::ofstream o(out, std::ios::binary | std::ios::trunc);
  o << "<!-- Generated from " << label << " by scripts/urdf-to-mjcf\n"
    << "     (tests/mujoco/urdf_to_mjcf.cpp, MuJoCo " << mj_versionString() << "): mj_loadXML of\n"
    << "     the URDF with <compiler " << compiler << "/>,\n"
    << "     then mj_saveLastXML with 17 significant digits. Do not edit: regenerate.\n"
    << "     Licence: that of the URDF (tests/data/SOURCES.md). -->\n"
    << mjcf;
  if (!o) throw std::runtime_error(out + ": cannot be written");
  return 0;
} catch (const std::exception& e) {
  std::cerr << "eldyn_urdf_to_mjcf: " << e.what() << "\n";
  return 1;
}
