# libFuzzer targets (doc/design.md section 10.3), configured by SPHFOAM_FUZZ; bin/sphFoamFuzz builds
# them with AddressSanitizer and UndefinedBehaviorSanitizer and runs them on corpus/<target>.

# sph_fuzzer(<name> LIBS <libs...> [SOURCES <extra sources...>]): <name>.cpp with libFuzzer's main.
function(sph_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS;SOURCES" ${ARGN})
  add_executable(${name} ${name}.cpp ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

# The controlDict readers are taken from sphSolver by source: linking the library would build
# its time loop, the slowest part of a clean build, which no dictionary reaches.
sph_fuzzer(dictionaryFuzz LIBS sphGeometry sphPostProcess sphModels sphMotion sphCore
  SOURCES ${PROJECT_SOURCE_DIR}/src/solver/runControl.cpp
          ${PROJECT_SOURCE_DIR}/src/solver/functionObjectList.cpp)
sph_fuzzer(particleFileFuzz LIBS sphIo)
