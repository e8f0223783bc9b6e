#pragma once
// Error types that applications turn into one-line messages and exit codes (DESIGN.md section 6).
#include <stdexcept>
#include <string>

namespace sph {

// Bad input: a dictionary, a particle file, a command-line option. Exit code 1.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The solution broke down (density out of range, NaN, particle left the domain). Exit code 2.
struct BreakdownError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace exitCode {
inline constexpr int ok = 0;
inline constexpr int badInput = 1;
inline constexpr int breakdown = 2;
inline constexpr int interrupted = 130;  // SIGINT
inline constexpr int terminated = 143;   // SIGTERM
}  // namespace exitCode

}  // namespace sph
