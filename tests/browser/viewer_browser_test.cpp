// `allgrasp view` in a real browser: a page for a curve result (built here from a planted path
// of configurations, so that no solve is needed) is opened in headless Chromium at two slider
// positions (set through the URL); the screenshots must show the hand (enough non-background
// pixels in the 3D view) and show it moved (the two pictures differ there).
#include <gtest/gtest.h>
#include <png.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "allgrasp/hand/GraspFormulation.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* kChromium = "/usr/bin/chromium";
const char* kThree = "/usr/share/javascript/three/three.min.js";

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int run(const std::string& command) {
  const int raw = std::system(command.c_str());
  return raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

struct Picture {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
  const unsigned char* at(int x, int y) const { return &rgba[4 * (y * width + x)]; }
};

// libpng's simplified API: any PNG to 8-bit RGBA.
Picture read_png(const fs::path& path) {
  Picture p;
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return p;
  image.format = PNG_FORMAT_RGBA;
  std::vector<unsigned char> buffer(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, buffer.data(), 0, nullptr)) {
    png_image_free(&image);
    return p;
  }
  p.width = static_cast<int>(image.width);
  p.height = static_cast<int>(image.height);
  p.rgba = std::move(buffer);
  return p;
}

// A three-finger hand (abduction about z, flexion starting along y) and a path of 40
// configurations: the fingers close while the object moves up.
json planted_curve_result() {
  json fingers = json::array();
  const double x[3] = {-30, 0, 30};
  for (int k = 0; k < 3; ++k) {
    // The paper's finger in the result's form (grasp_json): the chain at phi = 0 (phalanges
    // along r1 = z, flexion about r0 = x) and the paper's parameters.
    json joints = json::array();
    const double along[4] = {0, 0, 45, 75};
    for (int j = 0; j < 4; ++j)
      joints.push_back({{"name", "finger" + std::to_string(k) + "_phi" + std::to_string(j + 1)},
                        {"point", {x[k], 0, along[j]}},
                        {"axis", j == 0 ? json{0, 0, 1} : json{1, 0, 0}},
                        {"limits", j == 0 ? json{-20, 20} : json{0, 90}}});
    // The distal frame (r0, r1, r0 x r1) = (x, z, -y): the tip [0, 20, -8] lies at z + 20, y + 8.
    fingers.push_back({{"name", "finger" + std::to_string(k)},
                       {"joints", joints},
                       {"tip_point", {x[k], 8, 95}},
                       {"tip_normal", {0, 1, 0}},
                       {"paper",
                        {{"base", {x[k], 0, 0}},
                         {"abduction_axis", {0, 0, 1}},
                         {"zero_flexion_axis", {1, 0, 0}},
                         {"phalanges", {45, 30}},
                         {"tip", {0, 20, -8}},
                         {"tip_normal", {0, 0, -1}},
                         {"limits", {{-20, 20}, {0, 90}, {0, 90}, {0, 90}}}}}});
  }
  json contacts = json::array();
  for (int k = 0; k < 3; ++k)
    contacts.push_back(
        {{"finger", "finger" + std::to_string(k)}, {"point", {x[k], 0, 0}}, {"normal", {0, 0, 1}}});
  json path = json::array();
  const int points = 40;
  for (int p = 0; p < points; ++p) {
    const double t = p / (points - 1.0);
    json joints = json::object();
    for (int k = 0; k < 3; ++k)
      joints["finger" + std::to_string(k)] = {10.0 * (k - 1) * t, 10 + 60 * t, 10 + 50 * t,
                                              5 + 40 * t};
    json at_limit = json::array();
    if (p == points - 1)
      at_limit.push_back({{"finger", "finger0"}, {"joint", 2}, {"side", "upper"}});
    path.push_back({{"joints", joints},
                    {"object_pose",
                     {{1, 0, 0, 0}, {0, 1, 0, 60 - 20 * t}, {0, 0, 1, 40 + 30 * t}, {0, 0, 0, 1}}},
                    {"arc_length", t},
                    {"at_limit", at_limit}});
  }
  json solutions = json::array();
  for (int p = 0; p < points; p += 13)
    solutions.push_back({{"box", json::object()},
                         {"certified", false},
                         {"component", 0},
                         {"joints", path[p]["joints"]},
                         {"object_pose", path[p]["object_pose"]}});
  return {{"status", "complete"},
          {"dimension", 1},
          {"units", {{"length", "mm"}, {"angle", "deg"}}},
          {"hand", {{"name", "planted"}, {"fingers", fingers}}},
          {"contacts", contacts},
          {"solutions", solutions},
          {"components",
           {{{"kind", "curve"},
             {"boxes", {0, 1, 2, 3}},
             {"path", path},
             {"closed", false},
             {"branch_points", json::array()}}}},
          {"stats", json::object()}};
}

