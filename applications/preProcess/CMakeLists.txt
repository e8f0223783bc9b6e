add_executable(preProcess preProcess.cpp)
target_link_libraries(preProcess PRIVATE sphGeometry)
