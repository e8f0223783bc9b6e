# expat reads the XML header of a particles.vtp before VTK does (particleFileXml.cpp).
find_package(EXPAT REQUIRED)
add_library(sphIo particleFileCheck.cpp particleFileRead.cpp particleFileWrite.cpp
  particleFileXml.cpp particleSummary.cpp polyDataWriter.cpp timeDirectories.cpp vtkMessages.cpp)
target_link_libraries(sphIo PUBLIC sphCore PRIVATE ${VTK_LIBRARIES} EXPAT::EXPAT)
vtk_module_autoinit(TARGETS sphIo MODULES ${VTK_LIBRARIES})
