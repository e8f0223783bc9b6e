add_executable(waveFront waveFront.cpp)
target_link_libraries(waveFront PRIVATE sphPostProcess)
