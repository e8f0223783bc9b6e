#pragma once
// The preProcess application: system/preProcessDict -> 0/particles.vtp and particles.pvd.
// Returns the process exit code.
namespace sph {

int preProcessMain(int argc, char** argv);

}  // namespace sph
