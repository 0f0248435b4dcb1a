// Reading xacro (io/xacro.hpp): each construct on small inline files, the Python semantics of
// ${...} (precedence, ints and floats, str() of numbers), one-line messages with file and line
// for bad input, and the published UR5 and Panda xacros of tests/data/xacro against the URDFs
// the project bundles.
#include <gtest/gtest.h>

#include <cmath>
#include <eldyn/eldyn.hpp>
#include <eldyn/io/xacro.hpp>
#include <filesystem>
#include <initializer_list>
#include <string>

#include "cli_runner.hpp"  // scratch files
#include "model_error.hpp"

namespace {

using eldyn::testing::error_of;
using eldyn::testing::cli::CliTest;
using eldyn::testing::cli::lines;
using eldyn::testing::cli::Outcome;
using eldyn::testing::cli::scratch_file;
using eldyn::testing::cli::scratch_path;
using eldyn::testing::cli::slurp;

const std::string models = ELDYN_MODELS_DIR;
const std::string xacros = std::string(ELDYN_TEST_DATA_DIR) + "/xacro";

const std::string head = "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\" name=\"r\">\n";

// the URDF text of a robot whose elements are `body`
std::string expand(const std::string& body, const eldyn::XacroOptions& o = {}) {
  return eldyn::expand_xacro_string(head + body + "</robot>", o, "test.xacro");
}

// the value of the first attribute `name` in the text, "<none>" when there is none
std::string attribute(const std::string& urdf, const std::string& name = "v") {
  const std::string key = " " + name + "=\"";
  size_t k = urdf.find(key);
  if (k == std::string::npos) return "<none>";
  k += key.size();
  return urdf.substr(k, urdf.find('"', k) - k);
}

// what the attribute text `text` becomes after the definitions `defs`
std::string value(const std::string& text, const std::string& defs = "") {
  return attribute(expand(defs + "<e v=\"" + text + "\"/>"));
}

// the message of the error that expanding `body` gives
std::string failure(const std::string& body, const eldyn::XacroOptions& o = {}) {
  return error_of([&] { expand(body, o); });
}

void expect_contains(const std::string& message, std::initializer_list<const char*> parts) {
  for (const char* part : parts)
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
}

// --- ${...}: Python's arithmetic, precedence and printing ---

TEST(XacroExpression, ArithmeticWithPythonsPrecedence) {
  EXPECT_EQ(value("${1 + 2 * 3}"), "7");
  EXPECT_EQ(value("${(1 + 2) * 3}"), "9");
  EXPECT_EQ(value("${2 ** 3 ** 2}"), "512");  // ** is right-associative
  EXPECT_EQ(value("${-2 ** 2}"), "-4");       // and binds tighter than a unary minus before it
  EXPECT_EQ(value("${2 ** -1}"), "0.5");      // but not than one after it
  EXPECT_EQ(value("${10 - 4 - 3}"), "3");
  EXPECT_EQ(value("${7 // 2} ${-7 // 2} ${-7 % 3} ${7 % -3}"), "3 -4 2 -2");
  EXPECT_EQ(value("${7.5 // 2} ${-7.5 % 2}"), "3.0 0.5");
  EXPECT_EQ(value("${7 / 2} ${4 / 2}"), "3.5 2.0");  // / is true division
  EXPECT_EQ(value("${2 * 3} ${2 * 3.0} ${True + 1}"), "6 6.0 2");
}

TEST(XacroExpression, NumbersPrintedAsPythonsStr) {
  EXPECT_EQ(value("${0.1 + 0.2}"), "0.30000000000000004");
  EXPECT_EQ(value("${1./12}"), "0.08333333333333333");
  EXPECT_EQ(value("${pi}"), "3.141592653589793");
  EXPECT_EQ(value("${pi / 2}"), "1.5707963267948966");
  EXPECT_EQ(value("${-pi}"), "-3.141592653589793");
  EXPECT_EQ(value("${1e-4} ${1e-5} ${1.5e-7}"), "0.0001 1e-05 1.5e-07");
  EXPECT_EQ(value("${1e15} ${1e16} ${12345.678e20}"), "1000000000000000.0 1e+16 1.2345678e+24");
  EXPECT_EQ(value("${191.5e-3}"), "0.1915");
  EXPECT_EQ(value("${-0.0}"), "-0.0");
  // a literal property is a number, printed as one; an attribute's own text is left as it is
  EXPECT_EQ(value("${p} 0.10", "<xacro:property name='p' value='0.10'/>"), "0.1 0.10");
}

TEST(XacroExpression, MathFunctionsWithAndWithoutPrefix) {
  EXPECT_EQ(value("${radians(180)}"), "3.141592653589793");
  EXPECT_EQ(value("${math.degrees(pi / 2)}"), "90.0");
  EXPECT_EQ(value("${math.sqrt(2)}"), "1.4142135623730951");
  EXPECT_EQ(value("${sin(0)} ${cos(0)} ${atan2(1, 1)}"), "0.0 1.0 0.7853981633974483");
  EXPECT_EQ(value("${floor(-2.5)} ${ceil(2.1)} ${math.fabs(-3)}"), "-3 3 3.0");
  EXPECT_EQ(value("${exp(0)} ${log(e)} ${log(8, 2)}"), "1.0 1.0 3.0");
  EXPECT_EQ(value("${round(2.5)} ${round(3.5)} ${round(0.125, 2)} ${round(2.675, 2)}"),
            "2 4 0.12 2.67");  // ties to even, on the binary value as Python
  EXPECT_EQ(value("${abs(-3)} ${abs(-1.5)} ${min(3, 1, 2)} ${max([1, 5])}"), "3 1.5 1 5");
  EXPECT_EQ(value("${int('12') + int(2.9)} ${float('1.5')} ${str(2.0)} ${len('abc')}"),
            "14 1.5 2.0 3");
}

TEST(XacroExpression, ComparisonsAndLogic) {
  EXPECT_EQ(value("${1 &lt; 2 &lt; 3} ${1 &lt; 2 &gt; 3}"), "True False");  // chained
  EXPECT_EQ(value("${1 == 1.0} ${'1' == 1} ${'a' != 'b'}"), "True False True");
  EXPECT_EQ(value("${2 &gt;= 2 and 3 &lt;= 2}"), "False");
  EXPECT_EQ(value("${0 or 'x'} ${1 and 2} ${not 0}"), "x 2 True");  // and / or give an operand
  EXPECT_EQ(value("${3 if 1 &gt; 2 else 4}"), "4");
  EXPECT_EQ(value("${'y' in 'xyz'} ${2 in [1, 2]} ${3 not in [1, 2]}"), "True True True");
  // the branch not taken is not evaluated
  EXPECT_EQ(value("${1 if True else undefined_name}"), "1");
  EXPECT_EQ(value("${False and undefined_name}"), "False");
}

TEST(XacroExpression, StringsConcatenationAndMethods) {
  EXPECT_EQ(value("${'left' + '_' + 'arm'}"), "left_arm");
  EXPECT_EQ(value("pre_${'x'}_${1 + 1}"), "pre_x_2");  // mixed text is concatenation
  EXPECT_EQ(value("${'0 0.5 1'.split()[1]} ${'a,b'.split(',')[-1]}"), "0.5 b");
  EXPECT_EQ(value("${'Ab'.upper()} ${' a '.strip()} ${'a_b'.replace('_', '-')}"), "AB a a-b");
  EXPECT_EQ(value("${'%s' if 'ab'.startswith('a') else 'no'}"), "%s");
  EXPECT_EQ(value("$${p} costs $5 and $"), "${p} costs $5 and $");  // $$ escapes
  EXPECT_EQ(value("${[1, 2.5, 1 &gt; 2]} ${len([1, 2])}"), "[1, 2.5, False] 2");
  EXPECT_EQ(value("${u'a' + r'\\n' + 'b\\tc'}"), "a\\nb\tc");  // u'', raw r'', an escaped tab
}

// --- properties ---

TEST(XacroProperty, LazyScopedAndTyped) {
  // lazy: used before the property it needs is defined; a number stays a number
  EXPECT_EQ(value("${a}",
                  "<xacro:property name='a' value='${b * 2}'/>"
                  "<xacro:property name='b' value='1.5'/>"),
            "3.0");
  // a quoted text loses its quotes; true is a bool
  EXPECT_EQ(value("${s} ${t}",
                  "<xacro:property name='s' value=\"'0 0 1'\"/>"
                  "<xacro:property name='t' value='true'/>"),
            "0 0 1 True");
  // lazy_eval="false" evaluates at once: the later redefinition of b does not change a
  EXPECT_EQ(value("${a}",
                  "<xacro:property name='b' value='1'/>"
                  "<xacro:property name='a' value='${b}' lazy_eval='false'/>"
                  "<xacro:property name='b' value='2'/>"),
            "1");
  // default= sets only what is not set; remove= removes
  EXPECT_EQ(value("${a} ${c}",
                  "<xacro:property name='a' value='1'/>"
                  "<xacro:property name='a' default='2'/>"
                  "<xacro:property name='c' default='3'/>"),
            "1 3");
  expect_contains(failure("<xacro:property name='a' value='1'/>"
                          "<xacro:property name='a' remove='true'/><e v='${a}'/>"),
                  {"test.xacro:2: unknown property 'a'"});
  expect_contains(failure("<xacro:property name='1a' value='1'/>"),
                  {"test.xacro:2: xacro:property: the name '1a' is not a Python identifier"});
  expect_contains(failure("<xacro:property name='__a' value='1'/>"), {"starts with __"});
}

TEST(XacroProperty, MacroLocalUnlessScopeParentOrGlobal) {
  const std::string defs =
      "<xacro:macro name='m'>"
      "  <xacro:property name='local' value='1'/>"
      "  <xacro:property name='up' value='2' scope='parent'/>"
      "  <xacro:property name='top' value='3' scope='global'/>"
      "</xacro:macro>"
      "<xacro:macro name='outer'><xacro:m/><in v='${up}'/></xacro:macro>"
      "<xacro:outer/>";
  const std::string urdf = expand(defs + "<e w='${top}'/>");
  EXPECT_EQ(attribute(urdf), "2");  // set in outer's scope by m
  EXPECT_EQ(attribute(urdf, "w"), "3");
  expect_contains(failure(defs + "<e v='${local}'/>"), {"unknown property 'local'"});
  expect_contains(failure(defs + "<e v='${up}'/>"), {"unknown property 'up'"});
}

TEST(XacroProperty, BlockPropertyInserted) {
  const std::string urdf = expand(
      "<xacro:property name='pose'><origin xyz='${x} 0 0'/><axis/></xacro:property>"
      "<xacro:property name='x' value='0.5'/>"
      "<link><xacro:insert_block name='pose'/></link>");
  EXPECT_NE(urdf.find("<link>\n        <origin xyz=\"0.5 0 0\"/>\n        <axis/>"),
            std::string::npos)
      << urdf;
}

// --- macros ---

TEST(XacroMacro, ParametersDefaultsAndForwarding) {
  const std::string defs =
      "<xacro:property name='mass' value='4'/>"
      "<xacro:macro name='m' params=\"a b:=2 c:='x y' d:=^ f:=^|7 g=${mass * 10}\n h:=${pi}\">"
      "<e v='${a} ${b} ${c} ${d} ${f} ${g} ${h}'/></xacro:macro>";
  // d and f forward the caller's d and f (f defaults to 7); defaults are evaluated where the
  // call is (g sees the caller's mass)
  EXPECT_EQ(value("", defs + "<xacro:property name='d' value='fwd'/><xacro:m a='1'/>"),
            "1 2 x y fwd 7 40 3.141592653589793");
  EXPECT_EQ(value("", defs + "<xacro:property name='d' value='q'/><xacro:property name='f' "
                             "value='8'/><xacro:m a='1' b='3' c='z'/>"),
            "1 3 z q 8 40 3.141592653589793");
  expect_contains(failure(defs + "<xacro:m a='1'/>"),
                  {"test.xacro:3: macro 'm': parameter 'd' forwards (^) a property that is not "
                   "defined"});
  expect_contains(failure(defs + "<xacro:property name='d' value='0'/><xacro:m/>"),
                  {"macro 'm': parameter(s) not given: a"});
  expect_contains(failure(defs + "<xacro:m a='1' z='1'/>"), {"macro 'm' has no parameter 'z'"});
}

TEST(XacroMacro, BlockParametersAndNestedCallsSeeTheCallersScope) {
  const std::string urdf = expand(
      "<xacro:macro name='inertial' params='mass *origin **extra'>"
      "  <inertial><mass value='${mass}'/><xacro:insert_block name='origin'/>"
      "  <xacro:insert_block name='extra'/></inertial>"
      "</xacro:macro>"
      "<xacro:macro name='link' params='name m'>"
      "  <xacro:property name='half' value='${m / 2}'/>"
      "  <link name='${name}'>"
      "    <xacro:inertial mass='${half}'><origin xyz='${half} 0 0'/><more><a/><b/></more>"
      "    </xacro:inertial>"
      "  </link>"
      "</xacro:macro>"
      "<xacro:link name='l1' m='3'/>");
  EXPECT_NE(urdf.find("<link name=\"l1\">\n        <inertial>\n            <mass value=\"1.5\"/>\n"
                      "            <origin xyz=\"1.5 0 0\"/>\n            <a/>\n            <b/>"),
            std::string::npos)
      << urdf;
  expect_contains(failure("<xacro:macro name='m' params='*b'/><xacro:m/>"),
                  {"macro 'm': no block given for *b"});
  expect_contains(failure("<xacro:macro name='m'/><xacro:m><x/></xacro:m>"),
                  {"macro 'm': unused block <x>"});
}

TEST(XacroMacro, LocalMacrosDynamicCallsAndRecursionThatEnds) {
  const std::string urdf = expand(
      "<xacro:macro name='outer'><xacro:macro name='inner'><i/></xacro:macro><xacro:inner/>"
      "</xacro:macro><xacro:outer/>"
      "<xacro:property name='which' value='count'/>"
      "<xacro:macro name='count' params='n'><c v='${n}'/>"
      "  <xacro:if value='${n &gt; 1}'><xacro:call macro='${which}' n='${n - 1}'/></xacro:if>"
      "</xacro:macro><xacro:count n='3'/>");
  EXPECT_NE(urdf.find("<i/>"), std::string::npos);
  EXPECT_NE(urdf.find("<c v=\"3\"/>\n    <c v=\"2\"/>\n    <c v=\"1\"/>"), std::string::npos)
      << urdf;
  expect_contains(failure("<xacro:outer2/>"), {"test.xacro:2: unknown macro 'xacro:outer2'"});
}

// --- conditions, arguments, element and attribute ---

TEST(XacroCondition, TrueFalseOneZeroOrAnExpression) {
  EXPECT_EQ(value("",
                  "<xacro:if value='true'><e v='a'/></xacro:if>"
                  "<xacro:if value='0'><e v='b'/></xacro:if>"),
            "a");
  EXPECT_EQ(value("", "<xacro:unless value='${1 == 2}'><e v='c'/></xacro:unless>"), "c");
  EXPECT_EQ(value("",
                  "<xacro:property name='p' value='False'/>"
                  "<xacro:unless value='${p}'><e v='d'/></xacro:unless>"),
            "d");
  expect_contains(failure("<xacro:if value='maybe'><e/></xacro:if>"),
                  {"test.xacro:2: xacro:if: value=\"maybe\" is 'maybe', which is not a boolean"});
}

TEST(XacroArg, DefaultOverriddenByTheOptions) {
  const std::string defs =
      "<xacro:arg name='arm' default='panda'/><xacro:arg name='hand' default='false'/>";
  EXPECT_EQ(value("$(arg arm)_link ${xacro.arg('hand')}", defs), "panda_link false");
  eldyn::XacroOptions o;
  o.args = {{"arm", "fr3"}, {"hand", "true"}};
  EXPECT_EQ(
      attribute(expand(defs + "<xacro:if value='$(arg hand)'><e v='$(arg arm)'/></xacro:if>", o)),
      "fr3");
  EXPECT_EQ(value("$(eval 1 + 2) $(eval arm == 'panda')", defs), "3 True");
  expect_contains(failure("<e v='$(arg nope)'/>"),
                  {"test.xacro:2: $(arg nope): the argument is not given and has no default; set "
                   "XacroOptions::args[\"nope\"]"});
}

TEST(XacroElement, ElementAndAttributeNamedByExpressions) {
  const std::string urdf = expand(
      "<xacro:property name='tag' value='joint'/>"
      "<xacro:element xacro:name='${tag}' name='j'><xacro:attribute name='type' "
      "value='${\"fix\" + \"ed\"}'/></xacro:element>");
  EXPECT_NE(urdf.find("<joint name=\"j\" type=\"fixed\"/>"), std::string::npos) << urdf;
}

TEST(XacroOutput, XacroNamespaceAndAttributesRemoved) {
  const std::string urdf = eldyn::expand_xacro_string(
      "<robot xmlns:xacro='http://www.ros.org/wiki/xacro' name='r'>"
      "<link name='a' xacro:comment='x'/><!-- kept --></robot>");
  EXPECT_EQ(urdf,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<robot name=\"r\">\n    <link "
            "name=\"a\"/>\n    <!-- kept -->\n</robot>\n");
}

// --- includes, packages and YAML ---

TEST(XacroInclude, RelativeToTheIncludingFileWithNamespace) {
  const std::string dir = scratch_path("xacro_include");
  std::filesystem::create_directories(dir + "/sub");
  scratch_file("xacro_include/sub/part.xacro",
               head +
                   "<xacro:property name='len' value='0.25'/>"
                   "<xacro:macro name='box'><box size='${len} 1 1'/></xacro:macro></robot>");
  scratch_file("xacro_include/sub/mid.xacro",
               head + "<xacro:include filename='part.xacro'/><mid/></robot>");
  const std::string top = scratch_file("xacro_include/top.xacro",
                                       head +
                                           "<xacro:include filename='sub/mid.xacro'/><xacro:box/>"
                                           "<xacro:include filename='sub/part.xacro' ns='p'/>"
                                           "<e v='${p.len * 2}'/><xacro:p.box/></robot>");
  const std::string urdf = eldyn::expand_xacro(top);
  EXPECT_NE(urdf.find("<mid/>\n    <box size=\"0.25 1 1\"/>"), std::string::npos) << urdf;
  EXPECT_EQ(attribute(urdf), "0.5");
  // a call of ns.m evaluates its attributes in the namespace (xacro's issue 307); the body also
  // sees the caller's properties
  scratch_file("xacro_include/ns.xacro",
               head +
                   "<xacro:property name='len' value='2'/><xacro:property name='inner' "
                   "value='in'/><xacro:macro name='m' params='a'><m a='${a}' b='${len}' "
                   "c='${outer}'/></xacro:macro></robot>");
  const std::string ns = eldyn::expand_xacro_string(
      head +
          "<xacro:include filename='ns.xacro' ns='q'/><xacro:property name='len' value='1'/>"
          "<xacro:property name='outer' value='out'/><xacro:q.m a='${len} ${inner}'/></robot>",
      {}, dir + "/t.xacro");
  EXPECT_NE(ns.find("<m a=\"2 in\" b=\"2\" c=\"out\"/>"), std::string::npos) << ns;
  const std::string missing = error_of([&] {
    eldyn::expand_xacro_string(head +
                                   "\n<xacro:include filename='no.xacro'/>"
                                   "</robot>",
                               {}, dir + "/t.xacro");
  });
  expect_contains(missing, {"/t.xacro:3: xacro:include: ", "/no.xacro: no such file"});
}

TEST(XacroInclude, FindResolvedByTheOptionsOrByAPackageXmlAbove) {
  const std::string dir = scratch_path("xacro_pkg/my_robot");
  std::filesystem::create_directories(dir + "/urdf");
  scratch_file("xacro_pkg/my_robot/package.xml",
               "<package format=\"2\">\n  <name>my_robot</name>\n</package>\n");
  scratch_file("xacro_pkg/my_robot/urdf/arm.xacro", head + "<arm/></robot>");
  const std::string body = "<xacro:include filename='$(find my_robot)/urdf/arm.xacro'/>";
  const std::string top =
      scratch_file("xacro_pkg/my_robot/urdf/top.xacro", head + body + "</robot>");
  EXPECT_NE(eldyn::expand_xacro(top).find("<arm/>"), std::string::npos);  // package.xml above
  eldyn::XacroOptions o;
  o.packages["my_robot"] = dir;
  EXPECT_NE(expand(body, o).find("<arm/>"), std::string::npos);
  expect_contains(failure(body), {"test.xacro:2: $(find my_robot): package not given; set "
                                  "XacroOptions::packages[\"my_robot\"] to its directory"});
  o.packages.clear();
  o.vocabulary = eldyn::Vocabulary::command_line;
  expect_contains(failure(body, o),
                  {"$(find my_robot): package not given; pass --package my_robot=DIR"});
  // package://PKG/rest is $(find PKG)/rest (example-robot-data's hector quadrotor includes so)
  const std::string url =
      scratch_file("xacro_pkg/my_robot/urdf/url.xacro",
                   head + "<xacro:include filename='package://my_robot/urdf/arm.xacro'/></robot>");
  EXPECT_NE(eldyn::expand_xacro(url).find("<arm/>"), std::string::npos);
}

TEST(XacroYaml, DictionariesListsUnitsAndPyYamlTypes) {
  scratch_file("xacro_params.yaml",
               "arm:\n  mass: 4.0\n  name: 'a1'\n  lim: !degrees 90.0\n  small: 1e-3\n"
               "  list: [1, 2.5, yes]\n  mass: 5.5\n  inertia: {xx: 8.2904E-07, yy: 2.8110e-02}\n"
               "base: &b {r: 0.1}\nother: *b\n");
  const std::string defs = "<xacro:property name='c' value=\"${xacro.load_yaml('" +
                           scratch_path("xacro_params.yaml") + "')}\"/>";
  EXPECT_EQ(value("${c['arm']['mass']} ${c.arm.name} ${c.arm.lim} ${c.arm.small}", defs),
            "5.5 a1 1.5707963267948966 1e-3");  // the last of a repeated key; 1e-3 a string
  EXPECT_EQ(value("${c.arm.list[1] * 2} ${c.arm.list[2]} ${c.other.r}", defs), "5.0 True 0.1");
  EXPECT_EQ(value("${c.arm.inertia.xx} ${c.arm.inertia['yy']}", defs), "8.2904e-07 0.02811");
  EXPECT_EQ(value("${'arm' in c} ${'leg' in c} ${c.get('leg', 0)} ${len(c)}", defs),
            "True False 0 3");
  expect_contains(failure(defs + "\n<e v='${c.arm.nope}'/>"),
                  {"test.xacro:3: the dictionary has no key 'nope' in ${c.arm.nope}"});
}

// --- errors: one line, the file and the line, the construct ---

TEST(XacroErrors, OneLineWithFileLineAndConstruct) {
  expect_contains(failure("\n\n<link v='${foo + 1}'/>"),
                  {"test.xacro:4: unknown property 'foo' in ${foo + 1}"});
  expect_contains(failure("<e v='${1 +}'/>"), {"test.xacro:2: the expression ends too early"});
  expect_contains(failure("<e v='${(1 + 2}'/>"),
                  {"test.xacro:2: the expression ends too early: ')' expected"});
  expect_contains(failure("<e v='${1 2}'/>"), {"test.xacro:2: invalid syntax at '2'"});
  expect_contains(failure("<e v='${1 / 0}'/>"), {"division by zero in ${1 / 0}"});
  expect_contains(failure("<e v='${\"a\" + 1}'/>"), {"can only concatenate str (not \"int\")"});
  expect_contains(failure("<e v='${x'/>"), {"'${' without its '}'"});
  expect_contains(failure("<e v='${sqrt(-1)}'/>"), {"math domain error"});
  expect_contains(failure("<e v='${2 ** 64}'/>"), {"integer result beyond 64 bits"});
  // a property's error is placed where the property is defined
  expect_contains(failure("<xacro:property name='a' value='${b}'/>\n"
                          "<xacro:property name='b' value='${oops}'/>\n<e v='${a}'/>"),
                  {"test.xacro:3: unknown property 'oops' in ${oops} (in the value of property "
                   "'b')"});
  expect_contains(failure("<xacro:property name='a' value='${b}'/>"
                          "<xacro:property name='b' value='${a}'/><e v='${a}'/>"),
                  {"circular property definition: a -> b -> a"});
  // inside a macro: the line in the macro, and where it was called
  expect_contains(failure("<xacro:macro name='m'>\n<e v='${nope}'/></xacro:macro>\n<xacro:m/>"),
                  {"test.xacro:3: unknown property 'nope' in ${nope} (in macro 'm' called at "
                   "test.xacro:4)"});
}

TEST(XacroErrors, UnsupportedConstructsSayHowToExpandTheFile) {
  for (const char* expr :
       {"${(lambda x: x)(1)}", "${[1, 2][0:1]}", "${'%d' % 3}", "${1 | 2}", "${round(x=1)}"}) {
    const std::string m = failure(std::string("\n<e v=\"") + expr + "\"/>");
    expect_contains(
        m, {"test.xacro:3: ", "not supported",
            "expand the file with ROS's xacro (xacro test.xacro > test.urdf) and load the URDF"});
  }
  expect_contains(failure("<xacro:include filename='*.xacro'/>"),
                  {"xacro:include of a glob pattern", "is not supported", "ROS's xacro"});
}

TEST(XacroErrors, IncludeCycleAndEndlessRecursionStop) {
  scratch_file("xacro_cycle_a.xacro",
               head + "<xacro:include filename='xacro_cycle_b.xacro'/></robot>");
  const std::string b = scratch_file(
      "xacro_cycle_b.xacro", head + "\n<xacro:include filename='xacro_cycle_a.xacro'/></robot>");
  expect_contains(error_of([&] { eldyn::expand_xacro(b); }),
                  {"xacro_cycle_a.xacro:2: include cycle: xacro_cycle_b.xacro -> "
                   "xacro_cycle_a.xacro -> xacro_cycle_b.xacro"});
  expect_contains(failure("<xacro:macro name='m'><xacro:m/></xacro:macro>\n<xacro:m/>"),
                  {"test.xacro:2: calls of macro 'm' nested deeper than 250 levels (does it call "
                   "itself without end?)"});
  // macros that double each other's output stop at 200 000 nodes
  std::string doubling = "<xacro:macro name='m0'><a/></xacro:macro>";
  for (int k = 1; k <= 30; ++k)
    doubling += "<xacro:macro name='m" + std::to_string(k) + "'><xacro:m" + std::to_string(k - 1) +
                "/><xacro:m" + std::to_string(k - 1) + "/></xacro:macro>";
  expect_contains(failure(doubling + "<xacro:m30/>"),
                  {"the expansion visits more than 200000 nodes (macros that multiply"});
  // text doubled by properties stops at 1 M characters, at once
  std::string defs = "<xacro:property name='p0' value='xxxxxxxxxxxxxxxx'/>";
  for (int k = 1; k <= 24; ++k)
    defs += "<xacro:property name='p" + std::to_string(k) + "' value='${p" + std::to_string(k - 1) +
            " + p" + std::to_string(k - 1) + "}'/>";
  expect_contains(failure(defs + "<e v='${p24}'/>"),
                  {"the result has more than 1 M characters or items"});
  // nesting that would exhaust the stack of a recursive parser
  expect_contains(
      failure("<e v='${" + std::string(5000, '(') + "1" + std::string(5000, ')') + "}'/>"),
      {"nested deeper than 100 levels"});
  std::string sum = "1";
  for (int k = 0; k < 2000; ++k) sum += " + 1";
  expect_contains(failure("<e v='${" + sum + "}'/>"), {"tree is deeper than 1000 levels"});
}

TEST(XacroErrors, BadXmlAndBadYaml) {
  expect_contains(failure("<link>"), {"test.xacro:", "not well-formed XML"});
  scratch_file("xacro_bad.yaml", "a: [1, 2\n");
  expect_contains(failure("<e v=\"${load_yaml('" + scratch_path("xacro_bad.yaml") + "')}\"/>"),
                  {"test.xacro:2: load_yaml: ", "xacro_bad.yaml: line ", "malformed YAML"});
}

// --- the published files ---

double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// M(q) and g(q) of the two models at two states agree to `tolerance`, relative
void expect_same_dynamics(const eldyn::Model& a, const eldyn::Model& b, double tolerance) {
  ASSERT_EQ(a.n(), b.n());
  eldyn::Data da(a), db(b);
  for (double s : {0.37, -1.1}) {
    Eigen::VectorXd q(a.n());
    for (int i = 0; i < a.n(); ++i) q[i] = s * (1 + 0.3 * i) * (i % 2 ? -1 : 1);
    eldyn::crba(a, da, q);
    eldyn::crba(b, db, q);
    eldyn::recursive::gravity(a, da, q);
    eldyn::recursive::gravity(b, db, q);
    EXPECT_LE(relative_difference(da.M, db.M), tolerance) << "M at s = " << s;
    EXPECT_LE(relative_difference(da.g, db.g), tolerance) << "g at s = " << s;
  }
}

std::vector<std::string> joint_names(const eldyn::Model& m) {
  std::vector<std::string> names;
  for (const eldyn::Body& b : m.bodies()) names.push_back(b.joint_name);
  return names;
}

TEST(XacroReal, PandaOfFrankaRosIsTheBundledPanda) {
  // franka_ros puts the inertials in only for Gazebo (gazebo:=true); models/panda.urdf was
  // expanded from the same files by ROS's xacro
  eldyn::LoadOptions o;
  o.xacro.args["gazebo"] = "true";
  const std::string file = xacros + "/franka_ros/franka_description/robots/panda/panda.urdf.xacro";
  const eldyn::Model xacro = eldyn::load_model(file, o);
  const eldyn::Model urdf = eldyn::load_model(models + "/panda.urdf");
  EXPECT_EQ(joint_names(xacro), joint_names(urdf));
  expect_same_dynamics(xacro, urdf, 1e-12);  // the same numbers, printed as Python prints them
  EXPECT_EQ(xacro.body(0).inertia.inertia(0, 0), 0.70337);  // link1's xx in inertial.yaml
  // without Gazebo the file has no inertials: joints and frames only
  const std::string plain = eldyn::expand_xacro(file);
  EXPECT_EQ(plain.find("<mass "), std::string::npos);
  EXPECT_NE(plain.find("<joint name=\"panda_joint7\" type=\"revolute\">"), std::string::npos);
}

TEST(XacroReal, Ur5Of2019IsTheBundledUr5) {
  // models/ur5.urdf is this file expanded by the Python 2 xacro of the time, which printed 12
  // significant digits: the models agree to that rounding
  const eldyn::Model xacro =
      eldyn::load_model(xacros + "/ur_2019/ur_description/urdf/ur5_robot.urdf.xacro");
  const eldyn::Model urdf = eldyn::load_model(models + "/ur5.urdf");
  EXPECT_EQ(joint_names(xacro), joint_names(urdf));
  expect_same_dynamics(xacro, urdf, 1e-11);
  for (int i = 0; i < xacro.num_bodies(); ++i)
    EXPECT_EQ(xacro.body(i).inertia.mass, urdf.body(i).inertia.mass) << i;
  // wrist_3: 0.0833333 * 0.1879 * (3 * 0.6 * 0.6 + 0.12 * 0.12), the radius 0.6 of the upstream
  // bug, in full precision here
  EXPECT_DOUBLE_EQ(xacro.body(5).inertia.inertia(0, 0),
                   0.0833333 * 0.1879 * (3 * 0.6 * 0.6 + 0.12 * 0.12));
}

TEST(XacroReal, Ur5OfTodayReadsItsYamlParameters) {
  // ur_description now: the parameters in config/ur5/*.yaml (load_yaml, !degrees), read by macros
  // that store properties in their caller's scope; $(find ur_description) from its package.xml
  const std::string file = xacros + "/ur_noetic/ur_description/urdf/ur5.xacro";
  const eldyn::Model m = eldyn::load_model(file);
  EXPECT_EQ(joint_names(m),
            (std::vector<std::string>{"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                      "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"}));
  double mass = 0;
  for (const eldyn::Body& b : m.bodies()) mass += b.inertia.mass;
  EXPECT_DOUBLE_EQ(mass, 3.7 + 8.393 + 2.275 + 1.219 + 1.219 + 0.1879);
  // wrist_1: the yaml lists wrist_1 twice under links; the second (length 0.095) counts
  const eldyn::Body& w1 = m.body(3);
  EXPECT_EQ(w1.name, "wrist_1_link");
  EXPECT_DOUBLE_EQ(w1.inertia.inertia(2, 2), 0.5 * 1.219 * 0.06 * 0.06);
  EXPECT_DOUBLE_EQ(w1.inertia.inertia(0, 0), 0.0833333 * 1.219 * (3 * 0.06 * 0.06 + 0.095 * 0.095));
  // joint limits in degrees in joint_limits.yaml: !degrees 360.0
  EXPECT_EQ(m.body(0).limits.upper, 360.0 * (3.141592653589793 / 180.0));
  EXPECT_EQ(m.body(2).limits.lower, -3.141592653589793);
  const std::string urdf = eldyn::expand_xacro(file);
  EXPECT_NE(urdf.find("<limit lower=\"-6.283185307179586\" upper=\"6.283185307179586\" "
                      "effort=\"150.0\" velocity=\"3.141592653589793\"/>"),
            std::string::npos);
}

// --- the command line: eldyn expand, --package and --xacro-arg on every subcommand ---

using XacroCli = CliTest;

TEST_F(XacroCli, ExpandPrintsTheUrdfOrWritesIt) {
  const std::string file = xacros + "/franka_ros/franka_description/robots/panda/panda.urdf.xacro";
  const Outcome r = eldyn::testing::cli::run({"expand", file, "--xacro-arg", "arm_id=left"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, eldyn::expand_xacro(file, {{}, {{"arm_id", "left"}}}));
  EXPECT_NE(r.out.find("<joint name=\"left_joint7\" type=\"revolute\">"), std::string::npos);
  const std::string out = scratch_path("expanded.urdf");
  const Outcome w = eldyn::testing::cli::run({"expand", file, "-o", out});
  EXPECT_EQ(w.code, 0) << w.err;
  EXPECT_EQ(w.out, "");
  EXPECT_EQ(slurp(out), eldyn::expand_xacro(file));
}

TEST_F(XacroCli, ModelOptionsReadXacroFiles) {
  // the Panda with its inertials (gazebo:=true), the package given explicitly
  const std::string pkg = xacros + "/franka_ros/franka_description";
  const Outcome r = eldyn::testing::cli::run({"info", pkg + "/robots/panda/panda.urdf.xacro",
                                              "--package", "franka_description=" + pkg,
                                              "--xacro-arg", "gazebo=true", "--json"});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"n\": 7"), std::string::npos) << r.out;
}

TEST_F(XacroCli, BadInputIsOneLineAndExitCode2) {
  const std::string bad = scratch_file("cli_bad.xacro", head +
                                                            "\n<xacro:include filename="
                                                            "'$(find nowhere)/x.xacro'/></robot>");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"expand", bad},
       "error: " + bad + ":3: $(find nowhere): package not given; pass --package nowhere=DIR\n"},
      {{"info", bad},
       "error: " + bad +
           ":3: $(find nowhere): package not given; pass --package "
           "nowhere=DIR\n"},
      {{"expand", bad, "--package", "nowhere"}, "error: --package: 'nowhere' is not NAME=DIR\n"},
      {{"expand", bad, "--package", "nowhere=/no/such/dir"},
       "error: --package nowhere=/no/such/dir: no such directory\n"},
      {{"expand", bad, "--xacro-arg", "a=1", "--xacro-arg", "a=2"},
       "error: --xacro-arg: a given twice\n"},
      {{"expand", scratch_path("missing.xacro")},
       "error: " + scratch_path("missing.xacro") + ": no such file\n"},
  };
  for (const auto& [args, message] : cases) {
    const Outcome r = eldyn::testing::cli::run(args);
    EXPECT_EQ(r.code, 2) << message;
    EXPECT_EQ(r.err, message);
    EXPECT_EQ(lines(r.err), 1);
    EXPECT_EQ(r.out, "");
  }
}

}  // namespace