class ViewerBrowser : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("allgrasp-browser-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  // Headless Chromium (software WebGL, no X, root needs --no-sandbox) takes a screenshot.
  Picture screenshot(const fs::path& page, const std::string& query, const std::string& name) {
    const fs::path png = dir_ / (name + ".png");
    const std::string command =
        "/usr/bin/timeout 90 " + std::string(kChromium) +
        " --headless --no-sandbox --disable-gpu-sandbox --use-angle=swiftshader"
        " --enable-unsafe-swiftshader --hide-scrollbars --window-size=1000,700"
        " --virtual-time-budget=5000 --user-data-dir=" +
        quoted((dir_ / ("profile-" + name)).string()) + " --screenshot=" + quoted(png.string()) +
        " " + quoted("file://" + page.string() + "?" + query) + " > " +
        quoted((dir_ / (name + ".log")).string()) + " 2>&1";
    EXPECT_EQ(run(command), 0) << command;
    return read_png(png);
  }

  // The page's DOM after its script ran.
  std::string dom(const fs::path& page, const std::string& query) {
    const fs::path out = dir_ / "dom.html";
    const std::string command =
        "/usr/bin/timeout 90 " + std::string(kChromium) +
        " --headless --no-sandbox --disable-gpu-sandbox --use-angle=swiftshader"
        " --enable-unsafe-swiftshader --window-size=1000,700 --virtual-time-budget=5000"
        " --user-data-dir=" +
        quoted((dir_ / "profile-dom").string()) + " --dump-dom " +
        quoted("file://" + page.string() + "?" + query) + " > " + quoted(out.string()) + " 2> " +
        quoted((dir_ / "dom.log").string());
    EXPECT_EQ(run(command), 0) << command;
    std::ifstream in(out);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

  fs::path dir_;
};

TEST_F(ViewerBrowser, DrawsTheHandAndMovesItAlongTheCurve) {
  ASSERT_TRUE(fs::exists(kChromium)) << "install the Debian package chromium";
  ASSERT_TRUE(fs::exists(kThree)) << "install the Debian package libjs-three";
  const fs::path result = dir_ / "curve.json", page = dir_ / "page.html";
  std::ofstream(result) << planted_curve_result().dump(1);
  ASSERT_EQ(run(quoted(ALLGRASP_BINARY) + " view " + quoted(result.string()) + " -o " +
                quoted(page.string())),
            0);
  ASSERT_TRUE(fs::exists(page));

  const Picture start = screenshot(page, "item=curve0&pos=0.05", "start");
  const Picture end = screenshot(page, "item=curve0&pos=0.95", "end");
  ASSERT_GT(start.width, 0) << "no screenshot";
  ASSERT_EQ(start.width, end.width);
  ASSERT_EQ(start.height, end.height);

  // The 3D view: right of the 300-pixel side panel, above the 220-pixel plot.
  const int x0 = 310, x1 = start.width - 10, y0 = 10, y1 = start.height - 230;
  long drawn = 0, moved = 0, total = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* a = start.at(x, y);
      const unsigned char* b = end.at(x, y);
      ++total;
      if (a[0] < 235 || a[1] < 235 || a[2] < 235) ++drawn;
      if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 30) ++moved;
    }
  // The hand and the object cover a good part of the framed view; a blank (failed WebGL) or
  // frozen page does not.
  EXPECT_GT(drawn, total / 50) << drawn << " of " << total << " pixels drawn";
  EXPECT_GT(moved, total / 200) << moved << " of " << total << " pixels changed";

  // The plot under the view shows the joint curves (coloured, not grey, pixels).
  long coloured = 0;
  for (int y = start.height - 215; y < start.height - 5; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* a = start.at(x, y);
      if (std::max({a[0], a[1], a[2]}) - std::min({a[0], a[1], a[2]}) > 60) ++coloured;
    }
  EXPECT_GT(coloured, 200) << "the joint plot is missing";
}

