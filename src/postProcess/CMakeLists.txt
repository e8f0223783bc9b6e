add_library(sphPostProcess frontTracking.cpp)
target_link_libraries(sphPostProcess PUBLIC sphIo sphCore)
