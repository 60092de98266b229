// duloc-bag: inspects rosbag2 sqlite3 bags. `duloc-bag info DIR` prints what `ros2 bag info`
// prints, for any such bag (ours or recorded by ROS 2), without a ROS installation.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "duloc/bag/bag_error.hpp"
#include "duloc/bag/bag_info_format.hpp"
#include "duloc/bag/bag_reader.hpp"
#include "duloc/common/logger.hpp"

namespace {

int runInfo(const std::string& bag, const duloc::Logger& logger) {
  const duloc::bag::BagReader reader(bag, logger);
  std::fputs(duloc::bag::formatBagInfo(reader.info()).c_str(), stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"duloc-bag: inspect rosbag2 sqlite3 bags"};
  app.require_subcommand(1);
  std::string log_level = "warn";
  app.add_option("--log-level", log_level, "debug, info, warn or error")->capture_default_str();
  std::string bag;
  CLI::App* info = app.add_subcommand("info", "print the summary `ros2 bag info` prints");
  info->add_option("bag", bag, "bag directory, its metadata.yaml or a .db3 file")->required();
  CLI11_PARSE(app, argc, argv);

  try {
    const duloc::Logger logger(duloc::makeStderrSink(), "duloc-bag",
                               duloc::parseLogLevel(log_level));
    if (info->parsed()) return runInfo(bag, logger);
  } catch (const duloc::bag::BagError& e) {
    std::fprintf(stderr, "duloc-bag: bad bag: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "duloc-bag: %s\n", e.what());
    return 1;
  }
  return 1;
}
