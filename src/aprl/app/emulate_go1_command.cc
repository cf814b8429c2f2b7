// `aprl emulate-go1`: a MuJoCo Go1 that speaks the real robot's low-level UDP protocol, with faults to
// inject.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "aprl/app/commands.h"
#include "aprl/app/config_options.h"
#include "aprl/app/stop_signal.h"
#include "aprl/robot/go1/go1_emulator.h"

namespace aprl {
namespace {

struct EmulateOptions {
  ConfigOptions config;  // the scene (--scenario) and sim keys
  EmulatorSettings emulator;
  bool short_state = false;
  double seconds = 0;
  double latency_ms = 0;
  double odometry_latency_ms = 0;
};

// One line of counters; `since` holds the previous line's time and distance (for the mean true velocity).
void PrintCounters(const Go1Emulator& emulator, double seconds, std::pair<double, double>& since) {
  const EmulatorCounters c = emulator.counters();
  const double dt = seconds - since.first;
  const double velocity = dt > 0 ? (c.forward_distance - since.second) / dt : 0;
  since = {seconds, c.forward_distance};
  std::printf(
      "%.1f s: %llu states sent, %llu lost, %llu corrupted; %llu commands (%llu refused); "
      "trunk %.3f m; %llu auto-resets; %llu late ticks%s; true forward velocity %.3f m/s (mean since the "
      "last line)\n",
      seconds, static_cast<unsigned long long>(c.states_sent), static_cast<unsigned long long>(c.states_lost),
      static_cast<unsigned long long>(c.states_corrupted),
      static_cast<unsigned long long>(c.commands.accepted),
      static_cast<unsigned long long>(c.commands.rejected()), emulator.TrunkHeight(),
      static_cast<unsigned long long>(c.auto_resets), static_cast<unsigned long long>(c.late_ticks),
      c.realtime ? " (SCHED_FIFO)" : "", velocity);
  if (c.odometry.sent + c.odometry.lost > 0) {
    std::printf("  odometry: %llu samples sent, %llu lost\n",
                static_cast<unsigned long long>(c.odometry.sent),
                static_cast<unsigned long long>(c.odometry.lost));
  }
  std::fflush(stdout);
}

}  // namespace

void AddEmulateGo1Command(CLI::App& app) {
  auto o = std::make_shared<EmulateOptions>();
  CLI::App* command =
      app.add_subcommand("emulate-go1", "A simulated Go1 speaking the robot's low-level UDP protocol");
  AddConfigOptions(command, &o->config);
  EmulatorFaults& f = o->emulator.faults;
  command->add_option("--port", o->emulator.port, "UDP port to listen on (default 8007; 0: any free one)");
  command->add_flag("--short-state", o->short_state, "send the 807-byte state instead of 820");
  command->add_option("--seconds", o->seconds, "stop after this long (default: at Ctrl-C)")
      ->check(NotNegative());
  command->add_option("--loss", f.packet_loss, "share of state packets lost, 0..1")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--latency-ms", o->latency_ms, "extra latency of every state packet, ms")
      ->check(CLI::Range(0.0, 1000.0));
  command->add_option("--latency-at", f.latency_from, "the extra latency from this many seconds after start")
      ->check(NotNegative());
  command->add_option("--corrupt", f.corrupt, "share of state packets with a bad CRC, 0..1")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--silent-at", f.silent_from, "go silent this many seconds after start");
  command->add_option("--silent-for", f.silent_seconds, "for this long, s (default 0)")->check(NotNegative());
  command->add_option("--hot-joint", f.hot_joint, "joint 0-11 that reports a high temperature")
      ->check(CLI::Range(0, 11));
  command->add_option("--hot-at", f.hot_from, "from this many seconds after start (default 0)")
      ->check(NotNegative());
  command->add_option("--hot-temperature", f.hot_temperature, "°C it reports (default 70)");
  command->add_flag("--auto-reset", o->emulator.auto_reset,
                    "stand the robot up (as an operator would) 1 s after it has fallen");
  OdometryStreamSettings& odometry = o->emulator.odometry;
  command->add_option("--odometry-port", odometry.port,
                      "publish the true trunk velocity and pose to this UDP port (real.odometry_port)");
  command->add_option("--odometry-host", odometry.host,
                      "IPv4 address the odometry goes to (default 127.0.0.1)");
  command->add_option("--odometry-hz", odometry.hz, "odometry samples per second (default 100)")
      ->check(CLI::Range(1.0, 1000.0));
  command->add_option("--odometry-noise", odometry.noise, "σ of the odometry velocity's noise, m/s")
      ->check(CLI::Range(0.0, 10.0));
  command->add_option("--odometry-latency-ms", o->odometry_latency_ms, "odometry samples leave this late, ms")
      ->check(CLI::Range(0.0, 1000.0));
  command->add_option("--odometry-loss", odometry.loss, "share of odometry samples lost, 0..1")
      ->check(CLI::Range(0.0, 1.0));
  command->callback([o] {
    const Config config = LoadConfig(o->config);
    EmulatorSettings settings = o->emulator;
    settings.sim = config.sim;
    settings.sim.scene = ResolveDataPath(config.sim.scene).string();
    settings.state_size = o->short_state ? go1::kStateSizeShort : go1::kStateSize;
    settings.faults.extra_latency = o->latency_ms / 1000;
    settings.odometry.latency = o->odometry_latency_ms / 1000;
    Go1Emulator emulator(settings);
    const std::atomic<bool>& stop = InstallStopSignals();
    emulator.Start();
    std::cout << "emulated Go1 on UDP port " << emulator.port() << " (" << settings.state_size
              << "-byte states at 1 kHz)";
    if (settings.odometry.port != 0) {
      std::cout << "; odometry to " << settings.odometry.host << ":" << settings.odometry.port << " at "
                << settings.odometry.hz << " Hz";
    }
    std::cout << "; Ctrl-C stops" << std::endl;
    const auto start = std::chrono::steady_clock::now();
    double elapsed = 0;
    std::pair<double, double> since{0, 0};
    for (int k = 1; !stop && (o->seconds <= 0 || elapsed < o->seconds); ++k) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (k % 50 == 0) PrintCounters(emulator, elapsed, since);
    }
    emulator.Stop();
    PrintCounters(emulator, elapsed, since);
  });
}

}  // namespace aprl
