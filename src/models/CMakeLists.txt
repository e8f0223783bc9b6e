add_library(sphModels fluidProperties.cpp modelSettings.cpp
  interaction2DCubicSpline.cpp interaction2DWendlandC2.cpp interaction3DCubicSpline.cpp
  interaction3DWendlandC2.cpp)
target_link_libraries(sphModels PUBLIC sphParticles sphKernels sphNeighbours sphCore OpenMP::OpenMP_CXX)
