add_library(sphSolver runControl.cpp runTime.cpp timeWriter.cpp caseState.cpp energyFile.cpp
  functionObjectList.cpp caseInput.cpp sphFoamRun.cpp threadGovernor.cpp
  benchmark.cpp)
target_link_libraries(sphSolver PUBLIC sphIntegrators sphModels sphGeometry sphPostProcess sphIo sphCore
  OpenMP::OpenMP_CXX)
# sphFoam -parallel (doc/parallel.md): with MPI only.
if(SPHFOAM_MPI)
  target_sources(sphSolver PRIVATE parallelRun.cpp balanceFile.cpp)
  target_link_libraries(sphSolver PUBLIC sphParallel)
endif()
