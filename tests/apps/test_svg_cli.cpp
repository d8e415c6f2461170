// Every SVG the command line writes is well-formed XML, checked by an XML parser
// (Python's expat), whatever text it carries.
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "support/CliRun.h"

using namespace cgrasp::test;

namespace {
const std::string kScenes = std::string(CGRASP_SOURCE_DIR) + "/data/scenes/";

/// Exit code of an XML parser on the file: 0 when it is well-formed.
int parseXml(const std::string& path) {
  const std::string cmd =
      "python3 -c 'import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])' " + path +
      " 2>/dev/null";
  return std::system(cmd.c_str());
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("the XML parser used here rejects a malformed file") {
  const std::string bad = writeTempFile("cgrasp_bad", ".svg", "<svg><text>a < b</text></svg>");
  CHECK(parseXml(bad) != 0);
  const std::string good = writeTempFile("cgrasp_good", ".svg", "<svg><text>a &lt; b</text></svg>");
  CHECK(parseXml(good) == 0);
  std::remove(bad.c_str());
  std::remove(good.c_str());
}

TEST_CASE("grasps --svg writes valid XML, reasons with '<' included") {
  const std::string svg = uniqueTempFile("cgrasp_grasps", ".svg");
  // A circle too large for a full wrap: the reasons read "... m < a*pi*r = ... m".
  const CliResult r = runCli("grasps --arm octarm --circle -0.1 0.6 0.3 --wrap 2 --svg " + svg);
  INFO(r.err);
  REQUIRE(r.code == 1);  // no case is feasible
  const std::string text = readFile(svg);
  REQUIRE(text.find("&lt;") != std::string::npos);
  CHECK(parseXml(svg) == 0);
  std::remove(svg.c_str());
}

TEST_CASE("plan --svg and demo --svg write valid XML") {
  const std::string plan_svg = uniqueTempFile("cgrasp_plan", ".svg");
  const CliResult plan = runCli("plan --scene " + kScenes + "op2_avoid_two.yaml --svg " + plan_svg);
  REQUIRE(plan.code == 0);
  CHECK(parseXml(plan_svg) == 0);
  const std::string demo_svg = uniqueTempFile("cgrasp_demo", ".svg");
  const std::string csv = uniqueTempFile("cgrasp_demo", ".csv");
  const std::string html = uniqueTempFile("cgrasp_demo", ".html");
  const CliResult demo =
      runCli("demo --svg " + demo_svg + " --trajectory " + csv + " --report " + html, 300);
  REQUIRE(demo.code == 0);
  CHECK(parseXml(demo_svg) == 0);
  // The operation's page: one self-contained file, its data block naming the target.
  std::ifstream page(html);
  std::stringstream read;
  read << page.rdbuf();
  const std::string text = read.str();
  CHECK(text.find("<!DOCTYPE html>") != std::string::npos);
  CHECK(text.find("application/json") != std::string::npos);
  CHECK(text.find("src=\"http") == std::string::npos);
  for (const auto& f : {plan_svg, demo_svg, csv, html}) std::remove(f.c_str());
}
