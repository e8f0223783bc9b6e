add_executable(probes probes.cpp)
target_link_libraries(probes PRIVATE sphPostProcess)
