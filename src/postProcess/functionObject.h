#pragma once
// A post-processing computation on the particles of one time. The same object runs in a
// post-processing application over the time directories of a case and inside sphFoam while it
// solves (the functions of system/controlDict). Both hand it the same ParticleFileData (the
// solver's state exactly as it is written to particles.vtp), so both write the same numbers.
//
// Output goes to postProcessing/<name>/<first time executed>/ (doc/design.md section 9.1); a
// function object creates that folder when it first executes. Surfaces are the exception, as
// in OpenFOAM: one folder per time, postProcessing/<name>/<time>/.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/dictionary.h"
#include "io/particleFile.h"

namespace sph::postProcess {

struct FunctionObjectContext {
  std::filesystem::path caseDir;
  std::string name;       // the entry's name (the type, for an application)
  int timePrecision = 6;  // for time names (controlDict timePrecision)
};

class FunctionObject {
 public:
  explicit FunctionObject(FunctionObjectContext context) : context_(std::move(context)) {}
  virtual ~FunctionObject() = default;
  FunctionObject(const FunctionObject&) = delete;
  FunctionObject& operator=(const FunctionObject&) = delete;

  // Checks the settings against the case (e.g. points inside the domain) before anything is
  // written; called with the first state, for every function object before any executes.
  virtual void check(const io::ParticleFileData& /*particles*/) const {}
  // Processes the particles of one time (particles.time); called in increasing time order.
  virtual void execute(const io::ParticleFileData& particles) = 0;
  // After the last time: summaries such as plots. Default: nothing.
  virtual void end() {}

  const std::string& name() const { return context_.name; }

 protected:
  // postProcessing/<name>/<time name of startTime>, created if missing.
  std::filesystem::path outputDirectory(double startTime) const;
  const FunctionObjectContext& context() const { return context_; }

 private:
  FunctionObjectContext context_;
};

// How every postProcessing data file writes a number: 10 significant digits, "nan" for nothing
// to measure, and -0 as 0 (the ascii particle format reads -0 back as 0), so that the solver's
// function objects and the applications write the same bytes.
std::string formatValue(double v);

// Runs gnuplot on script (a file in directory), with directory as the working directory so that
// the script names its files without paths. Where gnuplot is missing or fails: a warning (the
// data and the script stay there to plot by hand) and false; a plot is never an error.
bool runGnuplot(const std::filesystem::path& directory, const std::string& script);

// The types known (the names of the selection table in functionObject.cpp, in its order), for
// errors and -help.
const std::vector<std::string>& functionObjectTypes();

// Makes the function object of a type from its dictionary (an entry of controlDict's functions,
// or system/<type>Dict for an application). The dictionary's keys are checked by the type; an
// unknown type is the one-line InputError at the dictionary's type key listing the known ones
// (core/selectionTable.h).
std::unique_ptr<FunctionObject> makeFunctionObject(const std::string& type, const Dictionary& dict,
                                                   const FunctionObjectContext& context);

// Each type's own maker (in its own file), registered in the table in functionObject.cpp.
std::unique_ptr<FunctionObject> makeWaveFront(const Dictionary& dict, const FunctionObjectContext& context);
std::unique_ptr<FunctionObject> makeSurfaceExtract(const Dictionary& dict,
                                                   const FunctionObjectContext& context);
std::unique_ptr<FunctionObject> makeProbes(const Dictionary& dict, const FunctionObjectContext& context);
std::unique_ptr<FunctionObject> makeHydrostaticError(const Dictionary& dict,
                                                     const FunctionObjectContext& context);
std::unique_ptr<FunctionObject> makeVelocityProfile(const Dictionary& dict,
                                                    const FunctionObjectContext& context);
std::unique_ptr<FunctionObject> makeProbeComparison(const Dictionary& dict,
                                                    const FunctionObjectContext& context);

// The keys every function object entry of controlDict may carry besides its own.
inline const std::vector<std::string> commonFunctionKeys = {"type", "executeControl",
                                                            "executeInterval"};

}  // namespace sph::postProcess
