// The live duloc-agent: options to AgentConfig, signals to Agent::stop() (see live_agent.hpp).
#include "live_agent.hpp"

#include <pthread.h>
#include <signal.h>

#include <iostream>
#include <stdexcept>
#include <thread>

#include "agent_files.hpp"
#include "duloc/agent/agent.hpp"
#include "duloc/config/estimator_config.hpp"

namespace duloc::agent_app {

namespace {

double faultValue(const std::string& fault, const std::string& name) {
  const std::string value = fault.substr(name.size() + 1);
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size()) {
    throw std::invalid_argument("--fault " + fault + ": " + name + " needs a number");
  }
  return v;
}

void applyFault(const std::string& fault, agent::AgentConfig& config) {
  if (fault.rfind("extrinsic-yaw:", 0) == 0) {
    config.extrinsic_yaw_fault_deg = faultValue(fault, "extrinsic-yaw");
  } else if (fault.rfind("silent-after:", 0) == 0) {
    config.silent_after_s = faultValue(fault, "silent-after");
    if (config.silent_after_s < 0.0) throw std::invalid_argument("--fault silent-after: S >= 0");
  } else {
    throw std::invalid_argument("--fault '" + fault +
                                "': expected extrinsic-yaw:DEG or silent-after:S");
  }
}

agent::AgentConfig toConfig(const LiveOptions& options, const Logger& logger) {
  agent::AgentConfig config;
  config.vehicle_id = options.vehicle;
  config.source = agent::parseSourceSpec(options.source);
  if (config.source.kind == agent::SourceSpec::Kind::kBag || !options.config.empty()) {
    config.calibration = readCalibrationFile(options.config, config.source.bag_dir, logger);
  }
  config.estimator = readEstimatorFile(options.estimator_config, logger);
  config.map_server = agent::parseMapServerSpec(options.map_server);
  config.domain_id = options.domain;
  config.rate = options.rate;
  config.mode = options.mode.empty() ? config.estimator.mode : duloc::config::parseMatchMode(options.mode);
  config.out = options.out;
  config.stats = options.stats;
  config.profiles_file = options.profiles;
  config.start_timeout_s = options.start_timeout_s;
  for (const std::string& fault : options.faults) applyFault(fault, config);
  return config;
}

}  // namespace

int runLive(const LiveOptions& options) {
  // Block the stop signals in every thread (DDS threads inherit the mask); one thread waits
  // for them and stops the agent, so nothing runs inside an asynchronous signal handler.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGUSR1);  // our own "run ended" wake-up of the waiting thread
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  const Logger logger(makeStderrSink(), "duloc-agent " + options.vehicle,
                      parseLogLevel(options.log_level));
  int code = 0;
  try {
    agent::Agent agent(toConfig(options, logger), logger);
    std::thread waiter([&] {
      int signal = 0;
      sigwait(&signals, &signal);
      if (signal != SIGUSR1) {
        logger.info("signal {}: stopping", signal == SIGINT ? "SIGINT" : "SIGTERM");
        agent.stop();
      }
    });
    try {
      agent.run();
    } catch (const std::exception& error) {
      std::cerr << "duloc-agent: " << error.what() << '\n';
      code = 1;
    }
    pthread_kill(waiter.native_handle(), SIGUSR1);
    waiter.join();
  } catch (const std::exception& error) {
    std::cerr << "duloc-agent: " << error.what() << '\n';
    code = 1;
  }
  return code;
}

}  // namespace duloc::agent_app
