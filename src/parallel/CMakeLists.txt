# Decomposed cases: the subdomains' boxes, decomposePar, reconstructPar; with MPI the ranks'
# communicator and Zoltan's RCB (doc/parallel.md).
add_library(sphParallel decomposeParDict.cpp subdomainBoxes.cpp processorDirectories.cpp
  decomposePar.cpp reconstructPar.cpp)
target_link_libraries(sphParallel PUBLIC sphIo sphCore PRIVATE sphPostProcess)
if(SPHFOAM_MPI)
  target_sources(sphParallel PRIVATE communicator.cpp rcbBoxes.cpp)
  target_include_directories(sphParallel PRIVATE ${ZOLTAN_INCLUDE_DIR})
  target_link_libraries(sphParallel PUBLIC MPI::MPI_CXX PRIVATE ${ZOLTAN_LIBRARY})
  target_compile_definitions(sphParallel PUBLIC SPHFOAM_MPI=1)
endif()
