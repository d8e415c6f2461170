// The viewer page in a real browser: Debian's chromium, headless, opens what `cgrasp view`
// and `cgrasp run --report` wrote, and the test reads back what the page computed and drew
// (its probe element) against the C++ kinematics.
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cgrasp/kinematics/PlanarKinematics.h"
#include "support/CliRun.h"

using namespace cgrasp::test;
namespace fs = std::filesystem;

namespace {
const std::string kSource = CGRASP_SOURCE_DIR;
const std::string kScene = kSource + "/data/scenes/op3_grasp_avoid.yaml";
const std::string kCamera = kSource + "/data/cameras/kinect_overhead.yaml";
const std::string kChromium = CGRASP_CHROMIUM;

/// Section 3's colour, #2ca02c, and the page's background.
const int kGreen[3] = {44, 160, 44};
const int kBackground[3] = {255, 255, 255};

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs headless chromium on `url` with `mode` (--dump-dom, --screenshot=F); its stdout.
std::string chromium(const std::string& url, const std::string& mode) {
  if (kChromium.empty() || kChromium.find("NOTFOUND") != std::string::npos) {
    FAIL(
        "chromium not found at configure time: install Debian's chromium "
        "(bash .ci/install-deps.sh) and re-run cmake");
  }
  std::string profile = (fs::temp_directory_path() / "cgrasp_chromium_XXXXXX").string();
  REQUIRE(::mkdtemp(profile.data()) != nullptr);
  // A hung browser fails the test instead of hanging CI; the sandbox cannot run as root.
  const std::string cmd = "timeout 120 " + kChromium +
                          " --headless --no-sandbox --disable-gpu --hide-scrollbars"
                          " --no-first-run --window-size=1200,900 --user-data-dir=" +
                          profile + " " + mode + " '" + url + "' 2>/dev/null";
  std::string out;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buf[4096];
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  const int status = ::pclose(pipe);
  fs::remove_all(profile);
  INFO(cmd);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  return out;
}

/// The probe the page wrote after drawing at the URL's time.
nlohmann::json probe(const std::string& page, const std::string& query) {
  const std::string dom = chromium("file://" + page + "?" + query, "--dump-dom");
  const std::string open = "<pre id=\"probe\" hidden=\"\">";
  const size_t begin = dom.find(open);
  INFO(dom.substr(0, 2000));
  REQUIRE(begin != std::string::npos);
  const size_t end = dom.find("</pre>", begin);
  REQUIRE(end != std::string::npos);
  std::string text = dom.substr(begin + open.size(), end - begin - open.size());
  // dump-dom writes the text HTML-escaped; JSON of numbers and ASCII ids has only &quot;.
  for (size_t k; (k = text.find("&quot;")) != std::string::npos;) text.replace(k, 6, "\"");
  for (size_t k; (k = text.find("&lt;")) != std::string::npos;) text.replace(k, 4, "<");
  for (size_t k; (k = text.find("&gt;")) != std::string::npos;) text.replace(k, 4, ">");
  for (size_t k; (k = text.find("&amp;")) != std::string::npos;) text.replace(k, 5, "&");
  return nlohmann::json::parse(text);
}

struct Timed {
  double time;
  cgrasp::Configuration q;
};

/// The setpoints `execute --trajectory` wrote.
std::vector<Timed> readTrajectory(const std::string& path) {
  const auto j = nlohmann::json::parse(readFile(path));
  std::vector<Timed> out;
  for (const auto& p : j["points"]) {
    const auto k = p["kappa"].get<std::vector<double>>();
    const auto s = p["length"].get<std::vector<double>>();
    out.push_back(
        {p["time"].get<double>(), cgrasp::Configuration({k[0], k[1], k[2]}, {s[0], s[1], s[2]})});
  }
  return out;
}

/// Linear between the setpoints around `t`, clamped: the viewer's reading of a trajectory.
cgrasp::Configuration at(const std::vector<Timed>& states, double t) {
  if (t <= states.front().time) return states.front().q;
  if (t >= states.back().time) return states.back().q;
  size_t k = 1;
  while (states[k].time <= t) ++k;
  const Timed& a = states[k - 1];
  const Timed& b = states[k];
  const double u = (t - a.time) / (b.time - a.time);
  cgrasp::Configuration q = a.q;
  q.kappa += u * (b.q.kappa - a.q.kappa);
  q.length += u * (b.q.length - a.q.length);
  return q;
}

void requireColour(const nlohmann::json& pixel, const int (&rgb)[3], const char* what) {
  INFO(what << ": pixel " << pixel.dump());
  REQUIRE(pixel.is_array());
  for (int c = 0; c < 3; ++c) REQUIRE(std::abs(pixel[c].get<int>() - rgb[c]) <= 3);
  REQUIRE(pixel[3].get<int>() == 255);
}

/// The probe's configuration and section tips against the C++ kinematics of `q`.
void requireArmMatches(const nlohmann::json& p, const cgrasp::Configuration& q) {
  const std::vector<cgrasp::PlanarPose> tips = cgrasp::planarTips(q);
  for (int i = 0; i < 3; ++i) {
    REQUIRE(p["kappa"][i].get<double>() == Approx(q.kappa[i]).margin(1e-9));
    REQUIRE(p["length"][i].get<double>() == Approx(q.length[i]).margin(1e-9));
  }
  REQUIRE(p["tips"].size() == tips.size());
  for (size_t k = 0; k < tips.size(); ++k) {
    INFO("section tip " << k);
    REQUIRE(p["tips"][k][0].get<double>() == Approx(tips[k].point.x()).margin(1e-6));
    REQUIRE(p["tips"][k][1].get<double>() == Approx(tips[k].point.y()).margin(1e-6));
  }
  REQUIRE(p["tip"][0].get<double>() == Approx(tips.back().point.x()).margin(1e-6));
  REQUIRE(p["tip"][1].get<double>() == Approx(tips.back().point.y()).margin(1e-6));
}

/// op3 planned, timed by `execute`, and the page written: {plan, trajectory, csv, page}.
struct Op3Files {
  std::string plan, trajectory, csv, page;
};

const Op3Files& op3() {
  static const Op3Files files = [] {
    Op3Files f{uniqueTempFile("cgrasp_view_plan", ".json"),
               uniqueTempFile("cgrasp_view_traj", ".json"),
               uniqueTempFile("cgrasp_view_traj", ".csv"), uniqueTempFile("cgrasp_view", ".html")};
    const CliResult plan = runCli("plan --scene " + kScene + " --seed 7 --json", 120);
    INFO(plan.err);
    REQUIRE(plan.code == 0);
    std::ofstream(f.plan) << plan.out;
    const CliResult timed = runCli("execute --scene " + kScene + " --path " + f.plan +
                                       " --trajectory " + f.trajectory + " --csv " + f.csv,
                                   120);
    INFO(timed.err);
    REQUIRE(timed.code == 0);
    const CliResult view = runCli("view --scene " + kScene + " --plan " + f.plan +
                                      " --trajectory " + f.trajectory + " --out " + f.page,
                                  120);
    INFO(view.err);
    REQUIRE(view.code == 0);
    return f;
  }();
  return files;
}

std::string number(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}
}  // namespace

