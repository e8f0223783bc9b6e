add_library(sphSolver runControl.cpp caseState.cpp sphFoamRun.cpp)
target_link_libraries(sphSolver PUBLIC sphIntegrators sphModels sphIo sphCore OpenMP::OpenMP_CXX)
