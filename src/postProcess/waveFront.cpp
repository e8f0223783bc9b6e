#include "postProcess/waveFront.h"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/errors.h"
#include "core/log.h"
#include "postProcess/damBreakSolutions.h"

extern char** environ;

namespace fs = std::filesystem;

namespace sph::postProcess {

namespace {

DamBreakReference readReference(const Dictionary& dict) {
  DamBreakReference r;
  if (!dict.found("reference")) return r;
  const Dictionary ref = dict.subDict("reference");
  ref.allowOnly({"type", "x0", "h0", "h1", "g", "releaseTime"});
  const std::string type = ref.word("type", {"stoker", "ritter", "none"});
  if (type == "none") return r;
  r.type = type == "stoker" ? DamBreakReference::Type::stoker : DamBreakReference::Type::ritter;
  r.x0 = ref.scalar("x0");
  r.h0 = ref.scalar("h0", Bounds::positive());
  if (r.type == DamBreakReference::Type::stoker) {
    r.h1 = ref.scalar("h1", Bounds::positive());
    if (r.h1 >= r.h0) ref.fail("h1", fmt::format("must be below h0 = {} m, got {}", r.h0, r.h1));
  }
  r.g = ref.scalar("g", 9.81, Bounds::positive());
  r.releaseTime = ref.scalar("releaseTime", 0.0, Bounds::any());
  return r;
}

}  // namespace

double DamBreakReference::position(double t, double origin, double sign) const {
  const double elapsed = std::max(0.0, t - releaseTime);
  const double speed = type == Type::stoker ? stoker(h0, h1, g).boreSpeed : ritterFrontSpeed(h0, g);
  return sign * (x0 - origin) + speed * elapsed;
}

std::string DamBreakReference::describe() const {
  if (type == Type::stoker) {
    const StokerState s = stoker(h0, h1, g);
    return fmt::format("Stoker bore, h0 = {} m, h1 = {} m: h2 = {:.4f} m, speed {:.4f} m/s", h0,
                       h1, s.h2, s.boreSpeed);
  }
  if (type == Type::ritter) {
    return fmt::format("Ritter front, h0 = {} m: speed {:.4f} m/s", h0, ritterFrontSpeed(h0, g));
  }
  return "";
}

WaveFrontSettings readWaveFrontSettings(const Dictionary& dict) {
  std::vector<std::string> keys = {"direction", "origin",  "minBodyFraction", "linkLength",
                                   "boreHeight", "gauges", "reference",       "plot",
                                   "plotCurves"};
  keys.insert(keys.end(), commonFunctionKeys.begin(), commonFunctionKeys.end());
  dict.allowOnly(keys);
  WaveFrontSettings s;
  s.where = dict.where();
  const std::string direction = dict.word("direction", "+x", {"+x", "-x", "+y", "-y"});
  s.front.axis = direction[1] == 'x' ? 0 : 1;
  s.front.sign = direction[0] == '+' ? 1.0 : -1.0;
  s.front.origin = dict.scalar("origin", 0.0, Bounds::any());
  s.front.minBodyFraction = dict.scalar("minBodyFraction", 0.01, Bounds::closed(0.0, 1.0));
  s.front.linkLength = dict.scalar("linkLength", 0.0, Bounds::nonNegative());
  s.bore = dict.found("boreHeight");
  if (s.bore) s.front.threshold = dict.scalar("boreHeight", Bounds::positive());
  // Stations [x, y] (or [x, y, z], z ignored) as for probes; y = 0 in 2D.
  if (dict.found("gauges")) {
    for (const auto& xy : dict.scalarLists("gauges", {2, 3})) {
      s.gauges.push_back({fmt::format("{}", s.gauges.size()), xy[0], xy[1]});
    }
  }
  s.reference = readReference(dict);
  s.plot = dict.boolean("plot", true);
  // On a wet bed the front is the far end of the still layer: draw the bore there by default.
  const std::vector<std::string> curves =
      dict.found("plotCurves") ? dict.wordList("plotCurves", {"front", "bore"})
                               : std::vector<std::string>{s.bore ? "bore" : "front"};
  s.plotFront = std::find(curves.begin(), curves.end(), "front") != curves.end();
  s.plotBore = std::find(curves.begin(), curves.end(), "bore") != curves.end();
  if (s.plotBore && !s.bore) dict.fail("plotCurves", "the bore is drawn only when boreHeight is given");
  return s;
}

WaveFront::WaveFront(WaveFrontSettings settings, SphInterpolation interpolation,
                     FunctionObjectContext context)
    : FunctionObject(std::move(context)),
      settings_(std::move(settings)),
      interpolation_(interpolation) {}

std::vector<double> WaveFront::measure(const io::ParticleFileData& particles) const {
  FrontSettings fs = settings_.front;
  fs.bedLevel = particles.bedLevel;
  const FrontResult r = trackFront(particles, fs);
  std::vector<double> row = {particles.time, r.front};
  if (settings_.bore) row.push_back(r.bore);
  std::vector<std::array<double, 2>> stations;
  for (const auto& g : settings_.gauges) stations.push_back({g.x, g.y});
  if (!stations.empty()) {
    for (const double level : waterLevels(particles, stations, interpolation_, particles.dx / 10)) {
      row.push_back(waterDepth(level, particles));
    }
  }
  row.push_back(static_cast<double>(r.mainBody));
  row.push_back(static_cast<double>(r.fluid));
  return row;
}

std::string WaveFront::header(const io::ParticleFileData& particles) const {
  const auto& f = settings_.front;
  const char axis = f.axis == 0 ? 'x' : 'y';
  std::string h = fmt::format(
      "# waveFront of case {}\n"
      "# front: leading edge of the water along {}{} from {} = {} m (the main body and detached "
      "bodies of at least {} of the fluid particles; links {} m)\n",
      fs::absolute(context().caseDir).lexically_normal().filename().string(), f.sign > 0 ? '+' : '-', axis, axis, f.origin, f.minBodyFraction,
      f.linkLength > 0 ? f.linkLength : 1.5 * particles.dx);
  if (settings_.bore) {
    h += fmt::format(
        "# bore: furthest column (width 2 dx) of the main body whose top stands more than {} m "
        "above the bed (z = {} m)\n",
        f.threshold, particles.bedLevel);
  }
  for (const auto& g : settings_.gauges) {
    h += fmt::format("# Gauge {} ({} {}): water height above the bed (m)\n", g.name, g.x, g.y);
  }
  if (settings_.reference.type != DamBreakReference::Type::none) {
    h += "# reference (reference.dat): " + settings_.reference.describe() + "\n";
  }
  h += "# Time front";
  if (settings_.bore) h += " bore";
  for (const auto& g : settings_.gauges) h += " h" + g.name;
  h += " mainBodyParticles fluidParticles\n";
  return h;
}

void WaveFront::check(const io::ParticleFileData& particles) const {
  if (particles.dimension == 2 && settings_.front.axis == 1) {
    throw InputError(fmt::format("{}: direction: a 2D case lives in the x-z plane; use +x or -x",
                                 settings_.where));
  }
  for (std::size_t i = 0; i < settings_.gauges.size(); ++i) {
    const auto& g = settings_.gauges[i];
    const bool inside = g.x >= particles.domainMin[0] && g.x <= particles.domainMax[0] &&
                        g.y >= particles.domainMin[1] && g.y <= particles.domainMax[1];
    if (!inside) {
      throw InputError(fmt::format("{}: gauges[{}]: station ({}, {}) is outside the domain of the case "
                                   "x [{}, {}], y [{}, {}]{}",
                                   settings_.where, i, g.x, g.y, particles.domainMin[0],
                                   particles.domainMax[0], particles.domainMin[1], particles.domainMax[1],
                                   particles.dimension == 2 && g.y != 0.0 ? " (2D: y = 0)" : ""));
    }
  }
}

void WaveFront::execute(const io::ParticleFileData& particles) {
  if (!data_.is_open()) {
    check(particles);
    directory_ = outputDirectory(particles.time);
    const fs::path file = directory_ / "waveFront.dat";
    data_.open(file, std::ios::trunc);
    if (!data_) throw InputError(fmt::format("{}: cannot write the file", file.string()));
    data_ << header(particles);
    firstTime_ = particles.time;
  }
  std::string line;
  for (const double v : measure(particles)) {
    if (!line.empty()) line += ' ';
    line += formatValue(v);
  }
  data_ << line << '\n';
  data_.flush();  // a run that stops keeps every row so far
  if (!data_) throw InputError(fmt::format("{}: write failed", (directory_ / "waveFront.dat").string()));
  lastTime_ = particles.time;
  ++rows_;
}

void WaveFront::writeReference(const fs::path& file) const {
  std::string text = "# " + settings_.reference.describe() + "\n# Time position\n";
  const int points = 200;
  for (int k = 0; k <= points; ++k) {
    const double t = firstTime_ + (lastTime_ - firstTime_) * k / points;
    text += fmt::format("{:.10g} {:.10g}\n", t,
                        settings_.reference.position(t, settings_.front.origin, settings_.front.sign));
  }
  std::ofstream out(file, std::ios::trunc);
  out << text;
  if (!out) throw InputError(fmt::format("{}: cannot write the file", file.string()));
}

void WaveFront::writePlotScript(const fs::path& file) const {
  const bool reference = settings_.reference.type != DamBreakReference::Type::none;
  std::vector<std::string> curves;
  if (settings_.plotFront) curves.push_back("'waveFront.dat' using 1:2 with lines lw 2 title 'front'");
  if (settings_.plotBore) curves.push_back("'waveFront.dat' using 1:3 with lines lw 2 title 'bore'");
  std::string plot = "plot ";
  for (std::size_t k = 0; k < curves.size(); ++k) plot += (k ? ", " : "") + curves[k];
  if (reference) {
    plot += fmt::format("{}'reference.dat' using 1:2 with lines dt 2 lw 2 lc rgb 'black' title '{}'",
                        curves.empty() ? "" : ", ",
                        settings_.reference.type == DamBreakReference::Type::stoker
                            ? "Stoker bore (instantaneous release)"
                            : "Ritter front (instantaneous release)");
  }
  const std::string text = fmt::format(
      "# gnuplot script written by waveFront: gnuplot waveFront.gp gives waveFront.png\n"
      "set terminal pngcairo size 900,600 font ',11'\n"
      "set output 'waveFront.png'\n"
      "set title 'Wave front: {}'\n"
      "set xlabel 'time (s)'\n"
      "set ylabel 'distance from {} = {} m (m)'\n"
      "set key left top\n"
      "set grid\n"
      "{}\n",
      context().caseDir.filename().string(), settings_.front.axis == 0 ? 'x' : 'y',
      settings_.front.origin, plot);
  std::ofstream out(file, std::ios::trunc);
  out << text;
  if (!out) throw InputError(fmt::format("{}: cannot write the file", file.string()));
}

void WaveFront::end() {
  if (!data_.is_open()) return;
  data_.close();
  if (settings_.reference.type != DamBreakReference::Type::none) {
    writeReference(directory_ / "reference.dat");
  }
  if (!settings_.plot || rows_ < 2) return;  // a curve needs two times
  writePlotScript(directory_ / "waveFront.gp");
  // gnuplot in the output folder, so the script names its files without paths.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, directory_.c_str());
  char program[] = "gnuplot", script[] = "waveFront.gp";
  char* argv[] = {program, script, nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, program, &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (spawned != 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    log::warning("no plot: gnuplot (Debian package gnuplot-nox) failed or is missing; the data and "
                 "{} are there to plot by hand",
                 (directory_ / "waveFront.gp").string());
    return;
  }
  log::info("waveFront: plot in {}", (directory_ / "waveFront.png").string());
}

std::unique_ptr<FunctionObject> makeWaveFront(const Dictionary& dict, const FunctionObjectContext& context) {
  return std::make_unique<WaveFront>(readWaveFrontSettings(dict), readInterpolation(context.caseDir),
                                     context);
}

}  // namespace sph::postProcess