TEST_CASE("view: the page's arm is the C++ kinematics of the trajectory, drawn in green") {
  const Op3Files& f = op3();
  const std::vector<Timed> trajectory = readTrajectory(f.trajectory);
  const double duration = trajectory.back().time;
  REQUIRE(duration > 1.0);
  // The start, a time between two setpoints, a setpoint's own time, and the end.
  for (const double t :
       {0.0, 0.4137 * duration, trajectory[trajectory.size() / 2].time, duration}) {
    INFO("t = " << t);
    const cgrasp::Configuration q = at(trajectory, t);
    // A point well away from the arm at this time, from the objects and from the labels.
    const nlohmann::json first = probe(f.page, "t=" + number(t));
    const auto window = first["window"];
    const Eigen::Vector2d empty(window[1][0].get<double>() - 0.037,
                                window[0][1].get<double>() + 0.113);
    // op3's objects all lie left of x = 0.02.
    REQUIRE(empty.x() > 0.06);
    double clearance = 1e9;
    for (size_t k = 0; k < trajectory.size(); k += 10) {
      for (const auto& pose : cgrasp::planarBackbone(trajectory[k].q, 20))
        clearance = std::min(clearance, (pose.point - empty).norm());
    }
    REQUIRE(clearance > 0.06);

    const nlohmann::json p =
        probe(f.page, "t=" + number(t) + "&probe=" + number(empty.x()) + "," + number(empty.y()));
    REQUIRE(p["t"].get<double>() == Approx(t).margin(1e-12));
    REQUIRE(p["duration"].get<double>() == Approx(duration).margin(1e-12));
    requireArmMatches(p, q);
    requireColour(p["pixel_at_tip"], kGreen, "the distal tip");
    requireColour(p["probe_point"]["pixel"], kBackground, "far from the arm and the objects");
    if (t == 0.0) {
      // The distal section in the air at the start: drawn as wide as its tube, no wider.
      REQUIRE(p["distal_tube"]["radius"].get<double>() == Approx(0.025));
      for (const auto& pixel : p["distal_tube"]["inside"])
        requireColour(pixel, kGreen, "in the tube");
      for (const auto& pixel : p["distal_tube"]["outside"]) {
        INFO("beyond the tube: " << pixel.dump());
        CHECK(std::abs(pixel[1].get<int>() - pixel[0].get<int>()) < 40);
      }
    }
    REQUIRE(p["ghost"].is_null());
    REQUIRE(p["objects"] == 2);
    REQUIRE(p["grasp_circles"].get<int>() >= 1);
  }
}

