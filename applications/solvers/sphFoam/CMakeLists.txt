add_executable(sphFoam sphFoam.cpp)
target_link_libraries(sphFoam PRIVATE sphSolver)
