// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where a run's time goes, per phase, for `celfx -v` and bench/: reading
// files, converting colour, rendering (the plugins' render actions, less the
// host's copies of images in and out, which host::copy_nanoseconds() counts)
// and writing. Phases are summed over every thread.
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>

namespace celfx::runner {

enum class Phase { Read, Colour, Render, Write, Count };

inline std::atomic<int64_t>& phase_ns(Phase p) {
  static std::array<std::atomic<int64_t>, size_t(Phase::Count)> ns{};
  return ns[size_t(p)];
}

/// Adds the time from construction to destruction to a phase.
class PhaseTimer {
 public:
  explicit PhaseTimer(Phase p) : p_(p), t0_(std::chrono::steady_clock::now()) {}
  ~PhaseTimer() {
    phase_ns(p_).fetch_add(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0_).count());
  }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  Phase p_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace celfx::runner
