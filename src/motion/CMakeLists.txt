# Prescribed motions of boundary bodies and their reading (constant/motionProperties).
add_library(sphMotion readMotions.cpp motionTableFile.cpp)
target_link_libraries(sphMotion PUBLIC sphParticles sphCore)
