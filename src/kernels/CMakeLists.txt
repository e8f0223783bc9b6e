add_library(sphKernels INTERFACE)
target_link_libraries(sphKernels INTERFACE sphCore)
