// The `cgrasp grasps` contract of CONVENTIONS.md §5: JSON shape and exit codes.
#include <sys/wait.h>
#include <array>
#include <catch2/catch.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace {
struct Run {
  int code = -1;
  std::string out;
};

Run run(const std::string& args) {
  const std::string cmd = std::string(CGRASP_CLI) + " grasps " + args + " 2>/tmp/cgrasp_grasps_err";
  Run r;
  FILE* pipe = popen(cmd.c_str(), "r");
  REQUIRE(pipe);
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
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
  const Run pair = run("--circle 0 1 0.3 --circle 0.1 1 0.2 --json");
  CHECK((pair.code == 0 || pair.code == 1));
  CHECK(nlohmann::json::parse(pair.out)["cases"].size() == 4);
  const Run poly = run("--polygon 0.20 0.55 0.42 0.50 0.36 0.62 0.30 0.70 --wrap 0.5 --json");
  CHECK((poly.code == 0 || poly.code == 1));
  CHECK(nlohmann::json::parse(poly.out)["cases"].size() == 10);
}
