cmake_minimum_required(VERSION 3.20)
project(sphFoam VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Bitwise-reproducible arithmetic: no fused multiply-add contraction (doc/design.md section 7.2).
add_compile_options(-Wall -Wextra -ffp-contract=off)

# libFuzzer targets (tests/fuzz, built by bin/sphFoamFuzz): all our code gets the coverage
# instrumentation that guides the fuzzer; only the targets link libFuzzer itself.
option(SPHFOAM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(SPHFOAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPHFOAM_FUZZ needs clang for libFuzzer (bin/sphFoamFuzz sets it up)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(yaml-cpp REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(OpenMP REQUIRED)
# MPI (OpenMPI) for runs over several processes (doc/parallel.md); without it (-DSPHFOAM_MPI=OFF,
# or none found) the build is the serial one and passes every other test.
option(SPHFOAM_MPI "Build the MPI parts (doc/parallel.md)" ON)
if(SPHFOAM_MPI)
  find_package(MPI COMPONENTS CXX)
  # Zoltan (libtrilinos-zoltan-dev) partitions and rebalances the subdomains. Found by hand:
  # Debian 12's ZoltanConfig.cmake links libscotch.so and libptscotch.so, which only the
  # (unneeded) Scotch -dev packages provide; the shared library resolves them itself.
  find_path(ZOLTAN_INCLUDE_DIR zoltan.h PATH_SUFFIXES trilinos)
  find_library(ZOLTAN_LIBRARY trilinos_zoltan)
  if(NOT MPI_CXX_FOUND OR NOT ZOLTAN_INCLUDE_DIR OR NOT ZOLTAN_LIBRARY)
    message(STATUS "MPI or Zoltan not found: building without them (serial only)")
    set(SPHFOAM_MPI OFF)
  endif()
endif()
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonTransforms IOCore IOXML
  IOParallelXML
  IOGeometry IOImage ImagingCore FiltersCore FiltersGeneral FiltersModeling FiltersSources)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_subdirectory(src)
add_subdirectory(applications)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(SPHFOAM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