// A configuration classified colliding (grasp --collisions) is said so, with its closest
// pair, and drawn differently (the pair's links in red, the capsules at the links' radius).
TEST_F(ViewerBrowser, MarksCollidingConfigurations) {
  ASSERT_TRUE(fs::exists(kChromium)) << "install the Debian package chromium";
  json plain = planted_curve_result();
  json marked = plain;
  for (auto& f : marked["hand"]["fingers"]) f["link_radius"] = 6;
  json& point = marked["components"][0]["path"][20];
  point["collision"] = "colliding";
  point["closest_pair"] = {"finger0_phi2", "finger1_phi3"};
  point["clearance"] = -1.5;
  marked["object"] = {{"shape", "sphere"}, {"center", {0, 0, -10}}, {"radius", 12}};
  const fs::path plain_page = dir_ / "plain.html", marked_page = dir_ / "marked.html";
  for (const auto& [result, page] : {std::pair{&plain, plain_page}, {&marked, marked_page}}) {
    const fs::path file = dir_ / (page.stem().string() + ".json");
    std::ofstream(file) << result->dump(1);
    ASSERT_EQ(run(quoted(ALLGRASP_BINARY) + " view " + quoted(file.string()) + " -o " +
                  quoted(page.string())),
              0);
  }
  const std::string text = dom(marked_page, "item=curve0&pos=0.5");
  EXPECT_NE(text.find("collision: colliding (closest: finger0_phi2 and finger1_phi3, -1.500 mm)"),
            std::string::npos)
      << text.substr(0, 2000);
  const Picture a = screenshot(plain_page, "item=curve0&pos=0.5", "plain");
  const Picture b = screenshot(marked_page, "item=curve0&pos=0.5", "marked");
  ASSERT_GT(a.width, 0) << "no screenshot";
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  long changed = 0, total = 0;
  for (int y = 10; y < a.height - 230; ++y)
    for (int x = 310; x < a.width - 10; ++x) {
      const unsigned char* p = a.at(x, y);
      const unsigned char* q = b.at(x, y);
      ++total;
      if (std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) > 30) ++changed;
    }
  EXPECT_GT(changed, total / 500) << changed << " of " << total << " pixels changed";
}

// The page's forward kinematics (JavaScript) against finger_frames(): the fingertip-contact
// gap it reports for a path point is the one the library computes.
TEST_F(ViewerBrowser, PageKinematicsAgreeWithTheLibrary) {
  ASSERT_TRUE(fs::exists(kChromium)) << "install the Debian package chromium";
  const json result = planted_curve_result();
  const fs::path file = dir_ / "curve.json", page = dir_ / "page.html";
  std::ofstream(file) << result.dump(1);
  ASSERT_EQ(run(quoted(ALLGRASP_BINARY) + " view " + quoted(file.string()) + " -o " +
                quoted(page.string())),
            0);
  const json& path = result["components"][0]["path"];
  const int index = 20;  // pos = 0.5 of 40 points: Math.round(19.5)
  const json& point = path[index];
  double expected = 0;
  for (const auto& f : result["hand"]["fingers"]) {
    auto vec = [](const json& a) { return Eigen::Vector3d(a[0], a[1], a[2]); };
    const json& p = f["paper"];
    allgrasp::PaperFinger m;
    m.base = vec(p["base"]);
    m.abduction_axis = vec(p["abduction_axis"]);
    m.zero_flexion_axis = vec(p["zero_flexion_axis"]);
    m.proximal = p["phalanges"][0];
    m.middle = p["phalanges"][1];
    m.tip = vec(p["tip"]);
    m.tip_normal = vec(p["tip_normal"]);
    std::vector<double> phi(4);
    const std::string name = f["name"];
    for (int q = 0; q < 4; ++q) phi[q] = point["joints"][name][q].get<double>() * M_PI / 180;
    const Eigen::Vector3d tip =
        allgrasp::finger_contact(allgrasp::paper_finger_model(name, m), phi).point;
    Eigen::Matrix4d T;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) T(r, c) = point["object_pose"][r][c];
    for (const auto& c : result["contacts"])
      if (c["finger"] == name) {
        const Eigen::Vector3d contact =
            T.topLeftCorner<3, 3>() * vec(c["point"]) + T.topRightCorner<3, 1>();
        expected = std::max(expected, (tip - contact).norm());
      }
  }
  const std::string text = dom(page, "item=curve0&pos=0.5");
  const std::string label = "largest fingertip-contact gap: ";
  const std::size_t at = text.find(label);
  ASSERT_NE(at, std::string::npos) << text.substr(0, 2000);
  const double shown = std::stod(text.substr(at + label.size()));
  EXPECT_NEAR(shown, expected, 1e-4 * expected) << "point " << index;
  EXPECT_GT(expected, 1.0);  // a gap that tells conventions apart
}

}  // namespace

