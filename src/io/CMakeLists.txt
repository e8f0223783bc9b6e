add_library(sphIo particleFile.cpp timeDirectories.cpp)
target_link_libraries(sphIo PUBLIC sphCore PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS sphIo MODULES ${VTK_LIBRARIES})
