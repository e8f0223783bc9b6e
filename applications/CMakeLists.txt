# The applications a user runs; target "applications" builds them and nothing else (the first
# command of README.md, bin/sphFoamInstall, builds only these: no tests, no fuzzing targets).
set(SPHFOAM_APPLICATIONS preProcess solvers/sphFoam utilities/sphBench utilities/waveFront
  utilities/surfaceExtract utilities/probes utilities/hydrostaticError utilities/sphStudy
  utilities/velocityProfile utilities/probeComparison utilities/decomposePar
  utilities/reconstructPar)
add_custom_target(applications)
foreach(app ${SPHFOAM_APPLICATIONS})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${app}/CMakeLists.txt)
    message(FATAL_ERROR "applications/${app}/CMakeLists.txt is missing")
  endif()
  add_subdirectory(${app})
  get_filename_component(target ${app} NAME)
  add_dependencies(applications ${target})
endforeach()