TEST_CASE("view: measured states are the ghost at the slider's time") {
  const Op3Files& f = op3();
  // Measured states as the columns `execute --csv` writes, lagging the commanded by 0.3 s.
  const std::vector<Timed> trajectory = readTrajectory(f.trajectory);
  std::vector<Timed> measured;
  std::ostringstream csv;
  csv << std::setprecision(17)
      << "time,kappa1,length1,phi1,kappa2,length2,phi2,kappa3,length3,phi3\n";
  for (size_t k = 0; k < trajectory.size(); k += 5) {
    const Timed m{trajectory[k].time + 0.3, trajectory[k].q};
    measured.push_back(m);
    csv << m.time;
    for (int i = 0; i < 3; ++i) csv << ',' << m.q.kappa[i] << ',' << m.q.length[i] << ",0";
    csv << '\n';
  }
  const std::string states = writeTempFile("cgrasp_view_measured", ".csv", csv.str());
  const std::string page = uniqueTempFile("cgrasp_view_ghost", ".html");
  const CliResult view = runCli(
      "view --scene " + kScene + " --plan " + f.plan + " --measured " + states + " --out " + page,
      120);
  INFO(view.err);
  REQUIRE(view.code == 0);
  const double t = 0.5 * trajectory.back().time + 0.0031;
  const nlohmann::json p = probe(page, "t=" + number(t));
  // Without --trajectory the page timed the path itself, as execute does: the same setpoints.
  requireArmMatches(p, at(trajectory, t));
  REQUIRE(p["ghost"].is_object());
  const cgrasp::Configuration g = at(measured, t);
  const std::vector<cgrasp::PlanarPose> tips = cgrasp::planarTips(g);
  for (int i = 0; i < 3; ++i) {
    REQUIRE(p["ghost"]["kappa"][i].get<double>() == Approx(g.kappa[i]).margin(1e-9));
    REQUIRE(p["ghost"]["length"][i].get<double>() == Approx(g.length[i]).margin(1e-9));
  }
  REQUIRE(p["ghost"]["tip"][0].get<double>() == Approx(tips.back().point.x()).margin(1e-6));
  REQUIRE(p["ghost"]["tip"][1].get<double>() == Approx(tips.back().point.y()).margin(1e-6));
  const std::string text = readFile(page);
  REQUIRE(text.find("max tracking error") != std::string::npos);
  for (const auto& file : {states, page}) std::remove(file.c_str());
}

