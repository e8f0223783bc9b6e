add_library(sphModels fluidProperties.cpp modelSettings.cpp)
target_link_libraries(sphModels PUBLIC sphParticles sphKernels sphNeighbours sphCore OpenMP::OpenMP_CXX)
