# Tests of the output library (riser_output): one GoogleTest program per source file, and the
# files of a sample run checked by independent readers, h5py and ParaView.
function(riser_output_test name)
  riser_gtest(${name} unit ${ARGN})
  target_link_libraries(${name} PRIVATE riser_output_internals GTest::gmock)
endfunction()

riser_output_test(atomic_file_test atomic_file_test.cpp)
riser_output_test(hdf5_file_test hdf5_file_test.cpp)
riser_output_test(results_test results_test.cpp)
riser_output_test(snapshot_test snapshot_test.cpp)
riser_output_test(study_results_test study_results_test.cpp)
riser_output_test(value_checks_test value_checks_test.cpp)
riser_output_test(xdmf_index_test xdmf_index_test.cpp)

# Writes a small run directory (snapshots, XDMF indexes, results.h5) for the checks below.
add_executable(riser_output_sample make_sample_output.cpp)
target_link_libraries(riser_output_sample PRIVATE riser_output)

set(output_checks ${PROJECT_SOURCE_DIR}/tests/output)
add_test(NAME output.h5py
         COMMAND /usr/bin/python3 ${output_checks}/check_output.py $<TARGET_FILE:riser_output_sample>)
set_tests_properties(output.h5py PROPERTIES LABELS unit)

# ParaView (python3-paraview, about 1 GB installed) comes with `scripts/deps --paraview`, which
# `scripts/test --label paraview` (and --long) calls; Debian's build renders through X only,
# hence xvfb-run. Without them the test fails saying what to install.
find_program(RISER_PVBATCH pvbatch)
find_program(RISER_XVFB_RUN xvfb-run)
set(paraview_dir ${CMAKE_CURRENT_BINARY_DIR}/paraview)
file(MAKE_DIRECTORY ${paraview_dir})
if(RISER_PVBATCH AND RISER_XVFB_RUN)
  add_test(NAME output.paraview
           COMMAND ${RISER_XVFB_RUN} -a ${RISER_PVBATCH} ${output_checks}/check_paraview.py
                   $<TARGET_FILE:riser_output_sample>
           WORKING_DIRECTORY ${paraview_dir})
else()
  add_test(NAME output.paraview
           COMMAND /usr/bin/python3 -c
                   "raise SystemExit('pvbatch or xvfb-run not found: run scripts/deps --paraview')")
endif()
# What VTK, XDMF and HDF5 print when a file does not read is an error even if Python goes on.
set_tests_properties(output.paraview PROPERTIES LABELS paraview TIMEOUT 300
                     FAIL_REGULAR_EXPRESSION "ERR\\||XDMF Error|HDF5-DIAG|Loguru caught")
