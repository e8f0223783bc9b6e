add_library(sphNeighbours INTERFACE)
target_link_libraries(sphNeighbours INTERFACE sphParticles sphCore OpenMP::OpenMP_CXX)
