# Decomposed cases: the subdomains' boxes, decomposePar, reconstructPar (doc/parallel.md).
add_library(sphParallel decomposeParDict.cpp subdomainBoxes.cpp processorDirectories.cpp
  decomposePar.cpp reconstructPar.cpp)
target_link_libraries(sphParallel PUBLIC sphIo sphCore PRIVATE sphPostProcess)
