add_executable(sphBench sphBench.cpp)
target_link_libraries(sphBench PRIVATE sphSolver sphStudies)
target_compile_definitions(sphBench PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
if(SPHFOAM_MPI)  # the strong-scaling rows run sphFoam -parallel under mpirun
  target_compile_definitions(sphBench PRIVATE SPH_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()

# sphBench once more for each optional model, compiled without it: the proof that a model
# switched off costs nothing (bin/sphBenchModelsRemoved, doc/benchmark.md). Off by default: three
# more builds of the solver templates.
option(SPHFOAM_BENCH_MODELS_REMOVED "Also build sphBench without each optional model" OFF)
if(SPHFOAM_BENCH_MODELS_REMOVED)
  foreach(model ARTIFICIAL_VISCOSITY XSPH SHEPARD)
    string(TOLOWER ${model} suffix)
    set(target sphBench_without_${suffix})
    add_executable(${target} sphBench.cpp ${PROJECT_SOURCE_DIR}/src/solver/benchmark.cpp
      ${PROJECT_SOURCE_DIR}/src/solver/runControl.cpp ${PROJECT_SOURCE_DIR}/src/solver/runTime.cpp)
    target_link_libraries(${target} PRIVATE sphIntegrators sphModels sphGeometry sphPostProcess
      sphIo sphCore OpenMP::OpenMP_CXX)
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_compile_definitions(${target} PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      SPH_BUILD_TYPE="${CMAKE_BUILD_TYPE}" SPHFOAM_REMOVE_${model})
  endforeach()
endif()
