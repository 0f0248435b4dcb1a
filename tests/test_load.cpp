// eldyn::load_model and eldyn::model_format: the format by extension and, for .xml, by the
// root element; the messages for SDF, unknown extensions and other XML. (The MJCF loader itself
// is tested against MuJoCo in tests/mujoco/.)
#include <gtest/gtest.h>

#include <eldyn/eldyn.hpp>
#include <functional>
#include <string>

#include "cli_runner.hpp"  // scratch files
#include "model_error.hpp"

namespace {

const std::string models = ELDYN_MODELS_DIR;
const std::string data = ELDYN_TEST_DATA_DIR;
const std::string formats_read =
    "eldyn reads URDF (.urdf, .xml with <robot>, and xacro: .xacro), MJCF (.xml with <mujoco>, "
    ".mjcf) and DH tables in YAML (.yaml, .yml)";

using eldyn::testing::cli::scratch_file;
using eldyn::testing::cli::slurp;

using eldyn::testing::error_of;

const std::string mujoco_text =
    "<mujoco model=\"m\"><worldbody><body name=\"b\"><joint name=\"j\" axis=\"0 1 0\"/>"
    "<geom type=\"sphere\" size=\"0.1\" mass=\"1\" pos=\"0.2 0 0\"/></body></worldbody></mujoco>";

TEST(LoadFormat, ByExtensionAndForXmlByRootElement) {
  using eldyn::ModelFormat;
  EXPECT_EQ(eldyn::model_format("a/robot.urdf"), ModelFormat::urdf);
  EXPECT_EQ(eldyn::model_format("robot.URDF"), ModelFormat::urdf);
  EXPECT_EQ(eldyn::model_format("robot.mjcf"), ModelFormat::mjcf);
  EXPECT_EQ(eldyn::model_format("robot.yaml"), ModelFormat::dh_yaml);
  EXPECT_EQ(eldyn::model_format("robot.yml"), ModelFormat::dh_yaml);
  EXPECT_EQ(eldyn::model_format("robot.sdf"), ModelFormat::unknown);
  EXPECT_EQ(eldyn::model_format("robot.txt"), ModelFormat::unknown);
  // .xml: the file is read
  EXPECT_EQ(eldyn::model_format(scratch_file("u.xml", slurp(models + "/two_link.urdf"))),
            ModelFormat::urdf);
  EXPECT_EQ(eldyn::model_format(scratch_file("m.xml", mujoco_text)), ModelFormat::mjcf);
  EXPECT_EQ(eldyn::model_format(data + "/sdf/arm_sdf.xml"), ModelFormat::unknown);
  EXPECT_EQ(eldyn::model_format("/nonexistent/robot.xml"), ModelFormat::unknown);
}

TEST(LoadFormat, RootElementAfterBomDeclarationCommentsAndDoctype) {
  const std::string head =
      "\xEF\xBB\xBF<?xml version=\"1.0\"?>\n<!-- <robot> in a comment -->\n"
      "<!DOCTYPE mujoco [ <!ENTITY e \"<robot>\"> ]>\n<?pi x?>\n";
  EXPECT_EQ(eldyn::model_format(scratch_file("bom.xml", head + mujoco_text)),
            eldyn::ModelFormat::mjcf);
  EXPECT_EQ(eldyn::model_format(scratch_file("bom_urdf.xml", head + "<robot name=\"r\"/>")),
            eldyn::ModelFormat::urdf);
}

TEST(LoadXml, RobotRootIsReadAsUrdf) {
  const std::string path = scratch_file("two_link.xml", slurp(models + "/two_link.urdf"));
  const eldyn::Model model = eldyn::load_model(path);
  EXPECT_EQ(model.convention(), "URDF");
  EXPECT_EQ(model.source(), path);
  EXPECT_EQ(model.n(), 2);
}

TEST(LoadXml, MujocoRootIsReadAsMjcfWhenSupported) {
  const std::string path = scratch_file("one_hinge.xml", mujoco_text);
  if (!eldyn::mjcf_supported()) {
    EXPECT_EQ(error_of([&] { eldyn::load_model(path); }),
              path +
                  ": this build of eldyn has no MJCF support (MuJoCo, libmujoco, was not found "
                  "when it was built)");
    return;
  }
  const eldyn::Model model = eldyn::load_model(path);
  EXPECT_EQ(model.convention(), "MJCF");
  EXPECT_EQ(model.n(), 1);
  EXPECT_EQ(model.body(0).joint_name, "j");
}

TEST(LoadErrors, SdfFileIsNotRead) {
  const std::string path = data + "/sdf/arm.sdf";
  EXPECT_EQ(error_of([&] { eldyn::load_model(path); }),
            path + ": SDF is not read; " + formats_read);
}

TEST(LoadErrors, SdfInAnXmlFileIsNotRead) {
  const std::string path = data + "/sdf/arm_sdf.xml";
  EXPECT_EQ(error_of([&] { eldyn::load_model(path); }),
            path + ": SDF is not read; " + formats_read);
}

TEST(LoadErrors, UnknownExtensionListsTheFormatsRead) {
  const std::string path = scratch_file("robot.txt", "x");
  EXPECT_EQ(error_of([&] { eldyn::load_model(path); }),
            path + ": unknown model format '.txt'; " + formats_read);
}

TEST(LoadErrors, XmlWithAnotherRootOrNoElement) {
  const std::string other = scratch_file("other.xml", "<?xml version=\"1.0\"?><scene/>");
  EXPECT_EQ(
      error_of([&] { eldyn::load_model(other); }),
      other + ": the XML root element <scene> is neither <robot> nor <mujoco>; " + formats_read);
  const std::string text = scratch_file("text.xml", "just text");
  EXPECT_EQ(error_of([&] { eldyn::load_model(text); }),
            text + ": not an XML model file (no root element); " + formats_read);
}

TEST(LoadErrors, MissingXmlFileIsNamed) {
  EXPECT_EQ(error_of([] { eldyn::load_model("/nonexistent/robot.xml"); }),
            "/nonexistent/robot.xml: no such file");
}

}  // namespace