TEST_CASE("view: straight sections (kappa = 0) are exact on the page too") {
  // Sections 1 and 3 of the OctArm admit 0; the page's sinc must not divide by zero.
  const std::string plan =
      writeTempFile("cgrasp_view_straight", ".json",
                    "[{\"kappa\": [0, 3.5, 0], \"length\": [0.3, 0.3, 0.4]},"
                    " {\"kappa\": [1e-7, 3.5, -2e-4], \"length\": [0.31, 0.3, 0.41]}]");
  const std::string page = uniqueTempFile("cgrasp_view_straight", ".html");
  const CliResult view =
      runCli("view --scene " + kScene + " --plan " + plan + " --out " + page, 120);
  INFO(view.err);
  REQUIRE(view.code == 0);
  const nlohmann::json start = probe(page, "t=0");
  requireArmMatches(start, cgrasp::Configuration({0, 3.5, 0}, {0.3, 0.3, 0.4}));
  REQUIRE(start["tips"][1][0].get<double>() == 0.0);
  REQUIRE(start["tips"][1][1].get<double>() == 0.3);
  const nlohmann::json end = probe(page, "t=1e9");
  requireArmMatches(end, cgrasp::Configuration({1e-7, 3.5, -2e-4}, {0.31, 0.3, 0.41}));
  requireColour(end["pixel_at_tip"], kGreen, "the distal tip");
  for (const auto& file : {plan, page}) std::remove(file.c_str());
}

TEST_CASE("view: ids that look like markup stay text on the page") {
  const std::string scene = writeTempFile(
      "cgrasp_view_markup", ".yaml",
      "arm: octarm\nstart: {kappa: [0.0, 3.5, 0.0], length: [0.30, 0.30, 0.40]}\n"
      "target: \"</script><b>&amp;\"\nobjects:\n"
      "  - {id: \"</script><b>&amp;\", circle: {center: [0.3, 0.3], radius: 0.05}}\n");
  const std::string plan = writeTempFile("cgrasp_view_markup", ".json",
                                         "[{\"kappa\": [0, 3.5, 0], \"length\": [0.3, 0.3, 0.4]}]");
  const std::string page = uniqueTempFile("cgrasp_view_markup", ".html");
  const CliResult view = runCli(
      "view --scene " + scene + " --plan " + plan + " --out " + page + " --title '<i>a & b</i>'",
      120);
  INFO(view.err);
  REQUIRE(view.code == 0);
  const std::string text = readFile(page);
  CHECK(text.find("</script><b>") == std::string::npos);
  // Inside the JSON block only "</" could end the element; the title element is escaped.
  CHECK(text.find("<title>&lt;i&gt;a &amp; b&lt;/i&gt;</title>") != std::string::npos);
  // The data block still parses and the script ran to the end.
  const nlohmann::json p = probe(page, "t=0");
  REQUIRE(p["objects"] == 1);
  requireArmMatches(p, cgrasp::Configuration({0, 3.5, 0}, {0.3, 0.3, 0.4}));
  for (const auto& file : {scene, plan, page}) std::remove(file.c_str());
}

