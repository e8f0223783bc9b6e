add_executable(sphBench sphBench.cpp)
target_link_libraries(sphBench PRIVATE sphSolver)
target_compile_definitions(sphBench PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPH_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
