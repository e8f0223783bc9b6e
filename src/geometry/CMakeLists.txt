add_library(sphGeometry preProcessDict.cpp particleGenerator.cpp preProcessRun.cpp)
target_link_libraries(sphGeometry PUBLIC sphModels sphIo sphCore)