TEST_CASE("view: the page is one file that fetches nothing") {
  const std::string text = readFile(op3().page);
  REQUIRE(text.find("<script type=\"application/json\" id=\"cgrasp-data\">") != std::string::npos);
  for (const char* fetch :
       {"src=", "href=", "http://", "https://", "fetch(", "XMLHttpRequest", "@import", "url("}) {
    INFO(fetch);
    CHECK(text.find(fetch) == std::string::npos);
  }
}

TEST_CASE("view: screenshots of op3 at the start, midway and at the grasp") {
  const Op3Files& f = op3();
  const double duration = readTrajectory(f.trajectory).back().time;
  const fs::path dir = CGRASP_ARTIFACTS_DIR;
  fs::create_directories(dir);
  const std::pair<const char*, double> shots[] = {
      {"viewer_start.png", 0.0}, {"viewer.png", 0.5 * duration}, {"viewer_end.png", duration}};
  for (const auto& [name, t] : shots) {
    const std::string png = (dir / name).string();
    fs::remove(png);
    chromium("file://" + f.page + "?t=" + number(t), "--screenshot=" + png);
    const std::string bytes = readFile(png);
    INFO(png);
    REQUIRE(bytes.size() > 10000);
    REQUIRE(bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  }
}

TEST_CASE("run --report: the page shows the detections and the arm where the run left it") {
  const std::string depth = uniqueTempFile("cgrasp_report", ".pgm");
  const CliResult render = runCli(
      "render-depth --scene " + kScene + " --camera " + kCamera + " --out " + depth + " --with-arm",
      120);
  REQUIRE(render.code == 0);
  const std::string page = uniqueTempFile("cgrasp_report", ".html");
  const CliResult run = runCli("run --depth " + depth + " --camera " + kCamera +
                                   " --start-kappa -1.8 3.3 -4.0 --start-length 0.30 0.28 0.35"
                                   " --wrap 0.8 --squeeze 0.01 --sim --json --report " +
                                   page,
                               300);
  INFO(run.err);
  REQUIRE(run.code == 0);
  const auto result = nlohmann::json::parse(run.out);
  const nlohmann::json p = probe(page, "t=1e9");
  REQUIRE(p["detected"].get<size_t>() == result["objects"].size());
  REQUIRE(p["t"].get<double>() == Approx(p["duration"].get<double>()));
  // At the end the arm is at the grasp the run printed.
  cgrasp::Configuration grasp(3);
  for (int i = 0; i < 3; ++i) {
    grasp.kappa[i] = result["grasp"]["kappa"][i].get<double>();
    grasp.length[i] = result["grasp"]["length"][i].get<double>();
  }
  requireArmMatches(p, grasp);
  requireColour(p["pixel_at_tip"], kGreen, "the distal tip");
  // The simulated arm's measured states are the ghost; at rest at the end it is at the grasp.
  REQUIRE(p["ghost"].is_object());
  const std::vector<cgrasp::PlanarPose> tips = cgrasp::planarTips(grasp);
  REQUIRE(p["ghost"]["tip"][0].get<double>() == Approx(tips.back().point.x()).margin(0.01));
  REQUIRE(p["ghost"]["tip"][1].get<double>() == Approx(tips.back().point.y()).margin(0.01));
  for (const auto& file : {depth, page}) std::remove(file.c_str());
}

TEST_CASE("run --report: a run that stops before planning still shows the arm where it is") {
  const std::string scene = writeTempFile(
      "cgrasp_report_empty", ".yaml",
      "arm: octarm\nstart: {kappa: [-1.8, 3.3, -4.0], length: [0.30, 0.28, 0.35]}\n"
      "target: far\nobjects:\n  - {id: far, circle: {center: [9.0, 9.0], radius: 0.01}}\n");
  const std::string depth = uniqueTempFile("cgrasp_report_empty", ".pgm");
  REQUIRE(runCli("render-depth --scene " + scene + " --camera " + kCamera + " --out " + depth +
                     " --with-arm",
                 120)
              .code == 0);
  const std::string page = uniqueTempFile("cgrasp_report_empty", ".html");
  const CliResult run = runCli("run --depth " + depth + " --camera " + kCamera +
                                   " --start-kappa -1.8 3.3 -4.0 --start-length 0.30 0.28 0.35"
                                   " --sim --report " +
                                   page,
                               300);
  INFO(run.err);
  REQUIRE(run.code == 1);  // no_object
  const nlohmann::json p = probe(page, "t=0");
  REQUIRE(p["duration"].get<double>() == 0.0);
  REQUIRE(p["detected"] == 0);
  requireArmMatches(p, cgrasp::Configuration({-1.8, 3.3, -4.0}, {0.30, 0.28, 0.35}));
  requireColour(p["pixel_at_tip"], kGreen, "the distal tip");
  REQUIRE(readFile(page).find("no_object") != std::string::npos);
  for (const auto& file : {scene, depth, page}) std::remove(file.c_str());
}

TEST_CASE("view: bad input exits 2 with one line naming the file and key") {
  const Op3Files& f = op3();
  const std::string bad_json = writeTempFile("cgrasp_view_bad", ".json", "{\"path\": [");
  const std::string short_kappa =
      writeTempFile("cgrasp_view_short", ".json",
                    "{\"path\": [{\"kappa\": [1, 2], \"length\": [0.3, 0.3, 0.4]}]}");
  const std::string bad_circle = writeTempFile(
      "cgrasp_view_circle", ".json",
      "{\"grasp\": {\"case\": 2, \"circles\": [{\"center\": [0.1], \"radius\": 0.05}]}, "
      "\"path\": [{\"kappa\": [0, 3.5, 0], \"length\": [0.3, 0.3, 0.4]}]}");
  const std::string bad_time = writeTempFile(
      "cgrasp_view_time", ".json",
      "{\"points\": [{\"time\": \"soon\", \"kappa\": [0, 3.5, 0], \"length\": [0.3, 0.3, 0.4]}]}");
  const std::string nan_state = writeTempFile("cgrasp_view_nan", ".csv",
                                              "time,kappa1,length1,kappa2,length2,kappa3,length3\n"
                                              "0,0,0.3,3.5,0.3,nan,0.4\n");
  const std::string no_column =
      writeTempFile("cgrasp_view_col", ".csv", "time,kappa1,length1\n0,0,0.3\n");
  const std::string out = uniqueTempFile("cgrasp_view_out", ".html");
  const std::string base = "view --scene " + kScene + " --out " + out;
  const std::pair<std::string, std::string> cases[] = {
      {base + " --plan /nonexistent/plan.json", "/nonexistent/plan.json"},
      {"view --scene /nonexistent.yaml --plan " + f.plan + " --out " + out, "/nonexistent.yaml"},
      {base + " --plan " + bad_json, bad_json + ": malformed JSON"},
      {base + " --plan " + short_kappa, short_kappa + ": [0].kappa: expected 3 values"},
      {base + " --plan " + bad_circle, bad_circle + ": grasp.circles[0].center"},
      {base + " --plan " + f.plan + " --trajectory " + bad_time, bad_time + ": points[0].time"},
      {base + " --plan " + f.plan + " --measured " + nan_state,
       nan_state + ": line 2, column kappa3: expected a finite number"},
      {base + " --plan " + f.plan + " --measured " + no_column,
       no_column + ": header: no column kappa2"},
      {base + " --plan " + f.plan + " --ramp nan", "--ramp"},
  };
  for (const auto& [args, expected] : cases) {
    INFO(args);
    const CliResult r = runCli(args, 120);
    INFO(r.err);
    CHECK(r.code == 2);
    CHECK(r.err.find(expected) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  for (const auto& file :
       {bad_json, short_kappa, bad_circle, bad_time, nan_state, no_column, out}) {
    std::remove(file.c_str());
  }
}
