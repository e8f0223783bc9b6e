add_library(sphModels fluidProperties.cpp modelSettings.cpp
  interaction2DCubicSpline.cpp interaction2DWendlandC2.cpp interaction3DCubicSpline.cpp
  interaction3DWendlandC2.cpp)
target_link_libraries(sphModels PUBLIC sphParticles sphKernels sphNeighbours sphCore OpenMP::OpenMP_CXX)
# The pair terms' loop of computeRates (interaction.h) is vectorised by the compiler only if sqrt
# need not set errno and floating-point operations may be evaluated where their lanes are then
# discarded; neither option changes a value (IEEE arithmetic, no reassociation, no contraction).
set_source_files_properties(interaction2DCubicSpline.cpp interaction2DWendlandC2.cpp
  interaction3DCubicSpline.cpp interaction3DWendlandC2.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
