// The dashboard in a real browser: a map server, duloc-monitor and the scripted fleet (one vehicle
// stops, one drifts) as in tests/monitor, and dashboard_check.mjs driving headless Chromium
// against the monitor's page: the vehicles with their states, the OFFLINE and DRIFT alerts, a
// drawn canvas. The screenshot stays in the build directory (dashboard.png). Skipped only when
// Chromium is not installed.
#include <gtest/gtest.h>

#include <filesystem>

#include "monitor_processes.hpp"

namespace duloc::monitor {
namespace {

using std::chrono::milliseconds;

class DashboardBrowser : public testing::MonitorProcessFixture {};

TEST_F(DashboardBrowser, ShowsTheFleetItsStatesAndItsAlertsLive) {
  const char* chromium = std::getenv("DULOC_CHROMIUM");
  const std::filesystem::path browser = chromium ? chromium : "/usr/bin/chromium";
  if (!std::filesystem::exists(browser)) {
    GTEST_SKIP() << browser << " is not installed (Debian package chromium): browser test skipped";
  }
  const std::filesystem::path here = DULOC_DASHBOARD_TEST_DIR;
  ASSERT_TRUE(std::filesystem::exists(here / "node_modules/playwright-core"))
      << "playwright-core missing in " << here << ": the dashboard_npm_ci test installs it";

  const int port = startMapAndMonitor({});
  auto& monitor = *this->monitor();
  ASSERT_GT(port, 0) << monitor.errors();
  auto& script = startScript(6, 40.0, {"stop:IGV02@3", "step:IGV03:0.9@3"});
  const std::string screenshot = (here / "dashboard.png").string();
  std::filesystem::remove(screenshot);
  auto& page = spawn("browser",
                     {DULOC_NODE_BIN, (here / "dashboard_check.mjs").string(), "--url",
                      "http://127.0.0.1:" + std::to_string(port) + "/", "--screenshot", screenshot,
                      "--vehicles", "6", "--state", "IGV01=TRACKING", "--state", "IGV02=OFFLINE",
                      "--alert", "OFFLINE/IGV02", "--alert", "DRIFT/IGV03", "--timeout", "40"});
  EXPECT_EQ(page.waitForExit(90.0), 0) << page.output() << page.errors() << "\nmonitor:\n"
                                       << monitor.errors() << "\nscript:\n"
                                       << script.errors();
  EXPECT_NE(page.output().find("\"ok\":true"), std::string::npos) << page.output();
  ASSERT_TRUE(std::filesystem::exists(screenshot));
  EXPECT_GT(std::filesystem::file_size(screenshot), 10000u);
}

}  // namespace
}  // namespace duloc::monitor
