# One library per concern; dependencies point one way (doc/design.md section 2.2):
# solver -> (integrators, models, motion, io, postProcess, geometry); integrators -> (models,
# motion); models -> kernels, neighbours, particles -> core; motion -> particles;
# study (runs the applications of a case in copies of it) -> (postProcess, io) -> core;
# parallel (decomposed cases) -> (postProcess, io) -> core.
foreach(concern core particles kernels neighbours models motion integrators io geometry postProcess parallel solver study)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${concern}/CMakeLists.txt)
    message(FATAL_ERROR "src/${concern}/CMakeLists.txt is missing")
  endif()
  add_subdirectory(${concern})
endforeach()
