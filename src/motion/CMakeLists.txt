# Prescribed motions of boundary bodies and their reading (constant/motionProperties).
add_library(sphMotion motionTableFile.cpp)
target_link_libraries(sphMotion PUBLIC sphParticles sphCore)
