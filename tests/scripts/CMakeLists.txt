# Tests of the user-facing shell scripts (label "scripts"): scripts.<script> runs
# tests/scripts/<script>Test.sh SOURCE_DIR BINARY_DIR under /bin/sh (dash on Debian), working in
# BINARY_DIR/testRuns/scripts/<script>/. Seconds each; scripts.sphFoamTutorial runs the
# stillWater tutorial to 0.05 s with the applications of BINARY_DIR/bin.
#   ctest -L scripts        or directly: sh tests/scripts/sphListTimesTest.sh . build
set(sph_scripts sphListTimes sphCleanCase sphCloneCase RunFunctions bashrc sphRender sphFoamTutorial
  sphFoamInstall sphFoamValidate)
foreach(script IN LISTS sph_scripts)
  add_test(NAME scripts.${script}
    COMMAND /bin/sh ${CMAKE_CURRENT_SOURCE_DIR}/${script}Test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(scripts.${script} PROPERTIES LABELS scripts TIMEOUT 300)
endforeach()
# etc/paraview/sphFoamView.py where pvpython is installed; skipped with a message (exit 77)
# where it is not, as on Debian 12 beside python3-vtk9.
add_test(NAME scripts.sphFoamView
  COMMAND /bin/sh ${CMAKE_CURRENT_SOURCE_DIR}/sphFoamViewTest.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(scripts.sphFoamView PROPERTIES LABELS scripts TIMEOUT 300 SKIP_RETURN_CODE 77)