// The planner's answers (grasp --best, --samples): the page lists "best (...)" and "samples
// (N)", steps through the samples (each with its component, residual and joint values) and
// shows the best configuration's objective, value, bound and certification.
TEST_F(ViewerBrowser, ShowsTheBestConfigurationAndTheSamples) {
  ASSERT_TRUE(fs::exists(kChromium)) << "install the Debian package chromium";
  json result = planted_curve_result();
  const json& path = result["components"][0]["path"];
  json samples = json::array();
  for (int p : {3, 17, 31})
    samples.push_back({{"joints", path[p]["joints"]},
                       {"object_pose", path[p]["object_pose"]},
                       {"residual", {{"equations", 1e-12 * (p + 1)}, {"distance", 1e-13}}},
                       {"component", p == 31 ? 1 : 0},
                       {"solution", p / 13}});
  result["samples"] = samples;
  result["best"] = {{"objective", "limits"},
                    {"sense", "maximise"},
                    {"unit", "fraction of the joint's range"},
                    {"tolerance", 0.001},
                    {"found", true},
                    {"complete", true},
                    {"certified", true},
                    {"bound", 0.25},
                    {"value", 0.2497},
                    {"gap", 0.0003},
                    {"residual", {{"equations", 2e-15}}},
                    {"joints", path[25]["joints"]},
                    {"object_pose", path[25]["object_pose"]}};
  const fs::path file = dir_ / "planner.json", page = dir_ / "page.html";
  std::ofstream(file) << result.dump(1);
  ASSERT_EQ(run(quoted(ALLGRASP_BINARY) + " view " + quoted(file.string()) + " -o " +
                quoted(page.string())),
            0);
  // The joint values as the page writes them (degrees, one decimal).
  auto joint_line = [](const json& configuration, const std::string& finger) {
    std::string line = finger + ": ";
    for (std::size_t q = 0; q < configuration["joints"][finger].size(); ++q) {
      char value[32];
      std::snprintf(value, sizeof value, "%s%.1f", q ? ", " : "",
                    configuration["joints"][finger][q].get<double>());
      line += value;
    }
    return line + " deg";
  };
  for (int k = 0; k < 3; ++k) {
    const std::string text = dom(page, "item=samples&index=" + std::to_string(k));
    EXPECT_NE(text.find("<option value=\"samples\">samples (3)</option>"), std::string::npos)
        << text.substr(0, 3000);
    EXPECT_NE(text.find("<option value=\"best\">best (limits, value 0.249700, bound 0.250000, "
                        "certified)</option>"),
              std::string::npos)
        << text.substr(0, 3000);
    EXPECT_NE(text.find("samples (3), sample " + std::to_string(k) + " of 3"), std::string::npos)
        << text.substr(0, 3000);
    char residual[64];
    std::snprintf(residual, sizeof residual, "component %d, residual %.5e", k == 2 ? 1 : 0,
                  samples[k]["residual"]["equations"].get<double>());
    EXPECT_NE(text.find(residual), std::string::npos) << residual << "\n" << text.substr(0, 3000);
    EXPECT_NE(text.find(joint_line(samples[k], "finger2")), std::string::npos)
        << joint_line(samples[k], "finger2") << "\n"
        << text.substr(0, 3000);
  }
  const std::string text = dom(page, "item=best");
  EXPECT_NE(text.find("objective limits (maximise, fraction of the joint's range)"),
            std::string::npos)
      << text.substr(0, 3000);
  EXPECT_NE(text.find("value 0.249700, bound 0.250000, gap 0.000300000 (tolerance 0.001)"),
            std::string::npos)
      << text.substr(0, 3000);
  EXPECT_NE(text.find("certified, complete"), std::string::npos) << text.substr(0, 3000);
  EXPECT_NE(text.find(joint_line(result["best"], "finger0")), std::string::npos)
      << text.substr(0, 3000);
}
