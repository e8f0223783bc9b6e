// libFuzzer target: the bytes as a dictionary, read by every dictionary reader of sphFoam and by
// each typed accessor on every key (doc/design.md section 8.2). An InputError with a one-line
// message naming the file is the answer to bad input; any other exception, a sanitizer report or
// a hang is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "core/dictionary.h"
#include "core/errors.h"
#include "geometry/preProcessDict.h"
#include "io/particleFile.h"
#include "models/fluidProperties.h"
#include "models/modelSettings.h"
#include "motion/readMotions.h"
#include "postProcess/functionObject.h"
#include "solver/functionObjectList.h"
#include "solver/runControl.h"

namespace {

using sph::Bounds;
using sph::Dictionary;

[[noreturn]] void bug(const std::string& what) {
  std::fprintf(stderr, "dictionaryFuzz: %s\n", what.c_str());
  std::abort();
}

// Runs f; an InputError must keep the promise of dictionary.h (one line, naming the file).
template <class F>
void expectInputError(const std::string& fileName, F&& f) {
  try {
    f();
  } catch (const sph::InputError& e) {
    const std::string message = e.what();
    if (message.find('\n') != std::string::npos) bug("message of more than one line: " + message);
    if (!message.starts_with(fileName + ":")) bug("message does not name the file: " + message);
  }
}

// A fresh parse for each reader: the settings log is per file, as in the applications.
template <class F>
void readAs(const std::string& text, const std::string& fileName, F&& reader) {
  expectInputError(fileName, [&] { reader(Dictionary::parse(text, fileName)); });
}

// A small 2D state for the function objects' checks against the case (domain, resolution).
sph::io::ParticleFileData smallCase() {
  sph::io::ParticleFileData p;
  p.dimension = 2;
  p.dx = 0.01;
  p.domainMin = {0.0, 0.0, 0.0};
  p.domainMax = {1.0, 0.0, 0.5};
  p.referenceDepth = 0.1;
  p.bodyNames = {"fluid", "walls"};
  for (int i = 0; i < 4; ++i) {
    p.position.push_back({0.1 + 0.01 * i, 0.0, 0.05});
    p.velocity.push_back({0.0, 0.0, 0.0});
    p.density.push_back(1000.0);
    p.pressure.push_back(0.0);
    p.mass.push_back(0.1);
    p.kind.push_back(0);
    p.body.push_back(0);
    p.id.push_back(i);
  }
  return p;
}

// Every accessor on every key, down the sub-dictionaries, so that the validation of each is
// reached whatever the keys are called. The budget bounds the walk: aliases can make a small
// file a tree with very many paths.
void walk(const Dictionary& dict, int depth, int& budget) {
  const std::string& file = dict.fileName();
  const std::vector<std::string> words = {"true", "startTime", "a"};
  for (const std::string& key : dict.keys()) {
    if (--budget < 0) return;
    expectInputError(file, [&] { dict.scalar(key, Bounds::positive()); });
    expectInputError(file, [&] { dict.scalar(key, 1.0, Bounds::closed(0.0, 1.0)); });
    expectInputError(file, [&] { dict.integer(key, 0, 100); });
    expectInputError(file, [&] { dict.boolean(key); });
    expectInputError(file, [&] { dict.word(key, words); });
    expectInputError(file, [&] { dict.wordList(key, words); });
    expectInputError(file, [&] { dict.scalarList(key, {}); });
    expectInputError(file, [&] { dict.scalarList(key, {2, 3}, Bounds::nonNegative()); });
    expectInputError(file, [&] { dict.scalarLists(key, {3}); });
    expectInputError(file, [&] { dict.scalarLists(key, {}); });
    dict.whereElement(key, 0);
    dict.whereElement(key, 7);
    dict.where(key);
    if (depth < 8) expectInputError(file, [&] { walk(dict.subDict(key), depth + 1, budget); });
  }
  expectInputError(file, [&] { dict.allowOnly({"endTime", "deltaT"}); });
  expectInputError(file, [&] { dict.allowOnly({}); });
  expectInputError(file, [&] { dict.fail("", "a message\nof two lines"); });
  dict.settings();
}

// The case the function objects are made for: what they read besides their own dictionary
// (constant/fluidProperties) is there and sound, so that every error is the fuzzed file's.
const std::string& fuzzCase() {
  static const std::string dir = [] {
    const std::filesystem::path d = std::filesystem::temp_directory_path() / "sphFoamFuzzCase";
    std::filesystem::create_directories(d / "constant");
    std::ofstream(d / "constant" / "fluidProperties")
        << "rho0: 1000\ngamma: 7\nc0Coefficient: 10\ng: [0, 0, -9.81]\n";
    return d.string();
  }();
  return dir;
}

void readEverything(const std::string& text) {
  readAs(text, "system/controlDict", [](const Dictionary& d) {
    const sph::RunControl control = sph::readRunControl(d);
    sph::FunctionObjectList functions(d, fuzzCase(), control.timePrecision);
  });
  readAs(text, "constant/fluidProperties",
         [](const Dictionary& d) { sph::readFluidProperties(d, 0.15, 2); });
  readAs(text, "constant/fluidProperties",
         [](const Dictionary& d) { sph::readFluidProperties(d, 0.0, 3); });
  readAs(text, "system/sphSchemes", [](const Dictionary& d) { sph::readModelSettings(d); });
  readAs(text, "system/preProcessDict",
         [](const Dictionary& d) { sph::geometry::readPreProcessDict(d); });
  const std::vector<std::string> bodies = {"fluid", "gate", "piston"};
  const std::vector<bool> moves = {false, true, true};
  readAs(text, "constant/motionProperties",
         [&](const Dictionary& d) { sph::readMotions<2>(d, bodies, moves); });
  readAs(text, "constant/motionProperties",
         [&](const Dictionary& d) { sph::readMotions<3>(d, bodies, moves); });
  static const sph::io::ParticleFileData particles = smallCase();
  for (const std::string& type : sph::postProcess::functionObjectTypes()) {
    readAs(text, "system/" + type + "Dict", [&](const Dictionary& d) {
      sph::postProcess::makeFunctionObject(type, d, {fuzzCase(), type, 6})
          ->check(particles);
    });
  }
  readAs(text, "system/anyDict", [](const Dictionary& d) {
    int budget = 2000;
    walk(d, 0, budget);
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    readEverything(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const std::exception& e) {
    bug(std::string("escaped exception ") + typeid(e).name() + ": " + e.what());
  } catch (...) {
    bug("escaped exception of a type not derived from std::exception");
  }
  return 0;
}
