add_library(sphGeometry preProcessDict.cpp particleGenerator.cpp initialParticles.cpp preProcessRun.cpp)
target_link_libraries(sphGeometry PUBLIC sphModels sphIo sphCore)
