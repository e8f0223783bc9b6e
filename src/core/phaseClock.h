#pragma once
// Where a run's wall time goes, phase by phase (neighbour search, forces, update, checks,
// writes, function objects): the solver's Simulation and time loop keep the clock, sphFoam
// prints its table at the end of a run, and sphBench's end-to-end row reads it back from the
// log (doc/benchmark.md). Times are exclusive: a phase timed inside another (the neighbour
// search inside a step) is taken out of the outer one, so the phases and "other" add up to the
// wall time. Two clock reads per scope, a few scopes per step and none per particle: the clock
// costs nothing measurable against a step of milliseconds.
#include <array>
#include <chrono>
#include <cstddef>
#include <map>
#include <sstream>
#include <string>

#include <fmt/format.h>

namespace sph {

enum class Phase : std::size_t {
  neighbourSearch,  // the skin test, reordering memory by cell, building the lists
  forces,           // the pair state, the boundary model (mDBC), the interaction loop
  update,           // the stable step, the time scheme, the Shepard filter, outflow
  checks,           // the breakdown check and the energy bookkeeping after each step
  writes,           // the arrays of a written time, waiting for the write before it (the
                    // files are written in the background), the progress line
  functionObjects,  // controlDict's functions (probes, waveFront, ...)
  other,            // start-up, logging, the end of the run: whatever no scope names
  count
};

constexpr std::array<const char*, static_cast<std::size_t>(Phase::count)> phaseNames{
    "neighbour search", "forces", "update", "checks", "writes", "function objects", "other"};

class PhaseClock {
 public:
  using Clock = std::chrono::steady_clock;

  // Times the rest of its block as phase p (p's own time, without the scopes opened inside).
  class Scope {
   public:
    Scope(PhaseClock& clock, Phase p) : clock_(clock), outer_(clock.switchTo(p)) {}
    ~Scope() { clock_.switchTo(outer_); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    PhaseClock& clock_;
    Phase outer_;
  };

  Scope time(Phase p) { return Scope(*this, p); }

  // Seconds in phase p so far (the phase running now up to its last switch).
  double seconds(Phase p) const { return seconds_[static_cast<std::size_t>(p)]; }
  double total() const {
    double sum = 0.0;
    for (double s : seconds_) sum += s;
    return sum;
  }
  // Charges the time since the last switch to the running phase (before reading the times).
  void settle() { switchTo(current_); }

 private:
  // Charges the time since the last switch to the running phase, then runs p; returns the
  // phase that was running.
  Phase switchTo(Phase p) {
    const Clock::time_point now = Clock::now();
    seconds_[static_cast<std::size_t>(current_)] +=
        std::chrono::duration<double>(now - since_).count();
    since_ = now;
    const Phase was = current_;
    current_ = p;
    return was;
  }

  std::array<double, static_cast<std::size_t>(Phase::count)> seconds_{};
  Phase current_ = Phase::other;
  Clock::time_point since_ = Clock::now();
};

// The table sphFoam prints at the end of a run: each phase's seconds, its share of the wall
// time and its nanoseconds per particle-step (sphBench reads it back: phaseTable's rows).
inline std::string phaseTable(const PhaseClock& clock, double particleSteps) {
  const double wall = clock.total();
  std::string table = "Wall time per phase (s, share, ns per particle-step):";
  for (std::size_t k = 0; k < phaseNames.size(); ++k) {
    const double s = clock.seconds(static_cast<Phase>(k));
    table += fmt::format("\n  {:<17} {:>10.3f} {:>6.1f}% {:>9.1f}", phaseNames[k],
                         s, wall > 0 ? 100.0 * s / wall : 0.0,
                         particleSteps > 0 ? s / particleSteps * 1e9 : 0.0);
  }
  return table;
}

// The seconds of each phase in a log that holds phaseTable's rows (the last table if several);
// empty if it holds none.
inline std::map<std::string, double> readPhaseTable(const std::string& log) {
  std::map<std::string, double> seconds;
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    for (const char* name : phaseNames) {
      const std::string row = std::string("  ") + name + " ";
      if (line.rfind(row, 0) != 0) continue;
      std::istringstream value(line.substr(row.size()));
      if (double s = 0.0; value >> s) seconds[name] = s;
    }
  }
  return seconds;
}

}  // namespace sph
