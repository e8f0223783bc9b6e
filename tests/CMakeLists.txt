find_package(GTest REQUIRED)
include(GoogleTest)

# sph_unit_test(<name> <source> LIBS <libs...>): a GoogleTest executable registered with ctest.
function(sph_unit_test name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${source})
    return()
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SPH_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

sph_unit_test(dictionaryTest unit/dictionaryTest.cpp LIBS sphCore)
sph_unit_test(particleFileTest unit/particleFileTest.cpp LIBS sphIo)
