// The `cgrasp grasps` contract of CONVENTIONS.md §5: JSON shape and exit codes.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "support/CliRun.h"

namespace {
struct Run {
  int code = -1;
  std::string out, err;
};

Run run(const std::string& args) {
  const cgrasp::test::CliResult r = cgrasp::test::runCli("grasps " + args);
  return {r.code, r.out, r.err};
}

bool anyFeasible(const nlohmann::json& j) {
  for (const auto& c : j["cases"])
    if (c["feasible"]) return true;
  return false;
}
}  // namespace

TEST_CASE("cgrasp grasps: one circle, JSON per CONVENTIONS.md §5") {
  const Run r = run("--arm octarm --circle 0.135626 0.852053 0.25 --wrap 0.5 --per-case 3 --json");
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["arm"] == "octarm");
  CHECK(j["wrap"] == 0.5);
  REQUIRE(j["circles"].size() == 1);
  CHECK(j["circles"][0]["radius"] == 0.25);
  REQUIRE(j["cases"].size() == 6);
  bool any = false;
  for (int c = 0; c < 6; ++c) {
    const auto& k = j["cases"][static_cast<size_t>(c)];
    CHECK(k["case"] == c + 1);
    if (k["feasible"]) {
      any = true;
      REQUIRE(!k["configurations"].empty());
      if (c < 4) CHECK(k["configurations"].size() <= 3);
      for (const auto& q : k["configurations"]) {
        CHECK(q["kappa"].size() == 3);
        CHECK(q["length"].size() == 3);
        CHECK(q["points"].size() == 4);
      }
    } else {
      CHECK(k["configurations"].empty());
      CHECK(k["reason"].is_string());
    }
  }
  CHECK(any);
}

TEST_CASE("cgrasp grasps: exit codes") {
  CHECK(run("--circle 3 3 0.2 --json").code == 1);
  CHECK(run("--circle 0 1 0.3 --circle 0.2 1 0.2 --json").code == 2);  // not tangent
  CHECK(run("--circle 0 1 -0.3 --json").code == 2);
  CHECK(run("--circle 0 1 0.3 --wrap 3 --json").code == 2);
  CHECK(run("--polygon 0 0 1 1 2 2 --json").code == 2);
  CHECK(run("--polygon 0 0 1 --json").code == 2);
  CHECK(run("--json").code == 2);
  // Each once a crash, a runaway allocation or accepted nonsense.
  for (const char* bad : {"--circle -0.15 0.5 --json", "--circle -0.15 0.5 0.18 1 --json",
                          "--circle -0.15 0.5 0.18 --grid 100000 --json",
                          "--circle -0.15 0.5 0.18 --per-case 100000000 --json",
                          "--circle -0.15 0.5 0.18 --squeeze 1 --json",
                          "--circle -0.15 0.5 0.18 --squeeze -0.001 --json",
                          "--circle -0.15 0.5 0.18 --squeeze nan --json",
                          "--polygon 0 0.4 -0.3 0.6 -0.3 0.4 0 0.6 --json"}) {
    const Run r = run(bad);
    CHECK(r.code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  // A pair 1 m out: section 3 would have to wrap cir2 (or cir1) from beyond the reach of
  // sections 1 and 2 on it; no case is feasible, so exit 1 with all four cases listed.
  const Run pair = run("--circle 0 1 0.3 --circle 0.1 1 0.2 --json");
  CHECK(pair.code == 1);
  CHECK(nlohmann::json::parse(pair.out)["cases"].size() == 4);
  CHECK_FALSE(anyFeasible(nlohmann::json::parse(pair.out)));
  // A small quadrilateral out to the right: no section-2 arc of the OctArm's narrow
  // curvature range (3.27-3.79 1/m) reaches it in any case, so exit 1 with ten cases.
  const Run small = run("--polygon 0.20 0.55 0.42 0.50 0.36 0.62 0.30 0.70 --wrap 0.5 --json");
  CHECK(small.code == 1);
  CHECK(nlohmann::json::parse(small.out)["cases"].size() == 10);
  CHECK_FALSE(anyFeasible(nlohmann::json::parse(small.out)));
  // The paper's foam box (op1): case 2 is feasible, so exit 0.
  const Run box =
      run("--polygon 0.017 0.53 -0.099 0.641 -0.259 0.63 -0.30 0.445 -0.18 0.333 -0.043 0.41 "
          "--wrap 0.5 --json");
  CHECK(box.code == 0);
  const auto jb = nlohmann::json::parse(box.out);
  CHECK(jb["cases"].size() == 10);
  CHECK(jb["cases"][1]["feasible"] == true);
}

TEST_CASE("cgrasp grasps: every configuration carries force_closure and quality") {
  // A cylinder of radius 0.11 wrapped 1.2 pi (object circle grown by section 3's tube):
  // judged against the disc of the circle given, with the friction given.
  const std::string circle = "--circle -0.2 0.5 0.135 --wrap 1.2 --per-case 3 --json";
  const Run rough = run(circle);
  REQUIRE(rough.code == 0);
  const auto j = nlohmann::json::parse(rough.out);
  CHECK(j["friction"] == 0.8);
  int closure = 0;
  for (const auto& c : j["cases"]) {
    for (const auto& q : c["configurations"]) {
      REQUIRE(q["force_closure"].is_boolean());
      REQUIRE(q["quality"].is_number());
      if (q["force_closure"]) {
        ++closure;
        CHECK(q["quality"].get<double>() > 0.0);
      } else {
        CHECK(q["quality"].get<double>() == 0.0);
      }
    }
  }
  CHECK(closure > 0);
  // Without friction nothing can be lifted: no configuration is force closure.
  const auto smooth = nlohmann::json::parse(run(circle + " --friction 0").out);
  for (const auto& c : smooth["cases"]) {
    for (const auto& q : c["configurations"]) {
      CHECK_FALSE(q["force_closure"].get<bool>());
      CHECK(q["quality"].get<double>() == 0.0);
    }
  }
  CHECK(run(circle + " --friction -1").code == 2);
  // The human-readable listing counts them.
  const Run text = run("--circle -0.2 0.5 0.135 --wrap 1.2 --per-case 3");
  CHECK(text.out.find("force closure") != std::string::npos);
}
